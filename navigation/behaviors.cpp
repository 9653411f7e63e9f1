#include "navigation/behaviors.hpp"

#include <algorithm>
#include <cmath>

#include "planner/footprint_cost.hpp"
#include "planner/path.hpp"

namespace ob::navigation {
namespace {

//! CostmapTopicCollisionChecker::isCollisionFree: the footprint at the pose below LETHAL and on the map.
bool footprintFree(const CostmapInterface& local, double x, double y, double theta) {
  return planner::footprintCostAtPose(local.costmap(), x, y, theta, local.footprint()) <
         costmap::LETHAL_OBSTACLE;
}

}  // namespace

BehaviorStatus Behavior::stop(RobotInterface& robot, BehaviorStatus status, std::string message) {
  robot.command(msgs::Twist{});
  message_ = std::move(message);
  return status;
}

void Spin::start(const RobotInterface& robot, msgs::Time now) {
  prev_yaw_ = robot.localPose().theta;  // behavior_server works in odom (its global_frame)
  relative_yaw_ = 0.0;
  end_time_ = now + msgs::Duration::fromSeconds(config_.time_allowance);
  message_.clear();
}

BehaviorStatus Spin::update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) {
  if (now > end_time_) return stop(robot, BehaviorStatus::kFailed, "exceeded time allowance");
  const msgs::Pose2D pose = robot.localPose();
  double delta = pose.theta - prev_yaw_;
  if (std::abs(delta) > M_PI) delta = std::copysign(2.0 * M_PI - std::abs(delta), prev_yaw_);
  relative_yaw_ += delta;
  prev_yaw_ = pose.theta;
  const double remaining = std::abs(config_.spin_dist) - std::abs(relative_yaw_);
  if (remaining < 1e-6) return stop(robot, BehaviorStatus::kSucceeded);
  double vel = std::sqrt(2.0 * config_.rotational_acc_lim * remaining);
  vel = std::clamp(vel, config_.min_rotational_vel, config_.max_rotational_vel);
  msgs::Twist cmd;
  cmd.angular.z = std::copysign(vel, config_.spin_dist);
  if (!isCollisionFree(relative_yaw_, cmd.angular.z, pose, local)) {
    return stop(robot, BehaviorStatus::kFailed, "Collision Ahead");
  }
  robot.command(cmd);
  return BehaviorStatus::kRunning;
}

bool Spin::isCollisionFree(double relative_yaw, double angular_vel, const msgs::Pose2D& pose,
                           const CostmapInterface& local) const {
  // As spin.cpp (humble): the simulated turn is bounded by the yaw turned so far, not by the yaw
  // still to go, so the first cycles of a spin check little. Reproduced as Nav2 behaves.
  const int max_cycles = static_cast<int>(cycle_frequency_ * config_.simulate_ahead_time);
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    const double change = std::abs(angular_vel) * (cycle / cycle_frequency_);
    const double theta = pose.theta + std::copysign(change, config_.spin_dist);
    if (std::abs(relative_yaw) - change <= 0.0) break;
    if (!footprintFree(local, pose.x, pose.y, theta)) return false;
  }
  return true;
}

void BackUp::start(const RobotInterface& robot, msgs::Time now) {
  initial_ = robot.localPose();
  end_time_ = now + msgs::Duration::fromSeconds(config_.time_allowance);
  message_.clear();
}

BehaviorStatus BackUp::update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) {
  if (now > end_time_) return stop(robot, BehaviorStatus::kFailed, "exceeded time allowance");
  const msgs::Pose2D pose = robot.localPose();
  const double travelled = std::hypot(initial_.x - pose.x, initial_.y - pose.y);
  const double target = std::abs(config_.backup_dist);
  if (travelled >= target) return stop(robot, BehaviorStatus::kSucceeded);
  msgs::Twist cmd;
  cmd.linear.x = -std::abs(config_.backup_speed);
  // DriveOnHeading::isCollisionFree: poses along the commanded motion up to the remaining distance.
  const int max_cycles = static_cast<int>(cycle_frequency_ * config_.simulate_ahead_time);
  const double remaining = target - travelled;
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    const double change = cmd.linear.x * (cycle / cycle_frequency_);
    const double x = pose.x + change * std::cos(pose.theta);
    const double y = pose.y + change * std::sin(pose.theta);
    if (remaining - std::abs(change) <= 0.0) break;
    if (!footprintFree(local, x, y, pose.theta))
      return stop(robot, BehaviorStatus::kFailed, "Collision Ahead");
  }
  robot.command(cmd);
  return BehaviorStatus::kRunning;
}

void Wait::start(const RobotInterface& robot, msgs::Time now) {
  (void)robot;
  end_time_ = now + msgs::Duration::fromSeconds(config_.wait_duration);
  message_.clear();
}

BehaviorStatus Wait::update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) {
  (void)local;
  if (now >= end_time_) return stop(robot, BehaviorStatus::kSucceeded);
  return BehaviorStatus::kRunning;
}

}  // namespace ob::navigation
