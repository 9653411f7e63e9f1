#pragma once

#include <map>
#include <optional>
#include <string>

#include "report/figures.hpp"

// Readers of the per-run artefacts the engine writes next to its records
// (OUT/runs/<scenario>/seed_<s>/<variant>/, see docs/report.md). Each throws UserError naming the
// file and line on malformed content; a missing file is not an error (nullopt / empty).
namespace ob::report {

//! `png_path` with the geometry of the .json beside it ({"origin_x", "origin_y", "resolution",
//! "width", "height"}); nullopt when the PNG or its .json is missing.
std::optional<GeoImage> readGeoImage(const std::string& png_path);

//! trajectory.csv (`t,x,y,yaw,goal_index`): the ground-truth pose [m] per goal, in time order.
std::map<int, WorldPoints> readTrajectory(const std::string& csv_path);

//! plan.csv (`goal_index,x,y`): the first global plan [m] of each goal.
std::map<int, WorldPoints> readPlans(const std::string& csv_path);

//! A YAML subtree of `yaml_path` (dotted `key`, e.g. "pipeline") flattened to leaf key -> value
//! text ("segmenter.confidence" -> "0.4"); empty when the file or the key is missing.
std::map<std::string, std::string> flattenYamlSection(const std::string& yaml_path, const std::string& key);

}  // namespace ob::report
