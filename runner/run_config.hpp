#pragma once
// Everything one run needs, read and validated from a resolved scenario before anything is
// built or written: the simulator's world and sensors, the Nav2 params document (the scenario's
// `costmap:` file with the scenario's `pipeline:`, `planner:`, `navigator:` overrides and the
// variant's layer switch applied), the goals and the limits.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "runner/nav2_params.hpp"
#include "runner/scenario.hpp"
#include "sim/scenario_sections.hpp"

namespace ob::runner {

//! `limits:` — when a run gives up, on the sim clock.
struct Limits {
  double goal_timeout = 240.0;   // [s] per goal; the navigator aborts with "timeout" (max_navigation_time)
  double control_period = 0.05;  // [s] one loop iteration: sim step, costmap updates, navigator tick
};

//! `static:` — the paper's Fig. 8 experiment: the robot stands at its start for `duration`, then
//! the global planner runs once on the resulting costmap.
struct StaticSettings {
  double duration = 3.0;  // [s] of sensor data before planning
};

//! `map:` — the orchard map a survey would give the global costmap's static layer.
struct KnownMapSettings {
  std::vector<std::string> kinds = {"trunk", "post"};  // ObjectKind names drawn into the map
  double resolution = 0.05;                            // [m/cell]
};

struct RunConfig {
  std::string scenario_name;
  std::string scenario_hash;
  std::uint64_t seed = 0;
  Variant variant;
  Mode mode = Mode::kClosedLoop;
  YAML::Node resolved;              //!< the resolved scenario document (written as scenario.yaml)
  sim::SimScenario sim;             //!< world + sensors
  Nav2Params nav2;                  //!< the Nav2 params document the run uses
  std::vector<msgs::Pose2D> goals;  //!< world frame
  std::string goals_where;          //!< "FILE:LINE" of `goals:`, for messages about a goal
  Limits limits;
  StaticSettings static_settings;
  KnownMapSettings known_map;
};

//! Reads and validates one run (scenario × seed × variant). Throws UserError naming the file,
//! line and key of the first problem. Builds nothing heavy: safe to call for every run of a
//! suite before the first one starts (run_assembly.hpp: validateScenario builds the rest).
RunConfig buildRunConfig(const Scenario& scenario, std::uint64_t seed, const Variant& variant);

}  // namespace ob::runner
