#include "apps/cli/segmentation_report.hpp"

#include <cmath>
#include <cstdio>

namespace ob::cli {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

constexpr msgs::SegClass kClasses[] = {msgs::SegClass::kObstacle, msgs::SegClass::kTraversable,
                                       msgs::SegClass::kBackground};

}  // namespace

nlohmann::json metricsJson(const perception::ConfusionMatrix& cm) {
  nlohmann::json j;
  j["pixels"] = cm.total();
  j["pixel_accuracy"] = number(cm.pixelAccuracy());
  nlohmann::json classes = nlohmann::json::object();
  nlohmann::json names = nlohmann::json::array();
  nlohmann::json rows = nlohmann::json::array();
  for (const auto c : kClasses) {
    const auto m = cm.metrics(c);
    classes[perception::segClassName(c)] = {{"precision", number(m.precision)},
                                            {"recall", number(m.recall)},
                                            {"iou", number(m.iou)},
                                            {"true_positives", m.true_positives},
                                            {"false_positives", m.false_positives},
                                            {"false_negatives", m.false_negatives}};
    names.push_back(perception::segClassName(c));
    nlohmann::json row = nlohmann::json::array();
    for (const auto p : kClasses) row.push_back(cm.count(c, p));
    rows.push_back(row);
  }
  j["classes"] = classes;
  j["confusion"] = {{"classes", names}, {"rows_truth_cols_predicted", rows}};
  return j;
}

std::string metricsTable(const perception::ConfusionMatrix& cm) {
  std::string out = "class        precision  recall  IoU    (pixel-level)\n";
  char line[128];
  for (const auto c : {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle}) {
    const auto m = cm.metrics(c);
    std::snprintf(line, sizeof(line), "%-12s %9.3f  %6.3f  %5.3f\n", perception::segClassName(c).c_str(),
                  m.precision, m.recall, m.iou);
    out += line;
  }
  std::snprintf(line, sizeof(line), "pixel accuracy %.3f over %llu pixels\n", cm.pixelAccuracy(),
                static_cast<unsigned long long>(cm.total()));
  out += line;
  out += "paper (yolov8n-seg, instance-level, test set): precision 0.832, recall 0.783, mAP@0.5 0.810\n";
  return out;
}

}  // namespace ob::cli
