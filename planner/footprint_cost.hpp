#pragma once

#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/footprint.hpp"

namespace ob::planner {

//! Cost of a footprint placed on the costmap, as nav2_costmap_2d::FootprintCollisionChecker:
//! the largest cost under the polygon's outline (its edges rasterised with Bresenham), LETHAL
//! when a vertex lies off the map. `oriented` is the footprint already placed in the costmap's
//! frame [m] (transformFootprint).
double footprintCost(const costmap::Costmap2D& costmap, const costmap::Footprint& oriented);

//! footprintCost of `footprint` (robot frame [m]) at pose (x, y, theta) in the costmap's frame.
double footprintCostAtPose(const costmap::Costmap2D& costmap, double x, double y, double theta,
                           const costmap::Footprint& footprint);

}  // namespace ob::planner
