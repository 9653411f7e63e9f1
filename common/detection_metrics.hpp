#pragma once
// Precision, recall and average precision of ranked detections, as Ultralytics' val reports them
// (ultralytics/utils/metrics.py: ap_per_class, compute_ap). The input is what matching leaves of
// each prediction — its class, its confidence and whether it matched a ground-truth instance —
// and the number of ground-truth instances per class; pipeline/perception/instance_metrics.hpp
// produces it from masks. It lives here, below perception and records, because the report pools
// these counts over goals, runs and seeds and computes the same metrics from them: one formula.
//
// Counts are kept per confidence bin of 1e-3 (kScoreBins + 1 bins), so that they are bounded in
// size whatever the number of frames, are merged by adding, and give the same result in whatever
// order frames, goals or seeds are pooled. All predictions in one bin count as one operating
// point of the precision-recall curve (ties grouped), which Ultralytics' 1000-point confidence
// grid cannot resolve anyway.

#include <cstdint>
#include <map>
#include <vector>

namespace ob {

//! Confidence bins per unit: bin = round(confidence * kScoreBins), 0 ... kScoreBins.
inline constexpr int kScoreBins = 1000;

//! Matched (true positive) and unmatched (false positive) predictions of one bin.
struct ScoreBin {
  std::uint64_t tp = 0;
  std::uint64_t fp = 0;
};

//! Everything the metrics of one class need.
struct ClassDetections {
  std::uint64_t ground_truth = 0;  //!< ground-truth instances
  std::map<int, ScoreBin> bins;    //!< by confidence bin; only bins with a prediction

  //! One prediction of confidence `score` [0, 1] (clamped; NaN counts as 0).
  void add(float score, bool true_positive);
  std::uint64_t predictions() const;
  ClassDetections& operator+=(const ClassDetections& other);
};

//! Detections of every class, indexed by class id; mergeable by +=.
struct DetectionCounts {
  std::vector<ClassDetections> classes;

  //! The class's entry, created (with those before it) when missing.
  ClassDetections& at(std::size_t class_id);
  DetectionCounts& operator+=(const DetectionCounts& other);
  //! True when no class has a ground-truth instance or a prediction.
  bool empty() const;
};

//! How the area under the precision-recall curve is taken (all on the precision envelope).
enum class ApMethod {
  kUltralytics,  //!< compute_ap: sentinels (0, 1) and (1, 0), np.interp at 101 recalls, trapezoids
  kCoco101,      //!< cocoeval: precision at the first point with recall >= r, mean over 101 r
  kAllPoints,    //!< VOC 2010+: sum of recall steps times the envelope ("continuous")
};

//! AP of one precision-recall curve (points in descending-confidence order, recall rising).
double averagePrecision(const std::vector<double>& recall, const std::vector<double>& precision,
                        ApMethod method = ApMethod::kUltralytics);

//! Metrics of one class at the chosen confidence, or of "all" (their mean); NaN where undefined
//! (a class without ground truth).
struct DetectionScores {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  double ap50 = 0.0;  //!< AP at the matching's IoU threshold (0.5)
  std::uint64_t ground_truth = 0;
  std::uint64_t predictions = 0;
};

struct DetectionSummary {
  std::vector<DetectionScores> classes;  //!< by class id, as DetectionCounts::classes
  DetectionScores all;                   //!< mean over the classes with ground truth; sums of counts
  //! The confidence [0, 1] at which precision and recall are read: the point of Ultralytics'
  //! 1000-point grid where the mean F1 over classes, box-smoothed over 10 % of the grid, peaks.
  double confidence = 0.0;
  //! Every prediction had the same confidence (a back-end without scores): the curve has one
  //! point, and AP measures that point only.
  bool scores_constant = false;
};

//! Ultralytics' ap_per_class over the counts: classes without ground truth are left out of "all"
//! (NaN scores of their own); a class with ground truth and no prediction scores 0.
DetectionSummary summarise(const DetectionCounts& counts);

}  // namespace ob
