// Mask IoU, COCO's greedy matching and the instance metrics of hand-made frames (expected values
// worked out in the comments).
#include "pipeline/perception/instance_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/pipeline/perception/label_art.hpp"

namespace ob::perception {
namespace {

using msgs::SegClass;

//! An instance whose mask is the '#' of `rows`, placed with its top-left pixel at (x, y).
Instance art(SegClass cls, float confidence, int x, int y, const std::vector<std::string>& rows) {
  return test::instanceArt(cls, confidence, x, y, rows);
}

//! A one-row instance covering columns [x0, x1) of row 0.
Instance run(SegClass cls, float confidence, int x0, int x1) {
  return art(cls, confidence, x0, 0, {std::string(static_cast<std::size_t>(x1 - x0), '#')});
}

TEST(InstanceMetrics, MaskOverlapCountsPixelsThroughTheRois) {
  // a: 3x2 block at (0, 0) with one hole; b: 2x2 block at (1, 1). Image coordinates:
  //   a: (0,0) (1,0) (2,0) / (0,1) (2,1)        5 px
  //   b: (1,1) (2,1) / (1,2) (2,2)              4 px
  // intersection {(2,1)} = 1 px, union 5 + 4 - 1 = 8 px.
  const Instance a = art(SegClass::kObstacle, 1.0F, 0, 0, {"###", "#.#"});
  const Instance b = art(SegClass::kObstacle, 1.0F, 1, 1, {"##", "##"});
  const MaskOverlap o = maskOverlap(a, b);
  EXPECT_EQ(maskArea(a), 5U);
  EXPECT_EQ(o.intersection, 1U);
  EXPECT_EQ(o.union_area, 8U);
  EXPECT_DOUBLE_EQ(o.iou(), 1.0 / 8.0);
  EXPECT_EQ(maskOverlap(a, art(SegClass::kObstacle, 1.0F, 10, 10, {"#"})).intersection, 0U);
}

TEST(InstanceMetrics, IouOfExactlyOneHalfMatchesAndJustBelowDoesNot) {
  const std::vector<Instance> truth{run(SegClass::kObstacle, 1.0F, 0, 20)};  // 20 px
  // 10 of the 20: IoU 10 / 20 = 0.5, a match (>=).
  EXPECT_EQ(matchInstances({run(SegClass::kObstacle, 0.9F, 0, 10)}, truth), std::vector<int>{0});
  // 11 px of which 10 inside: IoU 10 / 21 = 0.476, no match.
  EXPECT_EQ(matchInstances({run(SegClass::kObstacle, 0.9F, 10, 21)}, truth), std::vector<int>{-1});
  // 11 inside: 11 / 20 = 0.55, a match.
  EXPECT_EQ(matchInstances({run(SegClass::kObstacle, 0.9F, 0, 11)}, truth), std::vector<int>{0});
}

TEST(InstanceMetrics, GreedyByScoreADuplicateIsAFalsePositiveAndTiesKeepTheirOrder) {
  const std::vector<Instance> truth{run(SegClass::kObstacle, 1.0F, 0, 10)};
  // The 0.9 prediction (IoU 0.6) takes the instance before the 0.8 one (IoU 1.0): COCO matches by
  // score, not by IoU; the second is a duplicate, a false positive.
  const std::vector<Instance> dup{run(SegClass::kObstacle, 0.8F, 0, 10),
                                  run(SegClass::kObstacle, 0.9F, 0, 6)};
  EXPECT_EQ(matchInstances(dup, truth), (std::vector<int>{-1, 0}));
  // Equal scores: the first given wins (stable order).
  const std::vector<Instance> tie{run(SegClass::kObstacle, 0.5F, 0, 6),
                                  run(SegClass::kObstacle, 0.5F, 0, 10)};
  EXPECT_EQ(matchInstances(tie, truth), (std::vector<int>{0, -1}));
  // Another class never matches; background predictions are not scored at all.
  EXPECT_EQ(matchInstances({run(SegClass::kTraversable, 0.9F, 0, 10)}, truth), std::vector<int>{-1});
}

TEST(InstanceMetrics, AFrameGivesTheHandComputedApPerClassAndOverall) {
  // Obstacles A = [0, 10) and B = [20, 30) of row 0; no traversable ground truth.
  const std::vector<Instance> truth{run(SegClass::kObstacle, 1.0F, 0, 10),
                                    run(SegClass::kObstacle, 1.0F, 20, 30)};
  // 0.9 on A (TP), 0.8 a duplicate of A (FP), 0.7 on B (TP), a traversable 0.6 (FP of a class
  // without ground truth), a background one (ignored). The obstacle class is then 2 ground
  // truths with TP, FP, TP: AP 0.828333 (tests/common/detection_metrics_test.cpp, case A).
  const std::vector<Instance> predicted{
      run(SegClass::kObstacle, 0.9F, 0, 10), run(SegClass::kObstacle, 0.8F, 1, 10),
      run(SegClass::kObstacle, 0.7F, 20, 29), run(SegClass::kTraversable, 0.6F, 40, 50),
      run(SegClass::kBackground, 0.6F, 0, 50)};
  DetectionCounts counts;
  addInstanceFrame(counts, predicted, truth);
  ASSERT_EQ(counts.classes.size(), 2U);
  EXPECT_EQ(counts.classes[0].ground_truth, 2U);
  EXPECT_EQ(counts.classes[0].predictions(), 3U);
  EXPECT_EQ(counts.classes[1].ground_truth, 0U);
  EXPECT_EQ(counts.classes[1].predictions(), 1U);
  const DetectionSummary s = summarise(counts);
  EXPECT_NEAR(s.classes[0].ap50, 0.8283333333, 1e-9);
  EXPECT_NEAR(s.classes[0].precision, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.classes[0].recall, 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(s.classes[1].ap50));
  EXPECT_NEAR(s.all.ap50, s.classes[0].ap50, 1e-12);

  // Pooled with a second frame where the traversable patch is found (IoU 1, score 1): the
  // traversable class gets 1 ground truth and predictions 0.6 FP, 1.0 TP: recall 1 at the first
  // point already (P 1), so its AP is Ultralytics' perfect 0.995 and "all" the mean of both.
  DetectionCounts second;
  addInstanceFrame(second, {run(SegClass::kTraversable, 1.0F, 0, 5)},
                   {run(SegClass::kTraversable, 1.0F, 0, 5)});
  counts += second;
  const DetectionSummary pooled = summarise(counts);
  EXPECT_NEAR(pooled.classes[1].ap50, 0.995, 1e-12);
  EXPECT_NEAR(pooled.all.ap50, (0.8283333333 + 0.995) / 2, 1e-9);
}

TEST(InstanceMetrics, SpecksBelowTheMinimumAreaAreNeitherTruthNorFalsePositives) {
  // Truth: a 30-px region and a 5-px speck; predictions: the region (TP), a 4-px speck that
  // matches nothing and a 25-px false region. With min_area 20 (COCO's area range, lower bound):
  // 1 truth, the speck ignored, TP + FP. With min_area 1: 2 truths, TP + 2 FP.
  const std::vector<Instance> truth{run(SegClass::kTraversable, 1.0F, 0, 30),
                                    run(SegClass::kTraversable, 1.0F, 40, 45)};
  const std::vector<Instance> predicted{run(SegClass::kTraversable, 1.0F, 0, 30),
                                        run(SegClass::kTraversable, 1.0F, 50, 54),
                                        run(SegClass::kTraversable, 1.0F, 60, 85)};
  DetectionCounts ranged, all;
  addInstanceFrame(ranged, predicted, truth, kInstanceMatchIou, 20);
  addInstanceFrame(all, predicted, truth);
  EXPECT_EQ(ranged.classes[1].ground_truth, 1U);
  EXPECT_EQ(ranged.classes[1].predictions(), 2U);
  EXPECT_EQ(ranged.classes[1].bins.at(1000).tp, 1U);
  EXPECT_EQ(all.classes[1].ground_truth, 2U);
  EXPECT_EQ(all.classes[1].predictions(), 3U);
  EXPECT_EQ(all.classes[1].bins.at(1000).fp, 2U);
}

}  // namespace
}  // namespace ob::perception
