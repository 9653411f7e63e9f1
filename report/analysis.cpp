#include "report/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include "common/random.hpp"

namespace ob::report {
namespace {

using records::GoalRecord;

std::string count(int n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

bool hasOutcome(const GoalRecord& r) {
  return r.outcome == records::Outcome::kSucceeded || r.outcome == records::Outcome::kAborted;
}

std::optional<double> ratio(std::optional<double> num, std::optional<double> den) {
  if (!num || !den || !(*den > 0.0) || !std::isfinite(*num)) return std::nullopt;
  return *num / *den;
}

std::optional<double> pathRatio(const GoalRecord& r) { return ratio(pathLength(r), r.straight_line); }
std::optional<double> optimalRatio(const GoalRecord& r) { return ratio(pathLength(r), r.optimal_length); }
std::optional<double> timeToGoal(const GoalRecord& r) {
  if (r.mode == records::RunMode::kStatic) return std::nullopt;  // the robot does not drive
  return r.time_to_goal;
}
std::optional<double> recoveries(const GoalRecord& r) { return static_cast<double>(r.recoveries); }
std::optional<double> minClearance(const GoalRecord& r) { return r.min_clearance; }

std::optional<double> fraction(std::uint64_t num, std::uint64_t den) {
  if (den == 0) return std::nullopt;
  return static_cast<double>(num) / static_cast<double>(den);
}

std::optional<double> meanOf(const std::optional<double> (&v)[2]) {
  double sum = 0;
  int n = 0;
  for (const auto& x : v) {
    if (x) {
      sum += *x;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<double> medianOf(const Distribution& d) {
  if (d.n == 0) return std::nullopt;
  return d.median;
}
std::optional<double> maxOf(const Distribution& d) {
  if (d.n == 0) return std::nullopt;
  return d.max;
}

}  // namespace

Distribution describe(std::vector<double> values) {
  Distribution d;
  std::sort(values.begin(), values.end());
  d.n = static_cast<int>(values.size());
  if (d.n > 0) {
    d.median = quantile(values, 0.5);
    d.q1 = quantile(values, 0.25);
    d.q3 = quantile(values, 0.75);
    d.min = values.front();
    d.max = values.back();
  }
  d.values = std::move(values);
  return d;
}

std::optional<double> pathLength(const GoalRecord& r) {
  if (r.mode == records::RunMode::kStatic) return r.planned_length;
  return r.driven_length;
}

const std::vector<MetricDef>& pairedMetrics() {
  static const std::vector<MetricDef> defs = {
      {"path_ratio", "path / straight line", "", Over::kSucceeded, &pathRatio},
      {"optimal_ratio", "path / A* optimum", "", Over::kSucceeded, &optimalRatio},
      {"time_to_goal", "time to goal", "s", Over::kSucceeded, &timeToGoal},
      {"recoveries", "recoveries per goal", "", Over::kAllGoals, &recoveries},
      {"min_clearance", "min clearance to SOLID", "m", Over::kAllGoals, &minClearance},
  };
  return defs;
}

SegmentationScores segmentationScores(const records::SegmentationCounts& c) {
  SegmentationScores s;
  s.frames = c.frames;
  for (int k = 0; k < 2; ++k) {
    s.precision[k] = fraction(c.tp[k], c.tp[k] + c.fp[k]);
    s.recall[k] = fraction(c.tp[k], c.tp[k] + c.fn[k]);
    s.iou[k] = fraction(c.tp[k], c.tp[k] + c.fp[k] + c.fn[k]);
  }
  s.mean_precision = meanOf(s.precision);
  s.mean_recall = meanOf(s.recall);
  return s;
}

const Distribution& VariantSummary::metric(const std::string& name) const {
  const auto& defs = pairedMetrics();
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (name == defs[i].name) return metrics.at(i);
  }
  throw std::invalid_argument("VariantSummary::metric: unknown metric " + name);
}

const MetricPairs& PairedComparison::metric(const std::string& name) const {
  for (const auto& m : metrics) {
    if (m.metric == name) return m;
  }
  throw std::invalid_argument("PairedComparison::metric: unknown metric " + name);
}

VariantSummary summarise(const std::vector<const GoalRecord*>& records) {
  VariantSummary s;
  const auto& defs = pairedMetrics();
  std::vector<std::vector<double>> values(defs.size());
  std::set<std::uint64_t> seeds;
  // Identity from the first record that ran: an error record carries no variant settings.
  const GoalRecord* identity = nullptr;
  for (const GoalRecord* r : records) {
    if (!identity || (!hasOutcome(*identity) && hasOutcome(*r))) identity = r;
  }
  if (identity) {
    s.scenario = identity->scenario;
    s.variant = identity->variant;
    s.layer = identity->layer;
    s.clearing_policy = identity->clearing_policy;
    s.mode = identity->mode;
  }
  for (const GoalRecord* r : records) {
    seeds.insert(r->seed);
    if (!hasOutcome(*r)) {
      ++s.errors;
      const std::string msg = r->error.empty() ? records::toString(r->outcome) : r->error;
      if (s.error_messages.size() < 3 &&
          std::find(s.error_messages.begin(), s.error_messages.end(), msg) == s.error_messages.end())
        s.error_messages.push_back(msg);
      continue;
    }
    ++s.goals;
    const bool ok = r->outcome == records::Outcome::kSucceeded;
    if (ok) {
      ++s.succeeded;
    } else {
      ++s.aborted;
      ++s.abort_reasons[r->abort_reason.empty() ? "(no reason recorded)" : r->abort_reason];
    }
    for (std::size_t i = 0; i < defs.size(); ++i) {
      if (defs[i].over == Over::kSucceeded && !ok) continue;
      if (const auto v = defs[i].value(*r); v && std::isfinite(*v)) values[i].push_back(*v);
    }
    s.recoveries += r->recoveries;
    s.collisions += static_cast<int>(r->collisions.size());
    s.goals_with_collision += r->collisions.empty() ? 0 : 1;
    for (const auto& c : r->collisions) ++s.collision_kinds[c.kind.empty() ? "?" : c.kind];
    s.false_clears += r->false_clears;
    s.hidden_rock_contacts += r->hidden_rock_contacts;
    s.sim_time += r->sim_time;
    s.wall_time += r->wall_time;
    if (r->rtf > 0 && std::isfinite(r->rtf)) s.rtf_min = s.rtf_min ? std::min(*s.rtf_min, r->rtf) : r->rtf;
    s.segmentation += r->segmentation;
  }
  s.runs = static_cast<int>(seeds.size());
  s.success_ci = wilsonInterval(s.succeeded, s.goals);
  s.aborted_ci = wilsonInterval(s.aborted, s.goals);
  for (auto& v : values) s.metrics.push_back(describe(std::move(v)));
  if (s.wall_time > 0) s.rtf = s.sim_time / s.wall_time;
  return s;
}

PairedComparison comparePaired(const std::vector<const GoalRecord*>& first,
                               const std::vector<const GoalRecord*>& second, std::uint64_t seed,
                               const std::string& stream, int resamples) {
  PairedComparison c;
  using Key = std::pair<std::uint64_t, int>;  // (seed, goal index)
  std::map<Key, const GoalRecord*> a, b;
  for (const auto* r : first) {
    if (hasOutcome(*r)) a[{r->seed, r->goal_index}] = r;
  }
  for (const auto* r : second) {
    if (hasOutcome(*r)) b[{r->seed, r->goal_index}] = r;
  }
  std::vector<std::pair<const GoalRecord*, const GoalRecord*>> pairs;
  for (const auto& [key, ra] : a) {
    const auto it = b.find(key);
    if (it != b.end()) pairs.emplace_back(ra, it->second);
  }
  c.unpaired = static_cast<int>(first.size() + second.size() - 2 * pairs.size());
  std::set<std::uint64_t> seeds;
  for (const auto& [ra, rb] : pairs) seeds.insert(ra->seed);
  c.seeds = static_cast<int>(seeds.size());

  auto& o = c.outcome;
  o.pairs = static_cast<int>(pairs.size());
  for (const auto& [ra, rb] : pairs) {
    const bool sa = ra->outcome == records::Outcome::kSucceeded,
               sb = rb->outcome == records::Outcome::kSucceeded;
    if (sa && sb) ++o.both_succeeded;
    if (sa && !sb) ++o.only_first;
    if (!sa && sb) ++o.only_second;
    if (!sa && !sb) ++o.neither;
  }
  const int discordant = o.only_first + o.only_second;
  if (o.pairs == 0) {
    o.note = "no paired goals";
  } else if (discordant == 0) {
    o.note = "no discordant pairs";
  } else if (discordant < kMinInformativePairs) {
    o.note = "n too small (" + count(discordant, "discordant pair") + ")";
  } else {
    o.p = mcnemarExactP(o.only_first, o.only_second);
  }

  for (const auto& def : pairedMetrics()) {
    MetricPairs m;
    m.metric = def.name;
    std::vector<double> x, y, d;
    for (const auto& [ra, rb] : pairs) {
      if (def.over == Over::kSucceeded &&
          (ra->outcome != records::Outcome::kSucceeded || rb->outcome != records::Outcome::kSucceeded))
        continue;
      const auto va = def.value(*ra), vb = def.value(*rb);
      if (!va || !vb || !std::isfinite(*va) || !std::isfinite(*vb)) continue;
      x.push_back(*va);
      y.push_back(*vb);
      d.push_back(*vb - *va);
    }
    m.pairs = static_cast<int>(d.size());
    m.nonzero = static_cast<int>(std::count_if(d.begin(), d.end(), [](double v) { return v != 0.0; }));
    m.positive = static_cast<int>(std::count_if(d.begin(), d.end(), [](double v) { return v > 0.0; }));
    if (m.pairs > 0) {
      m.first_median = median(x);
      m.second_median = median(y);
      m.median_diff = median(d);
    }
    if (m.pairs == 0) {
      m.note = "no paired values";
    } else if (m.nonzero == 0) {
      m.note = m.pairs == 1 ? "identical in the one pair" : "identical in all " + count(m.pairs, "pair");
    } else if (m.nonzero < kMinInformativePairs) {
      m.note = "n too small (" + count(m.nonzero, "non-zero difference") + ")";
    } else {
      const auto w = wilcoxonSignedRank(y, x);
      m.p = w.p_value;
      m.exact = w.exact;
    }
    if (m.pairs >= kMinInformativePairs) {
      const std::uint64_t s = deriveSeed(seed, "report.bootstrap/" + stream + "/" + def.name);
      m.diff_ci = bootstrapInterval(d, Statistic::kMedian, s, resamples);
    }
    c.metrics.push_back(std::move(m));
  }
  return c;
}

std::vector<const GoalRecord*> recordsOf(const ResultSet& results, const std::string& scenario,
                                         const std::string& variant) {
  std::vector<const GoalRecord*> out;
  for (const auto& r : results.records) {
    if (r.scenario == scenario && r.variant == variant) out.push_back(&r);
  }
  return out;
}

SuiteAnalysis analyse(const ResultSet& results, const AnalysisOptions& options) {
  SuiteAnalysis out;
  for (const auto& name : results.scenarioNames()) {
    ScenarioAnalysis sa;
    sa.name = name;
    std::vector<VariantSummary> summaries;
    for (const auto& v : results.variantNames(name)) {
      VariantSummary s = summarise(recordsOf(results, name, v));
      s.scenario = name;
      s.variant = v;
      summaries.push_back(std::move(s));
    }
    if (summaries.empty()) continue;
    // Baseline: the requested one, else the first variant with the layer off, else the first.
    std::size_t base = 0;
    bool chosen = false;
    for (std::size_t i = 0; i < summaries.size() && !options.baseline.empty(); ++i) {
      if (summaries[i].variant == options.baseline && summaries[i].goals + summaries[i].errors > 0) {
        base = i;
        chosen = true;
      }
    }
    for (std::size_t i = 0; i < summaries.size() && !chosen; ++i) {
      if (!summaries[i].layer && summaries[i].goals + summaries[i].errors > 0) {
        base = i;
        chosen = true;
      }
    }
    std::rotate(summaries.begin(), summaries.begin() + static_cast<long>(base),
                summaries.begin() + static_cast<long>(base) + 1);
    sa.baseline = summaries.front().variant;
    for (const auto& s : summaries) {
      if (!sa.mode) sa.mode = s.mode;
    }
    const auto base_records = recordsOf(results, name, sa.baseline);
    for (std::size_t i = 1; i < summaries.size() && options.compare_variants; ++i) {
      sa.comparisons.push_back(
          comparePaired(base_records, recordsOf(results, name, summaries[i].variant), options.bootstrap_seed,
                        name + "/" + sa.baseline + "/" + summaries[i].variant, options.resamples));
      sa.comparisons.back().scenario = name;
      sa.comparisons.back().first = sa.baseline;
      sa.comparisons.back().second = summaries[i].variant;
    }
    sa.variants = std::move(summaries);
    out.scenarios.push_back(std::move(sa));
  }
  return out;
}

const std::vector<std::pair<std::string, std::string>>& summaryMetricNames() {
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"goals", "goals with an outcome (succeeded + aborted)"},
      {"errors", "records of runs that failed to run (outcome error)"},
      {"success_rate", "succeeded / goals, in [0, 1]"},
      {"aborted_rate", "aborted / goals, in [0, 1]"},
      {"path_ratio_median", "median path / straight line over succeeded goals"},
      {"path_ratio_max", "largest path / straight line over succeeded goals"},
      {"optimal_ratio_median", "median path / A* optimum over succeeded goals"},
      {"optimal_ratio_max", "largest path / A* optimum over succeeded goals"},
      {"time_to_goal_median", "median time to goal over succeeded goals [s]"},
      {"recoveries", "recovery behaviours run, summed over goals"},
      {"recoveries_per_goal", "recoveries / goals"},
      {"collisions", "collision events with SOLID objects, summed"},
      {"goals_with_collision", "goals with at least one collision"},
      {"false_clears", "cells the layer cleared that hold a SOLID object, summed"},
      {"hidden_rock_contacts", "contacts with rocks hidden in grass, summed"},
      {"min_clearance", "smallest clearance of any goal to a SOLID object [m]"},
      {"rtf", "real-time factor: summed sim time / summed wall time"},
      {"rtf_min", "real-time factor of the slowest goal"},
      {"seg_precision", "pixel precision of the traversable class"},
      {"seg_recall", "pixel recall of the traversable class"},
  };
  return names;
}

std::optional<double> summaryMetric(const VariantSummary& s, const std::string& name) {
  const auto rate = [&](int k) -> std::optional<double> {
    if (s.goals == 0) return std::nullopt;
    return static_cast<double>(k) / s.goals;
  };
  if (name == "goals") return s.goals;
  if (name == "errors") return s.errors;
  if (name == "success_rate") return rate(s.succeeded);
  if (name == "aborted_rate") return rate(s.aborted);
  if (name == "path_ratio_median") return medianOf(s.metric("path_ratio"));
  if (name == "path_ratio_max") return maxOf(s.metric("path_ratio"));
  if (name == "optimal_ratio_median") return medianOf(s.metric("optimal_ratio"));
  if (name == "optimal_ratio_max") return maxOf(s.metric("optimal_ratio"));
  if (name == "time_to_goal_median") return medianOf(s.metric("time_to_goal"));
  if (name == "recoveries") return s.recoveries;
  if (name == "recoveries_per_goal") return rate(s.recoveries);
  if (name == "collisions") return s.collisions;
  if (name == "goals_with_collision") return s.goals_with_collision;
  if (name == "false_clears") return s.false_clears;
  if (name == "hidden_rock_contacts") return s.hidden_rock_contacts;
  if (name == "min_clearance") {
    const auto& d = s.metric("min_clearance");
    if (d.n == 0) return std::nullopt;
    return d.min;
  }
  if (name == "rtf") return s.rtf;
  if (name == "rtf_min") return s.rtf_min;
  if (name == "seg_precision") return segmentationScores(s.segmentation).precision[1];
  if (name == "seg_recall") return segmentationScores(s.segmentation).recall[1];
  throw std::invalid_argument("summaryMetric: unknown metric " + name);
}

}  // namespace ob::report
