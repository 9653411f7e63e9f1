#pragma once

#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/point_cloud.hpp"

namespace ob::costmap {

//! `p` [m] given in the child frame of `transform`, expressed in its parent frame.
msgs::Point transformPoint(const msgs::TransformStamped& transform, const msgs::Point& p);

//! A laser scan as points in the global frame — laser_geometry::LaserProjection's
//! transformLaserScanToPointCloud for a laser that does not move during the scan (one transform
//! for every beam), as Nav2's ObstacleLayer calls it:
//!  - beam i at angle_min + i·angle_increment becomes (r cos a, r sin a, 0) in the laser frame,
//!    transformed by `laser_in_global`;
//!  - a beam is kept when range_min <= r < range_max; NaN and ±inf fail that test and are dropped;
//!  - with `inf_is_valid` (the source parameter), +inf first becomes range_max − 0.1 mm, so it
//!    clears along the whole beam (it still lies beyond any sensible obstacle range).
std::vector<msgs::Point32> projectLaserScan(const msgs::LaserScan& scan,
                                            const msgs::TransformStamped& laser_in_global, bool inf_is_valid);

}  // namespace ob::costmap
