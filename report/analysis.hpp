#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "records/results.hpp"
#include "report/result_set.hpp"
#include "report/stats.hpp"

namespace ob::report {

//! Fewest informative pairs (discordant pairs for McNemar, non-zero differences for Wilcoxon)
//! with which a two-sided exact test can reach p < 0.05: with n such pairs the smallest
//! attainable p is 2^(1-n), 0.0625 for n = 5 and 0.03125 for n = 6. Below it the report says
//! "n too small" instead of a p that cannot mean anything. The bootstrap interval of a paired
//! median needs as many pairs: with fewer, its percentiles are just the extreme observations.
inline constexpr int kMinInformativePairs = 6;

//! Order statistics of a sample (type 7 quantiles, stats.hpp). Every field but `n` and
//! `values` is meaningful only when n > 0.
struct Distribution {
  int n = 0;
  double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
  std::vector<double> values;  //!< sorted
};
Distribution describe(std::vector<double> values);

//! Which goals a metric is measured on.
enum class Over {
  kSucceeded,  //!< only goals that were reached (a path or a time to an aborted goal means little)
  kAllGoals,   //!< every goal with an outcome (succeeded or aborted)
};

//! A per-goal metric that the report summarises and compares between paired goals.
struct MetricDef {
  const char* name;   //!< key in tables, thresholds and compare output: "path_ratio"
  const char* label;  //!< human label: "path / straight line"
  const char* unit;   //!< "" (ratio, count), "s", "m"
  Over over;
  //! The value for one goal record; nullopt when the record does not have it.
  std::optional<double> (*value)(const records::GoalRecord&);
};

//! The paired per-goal metrics, in report order: path_ratio, optimal_ratio, time_to_goal,
//! recoveries, min_clearance.
const std::vector<MetricDef>& pairedMetrics();

//! Length of the path a goal's record stands for [m]: the driven path in closed loop, the planned
//! path in static mode (the robot does not move there; the paper's Fig. 8).
std::optional<double> pathLength(const records::GoalRecord& r);

//! Pixel-level segmentation scores of the paper's two classes (0 obstacle, 1 traversable) from
//! summed counts; a score is absent when its denominator is 0.
struct SegmentationScores {
  std::uint64_t frames = 0;
  std::optional<double> precision[2], recall[2], iou[2];
  std::optional<double> mean_precision, mean_recall;  //!< over the classes that have a value
};
SegmentationScores segmentationScores(const records::SegmentationCounts& c);

//! Everything the report says about one variant of one scenario, over all its seeds and goals.
struct VariantSummary {
  std::string scenario;
  std::string variant;
  bool layer = true;
  std::optional<records::ClearingPolicy> clearing_policy;  //!< none with the layer off
  std::optional<records::RunMode> mode;                    //!< none when no record ran
  int runs = 0;                                            //!< distinct seeds with a record
  int goals = 0;                                           //!< goals with an outcome: succeeded + aborted
  int succeeded = 0;
  int aborted = 0;
  int errors = 0;  //!< records with outcome "error": runs that crashed or could not start
  Interval success_ci{0, 1}, aborted_ci{0, 1};  //!< Wilson 95%
  //! One per pairedMetrics() entry, same order.
  std::vector<Distribution> metrics;
  int recoveries = 0;
  int collisions = 0;            //!< collision events
  int goals_with_collision = 0;  //!< goals with at least one
  int false_clears = 0;
  int hidden_rock_contacts = 0;
  std::map<std::string, int> collision_kinds;  //!< object kind -> events
  std::map<std::string, int> abort_reasons;    //!< abort_reason -> aborted goals
  double sim_time = 0;                         //!< [s] summed
  double wall_time = 0;                        //!< [s] summed
  std::optional<double> rtf;                   //!< sim_time / wall_time over all goals
  std::optional<double> rtf_min;               //!< the slowest goal's
  records::SegmentationCounts segmentation;    //!< summed over runs
  std::vector<std::string> error_messages;     //!< distinct, first few

  const Distribution& metric(const std::string& name) const;
};

VariantSummary summarise(const std::vector<const records::GoalRecord*>& records);

//! Paired outcomes of two arms on the same (seed, goal): counts and McNemar's exact test.
struct OutcomePairs {
  int pairs = 0;
  int both_succeeded = 0;
  int only_first = 0;   //!< first arm succeeded, second aborted (McNemar's b)
  int only_second = 0;  //!< second succeeded, first aborted (c)
  int neither = 0;
  std::optional<double> p;  //!< present when b + c >= kMinInformativePairs
  std::string note;         //!< why p is absent
};

//! One metric on the pairs where both arms have a value: differences second - first.
struct MetricPairs {
  std::string metric;
  int pairs = 0;
  int nonzero = 0;   //!< pairs whose difference is not 0 (what Wilcoxon ranks)
  int positive = 0;  //!< of them, differences > 0
  std::optional<double> first_median, second_median;
  std::optional<double> median_diff;  //!< median of (second - first)
  std::optional<Interval> diff_ci;    //!< percentile bootstrap 95% CI of that median, fixed seed
  std::optional<double> p;            //!< Wilcoxon signed-rank, two-sided
  bool exact = false;                 //!< p from the exact null distribution
  std::string note;                   //!< why p or the CI is absent
};

//! Two arms of one scenario paired on (seed, goal index): a variant against the baseline, or the
//! same variant in two result folders (`compare`).
struct PairedComparison {
  std::string scenario;
  std::string first, second;  //!< arm names as shown
  OutcomePairs outcome;
  std::vector<MetricPairs> metrics;  //!< one per pairedMetrics() entry
  int unpaired = 0;                  //!< goals of either arm without a partner, errors included
  int seeds = 0;                     //!< distinct seeds among the pairs

  const MetricPairs& metric(const std::string& name) const;
};

//! Pairs the records of two arms on (seed, goal_index); records with outcome "error" are never
//! paired. Bootstrap intervals draw from a stream derived from `seed` and `stream` + the metric's
//! name, so every interval is reproducible and independent of the others.
PairedComparison comparePaired(const std::vector<const records::GoalRecord*>& first,
                               const std::vector<const records::GoalRecord*>& second, std::uint64_t seed,
                               const std::string& stream, int resamples = 10000);

struct ScenarioAnalysis {
  std::string name;
  std::optional<records::RunMode> mode;       //!< the first variant's that has one
  std::string baseline;                       //!< variant every other one is compared with
  std::vector<VariantSummary> variants;       //!< baseline first, then the others in suite order
  std::vector<PairedComparison> comparisons;  //!< each non-baseline variant vs the baseline
};

struct AnalysisOptions {
  //! Baseline variant for every scenario that has it; otherwise the first variant with the layer
  //! off, otherwise the first variant.
  std::string baseline;
  std::uint64_t bootstrap_seed = 20240601;
  int resamples = 10000;
  bool compare_variants = true;  //!< false: summaries only (what `check` needs)
};

struct SuiteAnalysis {
  std::vector<ScenarioAnalysis> scenarios;
};

SuiteAnalysis analyse(const ResultSet& results, const AnalysisOptions& options = {});

//! The records of one scenario and variant, in result-set order.
std::vector<const records::GoalRecord*> recordsOf(const ResultSet& results, const std::string& scenario,
                                                  const std::string& variant);

//! A scalar of a VariantSummary by name, for thresholds (`check`): see summaryMetricNames().
//! nullopt when the summary has no value for it (e.g. a median over no succeeded goal).
std::optional<double> summaryMetric(const VariantSummary& s, const std::string& name);
//! Name and one-line description of every summary metric, in documentation order.
const std::vector<std::pair<std::string, std::string>>& summaryMetricNames();

}  // namespace ob::report
