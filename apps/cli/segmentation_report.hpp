#pragma once
// Segmentation metrics as JSON and as the table `segment` and `train-segmenter` print.

#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/perception/segmentation_metrics.hpp"

namespace ob::cli {

//! {"pixels", "pixel_accuracy", "classes": {name: {precision, recall, iou, tp, fp, fn}},
//!  "confusion": {"rows_truth_cols_predicted": [...], "classes": [...]}}; NaN becomes null.
nlohmann::json metricsJson(const perception::ConfusionMatrix& cm);

//! Lines "class  precision  recall  IoU" for traversable and obstacle (pixel-level), plus the
//! paper's Table I figures for reference (instance-level, so not the same measure).
std::string metricsTable(const perception::ConfusionMatrix& cm);

}  // namespace ob::cli
