#include "pipeline/costmap/laser_projection.hpp"

#include <cmath>

namespace ob::costmap {

namespace {

//! Rotates v by the unit quaternion q (v' = q v q*).
msgs::Vector3 rotate(const msgs::Quaternion& q, const msgs::Vector3& v) {
  // t = 2 (q.xyz × v); v' = v + w t + q.xyz × t
  const double tx = 2.0 * (q.y * v.z - q.z * v.y);
  const double ty = 2.0 * (q.z * v.x - q.x * v.z);
  const double tz = 2.0 * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}

}  // namespace

msgs::Point transformPoint(const msgs::TransformStamped& transform, const msgs::Point& p) {
  const msgs::Vector3 r = rotate(transform.rotation, p);
  return {r.x + transform.translation.x, r.y + transform.translation.y, r.z + transform.translation.z};
}

std::vector<msgs::Point32> projectLaserScan(const msgs::LaserScan& scan,
                                            const msgs::TransformStamped& laser_in_global,
                                            bool inf_is_valid) {
  constexpr float kEpsilon = 0.0001F;  // [m], Nav2's laserScanValidInfCallback
  std::vector<msgs::Point32> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    float range = scan.ranges[i];
    if (inf_is_valid && std::isinf(range) && range > 0) range = scan.range_max - kEpsilon;
    if (!(range < scan.range_max && range >= scan.range_min)) continue;
    const double a = scan.angle(i);
    const msgs::Point in_laser{static_cast<double>(range) * std::cos(a),
                               static_cast<double>(range) * std::sin(a), 0.0};
    const msgs::Point g = transformPoint(laser_in_global, in_laser);
    points.push_back({static_cast<float>(g.x), static_cast<float>(g.y), static_cast<float>(g.z)});
  }
  return points;
}

}  // namespace ob::costmap
