#pragma once

#include <string>
#include <vector>

#include "msgs/geometry.hpp"

namespace ob::planner {

//! A planned path (nav_msgs/Path without stamps): poses in `frame_id`, the frame of the costmap it
//! was planned on (map for a global costmap). x, y [m], theta [rad] — the heading of travel, the
//! last pose carries the goal's heading as Nav2's planners set it.
struct Path {
  std::string frame_id;
  std::vector<msgs::Pose2D> poses;

  bool empty() const { return poses.empty(); }
  std::size_t size() const { return poses.size(); }
};

//! Sum of the Euclidean distances between consecutive poses [m]
//! (nav2_util::geometry_utils::calculate_path_length).
double pathLength(const Path& path);
double pathLength(const std::vector<msgs::Pose2D>& poses);

//! Sets every pose's heading to the direction towards the next pose; the last pose keeps
//! `last_theta`. Repeated points take the previous heading.
void setHeadingsAlongPath(std::vector<msgs::Pose2D>& poses, double last_theta);

//! The smallest signed angle from `from` to `to` [rad], in [-pi, pi] (angles::shortest_angular_distance).
double shortestAngularDistance(double from, double to);
//! `a` wrapped into [-pi, pi) [rad].
double normalizeAngle(double a);

}  // namespace ob::planner
