#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "navigation/nav_interfaces.hpp"
#include "planner/path.hpp"

namespace ob::navigation {

//! nav2_regulated_pure_pursuit_controller parameters, Nav2 (humble) names and defaults.
struct RegulatedPurePursuitConfig {
  double desired_linear_vel = 0.5;                          // [m/s]
  double lookahead_dist = 0.6;                              // [m], when not velocity scaled
  double min_lookahead_dist = 0.3;                          // [m]
  double max_lookahead_dist = 0.9;                          // [m]
  double lookahead_time = 1.5;                              // [s] lookahead = |v| * lookahead_time, clamped
  bool use_velocity_scaled_lookahead_dist = false;          // Nav2's default: fixed lookahead_dist
  double rotate_to_heading_angular_vel = 1.8;               // [rad/s]
  double min_approach_linear_velocity = 0.05;               // [m/s]
  double approach_velocity_scaling_dist = 0.6;              // [m] slow down over the last metres of the path
  double max_allowed_time_to_collision_up_to_carrot = 1.0;  // [s] collision look-ahead
  bool use_collision_detection = true;
  bool use_regulated_linear_velocity_scaling = true;       // curvature regulation
  bool use_cost_regulated_linear_velocity_scaling = true;  // proximity regulation
  double cost_scaling_dist = 0.6;                          // [m]
  double cost_scaling_gain = 1.0;
  double inflation_cost_scaling_factor = 3.0;         // must match the local costmap's inflation layer
  double regulated_linear_scaling_min_radius = 0.90;  // [m]
  double regulated_linear_scaling_min_speed = 0.25;   // [m/s]
  bool use_rotate_to_heading = true;
  double rotate_to_heading_min_angle = 0.785;  // [rad]
  double max_angular_accel = 3.2;              // [rad/s^2]
  double max_robot_pose_search_dist = -1.0;    // [m]; < 0: the local costmap's half extent (Nav2's default)
  bool use_interpolation = true;               // carrot on the path segment, exactly lookahead away

  //! Reads the controller's mapping (controller_server.ros__parameters.FollowPath); unknown keys
  //! and bad values throw UserError. allow_reversing must be false (not implemented).
  static RegulatedPurePursuitConfig fromParams(const YamlParams& params);
  void validate() const;
};

//! One control step's outcome. kCollisionAhead and kFailed are the exceptions Nav2's RPP throws
//! ("detected collision ahead", "Resulting plan has 0 poses in it", ...).
struct ControlResult {
  enum class Status { kOk, kCollisionAhead, kFailed };
  Status status = Status::kOk;
  msgs::Twist cmd;      // body frame; zero unless kOk
  msgs::Pose2D carrot;  // lookahead point, robot frame [m]
  std::string message;
};

//! Regulated Pure Pursuit (Macenski et al. 2023) as nav2_regulated_pure_pursuit_controller
//! (humble) computes it: prune and transform the plan into the robot frame, carrot at the
//! lookahead distance, curvature 2y/L^2, rotate to the path or goal heading in place, curvature,
//! proximity and approach regulation of the speed, and a collision look-ahead along the commanded
//! arc on the local costmap. No reversing.
class RegulatedPurePursuit {
 public:
  explicit RegulatedPurePursuit(RegulatedPurePursuitConfig config = {}, double controller_frequency = 20.0);

  //! The global plan to follow, in its own frame (the global costmap's, map).
  void setPlan(const planner::Path& path);
  const planner::Path& plan() const { return global_plan_; }

  //! One control step: robot pose in the local costmap's frame (odom), its body-frame speed, the
  //! local costmap, the goal checker's xy tolerance [m] (Nav2 reads it from the goal checker), and
  //! the local costmap's frame in the plan's frame (map → odom; the identity when they coincide).
  //! As Nav2's transformGlobalPlan, the robot pose is taken into the plan's frame to prune the
  //! plan there, and the plan into the robot's frame; collision checks are on the local costmap.
  ControlResult computeVelocityCommands(const msgs::Pose2D& pose, const msgs::Twist& speed,
                                        const CostmapInterface& local_costmap, double goal_xy_tolerance,
                                        const msgs::Pose2D& costmap_in_plan_frame = {});

  const RegulatedPurePursuitConfig& config() const { return config_; }

 private:
  // The steps of computeVelocityCommands, named and cut as in Nav2's RegulatedPurePursuitController.

  //! `pose`: the robot in the plan's frame. The part of the plan from the pose nearest the robot (searched
  //! within max_robot_pose_search_dist along the plan) to the local costmap's half extent, in the robot
  //! frame; the part already passed is pruned from the stored plan. Requires a non-empty plan.
  std::vector<msgs::Pose2D> transformGlobalPlan(const msgs::Pose2D& pose, const costmap::Costmap2D& costmap);
  //! [m]: lookahead_dist, or |v| * lookahead_time clamped when velocity scaled.
  double getLookAheadDistance(const msgs::Twist& speed) const;
  //! The carrot (robot frame): the first pose at least lookahead_dist away, interpolated onto the
  //! circle of that radius when use_interpolation, else the plan's last pose.
  msgs::Pose2D getLookAheadPoint(double lookahead_dist, const std::vector<msgs::Pose2D>& plan) const;
  //! Carrot within the goal checker's xy tolerance [m]: turn in place to the goal's heading.
  bool shouldRotateToGoalHeading(const msgs::Pose2D& carrot, double goal_xy_tolerance) const;
  //! Carrot more than rotate_to_heading_min_angle off the robot's heading; angle_to_path [rad].
  bool shouldRotateToPath(const msgs::Pose2D& carrot, double& angle_to_path) const;
  //! In-place turn toward angle_to_path [rad] within max_angular_accel of the current speed.
  void rotateToHeading(double& linear_vel, double& angular_vel, double angle_to_path,
                       const msgs::Twist& curr_speed) const;
  //! Curvature, proximity and approach regulation of linear_vel [m/s], clamped to
  //! [0, desired_linear_vel]; `path` in the robot frame.
  void applyConstraints(double curvature, double pose_cost, const std::vector<msgs::Pose2D>& path,
                        const CostmapInterface& local, double& linear_vel) const;
  //! Cost of the cell under (x, y) [m, costmap frame]; none off the costmap (Nav2 throws there).
  std::optional<double> costAtPose(double x, double y, const costmap::Costmap2D& costmap) const;
  bool isCollisionImminent(const msgs::Pose2D& pose, double linear_vel, double angular_vel,
                           double carrot_dist, const CostmapInterface& local) const;
  bool inCollision(double x, double y, double theta, const CostmapInterface& local) const;

  RegulatedPurePursuitConfig config_;
  double control_duration_;  // [s]
  planner::Path global_plan_;
};

}  // namespace ob::navigation
