#pragma once
// Segmentation quality against ground-truth labels: a confusion matrix over the paper's classes
// (obstacle, traversable, background) and per-class precision, recall and IoU, per frame and
// accumulated over frames (sum the matrices, then compute: pixel-weighted, as in RELLIS-3D).

#include <array>
#include <cstdint>
#include <string>

#include "msgs/image.hpp"
#include "msgs/labels.hpp"

namespace ob::perception {

inline constexpr int kSegClassCount = 3;

//! Precision, recall and IoU of one class; NaN where the denominator is 0 (no such pixels).
struct ClassMetrics {
  std::uint64_t true_positives = 0;
  std::uint64_t false_positives = 0;
  std::uint64_t false_negatives = 0;
  double precision = 0.0;  // TP / (TP + FP)
  double recall = 0.0;     // TP / (TP + FN)
  double iou = 0.0;        // TP / (TP + FP + FN)
};

class ConfusionMatrix {
 public:
  //! Adds one frame: `predicted` is an 8UC1 msgs::SegClass image (Segmentation::classes),
  //! `truth_labels` the 8UC1 msgs::Label image. Throws UserError on a size mismatch.
  void addFrame(const msgs::Image& predicted, const msgs::Image& truth_labels);
  //! Same, with the truth already in SegClass values.
  void addFrameClasses(const msgs::Image& predicted, const msgs::Image& truth_classes);
  ConfusionMatrix& operator+=(const ConfusionMatrix& other);

  //! Pixels whose truth is `truth` and prediction `predicted`.
  std::uint64_t count(msgs::SegClass truth, msgs::SegClass predicted) const {
    return counts_[static_cast<int>(truth)][static_cast<int>(predicted)];
  }
  std::uint64_t total() const;
  ClassMetrics metrics(msgs::SegClass c) const;
  //! Fraction of pixels whose predicted class equals the truth.
  double pixelAccuracy() const;

 private:
  std::array<std::array<std::uint64_t, kSegClassCount>, kSegClassCount> counts_{};  // [truth][predicted]
};

std::string segClassName(msgs::SegClass c);

}  // namespace ob::perception
