#pragma once
// Instance-level segmentation quality, as Ultralytics' val measures masks (the paper's Table I):
// each frame's predicted instances are matched to its ground-truth instances of the same class
// by mask IoU, and every prediction becomes a (class, confidence, matched) entry of a
// DetectionCounts (common/detection_metrics.hpp), whose summarise() gives P and R at the max-F1
// confidence and mAP@0.5. The counts are merged by adding, so frames, goals, runs and seeds pool.

#include <cstdint>
#include <vector>

#include "common/detection_metrics.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! The IoU a prediction needs with a ground-truth instance to match it (mAP@0.5).
inline constexpr double kInstanceMatchIou = 0.5;

//! Intersection and union [px] of two instance masks (exact pixel counts over their ROIs).
struct MaskOverlap {
  std::uint64_t intersection = 0;
  std::uint64_t union_area = 0;
  //! 0 when both masks are empty.
  double iou() const;
};
MaskOverlap maskOverlap(const Instance& a, const Instance& b);
//! Pixels set in an instance's mask.
std::uint64_t maskArea(const Instance& inst);

//! COCO's greedy matching (cocoeval.evaluateImg): predictions in descending confidence — ties in
//! their given order (a stable sort) — each take the unmatched ground-truth instance of their
//! class with the highest mask IoU >= `iou_threshold` (the last of equal IoUs, as cocoeval's loop leaves it).
//! Returns, per prediction in its given order, the index of its ground-truth instance, or -1 (a false
//! positive: no overlap enough, or a duplicate of an instance already taken). Instances of the
//! background class are never matched.
std::vector<int> matchInstances(const std::vector<Instance>& predicted, const std::vector<Instance>& truth,
                                double iou_threshold = kInstanceMatchIou);

//! Adds one frame to `counts` (class id = msgs::SegClass value: 0 obstacle, 1 traversable; both
//! present afterwards): every ground-truth instance, and every prediction with its confidence and
//! whether it matched. Background instances are ignored. `min_area` [px] is COCO's area range
//! with a lower bound only: ground truth smaller is left out, and a prediction smaller that
//! matches nothing is ignored rather than a false positive (an annotator draws no specks; the
//! runner and `segment` pass kAnnotationMinAreaPx, the dataset's smallest polygon).
void addInstanceFrame(DetectionCounts& counts, const std::vector<Instance>& predicted,
                      const std::vector<Instance>& truth, double iou_threshold = kInstanceMatchIou,
                      std::uint64_t min_area = 1);

}  // namespace ob::perception
