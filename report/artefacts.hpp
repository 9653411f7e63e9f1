#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "report/figures.hpp"

// Readers of the per-run artefacts the engine writes next to its records
// (OUT/runs/<scenario>/seed_<s>/<variant>/, see docs/report.md); trajectory.csv and plan.csv are
// read by records/run_folder.hpp (readTrajectory, readPlans). Each throws UserError naming the
// file and line on malformed content; a missing file is not an error (nullopt / empty).
namespace ob::report {

//! `png_path` with the geometry of the .json beside it ({"origin_x", "origin_y", "resolution",
//! "width", "height"}); nullopt when the PNG or its .json is missing.
std::optional<GeoImage> readGeoImage(const std::string& png_path);

//! A YAML subtree of `yaml_path` (dotted `key`, e.g. "pipeline") flattened to leaf key -> value
//! text ("segmenter.confidence" -> "0.4"); empty when the file or the key is missing.
std::map<std::string, std::string> flattenYamlSection(const std::string& yaml_path, const std::string& key);

//! What a run's perception.json says of its segmenter.
struct SegmenterInfo {
  std::string name;      //!< "oracle", "forest", "yolov8-onnx", "external"; "" when unknown
  std::string identity;  //!< the back-end with its model files' SHA-256 ("" in older files)
  //! The external back-end's simulated latency and measured wall time per frame.
  struct External {
    double latency_s = 0.0;
    double wall_mean_ms = 0.0;
    double wall_max_ms = 0.0;
    std::uint64_t frames = 0;
  };
  std::optional<External> external;
};

//! The segmenter a run's perception.json names; empty fields when the file or a key is missing,
//! UserError naming the file when it is not such a JSON object.
SegmenterInfo readSegmenterInfo(const std::string& perception_json_path);

}  // namespace ob::report
