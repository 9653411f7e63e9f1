#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "planner/global_planner.hpp"

namespace ob::planner {

//! Every planner name createPlanner() accepts: "smac_2d", "navfn", then the OMPL planners
//! ("rrtstar", "informed_rrtstar", "bitstar", "prmstar", "lazyprmstar").
std::vector<std::string> plannerNames();

//! A planner by name, configured from its parameter mapping (Nav2 names for smac_2d / navfn; see
//! docs/planner.md). Throws UserError for an unknown name (listing the known ones) or a bad
//! parameter (file:line: key: expected ..., got ...).
std::unique_ptr<GlobalPlanner> createPlanner(const std::string& name, const YamlParams& params);
//! A planner by name with default parameters.
std::unique_ptr<GlobalPlanner> createPlanner(const std::string& name);

//! The planner a Nav2 planner_server plugin mapping describes, e.g. the `GridBased:` mapping with
//! `plugin: "nav2_smac_planner/SmacPlanner2D"` or `"nav2_navfn_planner/NavfnPlanner"` (`::` also
//! accepted); `plugin: "ompl/<name>"` selects an OMPL planner. Throws UserError otherwise.
//! `type`, when given, stands for an absent `plugin:` (Nav2's default type of a default id).
std::unique_ptr<GlobalPlanner> createPlannerFromPlugin(const YamlParams& plugin_params,
                                                       const std::string& type = "");

}  // namespace ob::planner
