#pragma once

#include <string>

#include "common/yaml_params.hpp"
#include "planner/global_planner.hpp"
#include "planner/grid_search.hpp"
#include "planner/path_smoother.hpp"

namespace ob::planner {

//! nav2_smac_planner/SmacPlanner2D parameters (Nav2 names and defaults).
struct SmacPlanner2DConfig {
  double tolerance = 0.125;                // [m] accept a path ending this close to an unreachable goal
  double cost_travel_multiplier = 1.0;     // weight of cell cost against distance, >= 0
  bool allow_unknown = true;               // NO_INFORMATION cells are traversable
  long max_iterations = 1000000;           // expansions; <= 0: no limit
  long max_on_approach_iterations = 1000;  // expansions after getting within tolerance; <= 0: no limit
  //! [s] wall clock for the search, read as Smac reads it: before the first expansion and every
  //! terminal_checking_interval after, so <= 0 fails every plan (as on a robot). Not reproducible under load:
  //! the shipped params keep it far above a plan's time and budget with max_iterations.
  double max_planning_time = 2.0;
  //! [expansions] between two reads of the clock; Jazzy's parameter, Humble's fixed value, >= 1.
  long terminal_checking_interval = 5000;
  bool use_final_approach_orientation = false;  // last pose faces along the approach, not the goal heading
  SmootherParams smoother;                      // `smoother:` sub-mapping

  //! Reads the planner's mapping (e.g. planner_server.ros__parameters.GridBased). Unknown keys,
  //! wrong types and out-of-range values throw UserError naming file, line and key.
  static SmacPlanner2DConfig fromParams(const YamlParams& params);
  //! Throws UserError naming the first bad field.
  void validate() const;
};

//! Smac Planner 2D: the wrapper that turns parameters and world poses into a GridSearch
//! (A*, octile heuristic, Smac's travel cost) and smooths the result.
class SmacPlanner2D : public GlobalPlanner {
 public:
  explicit SmacPlanner2D(SmacPlanner2DConfig config = {}, std::string name = "smac_2d");

  std::string name() const override { return name_; }
  PlanResult plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start, const msgs::Pose2D& goal,
                  const PlanBudget& budget = {}) override;
  const SmacPlanner2DConfig& config() const { return config_; }
  PlannerSettings settings() const override;
  std::optional<double> timeLimit(const PlanBudget& budget) const override;

 private:
  SmacPlanner2DConfig config_;
  std::string name_;
  GridSearch search_;
  PathSmoother smoother_;
};

//! nav2_navfn_planner/NavfnPlanner parameters (Nav2 names and defaults), plus max_iterations,
//! which Nav2's NavFn does not have (its budget is a cycle count tied to the map size).
struct NavfnPlannerConfig {
  double tolerance = 0.5;     // [m] square around an unreachable goal searched for a reachable cell
  bool use_astar = false;     // false: Dijkstra (Nav2's default)
  bool allow_unknown = true;  // NO_INFORMATION cells cost 253 instead of blocking
  bool use_final_approach_orientation = false;
  long max_iterations = -1;         // expansions; <= 0: no limit
  double max_planning_time = -1.0;  // [s] wall clock; <= 0: no limit

  static NavfnPlannerConfig fromParams(const YamlParams& params);
  void validate() const;
};

//! NavFn-like planner: NavFn's cost function (50 + 0.8 cost per cell), its Dijkstra (or A*)
//! propagation from the start, its tolerance search and its handling of the robot's own cell
//! (always free). Unlike NavFn, the path follows the 8-connected back-pointers rather than the
//! gradient of an interpolated potential, so it has grid corners and no smoothing.
class NavfnPlanner : public GlobalPlanner {
 public:
  explicit NavfnPlanner(NavfnPlannerConfig config = {}, std::string name = "navfn");

  std::string name() const override { return name_; }
  PlanResult plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start, const msgs::Pose2D& goal,
                  const PlanBudget& budget = {}) override;
  const NavfnPlannerConfig& config() const { return config_; }
  PlannerSettings settings() const override;
  std::optional<double> timeLimit(const PlanBudget& budget) const override;

 private:
  NavfnPlannerConfig config_;
  std::string name_;
  GridSearch search_;
};

//! PlanStatus of a finished grid search.
PlanStatus toPlanStatus(GridSearchStatus status);

}  // namespace ob::planner
