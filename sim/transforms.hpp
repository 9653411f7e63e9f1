#pragma once
// Rigid transforms between the frames of the simulator (REP 103/105): world (= map), base_link
// (x forward, y left, z up), sensor links, and camera optical frames (z forward, x right, y down).

#include <Eigen/Geometry>

#include "msgs/geometry.hpp"
#include "sim/sensor_config.hpp"

namespace ob::sim {

//! Pose of a sensor link in base_link from its mount (roll, pitch, yaw applied as ZYX).
inline Eigen::Isometry3d mountTransform(const msgs::SensorMount& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(m.x, m.y, m.z);
  t.linear() = (Eigen::AngleAxisd(m.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(m.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(m.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

//! Pose of a camera's optical frame in its link frame: optical z = link x, optical x = −link y,
//! optical y = −link z.
inline Eigen::Isometry3d opticalInLink() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return t;
}

inline msgs::Pose toPose(const Eigen::Isometry3d& t) {
  msgs::Pose p;
  p.position = {t.translation().x(), t.translation().y(), t.translation().z()};
  const Eigen::Quaterniond q(t.linear());
  p.orientation = {q.x(), q.y(), q.z(), q.w()};
  return p;
}

inline Eigen::Isometry3d toIsometry(const msgs::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

inline msgs::TransformStamped toTransform(const Eigen::Isometry3d& t, const std::string& parent,
                                          const std::string& child, msgs::Time stamp = {}) {
  msgs::TransformStamped ts;
  ts.header.stamp = stamp;
  ts.header.frame_id = parent;
  ts.child_frame_id = child;
  const msgs::Pose p = toPose(t);
  ts.translation = p.position;
  ts.rotation = p.orientation;
  return ts;
}

}  // namespace ob::sim
