#pragma once
// What the plan and plan-bench commands share: poses from flags, the planner from a params file,
// the global costmap from a map and a params file.

#include <memory>
#include <string>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "planner/global_planner.hpp"

namespace ob::cli {

//! "X,Y" or "X,Y,YAW" [m, m, rad]; anything else is a UserError naming `flag`.
msgs::Pose2D parsePlanPose(const std::string& text, const std::string& flag);

//! "smac_2d, navfn, ..." for help texts.
std::string plannerNameList();

//! The planner `name` names in a Nav2 params file: a planner_server plugin id with a `plugin:`
//! key (planner_server.ros__parameters.<name>), else one of planner::plannerNames() configured
//! from planner_server.ros__parameters.<name> when present. UserError otherwise.
std::unique_ptr<planner::GlobalPlanner> plannerFromParams(const YamlParams& params, const std::string& name);

//! A global costmap from `map_yaml` (map_server format) and the `node` section of `params`,
//! updated once with the robot at `robot`.
struct PlanCostmap {
  costmap::CostmapStack stack;
  std::string frame_id;
};
PlanCostmap buildPlanCostmap(const std::string& map_yaml, const YamlParams& params, const std::string& node,
                             const msgs::Pose2D& robot);

//! --max-iterations N: a budget of N >= 1 (an OMPL planner with no limit would never return).
long checkedMaxIterations(long n);

//! The budget the flags ask for, checked against a planner before any planning (PRM* takes no
//! iteration budget): a usage error naming --max-iterations, not a planner failure.
void checkBudgetFlags(const planner::GlobalPlanner& planner, const planner::PlanBudget& budget);

}  // namespace ob::cli
