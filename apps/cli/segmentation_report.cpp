#include "apps/cli/segmentation_report.hpp"

#include <cmath>
#include <cstdio>

#include "pipeline/perception/instance_metrics.hpp"

namespace ob::cli {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The paper's instance-level test-set figures (shared/reference/paper.md, Sec. IV-A).
constexpr double kPaperPrecision = 0.832, kPaperRecall = 0.783, kPaperMap50 = 0.810;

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
  return out;
}

nlohmann::json instanceMetricsJson(const DetectionCounts& counts) {
  const DetectionSummary s = summarise(counts);
  const auto scores = [](const DetectionScores& d) {
    return nlohmann::json{
        {"ground_truth", d.ground_truth}, {"predictions", d.predictions}, {"precision", number(d.precision)},
        {"recall", number(d.recall)},     {"f1", number(d.f1)},           {"map50", number(d.ap50)}};
  };
  nlohmann::json classes = nlohmann::json::object();
  for (std::size_t k = 0; k < s.classes.size(); ++k)
    classes[perception::segClassName(static_cast<msgs::SegClass>(k))] = scores(s.classes[k]);
  return {{"iou_threshold", perception::kInstanceMatchIou},
          {"confidence", number(s.confidence)},
          {"scores_constant", s.scores_constant},
          {"classes", classes},
          {"all", scores(s.all)},
          {"paper", {{"precision", kPaperPrecision}, {"recall", kPaperRecall}, {"map50", kPaperMap50}}}};
}

std::string instanceMetricsTable(const DetectionCounts& counts) {
  const DetectionSummary s = summarise(counts);
  char line[160];
  if (s.scores_constant)
    std::snprintf(line, sizeof(line), "instance level (mask IoU >= %.2f; one confidence for all)\n",
                  perception::kInstanceMatchIou);
  else
    std::snprintf(line, sizeof(line),
                  "instance level (mask IoU >= %.2f; P and R at the max-F1 confidence %.3f)\n",
                  perception::kInstanceMatchIou, s.confidence);
  std::string out = line;
  out += "class           truth  predicted  precision  recall  mAP@0.5\n";
  const auto row = [&](const char* name, const DetectionScores& d) {
    std::snprintf(line, sizeof(line), "%-12s %8llu %10llu %10.3f %7.3f %8.3f\n", name,
                  static_cast<unsigned long long>(d.ground_truth),
                  static_cast<unsigned long long>(d.predictions), d.precision, d.recall, d.ap50);
    out += line;
  };
  for (const auto c : {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle}) {
    const auto k = static_cast<std::size_t>(c);
    row(perception::segClassName(c).c_str(), k < s.classes.size() ? s.classes[k] : DetectionScores{});
  }
  row("all", s.all);
  std::snprintf(line, sizeof(line), "%-12s %8s %10s %10.3f %7.3f %8.3f\n", "paper (all)", "", "",
                kPaperPrecision, kPaperRecall, kPaperMap50);
  out += line;
  out += "  paper: yolov8n-seg on its own orchard test set (Table I, Sec. IV-A)\n";
  if (s.scores_constant)
    out += "  scores constant: every instance has the same confidence, so mAP measures one operating point\n";
  return out;
}

}  // namespace ob::cli
