#pragma once

#include <cmath>
#include <string>

#include "msgs/time.hpp"

namespace ob::msgs {

//! geometry_msgs/Point and Vector3 [m] (or [m/s], [rad/s] where a Twist uses it).
struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};
using Point = Vector3;

//! geometry_msgs/Quaternion, Hamilton convention (x, y, z, w), unit length.
struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;

  //! Rotation of `yaw` [rad] about +z.
  static Quaternion fromYaw(double yaw) { return {0.0, 0.0, std::sin(yaw / 2.0), std::cos(yaw / 2.0)}; }
  //! Roll, pitch, yaw [rad] (ZYX, as tf2::Matrix3x3::getRPY).
  static Quaternion fromRPY(double roll, double pitch, double yaw) {
    const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
    const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
    const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
    return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy};
  }
  //! Yaw [rad] in (-pi, pi] (tf2::getYaw).
  double yaw() const { return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)); }
};

//! geometry_msgs/Pose: position [m] and orientation of a frame in its parent frame.
struct Pose {
  Point position;
  Quaternion orientation;
};

//! A planar pose: x, y [m] and heading theta [rad] in the frame of the surrounding message
//! (geometry_msgs/Pose2D).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

//! geometry_msgs/PoseStamped.
struct PoseStamped {
  Header header;
  Pose pose;
};

//! geometry_msgs/Twist: linear [m/s] and angular [rad/s] velocity in the child (body) frame.
struct Twist {
  Vector3 linear;
  Vector3 angular;
};

//! geometry_msgs/TransformStamped: pose of `child_frame_id` in `header.frame_id`.
struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Vector3 translation;  // [m]
  Quaternion rotation;
};

//! nav_msgs/Odometry: pose of `child_frame_id` (base_link) in `header.frame_id` (odom) and its
//! body-frame twist.
struct Odometry {
  Header header;
  std::string child_frame_id;
  Pose pose;
  Twist twist;
};

//! Frame names used across the project (REP 105 / the Husky description).
namespace frames {
inline constexpr const char* kMap = "map";
inline constexpr const char* kOdom = "odom";
inline constexpr const char* kBaseLink = "base_link";
inline constexpr const char* kLaser = "laser";
inline constexpr const char* kCameraOptical = "camera_color_optical_frame";
}  // namespace frames

}  // namespace ob::msgs
