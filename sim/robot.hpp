#pragma once
// A Husky-like differential-drive robot: commanded body twist → velocity and acceleration
// limits → exact arc integration over the fixed sim step. SOLID contact (a Bullet box test of the
// body) blocks the step and is a collision event; VEGETATION contact scales the speed by the
// touched objects' slow-down factor (their outlines on the ground against the footprint: a patch
// is one mesh of thousands of blades, and what slows the robot is being in the patch). Wheel odometry
// integrates the measured twist (optionally with seeded scale errors and noise).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "common/random.hpp"
#include "msgs/geometry.hpp"
#include "sim/collision_world.hpp"
#include "sim/scene.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! The robot pushed into a SOLID object. One event per contact: while the robot keeps pushing
//! into the same object no new event is raised; once it is free of it, a new contact is a new
//! event.
struct CollisionEvent {
  msgs::Time stamp;             // sim time of the blocked step
  std::uint32_t object_id = 0;  // Scene object id
  ObjectKind kind = ObjectKind::kRock;
  msgs::Pose2D robot_pose;  // where the robot was stopped (world frame)
};

class Robot {
 public:
  Robot(const RobotConfig& config, const Scene& scene, const CollisionWorld& world, std::uint64_t seed);

  //! Body-frame command: linear.x [m/s], angular.z [rad/s] (others ignored), clamped to the
  //! velocity limits. Holds until the next call. A non-finite linear.x or angular.z throws
  //! std::invalid_argument (callers validate user input first).
  void setCommand(const msgs::Twist& cmd);
  //! Advances one fixed step (config().step seconds) ending at `stamp`.
  void step(msgs::Time stamp);
  //! Puts the robot at `pose` at rest (tools, tests); resets odometry to the identity there.
  void teleport(const msgs::Pose2D& pose);

  //! Ground-truth base_link pose in the world (map) frame.
  const msgs::Pose2D& pose() const { return pose_; }
  //! base_link on the ground: on a plane, z from the plane and roll/pitch from its slope; on a
  //! rough ground, the least-squares plane through the ground heights under the four wheel
  //! contacts (±wheelbase/2, ±track/2) gives z at the body centre and roll/pitch. Rigid body, no
  //! suspension: x, y and yaw stay the planar pose's.
  Eigen::Isometry3d pose3d() const { return pose3dAt(pose_, scene_.ground(), config_); }
  static Eigen::Isometry3d pose3dAt(const msgs::Pose2D& pose, const Ground& ground, const RobotConfig& robot);
  //! Actual body twist after limits, slow-down and blocking [m/s], [rad/s].
  double linearVelocity() const { return v_ * (blocked_ ? 0.0 : factor_); }
  double angularVelocity() const { return w_ * (blocked_ ? 0.0 : factor_); }
  //! Wheel odometry: base_link in odom (= the start pose), the measured twist.
  msgs::Odometry odometry(msgs::Time stamp) const;

  //! Collision events since the last call.
  std::vector<CollisionEvent> takeCollisionEvents();
  //! True when the last step was blocked by SOLID contact.
  bool blocked() const { return blocked_; }
  //! The vegetation slow-down factor of the last step (1 = none).
  double slowdown() const { return factor_; }
  //! Total collision events so far.
  std::size_t collisionCount() const { return collision_count_; }
  //! Footprint corners in base_link [m] (counter-clockwise, from front-left).
  std::vector<Vec2> footprint() const;
  const RobotConfig& config() const { return config_; }

  //! SOLID objects a robot at `pose` would penetrate (sorted ids).
  std::vector<std::uint32_t> solidContactsAt(const msgs::Pose2D& pose) const;

 private:
  std::vector<Vec2> footprintAt(const msgs::Pose2D& pose) const;
  double vegetationFactorAt(const msgs::Pose2D& pose) const;

  //! VEGETATION the body can touch (lower than the robot), with outline bounds for a quick reject.
  struct Vegetation {
    std::vector<Vec2> outline;
    Vec2 min, max;
    double slowdown;
  };
  std::vector<Vegetation> vegetation_;

  RobotConfig config_;
  const Scene& scene_;
  const CollisionWorld& world_;
  Rng rng_;
  msgs::Pose2D pose_;
  double v_ = 0.0, w_ = 0.0;          // [m/s], [rad/s] after the acceleration limits
  double cmd_v_ = 0.0, cmd_w_ = 0.0;  // clamped command
  double factor_ = 1.0;
  bool blocked_ = false;
  std::vector<std::uint32_t> touching_;  // SOLID ids of the current contact
  std::vector<CollisionEvent> events_;
  std::size_t collision_count_ = 0;
  // Odometry
  msgs::Pose2D odom_pose_;
  double odom_v_ = 0.0, odom_w_ = 0.0;
  double scale_v_ = 1.0, scale_w_ = 1.0;
};

//! Exact pose after moving with constant (v, w) for dt [s] from `p` (arc, or line when w = 0).
msgs::Pose2D integrateArc(const msgs::Pose2D& p, double v, double w, double dt);

}  // namespace ob::sim
