#pragma once
// A top-down picture of the world (north up: +y toward the top row): ground, vegetation patches,
// canopies as outlines, SOLID objects filled, the robot footprint and heading.

#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "sim/scene.hpp"

namespace ob::sim {

//! rgb8 image of the whole ground at `resolution` [m/px]; pixel (u, v) centre is at
//! x = min.x + (u + 0.5)·res, y = max.y − (v + 0.5)·res. `robot` may be null.
msgs::Image renderTopDownMap(const Scene& scene, const msgs::Pose2D* robot,
                             const std::vector<Vec2>& robot_footprint, double resolution = 0.05);

}  // namespace ob::sim
