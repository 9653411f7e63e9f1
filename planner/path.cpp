#include "planner/path.hpp"

#include <cmath>

namespace ob::planner {

double pathLength(const std::vector<msgs::Pose2D>& poses) {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    length += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  }
  return length;
}

double pathLength(const Path& path) { return pathLength(path.poses); }

void setHeadingsAlongPath(std::vector<msgs::Pose2D>& poses, double last_theta) {
  if (poses.empty()) return;
  double previous = last_theta;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const double dx = poses[i + 1].x - poses[i].x;
    const double dy = poses[i + 1].y - poses[i].y;
    if (std::hypot(dx, dy) > 1e-9) previous = std::atan2(dy, dx);
    poses[i].theta = previous;
  }
  poses.back().theta = last_theta;
}

double normalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

double shortestAngularDistance(double from, double to) { return normalizeAngle(to - from); }

}  // namespace ob::planner
