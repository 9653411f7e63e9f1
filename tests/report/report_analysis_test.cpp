// The report's numbers on records with known statistics (report/analysis.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "common/detection_metrics.hpp"
#include "common/error.hpp"
#include "common/random.hpp"
#include "report/analysis.hpp"
#include "tests/runner/support/synthetic_results.hpp"

namespace ob::report {
namespace {

using records::GoalRecord;
using test::goal;

std::vector<const GoalRecord*> pointers(const std::vector<GoalRecord>& v) {
  std::vector<const GoalRecord*> out;
  for (const auto& r : v) out.push_back(&r);
  return out;
}

// 12 seeds. Baseline reaches seeds 8..11; the variant every seed but 0 and 9. So b (only the
// baseline) = 1 (seed 9), c (only the variant) = 7 (seeds 1..7), both = 3, neither = 1.
struct McNemarCase {
  std::vector<GoalRecord> base, var;
  McNemarCase() {
    for (std::uint64_t s = 0; s < 12; ++s) {
      base.push_back(goal("x", s, "off", false, s >= 8));
      var.push_back(goal("x", s, "on", true, s != 0 && s != 9));
    }
  }
};

TEST(ReportAnalysis, PairedOutcomesAndMcNemarExact) {
  McNemarCase m;
  const auto c = comparePaired(pointers(m.base), pointers(m.var), 1, "t");
  EXPECT_EQ(c.outcome.pairs, 12);
  EXPECT_EQ(c.outcome.only_first, 1);
  EXPECT_EQ(c.outcome.only_second, 7);
  EXPECT_EQ(c.outcome.both_succeeded, 3);
  EXPECT_EQ(c.outcome.neither, 1);
  ASSERT_TRUE(c.outcome.p.has_value()) << c.outcome.note;
  EXPECT_DOUBLE_EQ(*c.outcome.p, 18.0 / 256.0);  // 2 (C(8,0) + C(8,1)) / 2^8
  EXPECT_EQ(c.unpaired, 0);
}

TEST(ReportAnalysis, SummaryRatesUseWilson) {
  McNemarCase m;
  const auto s = summarise(pointers(m.var));
  EXPECT_EQ(s.goals, 12);
  EXPECT_EQ(s.succeeded, 10);
  EXPECT_EQ(s.aborted, 2);
  EXPECT_EQ(s.runs, 12);
  const auto w = wilsonInterval(10, 12);
  EXPECT_DOUBLE_EQ(s.success_ci.lo, w.lo);
  EXPECT_DOUBLE_EQ(s.success_ci.hi, w.hi);
  EXPECT_EQ(s.abort_reasons.at("planner:NoValidPath"), 2);
  EXPECT_DOUBLE_EQ(*summaryMetric(s, "aborted_rate"), 2.0 / 12.0);
  EXPECT_DOUBLE_EQ(*summaryMetric(s, "success_rate"), 10.0 / 12.0);
  EXPECT_DOUBLE_EQ(*summaryMetric(s, "rtf"), 40.0);
  EXPECT_DOUBLE_EQ(*summaryMetric(s, "min_clearance"), 0.5);
}

// Hollander & Wolfe (1973), p. 29 (R's ?wilcox.test): as path ratios of the baseline (x) and the
// variant (y) on 9 seeds; differences y - x have W- = 40, W+ = 5, exact two-sided p = 20 / 512.
const std::vector<double> kX = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kY = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

TEST(ReportAnalysis, PairedPathRatioWilcoxonMatchesTextbook) {
  std::vector<GoalRecord> base, var;
  for (std::size_t i = 0; i < kX.size(); ++i) {
    base.push_back(goal("x", i, "off", false, true, 10.0 * kX[i]));
    var.push_back(goal("x", i, "on", true, true, 10.0 * kY[i]));
  }
  const auto c = comparePaired(pointers(base), pointers(var), 7, "hw");
  const auto& m = c.metric("path_ratio");
  EXPECT_EQ(m.pairs, 9);
  EXPECT_EQ(m.nonzero, 9);
  ASSERT_TRUE(m.p.has_value()) << m.note;
  EXPECT_TRUE(m.exact);
  EXPECT_DOUBLE_EQ(*m.p, 20.0 / 512.0);
  // Median of y - x: sorted -1.022 -0.952 -0.62 -0.59 -0.49 -0.43 -0.01 0.08 0.147.
  EXPECT_NEAR(*m.median_diff, -0.49, 1e-9);
  EXPECT_NEAR(*m.first_median, 1.68, 1e-9);
  EXPECT_NEAR(*m.second_median, 1.06, 1e-9);
  // The interval is the stats module's bootstrap on the differences, seeded from (seed, stream).
  std::vector<double> d;
  for (std::size_t i = 0; i < kX.size(); ++i) d.push_back(10.0 * kY[i] / 10.0 - 10.0 * kX[i] / 10.0);
  const auto expected =
      bootstrapInterval(d, Statistic::kMedian, deriveSeed(7, "report.bootstrap/hw/path_ratio"));
  ASSERT_TRUE(m.diff_ci.has_value());
  EXPECT_DOUBLE_EQ(m.diff_ci->lo, expected.lo);
  EXPECT_DOUBLE_EQ(m.diff_ci->hi, expected.hi);
  EXPECT_LE(m.diff_ci->lo, *m.median_diff);
  EXPECT_GE(m.diff_ci->hi, *m.median_diff);
  // Same records and seed, same interval; another stream, (almost surely) another one.
  const auto again = comparePaired(pointers(base), pointers(var), 7, "hw");
  EXPECT_EQ(again.metric("path_ratio").diff_ci->lo, m.diff_ci->lo);
  EXPECT_EQ(again.metric("path_ratio").diff_ci->hi, m.diff_ci->hi);
}

TEST(ReportAnalysis, FewInformativePairsSayNTooSmall) {
  std::vector<GoalRecord> base, var;
  for (std::uint64_t s = 0; s < 8; ++s) {
    base.push_back(goal("x", s, "off", false, true, 12.0));
    // 5 differ, 3 equal: Wilcoxon could not reach p < 0.05 with 5.
    var.push_back(goal("x", s, "on", true, true, s < 5 ? 10.0 + 0.1 * static_cast<double>(s) : 12.0));
  }
  const auto c = comparePaired(pointers(base), pointers(var), 1, "t");
  const auto& m = c.metric("path_ratio");
  EXPECT_EQ(m.pairs, 8);
  EXPECT_EQ(m.nonzero, 5);
  EXPECT_FALSE(m.p.has_value());
  EXPECT_EQ(m.note, "n too small (5 non-zero differences)");
  EXPECT_TRUE(m.diff_ci.has_value());  // 8 pairs are enough for the interval
  EXPECT_EQ(c.outcome.note, "no discordant pairs");
  EXPECT_FALSE(c.outcome.p.has_value());
  EXPECT_EQ(c.metric("recoveries").note, "identical in all 8 pairs");

  // Six non-zero differences are enough.
  var[5].driven_length = 11.0;
  const auto c6 = comparePaired(pointers(base), pointers(var), 1, "t");
  EXPECT_TRUE(c6.metric("path_ratio").p.has_value());

  // Three discordant outcomes: no McNemar p.
  for (int i = 0; i < 3; ++i) var[static_cast<std::size_t>(i)].outcome = records::Outcome::kAborted;
  const auto c3 = comparePaired(pointers(base), pointers(var), 1, "t");
  EXPECT_EQ(c3.outcome.note, "n too small (3 discordant pairs)");
  EXPECT_FALSE(c3.outcome.p.has_value());
}

TEST(ReportAnalysis, ErrorsAreCountedButNeverPaired) {
  std::vector<GoalRecord> base, var;
  for (std::uint64_t s = 0; s < 4; ++s) {
    base.push_back(goal("x", s, "off", false, true));
    var.push_back(goal("x", s, "on", true, true));
  }
  var[2].outcome = records::Outcome::kError;
  var[2].error = "exit code 3: boom";
  const auto s = summarise(pointers(var));
  EXPECT_EQ(s.errors, 1);
  EXPECT_EQ(s.goals, 3);
  EXPECT_EQ(s.error_messages, std::vector<std::string>{"exit code 3: boom"});
  const auto c = comparePaired(pointers(base), pointers(var), 1, "t");
  EXPECT_EQ(c.outcome.pairs, 3);
  EXPECT_EQ(c.unpaired, 2);  // the error and its partner
}

TEST(ReportAnalysis, AnArmWithoutGoalsHasNoRatesAndNoNumbers) {
  std::vector<GoalRecord> only_errors = {goal("x", 0, "on", true, true)};
  only_errors[0].outcome = records::Outcome::kError;
  const auto s = summarise(pointers(only_errors));
  EXPECT_EQ(s.goals, 0);
  EXPECT_FALSE(summaryMetric(s, "aborted_rate").has_value());
  EXPECT_FALSE(summaryMetric(s, "path_ratio_median").has_value());
  EXPECT_FALSE(summaryMetric(s, "rtf").has_value());
  EXPECT_DOUBLE_EQ(*summaryMetric(s, "errors"), 1.0);
  EXPECT_EQ(s.aborted_ci.lo, 0.0);
  EXPECT_EQ(s.aborted_ci.hi, 1.0);
  const auto empty = summarise({});
  EXPECT_EQ(empty.goals, 0);
  EXPECT_EQ(empty.metric("path_ratio").n, 0);
}

TEST(ReportAnalysis, PathLengthIsThePlanInStaticMode) {
  GoalRecord r = goal("x", 0, "on", true, true, 13.0);
  r.mode = records::RunMode::kStatic;
  r.driven_length = 0;
  r.planned_length = 12.5;
  EXPECT_DOUBLE_EQ(*pathLength(r), 12.5);
  const auto s = summarise({&r});
  EXPECT_DOUBLE_EQ(s.metric("path_ratio").median, 1.25);
  EXPECT_EQ(s.metric("time_to_goal").n, 0);  // the robot does not drive
  GoalRecord zero = goal("x", 0, "on", true, true);
  zero.straight_line = 0;  // start on the goal: no ratio rather than a division by zero
  EXPECT_EQ(summarise({&zero}).metric("path_ratio").n, 0);
}

TEST(ReportAnalysis, SegmentationScoresFromCounts) {
  records::SegmentationCounts c;
  c.tp[1] = 90;
  c.fp[1] = 10;
  c.fn[1] = 30;
  c.frames = 3;
  const auto s = segmentationScores(c);
  EXPECT_DOUBLE_EQ(*s.precision[1], 0.9);
  EXPECT_DOUBLE_EQ(*s.recall[1], 0.75);
  EXPECT_DOUBLE_EQ(*s.iou[1], 90.0 / 130.0);
  EXPECT_FALSE(s.precision[0].has_value());  // no obstacle pixels at all
  EXPECT_DOUBLE_EQ(*s.mean_precision, 0.9);  // mean over the classes that have a value
}

TEST(ReportAnalysis, InstanceCountsPoolOverSeedsBeforeTheMetrics) {
  // Seed 0: one traversable patch, found at confidence 1 (alone: AP 0.995). Seed 1: one patch,
  // missed (alone: AP 0). Pooled: 2 patches, one TP at 1.0: recall 0.5 at precision 1. The
  // envelope [1, 1, 0] over mrec [0, 0.5, 1] is 1 up to 0.5, then 2 - 2 x, so the trapezoids give
  // 0.5 + 0.25 = 0.75 — not the mean of the seeds' APs (0.4975). P and R at the max F1: 1, 0.5.
  GoalRecord a = goal("x", 0, "on", true, true), b = goal("x", 1, "on", true, true);
  a.segmentation.instances.at(1).ground_truth = 1;
  a.segmentation.instances.at(1).add(1.0F, true);
  b.segmentation.instances.at(1).ground_truth = 1;
  const auto s = summarise({&a, &b});
  ASSERT_EQ(s.segmentation.instances.classes.size(), 2U);
  EXPECT_EQ(s.segmentation.instances.classes[1].ground_truth, 2U);
  const DetectionSummary d = ob::summarise(s.segmentation.instances);
  EXPECT_NEAR(d.classes[1].ap50, 0.75, 1e-12);
  EXPECT_NEAR(d.all.precision, 1.0, 1e-12);
  EXPECT_NEAR(d.all.recall, 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(d.classes[0].ap50));  // no obstacle truth: out of "all"
  EXPECT_NEAR(d.all.ap50, 0.75, 1e-12);
}

TEST(ReportAnalysis, BaselineIsTheLayerOffVariantUnlessAsked) {
  std::vector<GoalRecord> recs;
  for (std::uint64_t s = 0; s < 3; ++s) {
    recs.push_back(goal("x", s, "on_a", true, true));
    recs.push_back(goal("x", s, "off", false, true));
    recs.push_back(goal("x", s, "on_b", true, true));
  }
  const std::string dir = test::freshDir("baseline");
  test::FolderOptions o;
  o.artefacts = false;
  test::writeResultFolder(dir, recs, o);
  const auto rs = loadResultSet(dir);
  auto a = analyse(rs);
  ASSERT_EQ(a.scenarios.size(), 1U);
  EXPECT_EQ(a.scenarios[0].baseline, "off");
  ASSERT_EQ(a.scenarios[0].comparisons.size(), 2U);
  EXPECT_EQ(a.scenarios[0].comparisons[0].second, "on_a");
  EXPECT_EQ(a.scenarios[0].variants[0].variant, "off");
  AnalysisOptions opt;
  opt.baseline = "on_b";
  EXPECT_EQ(analyse(rs, opt).scenarios[0].baseline, "on_b");

  // No variant with the layer off: the first one.
  std::vector<GoalRecord> on_only;
  for (const auto& r : recs) {
    if (r.layer) on_only.push_back(r);
  }
  const std::string dir2 = test::freshDir("baseline2");
  test::writeResultFolder(dir2, on_only, o);
  EXPECT_EQ(analyse(loadResultSet(dir2)).scenarios[0].baseline, "on_a");
}

TEST(ReportAnalysis, ResultSetSortsAndRefusesDuplicates) {
  std::vector<GoalRecord> recs = {goal("x", 2, "on", true, true), goal("x", 1, "off", false, true),
                                  goal("x", 1, "on", true, true), goal("x", 2, "off", false, true)};
  const std::string dir = test::freshDir("resultset");
  test::FolderOptions o;
  o.artefacts = false;
  test::writeResultFolder(dir, recs, o);
  const auto rs = loadResultSet(dir);
  ASSERT_EQ(rs.records.size(), 4U);
  // Seed first, then the manifest's variant order (first seen: on, off).
  EXPECT_EQ(rs.records[0].run_id, "x/seed_1/on");
  EXPECT_EQ(rs.records[1].run_id, "x/seed_1/off");
  EXPECT_EQ(rs.records[3].run_id, "x/seed_2/off");
  EXPECT_EQ(rs.runDir("x", 1, "on"), dir + "/runs/x/seed_1/on");

  recs.push_back(recs.front());
  test::writeResultFolder(dir, recs, o);
  try {
    loadResultSet(dir);
    FAIL() << "a duplicated record must be refused";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "/runs.jsonl: record 5: run x/seed_2/on goal 0 is recorded twice (first as record 1)");
  }
  try {
    loadResultSet(dir + "/nope");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/nope: no such result folder");
  }
}

}  // namespace
}  // namespace ob::report
