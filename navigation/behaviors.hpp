#pragma once

#include <string>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"
#include "navigation/nav_interfaces.hpp"

namespace ob::navigation {

//! The recovery behaviours of nav2_behaviors (humble), stepped at the behaviour server's
//! cycle_frequency. Each checks its motion ahead on the local costmap (a footprint whose cost is
//! LETHAL, or off the map, is a collision) and fails when its time allowance runs out.
enum class BehaviorStatus { kRunning, kSucceeded, kFailed };

struct SpinConfig {
  double spin_dist = 1.57;           // [rad] (the BT's Spin node)
  double time_allowance = 10.0;      // [s]
  double max_rotational_vel = 1.0;   // [rad/s]
  double min_rotational_vel = 0.4;   // [rad/s]
  double rotational_acc_lim = 3.2;   // [rad/s^2]
  double simulate_ahead_time = 2.0;  // [s]
};

struct BackUpConfig {
  double backup_dist = 0.30;         // [m]
  double backup_speed = 0.05;        // [m/s]
  double time_allowance = 10.0;      // [s]
  double simulate_ahead_time = 2.0;  // [s]
};

struct WaitConfig {
  double wait_duration = 5.0;  // [s]
};

//! One running behaviour. start() latches the robot's pose and the clock; update() is one cycle:
//! it sends a command to the robot (zero when it ends) and says whether it is done.
class Behavior {
 public:
  virtual ~Behavior() = default;
  virtual std::string name() const = 0;
  virtual void start(const RobotInterface& robot, msgs::Time now) = 0;
  virtual BehaviorStatus update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) = 0;
  //! Why it failed ("Collision Ahead", "exceeded time allowance").
  const std::string& message() const { return message_; }

 protected:
  BehaviorStatus stop(RobotInterface& robot, BehaviorStatus status, std::string message = {});
  std::string message_;
};

//! nav2_behaviors::Spin: turn spin_dist in place, speed sqrt(2 a remaining), clamped.
class Spin : public Behavior {
 public:
  Spin(SpinConfig config, double cycle_frequency) : config_(config), cycle_frequency_(cycle_frequency) {}
  std::string name() const override { return "spin"; }
  void start(const RobotInterface& robot, msgs::Time now) override;
  BehaviorStatus update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) override;

 private:
  bool isCollisionFree(double relative_yaw, double angular_vel, const msgs::Pose2D& pose,
                       const CostmapInterface& local) const;
  SpinConfig config_;
  double cycle_frequency_;
  msgs::Time end_time_;
  double prev_yaw_ = 0.0;
  double relative_yaw_ = 0.0;
};

//! nav2_behaviors::BackUp (DriveOnHeading backwards): drive backup_dist at -backup_speed.
class BackUp : public Behavior {
 public:
  BackUp(BackUpConfig config, double cycle_frequency) : config_(config), cycle_frequency_(cycle_frequency) {}
  std::string name() const override { return "backup"; }
  void start(const RobotInterface& robot, msgs::Time now) override;
  BehaviorStatus update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) override;

 private:
  BackUpConfig config_;
  double cycle_frequency_;
  msgs::Time end_time_;
  msgs::Pose2D initial_;
};

//! nav2_behaviors::Wait: do nothing for wait_duration.
class Wait : public Behavior {
 public:
  explicit Wait(WaitConfig config) : config_(config) {}
  std::string name() const override { return "wait"; }
  void start(const RobotInterface& robot, msgs::Time now) override;
  BehaviorStatus update(RobotInterface& robot, const CostmapInterface& local, msgs::Time now) override;

 private:
  WaitConfig config_;
  msgs::Time end_time_;
};

}  // namespace ob::navigation
