#pragma once

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"

namespace ob::navigation {

//! nav2_controller::SimpleProgressChecker: the robot must move required_movement_radius from
//! where it last was "moving enough" within movement_time_allowance.
struct ProgressCheckerConfig {
  double required_movement_radius = 0.5;  // [m]
  double movement_time_allowance = 10.0;  // [s]
};

class SimpleProgressChecker {
 public:
  explicit SimpleProgressChecker(ProgressCheckerConfig config = {}) : config_(config) {}
  //! False once the robot has stayed within the radius for longer than the allowance.
  bool check(const msgs::Pose2D& pose, msgs::Time now);
  void reset() { baseline_set_ = false; }

 private:
  ProgressCheckerConfig config_;
  bool baseline_set_ = false;
  msgs::Pose2D baseline_;
  msgs::Time baseline_time_;
};

//! nav2_controller::SimpleGoalChecker (stateful: once inside the xy tolerance, only the yaw is
//! checked until reset()).
struct GoalCheckerConfig {
  double xy_goal_tolerance = 0.25;   // [m]
  double yaw_goal_tolerance = 0.25;  // [rad]
  bool stateful = true;
};

class SimpleGoalChecker {
 public:
  explicit SimpleGoalChecker(GoalCheckerConfig config = {}) : config_(config) {}
  bool isGoalReached(const msgs::Pose2D& pose, const msgs::Pose2D& goal);
  void reset() { check_xy_ = true; }
  const GoalCheckerConfig& config() const { return config_; }

 private:
  GoalCheckerConfig config_;
  bool check_xy_ = true;
};

}  // namespace ob::navigation
