#include "pipeline/perception/instance_metrics.hpp"

#include <algorithm>
#include <numeric>

namespace ob::perception {
namespace {

bool scoredClass(msgs::SegClass c) {
  return c == msgs::SegClass::kObstacle || c == msgs::SegClass::kTraversable;
}

std::uint64_t overlapPixels(const Instance& a, const Instance& b) {
  const int x0 = std::max(a.mask_roi.x, b.mask_roi.x);
  const int y0 = std::max(a.mask_roi.y, b.mask_roi.y);
  const int x1 = std::min(a.mask_roi.x + a.mask_roi.width, b.mask_roi.x + b.mask_roi.width);
  const int y1 = std::min(a.mask_roi.y + a.mask_roi.height, b.mask_roi.y + b.mask_roi.height);
  if (a.mask.empty() || b.mask.empty() || x0 >= x1 || y0 >= y1) return 0;
  std::uint64_t n = 0;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* ra = a.mask.row<std::uint8_t>(static_cast<std::uint32_t>(y - a.mask_roi.y));
    const std::uint8_t* rb = b.mask.row<std::uint8_t>(static_cast<std::uint32_t>(y - b.mask_roi.y));
    for (int x = x0; x < x1; ++x) n += (ra[x - a.mask_roi.x] != 0 && rb[x - b.mask_roi.x] != 0) ? 1 : 0;
  }
  return n;
}

}  // namespace

double MaskOverlap::iou() const {
  return union_area == 0 ? 0.0 : static_cast<double>(intersection) / static_cast<double>(union_area);
}

std::uint64_t maskArea(const Instance& inst) {
  if (inst.mask.empty()) return 0;
  std::uint64_t n = 0;
  for (std::uint32_t y = 0; y < inst.mask.height; ++y) {
    const std::uint8_t* r = inst.mask.row<std::uint8_t>(y);
    n += static_cast<std::uint64_t>(
        std::count_if(r, r + inst.mask.width, [](std::uint8_t v) { return v != 0; }));
  }
  return n;
}

MaskOverlap maskOverlap(const Instance& a, const Instance& b) {
  MaskOverlap o;
  o.intersection = overlapPixels(a, b);
  o.union_area = maskArea(a) + maskArea(b) - o.intersection;
  return o;
}

std::vector<int> matchInstances(const std::vector<Instance>& predicted, const std::vector<Instance>& truth,
                                double iou_threshold) {
  std::vector<int> match(predicted.size(), -1);
  std::vector<std::size_t> order(predicted.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return predicted[a].confidence > predicted[b].confidence;
  });
  std::vector<std::uint64_t> truth_area(truth.size());
  std::transform(truth.begin(), truth.end(), truth_area.begin(), maskArea);
  std::vector<bool> taken(truth.size(), false);
  for (const std::size_t p : order) {
    const Instance& pred = predicted[p];
    if (!scoredClass(pred.seg_class)) continue;
    const std::uint64_t pred_area = maskArea(pred);
    double best_iou = iou_threshold;
    for (std::size_t g = 0; g < truth.size(); ++g) {
      if (taken[g] || truth[g].seg_class != pred.seg_class) continue;
      const std::uint64_t inter = overlapPixels(pred, truth[g]);
      const std::uint64_t uni = pred_area + truth_area[g] - inter;
      if (inter == 0 || uni == 0) continue;
      const double iou = static_cast<double>(inter) / static_cast<double>(uni);
      // cocoeval.evaluateImg: only an IoU below the best so far (starting at the threshold) is
      // skipped, so of equal IoUs the last ground truth wins.
      if (iou < best_iou) continue;
      best_iou = iou;
      match[p] = static_cast<int>(g);
    }
    if (match[p] >= 0) taken[static_cast<std::size_t>(match[p])] = true;
  }
  return match;
}

void addInstanceFrame(DetectionCounts& counts, const std::vector<Instance>& predicted,
                      const std::vector<Instance>& truth, double iou_threshold, std::uint64_t min_area) {
  counts.at(static_cast<std::size_t>(msgs::SegClass::kObstacle));
  counts.at(static_cast<std::size_t>(msgs::SegClass::kTraversable));
  std::vector<Instance> kept;
  for (const Instance& g : truth) {
    if (!scoredClass(g.seg_class) || maskArea(g) < min_area) continue;
    ++counts.at(static_cast<std::size_t>(g.seg_class)).ground_truth;
    kept.push_back(g);
  }
  const std::vector<int> match = matchInstances(predicted, kept, iou_threshold);
  for (std::size_t p = 0; p < predicted.size(); ++p) {
    if (!scoredClass(predicted[p].seg_class)) continue;
    if (match[p] < 0 && maskArea(predicted[p]) < min_area) continue;  // a speck: outside the range
    counts.at(static_cast<std::size_t>(predicted[p].seg_class)).add(predicted[p].confidence, match[p] >= 0);
  }
}

}  // namespace ob::perception
