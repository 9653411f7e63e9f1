#pragma once
// Rigid transforms on the msgs value types: a msgs::Pose is read as the pose of a child frame in
// its parent frame, i.e. the transform that maps child coordinates to parent coordinates
// (p_parent = R * p_child + t), as tf2 reads a geometry_msgs/Transform.

#include <cmath>

#include "msgs/geometry.hpp"

namespace ob::perception {

inline msgs::Quaternion normalized(const msgs::Quaternion& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (n == 0.0) return {};
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

//! Hamilton product a * b (rotation b, then a).
inline msgs::Quaternion multiply(const msgs::Quaternion& a, const msgs::Quaternion& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

inline msgs::Quaternion conjugate(const msgs::Quaternion& q) { return {-q.x, -q.y, -q.z, q.w}; }

//! v rotated by the unit quaternion q.
inline msgs::Vector3 rotate(const msgs::Quaternion& q, const msgs::Vector3& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const double tx = 2.0 * (q.y * v.z - q.z * v.y);
  const double ty = 2.0 * (q.z * v.x - q.x * v.z);
  const double tz = 2.0 * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}

//! Spherical linear interpolation along the shorter arc, t in [0, 1] (tf2::slerp).
inline msgs::Quaternion slerp(const msgs::Quaternion& a, const msgs::Quaternion& b, double t) {
  double dot = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  msgs::Quaternion bb = b;
  if (dot < 0.0) {  // q and -q are the same rotation: take the short way round
    bb = {-b.x, -b.y, -b.z, -b.w};
    dot = -dot;
  }
  double s0 = 1.0 - t;
  double s1 = t;
  if (dot < 1.0 - 1e-12) {
    const double theta = std::acos(dot);
    const double sin_theta = std::sin(theta);
    s0 = std::sin((1.0 - t) * theta) / sin_theta;
    s1 = std::sin(t * theta) / sin_theta;
  }
  return normalized({s0 * a.x + s1 * bb.x, s0 * a.y + s1 * bb.y, s0 * a.z + s1 * bb.z, s0 * a.w + s1 * bb.w});
}

//! A point given in the child frame of `pose`, expressed in its parent frame.
inline msgs::Point transformPoint(const msgs::Pose& pose, const msgs::Point& p) {
  const msgs::Vector3 r = rotate(pose.orientation, p);
  return {r.x + pose.position.x, r.y + pose.position.y, r.z + pose.position.z};
}

//! Pose of frame C in frame A from the pose of B in A and of C in B.
inline msgs::Pose compose(const msgs::Pose& b_in_a, const msgs::Pose& c_in_b) {
  msgs::Pose out;
  out.position = transformPoint(b_in_a, c_in_b.position);
  out.orientation = normalized(multiply(b_in_a.orientation, c_in_b.orientation));
  return out;
}

//! Pose of A in B from the pose of B in A.
inline msgs::Pose inverse(const msgs::Pose& b_in_a) {
  msgs::Pose out;
  out.orientation = conjugate(b_in_a.orientation);
  const msgs::Vector3 t = rotate(out.orientation, b_in_a.position);
  out.position = {-t.x, -t.y, -t.z};
  return out;
}

//! REP 103 camera_link (x forward, y left, z up) to its optical frame (z forward, x right, y
//! down): the static rotation every ROS camera driver publishes (rpy = -pi/2, 0, -pi/2).
inline msgs::Quaternion opticalFromCameraLink() {
  return msgs::Quaternion::fromRPY(-M_PI / 2, 0.0, -M_PI / 2);
}

inline msgs::Pose poseFromTransform(const msgs::TransformStamped& t) {
  msgs::Pose p;
  p.position = t.translation;
  p.orientation = t.rotation;
  return p;
}

}  // namespace ob::perception
