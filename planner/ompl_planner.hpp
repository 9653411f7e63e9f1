#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/footprint.hpp"
#include "planner/global_planner.hpp"

namespace ob::planner {

//! The OMPL geometric planners offered by name (the `planner` of the factory).
//! "prmstar" is OMPL's PRM*, which grows and expands its roadmap in time slices and checks for a
//! solution in a second thread: it is time-budgeted only and not reproducible run to run.
//! "lazyprmstar" (single-threaded) is the reproducible roadmap planner.
std::vector<std::string>
omplPlannerNames();  // {"rrtstar", "informed_rrtstar", "bitstar", "prmstar", "lazyprmstar"}

//! How a request ends.
enum class OmplTermination {
  kIterations,  //!< after max_iterations planner iterations: same seed -> same path on any machine
  kTime,        //!< after max_planning_time seconds of wall clock: depends on machine load
};

//! Parameters of the OMPL planners (OMPL has no Nav2 plugin; names follow OMPL and Smac).
struct OmplPlannerConfig {
  std::string planner = "rrtstar";  // one of omplPlannerNames()
  std::string state_space = "r2";   // "r2" (x, y) or "se2" (x, y, yaw)
  std::string collision_model =
      "circle";                  // "circle": centre cell < INSCRIBED; "footprint": outline < LETHAL (se2)
  costmap::Footprint footprint;  // robot frame [m]; required for collision_model "footprint"
  bool allow_unknown = true;     // NO_INFORMATION cells are valid states
  double cost_travel_multiplier = 1.0;  // objective = length + multiplier * integral(cost/252) ds
  OmplTermination termination = OmplTermination::kIterations;  // the default: reproducible
  long max_iterations = 3000;           // iterations (RRT*, BIT*) or milestones (LazyPRM*), kIterations
  double max_planning_time = 1.0;       // [s], kTime
  bool stop_on_first_solution = false;  // also stop at the first exact solution
  double goal_tolerance = 0.125;        // [m] goal region radius (state-space distance)
  double range = 0.0;                   // [m] RRT* step; 0: OMPL's default (0.2 x extent)
  bool simplify = true;                 // OMPL PathSimplifier (shortcuts against the objective)
  std::uint64_t seed = 42;              // ompl::RNG::setSeed before each request

  //! Reads a planner mapping; throws UserError on unknown keys, bad values.
  static OmplPlannerConfig fromParams(const YamlParams& params, const std::string& planner);
  void validate() const;
};

//! A sampling-based planner from OMPL over the costmap: R^2 or SE(2) bounded by the map,
//! states valid per `collision_model`, motions checked at the costmap's resolution, objective of
//! path length plus the cost integral (a StateCostIntegralObjective whose state cost is
//! 1 + multiplier * cost / 252, so a path's cost is Smac's cost of the same path). Every request
//! seeds OMPL (ompl::RNG::setSeed) before it creates any OMPL object, so with the iteration
//! termination the same request and seed give the same path. The result is interpolated to the
//! costmap's resolution for the controller.
class OmplPlanner : public GlobalPlanner {
 public:
  explicit OmplPlanner(OmplPlannerConfig config, std::string name = "");
  ~OmplPlanner() override;

  std::string name() const override { return name_; }
  PlanResult plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start, const msgs::Pose2D& goal,
                  const PlanBudget& budget = {}) override;
  //! A limit <= 0 (the request would never end) or, for prmstar, any iteration limit: UserError.
  void validateBudget(const PlanBudget& budget) const override;
  void setSeed(std::uint64_t seed) override { config_.seed = seed; }
  const OmplPlannerConfig& config() const { return config_; }
  //! The config, then OMPL's own ParamSet of the planner and the space information as the last
  //! request's setup() left them (what ompl::tools::Benchmark records), prefixed "ompl.".
  PlannerSettings settings() const override;
  //! The request's max_planning_time, else the configured one under termination "time".
  std::optional<double> timeLimit(const PlanBudget& budget) const override;

  //! Seconds from the start of the last request to its first exact solution (-1 when none).
  double lastTimeToFirstSolution() const { return time_to_first_solution_; }

 private:
  OmplPlannerConfig config_;
  std::string name_;
  double time_to_first_solution_ = -1.0;
  PlannerSettings ompl_params_;  // OMPL's ParamSet after the last request's setup()
};

//! OMPL's messages go to spdlog (debug for info, warn for warnings and errors). Called by
//! OmplPlanner; idempotent.
void routeOmplMessagesToSpdlog();

}  // namespace ob::planner
