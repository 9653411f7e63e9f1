#pragma once
// Segmentation metrics as JSON and as the table `segment` and `train-segmenter` print.

#include <nlohmann/json.hpp>
#include <string>

#include "common/detection_metrics.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"

namespace ob::cli {

//! {"pixels", "pixel_accuracy", "classes": {name: {precision, recall, iou, tp, fp, fn}},
//!  "confusion": {"rows_truth_cols_predicted": [...], "classes": [...]}}; NaN becomes null.
nlohmann::json metricsJson(const perception::ConfusionMatrix& cm);

//! Lines "class  precision  recall  IoU" for traversable and obstacle (pixel-level).
std::string metricsTable(const perception::ConfusionMatrix& cm);

//! Instance-level metrics (Table I's measure, common/detection_metrics.hpp summarise()):
//! {"iou_threshold", "confidence", "scores_constant", "classes": {name: {ground_truth,
//!  predictions, precision, recall, f1, map50}}, "all": {...}, "paper": {precision, recall,
//!  map50}}; NaN becomes null.
nlohmann::json instanceMetricsJson(const DetectionCounts& counts);

//! The instance-level table per class and "all", with the paper's Table I figures beside it and
//! a line saying when the scores were constant.
std::string instanceMetricsTable(const DetectionCounts& counts);

}  // namespace ob::cli
