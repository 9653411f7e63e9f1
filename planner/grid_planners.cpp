#include "planner/grid_planners.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "common/error.hpp"

namespace ob::planner {
namespace {

using Clock = std::chrono::steady_clock;

constexpr long kNavfnTimingInterval = 1024;  // [expansions] this NavFn's own time check

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

//! What both wrappers share around a GridSearch: bounds checks, the start == goal corner case,
//! the search itself and cell centres to world poses (headings along the path, the last one the
//! goal's). The caller post-processes the poses and fills in timing and length.
PlanResult planOnGrid(GridSearch& search, const costmap::Costmap2D& costmap, const msgs::Pose2D& start,
                      const msgs::Pose2D& goal, const GridSearchParams& params, bool allow_unknown,
                      const std::string& who) {
  PlanResult result;
  costmap::MapLocation s, g;
  if (!costmap.worldToMap(start.x, start.y, s.x, s.y)) {
    result.status = PlanStatus::kStartOutsideMapBounds;
    result.message = who + ": start is off the costmap";
    return result;
  }
  if (!costmap.worldToMap(goal.x, goal.y, g.x, g.y)) {
    result.status = PlanStatus::kGoalOutsideMapBounds;
    result.message = who + ": goal is off the costmap";
    return result;
  }
  if (s == g) {
    // Start and goal in one cell (smac_planner_2d.cpp, navfn_planner.cpp): a one-pose path.
    if (costmap.getCost(s.x, s.y) == costmap::LETHAL_OBSTACLE) {
      result.status = PlanStatus::kStartOccupied;
      result.message = who + ": start and goal share a lethal cell";
      return result;
    }
    result.status = PlanStatus::kSuccess;
    result.path.poses.push_back({start.x, start.y, goal.theta});
    return result;
  }
  const GridCollisionChecker checker(costmap, allow_unknown);
  const GridSearchResult found = search.search(checker, s, g, params);
  result.status = toPlanStatus(found.status);
  result.iterations = found.expansions;
  result.cost = found.cost;
  if (found.cells.empty()) {
    result.message = who + ": " + planStatusName(result.status) + " after " +
                     std::to_string(found.expansions) + " expansions";
    return result;
  }
  result.path.poses.reserve(found.cells.size());
  for (const auto& c : found.cells) {
    const costmap::WorldPoint w = costmap.mapToWorld(c.x, c.y);
    result.path.poses.push_back({w.x, w.y, 0.0});
  }
  return result;
}

//! Heading of the last pose: the goal's, or (use_final_approach_orientation) the approach's.
void setFinalHeadings(std::vector<msgs::Pose2D>& poses, const msgs::Pose2D& start, const msgs::Pose2D& goal,
                      bool use_final_approach_orientation) {
  double last = goal.theta;
  if (use_final_approach_orientation) {
    last = start.theta;
    if (poses.size() > 1) {
      const auto& a = poses[poses.size() - 2];
      const auto& b = poses.back();
      last = std::atan2(b.y - a.y, b.x - a.x);
    }
  }
  setHeadingsAlongPath(poses, last);
}

}  // namespace

const char* planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess:
      return "Success";
    case PlanStatus::kApproximate:
      return "Approximate";
    case PlanStatus::kStartOccupied:
      return "StartOccupied";
    case PlanStatus::kGoalOccupied:
      return "GoalOccupied";
    case PlanStatus::kStartOutsideMapBounds:
      return "StartOutsideMapBounds";
    case PlanStatus::kGoalOutsideMapBounds:
      return "GoalOutsideMapBounds";
    case PlanStatus::kNoValidPath:
      return "NoValidPath";
    case PlanStatus::kTimeout:
      return "Timeout";
  }
  return "Unknown";
}

PlanStatus toPlanStatus(GridSearchStatus status) {
  switch (status) {
    case GridSearchStatus::kReachedGoal:
      return PlanStatus::kSuccess;
    case GridSearchStatus::kWithinTolerance:
      return PlanStatus::kApproximate;
    case GridSearchStatus::kStartInCollision:
      return PlanStatus::kStartOccupied;
    case GridSearchStatus::kGoalInCollision:
      return PlanStatus::kGoalOccupied;
    case GridSearchStatus::kExhausted:
      return PlanStatus::kNoValidPath;
    case GridSearchStatus::kIterationLimit:
    case GridSearchStatus::kTimeLimit:
      return PlanStatus::kTimeout;
  }
  return PlanStatus::kNoValidPath;
}

// --- Smac Planner 2D -------------------------------------------------------------------------

SmacPlanner2DConfig SmacPlanner2DConfig::fromParams(const YamlParams& p) {
  SmacPlanner2DConfig c;
  p.markUsed("plugin");
  c.tolerance = p.getInRange("tolerance", c.tolerance, 0.0, 1e6);
  c.cost_travel_multiplier = p.getInRange("cost_travel_multiplier", c.cost_travel_multiplier, 0.0, 1e6);
  c.allow_unknown = p.get("allow_unknown", c.allow_unknown);
  c.max_iterations = p.get("max_iterations", c.max_iterations);
  c.max_on_approach_iterations = p.get("max_on_approach_iterations", c.max_on_approach_iterations);
  c.terminal_checking_interval =
      p.getInRange("terminal_checking_interval", c.terminal_checking_interval, 1L, 1000000000L);
  c.max_planning_time = p.get("max_planning_time", c.max_planning_time);
  if (c.max_planning_time <= 0.0) {
    // Smac accepts it too, and then fails every plan before its first expansion.
    spdlog::warn(
        "{}:{}: {}: {} <= 0 s: Smac ends every search before its first expansion, so every plan "
        "fails (Smac's default is 2.0)",
        p.fileOf(p.keyPath("max_planning_time")), p.line("max_planning_time"), p.keyPath("max_planning_time"),
        c.max_planning_time);
  }
  c.use_final_approach_orientation =
      p.get("use_final_approach_orientation", c.use_final_approach_orientation);
  if (p.get("downsample_costmap", false))
    p.fail("downsample_costmap", "false (downsampling is not implemented)");
  const int factor = p.get("downsampling_factor", 1);
  if (factor != 1) p.fail("downsampling_factor", "1 (downsampling is not implemented)");
  const YamlParams s = p.child("smoother");
  c.smoother.tolerance = s.getInRange("tolerance", c.smoother.tolerance, 0.0, 1e6);
  c.smoother.max_iterations = s.getInRange("max_iterations", c.smoother.max_iterations, 0, 1000000);
  c.smoother.w_data = s.getInRange("w_data", c.smoother.w_data, 0.0, 1.0);
  c.smoother.w_smooth = s.getInRange("w_smooth", c.smoother.w_smooth, 0.0, 1.0);
  c.smoother.do_refinement = s.get("do_refinement", c.smoother.do_refinement);
  // Nav2's rule: misspellings of these keys are errors, Nav2's other keys warnings.
  s.checkNav2Keys({"refinement_num"});
  p.checkNav2Keys();
  return c;
}

void SmacPlanner2DConfig::validate() const {
  if (!(tolerance >= 0.0))
    throw UserError("smac_2d: tolerance: expected >= 0, got " + std::to_string(tolerance));
  if (!(cost_travel_multiplier >= 0.0)) {
    throw UserError("smac_2d: cost_travel_multiplier: expected >= 0, got " +
                    std::to_string(cost_travel_multiplier));
  }
  if (smoother.max_iterations < 0) throw UserError("smac_2d: smoother.max_iterations: expected >= 0");
}

SmacPlanner2D::SmacPlanner2D(SmacPlanner2DConfig config, std::string name)
    : config_(config), name_(std::move(name)), smoother_(config.smoother) {
  config_.validate();
}

PlanResult SmacPlanner2D::plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start,
                               const msgs::Pose2D& goal, const PlanBudget& budget) {
  const Clock::time_point t0 = Clock::now();
  GridSearchParams params;
  params.cost_model = TravelCostModel::kSmac;
  params.use_heuristic = true;
  params.cost_travel_multiplier = config_.cost_travel_multiplier;
  params.max_iterations = budget.max_iterations.value_or(config_.max_iterations);
  // Smac's semantics: the clock is read before the first expansion, so a limit <= 0 fails the plan.
  params.max_planning_time = budget.max_planning_time.value_or(config_.max_planning_time);
  params.timing_interval = config_.terminal_checking_interval;
  params.tolerance = config_.tolerance / costmap.getResolution();
  params.tolerance_mode = ToleranceMode::kBestHeuristic;
  params.max_on_approach_iterations = config_.max_on_approach_iterations;
  PlanResult result = planOnGrid(search_, costmap, start, goal, params, config_.allow_unknown, name_);
  if (result.path.size() > 1) {
    smoother_.smooth(result.path.poses, &costmap);
    setFinalHeadings(result.path.poses, start, goal, config_.use_final_approach_orientation);
  }
  result.length = pathLength(result.path);
  result.planning_time = secondsSince(t0);
  return result;
}

// --- NavFn ------------------------------------------------------------------------------------

NavfnPlannerConfig NavfnPlannerConfig::fromParams(const YamlParams& p) {
  NavfnPlannerConfig c;
  p.markUsed("plugin");
  c.tolerance = p.getInRange("tolerance", c.tolerance, 0.0, 1e6);
  c.use_astar = p.get("use_astar", c.use_astar);
  c.allow_unknown = p.get("allow_unknown", c.allow_unknown);
  c.use_final_approach_orientation =
      p.get("use_final_approach_orientation", c.use_final_approach_orientation);
  c.max_iterations = p.get("max_iterations", c.max_iterations);
  c.max_planning_time = p.get("max_planning_time", c.max_planning_time);
  p.checkNav2Keys({"max_cycles_factor"});  // NavFn's path extraction cycles: no gradient descent here
  return c;
}

void NavfnPlannerConfig::validate() const {
  if (!(tolerance >= 0.0))
    throw UserError("navfn: tolerance: expected >= 0, got " + std::to_string(tolerance));
}

NavfnPlanner::NavfnPlanner(NavfnPlannerConfig config, std::string name)
    : config_(config), name_(std::move(name)) {
  config_.validate();
}

PlanResult NavfnPlanner::plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start,
                              const msgs::Pose2D& goal, const PlanBudget& budget) {
  const Clock::time_point t0 = Clock::now();
  GridSearchParams params;
  params.cost_model = TravelCostModel::kNavFn;
  params.use_heuristic = config_.use_astar;
  params.max_iterations = budget.max_iterations.value_or(config_.max_iterations);
  // NavFn has no time limit in Nav2; this one's (an addition) means no limit when <= 0.
  const double limit = budget.max_planning_time.value_or(config_.max_planning_time);
  params.max_planning_time = limit > 0.0 ? limit : std::numeric_limits<double>::infinity();
  params.timing_interval = kNavfnTimingInterval;
  params.tolerance = config_.tolerance / costmap.getResolution();
  params.tolerance_mode = ToleranceMode::kNearestReached;
  params.treat_start_as_free = true;  // navfn_planner.cpp clearRobotCell()
  PlanResult result = planOnGrid(search_, costmap, start, goal, params, config_.allow_unknown, name_);
  if (result.path.size() > 1) {
    // smoothApproachToGoal: end exactly at the goal (or at the reachable point the tolerance search
    // chose, which is the last cell's centre here).
    if (result.status == PlanStatus::kSuccess) {
      auto& poses = result.path.poses;
      const auto& before = poses[poses.size() - 2];
      const double d_last = std::hypot(poses.back().x - before.x, poses.back().y - before.y);
      const double d_goal = std::hypot(goal.x - before.x, goal.y - before.y);
      if (d_last > d_goal) {
        poses.back() = goal;
      } else {
        poses.push_back(goal);
      }
    }
    setFinalHeadings(result.path.poses, start, goal, config_.use_final_approach_orientation);
  }
  result.length = pathLength(result.path);
  result.planning_time = secondsSince(t0);
  return result;
}

// --- Benchmark log ----------------------------------------------------------------------------

namespace {

std::optional<double> navfnTimeLimit(const PlanBudget& budget, double configured) {
  const double t = budget.max_planning_time.value_or(configured);
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;  // <= 0: no limit (NavFn's)
}

}  // namespace

PlannerSettings SmacPlanner2D::settings() const {
  const auto& c = config_;
  return {{"tolerance", settingText(c.tolerance)},
          {"cost_travel_multiplier", settingText(c.cost_travel_multiplier)},
          {"allow_unknown", settingText(c.allow_unknown)},
          {"max_iterations", std::to_string(c.max_iterations)},
          {"max_on_approach_iterations", std::to_string(c.max_on_approach_iterations)},
          {"max_planning_time", settingText(c.max_planning_time)},
          {"use_final_approach_orientation", settingText(c.use_final_approach_orientation)},
          {"smoother.max_iterations", std::to_string(c.smoother.max_iterations)},
          {"smoother.w_data", settingText(c.smoother.w_data)},
          {"smoother.w_smooth", settingText(c.smoother.w_smooth)},
          {"smoother.tolerance", settingText(c.smoother.tolerance)},
          {"smoother.do_refinement", settingText(c.smoother.do_refinement)}};
}

std::optional<double> SmacPlanner2D::timeLimit(const PlanBudget& budget) const {
  // Smac's semantics (plan() above): a limit <= 0 is not "none" but fails every plan at once.
  return std::max(0.0, budget.max_planning_time.value_or(config_.max_planning_time));
}

PlannerSettings NavfnPlanner::settings() const {
  const auto& c = config_;
  return {{"tolerance", settingText(c.tolerance)},
          {"use_astar", settingText(c.use_astar)},
          {"allow_unknown", settingText(c.allow_unknown)},
          {"use_final_approach_orientation", settingText(c.use_final_approach_orientation)},
          {"max_iterations", std::to_string(c.max_iterations)},
          {"max_planning_time", settingText(c.max_planning_time)}};
}

std::optional<double> NavfnPlanner::timeLimit(const PlanBudget& budget) const {
  return navfnTimeLimit(budget, config_.max_planning_time);
}

}  // namespace ob::planner
