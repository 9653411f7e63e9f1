#include "navigation/nav_checkers.hpp"

#include <cmath>

#include "planner/path.hpp"

namespace ob::navigation {

bool SimpleProgressChecker::check(const msgs::Pose2D& pose, msgs::Time now) {
  if (!baseline_set_ ||
      std::hypot(pose.x - baseline_.x, pose.y - baseline_.y) > config_.required_movement_radius) {
    baseline_ = pose;
    baseline_time_ = now;
    baseline_set_ = true;
    return true;
  }
  return !((now - baseline_time_) > msgs::Duration::fromSeconds(config_.movement_time_allowance));
}

bool SimpleGoalChecker::isGoalReached(const msgs::Pose2D& pose, const msgs::Pose2D& goal) {
  if (check_xy_) {
    const double dx = pose.x - goal.x, dy = pose.y - goal.y;
    if (dx * dx + dy * dy > config_.xy_goal_tolerance * config_.xy_goal_tolerance) return false;
    if (config_.stateful) check_xy_ = false;
  }
  return std::abs(planner::shortestAngularDistance(pose.theta, goal.theta)) <= config_.yaw_goal_tolerance;
}

}  // namespace ob::navigation
