#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/perception/oracle_segmenter.hpp"
#include "pipeline/perception/segmentation.hpp"
#include "pipeline/perception/yolo_segmenter.hpp"

namespace ob::perception {

//! Which segmenter to build and its settings.
struct SegmenterConfig {
  std::string backend = "oracle";  // one of segmenterBackends()
  std::string model;               // forest .yml / yolov8 .onnx (absolute, or relative to the cwd)
  OracleParams oracle;
  YoloParams yolo;                    // yolo.model is ignored: `model` is used
  int forest_min_instance_area = 20;  // [px]

  //! Reads `segmenter`, `model` (relative to `base_dir`, normally the params file's folder) and
  //! the `oracle`, `forest`, `yolov8_onnx` sub-sections of a `ros__parameters` mapping.
  static SegmenterConfig fromParams(const YamlParams& p, const std::string& base_dir);
};

//! "oracle", "forest", "yolov8-onnx".
const std::vector<std::string>& segmenterBackends();

//! Builds the back-end `config.backend`. UserError for an unknown name (listing the known ones),
//! a back-end that needs a model but has none, or a model file it cannot use.
std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config);

}  // namespace ob::perception
