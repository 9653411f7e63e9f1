// Ultralytics' ap_per_class / compute_ap on counts whose AP, precision and recall are worked out
// by hand in the comments.
#include "common/detection_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ob {
namespace {

//! Class 0 of case A: 2 ground-truth instances; predictions 0.9 TP, 0.8 FP, 0.7 TP.
//! After each: recall 0.5, 0.5, 1; precision 1, 0.5, 2/3.
DetectionCounts caseA() {
  DetectionCounts c;
  c.at(0).ground_truth = 2;
  c.at(0).add(0.9F, true);
  c.at(0).add(0.8F, false);
  c.at(0).add(0.7F, true);
  return c;
}

TEST(DetectionMetrics, UltralyticsAp101DiffersFromAllPointsAndCoco) {
  const std::vector<double> recall{0.5, 0.5, 1.0}, precision{1.0, 0.5, 2.0 / 3.0};
  // Ultralytics: mrec [0, .5, .5, 1, 1], envelope of mpre [1, 1, .5, 2/3, 0] = [1, 1, 2/3, 2/3, 0].
  // np.interp at x = k/100: 1 for k < 50; at 0.5 the later duplicate, 2/3; 2/3 up to k = 99;
  // 0 at x = 1 (xp[-1]). Trapezoids: 49 * 0.01 * 1 + 0.01 * (1 + 2/3) / 2 + 49 * 0.01 * 2/3
  // + 0.01 * (2/3) / 2 = 0.49 + 0.008333 + 0.326667 + 0.003333 = 0.828333.
  EXPECT_NEAR(averagePrecision(recall, precision, ApMethod::kUltralytics), 0.8283333333, 1e-9);
  // All points (VOC): 0.5 * 1 + 0.5 * 2/3 = 0.833333.
  EXPECT_NEAR(averagePrecision(recall, precision, ApMethod::kAllPoints), 0.8333333333, 1e-9);
  // COCO: envelope over the detections [1, 2/3, 2/3]; r = 0 ... 0.50 (51 thresholds) take the
  // first detection (1), r = 0.51 ... 1 (50) the third (2/3): (51 + 50 * 2/3) / 101 = 0.834983.
  EXPECT_NEAR(averagePrecision(recall, precision, ApMethod::kCoco101), (51.0 + 50.0 * 2.0 / 3.0) / 101.0,
              1e-12);
  EXPECT_NEAR(summarise(caseA()).classes[0].ap50, 0.8283333333, 1e-9);
}

TEST(DetectionMetrics, PrecisionAndRecallAtTheMaxF1Confidence) {
  // On the confidence grid: above 0.9 R = 0, P = 1; between 0.9 and 0.7 F1 < 0.8 (e.g. 0.75:
  // R 0.75, P 0.583, F1 0.656); at and below 0.7 R = 1, P = 2/3, F1 = 0.8, the maximum, which
  // 70 % of the grid holds, so the smoothed maximum lies there.
  const DetectionSummary s = summarise(caseA());
  ASSERT_EQ(s.classes.size(), 1U);
  EXPECT_NEAR(s.classes[0].precision, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.classes[0].recall, 1.0, 1e-9);
  EXPECT_NEAR(s.classes[0].f1, 0.8, 1e-9);
  EXPECT_LE(s.confidence, 0.7);
  EXPECT_EQ(s.classes[0].ground_truth, 2U);
  EXPECT_EQ(s.classes[0].predictions, 3U);
  EXPECT_FALSE(s.scores_constant);
  EXPECT_NEAR(s.all.ap50, s.classes[0].ap50, 1e-12);
}

TEST(DetectionMetrics, APerfectConstantScoreDetectorScoresUltralyticsPerfect0995) {
  // One point (R 1, P 1): the interpolated envelope is 1 up to x = 0.99 and 0 at x = 1, so the
  // last trapezoid is half: 0.99 + 0.005 = 0.995, YOLO's familiar "perfect" mAP50.
  DetectionCounts c;
  c.at(1).ground_truth = 3;
  for (int k = 0; k < 3; ++k) c.at(1).add(1.0F, true);
  const DetectionSummary s = summarise(c);
  EXPECT_NEAR(s.classes[1].ap50, 0.995, 1e-12);
  EXPECT_DOUBLE_EQ(s.classes[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(s.classes[1].recall, 1.0);
  EXPECT_TRUE(s.scores_constant);
}

TEST(DetectionMetrics, ClassesWithoutGroundTruthAreLeftOutAndClassesWithoutPredictionsScoreZero) {
  DetectionCounts c;
  c.at(0).ground_truth = 1;  // never predicted: P = R = AP = 0, and it counts in "all"
  c.at(1).ground_truth = 1;  // perfect: AP 0.995
  c.at(1).add(1.0F, true);
  c.at(2).add(0.5F, false);  // no ground truth: NaN, out of "all"
  const DetectionSummary s = summarise(c);
  EXPECT_DOUBLE_EQ(s.classes[0].ap50, 0.0);
  EXPECT_DOUBLE_EQ(s.classes[0].precision, 0.0);
  EXPECT_DOUBLE_EQ(s.classes[0].recall, 0.0);
  EXPECT_TRUE(std::isnan(s.classes[2].ap50));
  EXPECT_TRUE(std::isnan(s.classes[2].precision));
  EXPECT_TRUE(std::isnan(s.classes[2].recall));
  EXPECT_EQ(s.classes[2].predictions, 1U);
  EXPECT_NEAR(s.all.ap50, (0.0 + 0.995) / 2, 1e-12);
  EXPECT_NEAR(s.all.precision, 0.5, 1e-12);
  EXPECT_NEAR(s.all.recall, 0.5, 1e-12);
  EXPECT_EQ(s.all.ground_truth, 2U);
  EXPECT_EQ(s.all.predictions, 2U);
  EXPECT_FALSE(s.scores_constant);  // two confidences, 1.0 and 0.5
}

TEST(DetectionMetrics, TiedConfidencesAreOneOperatingPointWhateverTheOrder) {
  // 2 ground truths, one TP and one FP at 0.5: one point (R 0.5, P 0.5). The envelope
  // [1, 0.5, 0] over mrec [0, 0.5, 1] interpolates to 1 - x, whose trapezoids are exact: 0.5.
  // Taken one by one, TP first would have given a point (0.5, 1) and a larger AP.
  DetectionCounts tp_first, fp_first;
  tp_first.at(0).ground_truth = fp_first.at(0).ground_truth = 2;
  tp_first.at(0).add(0.5F, true);
  tp_first.at(0).add(0.5F, false);
  fp_first.at(0).add(0.5F, false);
  fp_first.at(0).add(0.5F, true);
  EXPECT_NEAR(summarise(tp_first).classes[0].ap50, 0.5, 1e-12);
  EXPECT_NEAR(summarise(fp_first).classes[0].ap50, 0.5, 1e-12);
}

TEST(DetectionMetrics, CountsMergeByAddingAndBinConfidencesAt1e3) {
  DetectionCounts a, b;
  a.at(0).ground_truth = 1;
  a.at(0).add(0.9F, true);
  b.at(0).ground_truth = 1;
  b.at(0).add(0.8F, false);
  b.at(1).ground_truth = 4;
  a += b;
  a.at(0).add(0.7F, true);
  a.at(0).ground_truth += 0;
  const DetectionCounts whole = caseA();
  ASSERT_EQ(a.classes.size(), 2U);
  EXPECT_EQ(a.classes[0].ground_truth, 2U);
  EXPECT_EQ(a.classes[1].ground_truth, 4U);
  EXPECT_DOUBLE_EQ(summarise(a).classes[0].ap50, summarise(whole).classes[0].ap50);

  ClassDetections q;
  q.add(0.9004F, true);
  q.add(0.8996F, false);
  q.add(2.0F, true);  // clamped to 1
  q.add(std::nanf(""), false);
  ASSERT_EQ(q.bins.size(), 3U);
  EXPECT_EQ(q.bins.at(900).tp, 1U);
  EXPECT_EQ(q.bins.at(900).fp, 1U);
  EXPECT_EQ(q.bins.at(1000).tp, 1U);
  EXPECT_EQ(q.bins.at(0).fp, 1U);
}

TEST(DetectionMetrics, NoGroundTruthAtAllIsUndefined) {
  DetectionCounts c;
  c.at(0).add(0.4F, false);
  const DetectionSummary s = summarise(c);
  EXPECT_TRUE(std::isnan(s.all.ap50));
  EXPECT_TRUE(std::isnan(s.all.precision));
  EXPECT_TRUE(std::isnan(s.confidence));
  EXPECT_TRUE(DetectionCounts{}.empty());
  EXPECT_FALSE(c.empty());
}

}  // namespace
}  // namespace ob
