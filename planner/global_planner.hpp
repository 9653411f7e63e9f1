#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "msgs/geometry.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "planner/path.hpp"

namespace ob::planner {

//! Outcome of one planning request. The failure names are nav2_core's planner exceptions
//! (planner_exceptions.hpp). Approximate is, for the grid planners, a path that ends within
//! `tolerance` of an unreachable goal (Nav2 counts that as a success) and, for OMPL, an
//! APPROXIMATE_SOLUTION whose end is within goal_tolerance of the goal position; one that ends
//! farther away is a Timeout with no path.
enum class PlanStatus {
  kSuccess,                //!< a path that ends at the goal cell (or, OMPL: inside the goal region)
  kApproximate,            //!< a path that ends near, not at, the goal
  kStartOccupied,          //!< start cell in collision (cost >= INSCRIBED, or unknown when not allowed)
  kGoalOccupied,           //!< goal cell in collision and nothing valid within tolerance
  kStartOutsideMapBounds,  //!< start off the costmap
  kGoalOutsideMapBounds,   //!< goal off the costmap
  kNoValidPath,            //!< the search space was exhausted without reaching the goal
  kTimeout,                //!< iteration or wall-clock budget exhausted first
};
inline constexpr int kPlanStatusCount = 8;

//! "Success", "StartOccupied", ... — stable names for reports and logs.
const char* planStatusName(PlanStatus status);

//! Limits of one request. Unset fields use the planner's configured parameters
//! (max_iterations, max_planning_time). Iteration limits make results reproducible; the wall-clock
//! limit depends on machine load and exists because Nav2 has it (max_planning_time).
//! A limit <= 0 means "no limit" to the grid planners (Nav2's -1: their search ends anyway) and is
//! a UserError to the OMPL planners, which optimise until stopped and would never return.
struct PlanBudget {
  std::optional<long> max_iterations;       // A* expansions / OMPL planner iterations
  std::optional<double> max_planning_time;  // [s] wall clock
};

//! A planner's parameters as OMPL's Benchmark records them (ParamSet::getParams): name and value
//! as text, e.g. {"range", "2.5"}, {"goal_bias", "0.05"}.
using PlannerSettings = std::vector<std::pair<std::string, std::string>>;

//! A setting's value as PlannerSettings holds it: a number to 10 significant digits, a bool as
//! "1" / "0" (as OMPL's ParamSet prints one).
std::string settingText(double v);
std::string settingText(bool v);

//! What a planner returns: the path or a typed failure, and what it cost to find it.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoValidPath;
  Path path;                   // empty unless status is kSuccess or kApproximate
  double planning_time = 0.0;  // [s] wall clock, search + smoothing
  long iterations = 0;  // A*: expanded cells; OMPL: planner iterations (RRT*, BIT*) or milestones (PRM*)
  double length = 0.0;  // [m] of `path`
  double cost = 0.0;    // planner's own objective value of the path (0 when not defined)
  std::string message;  // one line for logs; why it failed

  //! True when there is a path to follow (exact or approximate).
  bool hasPath() const { return status == PlanStatus::kSuccess || status == PlanStatus::kApproximate; }
};

//! One interface for every global planner (nav2_core::GlobalPlanner::createPlan without ROS).
//! Start and goal are poses in the costmap's global frame [m, rad]. Planners keep no reference to
//! the costmap between calls; a planner object is not thread-safe (one request at a time).
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  //! The name it was created with ("smac_2d", "navfn", "rrtstar", ...).
  virtual std::string name() const = 0;
  virtual PlanResult plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start,
                          const msgs::Pose2D& goal, const PlanBudget& budget = {}) = 0;
  //! Throws UserError when this planner cannot honour `budget` (see PlanBudget; PRM* takes no
  //! iteration limit). plan() checks the same; callers check before a batch of requests.
  virtual void validateBudget(const PlanBudget& budget) const { (void)budget; }
  //! Seed of a sampling-based planner's random numbers; deterministic planners ignore it.
  virtual void setSeed(std::uint64_t seed) { (void)seed; }
  //! Its parameters for a benchmark log (OMPL's "common properties"). OMPL planners add the
  //! values OMPL itself used in the last request (e.g. the range its setup() chose).
  virtual PlannerSettings settings() const { return {}; }
  //! [s] The wall-clock limit a request under `budget` runs with; nullopt when it has none (an
  //! iteration budget only, or no limit).
  virtual std::optional<double> timeLimit(const PlanBudget& budget) const {
    if (budget.max_planning_time && *budget.max_planning_time > 0.0) return budget.max_planning_time;
    return std::nullopt;
  }
};

}  // namespace ob::planner
