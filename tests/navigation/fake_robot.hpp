#pragma once
// A scripted robot and costmap for controller and navigator tests: a unicycle that executes its
// command exactly (or not at all when stuck), and a costmap whose clear can be scripted.

#include <cmath>
#include <functional>

#include "navigation/nav_interfaces.hpp"
#include "planner/path.hpp"

namespace ob::test {

class FakeRobot : public navigation::RobotInterface {
 public:
  explicit FakeRobot(msgs::Pose2D pose) : pose_(pose) {}
  msgs::Pose2D pose() const override { return pose_; }
  msgs::Twist velocity() const override { return stuck ? msgs::Twist{} : cmd_; }
  void command(const msgs::Twist& cmd) override {
    cmd_ = cmd;
    ++commands;
  }
  //! Integrates the held command for dt [s] (exact arc of a unicycle).
  void advance(double dt) {
    if (stuck) return;
    const double v = cmd_.linear.x, w = cmd_.angular.z;
    if (std::abs(w) < 1e-9) {
      pose_.x += v * dt * std::cos(pose_.theta);
      pose_.y += v * dt * std::sin(pose_.theta);
    } else {
      pose_.x += v / w * (std::sin(pose_.theta + w * dt) - std::sin(pose_.theta));
      pose_.y -= v / w * (std::cos(pose_.theta + w * dt) - std::cos(pose_.theta));
    }
    pose_.theta = planner::normalizeAngle(pose_.theta + w * dt);
    max_speed = std::max(max_speed, std::abs(v));
  }
  const msgs::Twist& lastCommand() const { return cmd_; }

  bool stuck = false;  // ignores every command (wheels spinning in mud)
  int commands = 0;
  double max_speed = 0.0;

 private:
  msgs::Pose2D pose_;
  msgs::Twist cmd_;
};

class FakeCostmap : public navigation::CostmapInterface {
 public:
  FakeCostmap(costmap::Costmap2D map, double robot_radius)
      : map_(std::move(map)), footprint_(costmap::makeFootprintFromRadius(robot_radius)) {}
  const costmap::Costmap2D& costmap() const override { return map_; }
  void clearEntirely() override {
    ++clears;
    if (on_clear) on_clear(map_);
  }
  costmap::Footprint footprint() const override { return footprint_; }
  costmap::Costmap2D& map() { return map_; }

  std::function<void(costmap::Costmap2D&)> on_clear;  // what the next update shows after a clear
  int clears = 0;

 private:
  costmap::Costmap2D map_;
  costmap::Footprint footprint_;
};

}  // namespace ob::test
