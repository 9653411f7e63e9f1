#pragma once
// Planar rigid transforms (SE(2)) on msgs::Pose2D, as tf2 composes 3-D ones: a pose of frame B in
// frame A is also the transform A ← B. Composing with the identity returns the other operand
// exactly (cos 0 = 1 and sin 0 = 0 are exact, and an angle already in (-pi, pi] is not re-wrapped),
// so a chain through an identity map → odom gives the same numbers as no chain at all.

#include <cmath>

#include "msgs/geometry.hpp"

namespace ob::msgs {

//! An angle [rad] brought into (-pi, pi]; one already there is returned unchanged.
inline double normalizeAngle(double a) {
  if (a > -M_PI && a <= M_PI) return a;
  return std::atan2(std::sin(a), std::cos(a));
}

//! a ∘ b: the pose b, given in the frame that a places, expressed in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

//! The inverse transform: inverse(a) ∘ a is the identity.
inline Pose2D inverse(const Pose2D& a) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {-(c * a.x + s * a.y), s * a.x - c * a.y, normalizeAngle(-a.theta)};
}

//! The planar part of a 3-D pose: x, y and the yaw (tf2::getYaw).
inline Pose2D toPose2D(const Pose& p) { return {p.position.x, p.position.y, p.orientation.yaw()}; }

//! A planar pose as a 3-D one: z 0, rotation about +z only.
inline Pose toPose(const Pose2D& p) {
  Pose out;
  out.position = {p.x, p.y, 0.0};
  out.orientation = Quaternion::fromYaw(p.theta);
  return out;
}

//! True for the identity transform exactly (a perfect localiser's map → odom).
inline bool isIdentity(const Pose2D& a) { return a.x == 0.0 && a.y == 0.0 && a.theta == 0.0; }

}  // namespace ob::msgs
