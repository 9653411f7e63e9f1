#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/perception/external_segmenter.hpp"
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
  //! The `external` back-end's command and settings; its files are checked only when `backend`
  //! is "external". Its seed is the run's (set it as the oracle's).
  ExternalParams external;

  //! Reads `segmenter`, `model` (relative to `base_dir`, normally the params file's folder) and
  //! the `oracle`, `forest`, `yolov8_onnx`, `external` sub-sections of a `ros__parameters`
  //! mapping. With `segmenter: external`, a command or model file that does not exist is a
  //! UserError here, before any run starts.
  //! `backend` (non-empty: a command line's --backend) replaces the file's `segmenter` before the
  //! sections are checked, so the files of the back-end that will run are the ones validated.
  static SegmenterConfig fromParams(const YamlParams& p, const std::string& base_dir,
                                    const std::string& backend = "");
};

//! "oracle", "forest", "yolov8-onnx", "external".
const std::vector<std::string>& segmenterBackends();

//! One line that says which segmenter this is, for the suite identity (resume, merge) and the
//! report: "oracle"; "forest: forest.yml sha256:HEX" and likewise for yolov8-onnx (the model's
//! file name and SHA-256); externalSegmenterIdentity() for "external". Reads the model files.
std::string segmenterIdentity(const SegmenterConfig& config);

//! Builds the back-end `config.backend`. UserError for an unknown name (listing the known ones),
//! a back-end that needs a model but has none, or a model file it cannot use.
std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config);

}  // namespace ob::perception
