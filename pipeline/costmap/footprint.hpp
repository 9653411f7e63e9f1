#pragma once

#include <string>
#include <vector>

#include "pipeline/costmap/costmap_2d.hpp"

namespace ob::costmap {

//! A robot footprint: a polygon in the robot's base frame [m], vertices in order
//! (nav2_costmap_2d/footprint.hpp).
using Footprint = std::vector<WorldPoint>;

//! Parses Nav2's footprint string "[[x0, y0], [x1, y1], ...]" (at least 3 points).
//! Returns false and leaves `footprint` untouched on a malformed string.
bool makeFootprintFromString(const std::string& text, Footprint& footprint);
//! A 16-gon approximating a circle of `radius` [m], as Nav2 does for robot_radius.
Footprint makeFootprintFromRadius(double radius);
//! Grows the footprint outward by `padding` [m] on every side (footprint_padding), per vertex
//! along the sign of each coordinate, as nav2_costmap_2d::padFootprint.
void padFootprint(Footprint& footprint, double padding);
//! Inscribed radius (shortest distance from the origin to an edge) and circumscribed radius
//! (largest vertex distance) [m].
void calculateMinAndMaxDistances(const Footprint& footprint, double& min_dist, double& max_dist);
//! The footprint placed at pose (x, y, theta) in the global frame.
Footprint transformFootprint(double x, double y, double theta, const Footprint& footprint);
//! Formats a footprint as Nav2's string form.
std::string footprintToString(const Footprint& footprint);

}  // namespace ob::costmap
