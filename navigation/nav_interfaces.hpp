#pragma once

#include "msgs/geometry.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/footprint.hpp"

namespace ob::navigation {

//! What the navigator and the controller need of a robot; the runner implements it with the
//! simulator's diff-drive and its estimated frames (tests with a scripted fake). Two frames, as
//! Nav2 has them: the global costmap's (map), where the planner works and the plan lives, and the
//! local costmap's (odom), where the controller, the goal and progress checkers and the behaviors
//! work. A robot with one frame (map ≡ odom) only implements pose().
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  //! Pose of base_link in the global (map) frame: x, y [m], theta [rad].
  virtual msgs::Pose2D pose() const = 0;
  //! Pose of base_link in the local costmap's frame (odom).
  virtual msgs::Pose2D localPose() const { return pose(); }
  //! The local frame's pose in the global frame (the map → odom transform); the identity when
  //! they coincide.
  virtual msgs::Pose2D localInGlobal() const { return {}; }
  //! Body-frame velocity from odometry: linear.x [m/s], angular.z [rad/s].
  virtual msgs::Twist velocity() const = 0;
  //! A velocity command (cmd_vel, body frame), held until the next one.
  virtual void command(const msgs::Twist& cmd) = 0;
};

//! One of the two costmaps (Nav2's Costmap2DROS as the navigator sees it). The runner backs it
//! with a CostmapStack; clearEntirely() is the clear_entirely_*_costmap service.
class CostmapInterface {
 public:
  virtual ~CostmapInterface() = default;
  //! The current master grid (global frame of this costmap).
  virtual const costmap::Costmap2D& costmap() const = 0;
  //! Resets every layer (CostmapStack::resetLayers); the next update cycle refills it from the sensors.
  virtual void clearEntirely() = 0;
  //! The padded robot footprint in the robot frame [m].
  virtual costmap::Footprint footprint() const = 0;
  //! Radius of the largest circle inside / smallest outside the footprint [m].
  virtual double inscribedRadius() const;
  virtual double circumscribedRadius() const;
  //! track_unknown_space of the costmap: a footprint on NO_INFORMATION is then not a collision.
  virtual bool isTrackingUnknown() const { return false; }
};

}  // namespace ob::navigation
