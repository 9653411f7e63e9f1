#include "pipeline/perception/segmentation_metrics.hpp"

#include <limits>

#include "common/error.hpp"

namespace ob::perception {
namespace {

double ratio(std::uint64_t num, std::uint64_t den) {
  return den == 0 ? std::numeric_limits<double>::quiet_NaN()
                  : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

std::string segClassName(msgs::SegClass c) {
  switch (c) {
    case msgs::SegClass::kObstacle:
      return "obstacle";
    case msgs::SegClass::kTraversable:
      return "traversable";
    default:
      return "background";
  }
}

void ConfusionMatrix::addFrame(const msgs::Image& predicted, const msgs::Image& truth_labels) {
  if (predicted.width != truth_labels.width || predicted.height != truth_labels.height)
    throw UserError("segmentation metrics: prediction is " + std::to_string(predicted.width) + "x" +
                    std::to_string(predicted.height) + " but the labels are " +
                    std::to_string(truth_labels.width) + "x" + std::to_string(truth_labels.height));
  for (std::uint32_t v = 0; v < predicted.height; ++v) {
    const std::uint8_t* p = predicted.row<std::uint8_t>(v);
    const std::uint8_t* t = truth_labels.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < predicted.width; ++u) {
      const int pc = p[u] < kSegClassCount ? p[u] : static_cast<int>(msgs::SegClass::kBackground);
      ++counts_[static_cast<int>(msgs::segClassOf(t[u]))][pc];
    }
  }
}

void ConfusionMatrix::addFrameClasses(const msgs::Image& predicted, const msgs::Image& truth_classes) {
  if (predicted.width != truth_classes.width || predicted.height != truth_classes.height)
    throw UserError("segmentation metrics: prediction and truth differ in size");
  for (std::uint32_t v = 0; v < predicted.height; ++v) {
    const std::uint8_t* p = predicted.row<std::uint8_t>(v);
    const std::uint8_t* t = truth_classes.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < predicted.width; ++u) {
      const int pc = p[u] < kSegClassCount ? p[u] : static_cast<int>(msgs::SegClass::kBackground);
      const int tc = t[u] < kSegClassCount ? t[u] : static_cast<int>(msgs::SegClass::kBackground);
      ++counts_[tc][pc];
    }
  }
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& other) {
  for (int t = 0; t < kSegClassCount; ++t)
    for (int p = 0; p < kSegClassCount; ++p) counts_[t][p] += other.counts_[t][p];
  return *this;
}

std::uint64_t ConfusionMatrix::total() const {
  std::uint64_t n = 0;
  for (const auto& row : counts_)
    for (auto c : row) n += c;
  return n;
}

ClassMetrics ConfusionMatrix::metrics(msgs::SegClass c) const {
  const int k = static_cast<int>(c);
  ClassMetrics m;
  m.true_positives = counts_[k][k];
  for (int j = 0; j < kSegClassCount; ++j) {
    if (j == k) continue;
    m.false_positives += counts_[j][k];
    m.false_negatives += counts_[k][j];
  }
  m.precision = ratio(m.true_positives, m.true_positives + m.false_positives);
  m.recall = ratio(m.true_positives, m.true_positives + m.false_negatives);
  m.iou = ratio(m.true_positives, m.true_positives + m.false_positives + m.false_negatives);
  return m;
}

double ConfusionMatrix::pixelAccuracy() const {
  std::uint64_t correct = 0;
  for (int k = 0; k < kSegClassCount; ++k) correct += counts_[k][k];
  return ratio(correct, total());
}

}  // namespace ob::perception
