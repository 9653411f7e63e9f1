#pragma once
// What the runner and the metrics may know about the world that no sensor tells the robot:
// objects with their footprints, a rasterisation of the SOLID ones onto any grid (false clears,
// the A* optimum on the true map), the clearance of a footprint to SOLID, the world's bounds.

#include <cstdint>
#include <limits>
#include <vector>

#include "msgs/geometry.hpp"
#include "sim/polygon.hpp"
#include "sim/scene.hpp"

namespace ob::sim {

//! SOLID objects on a grid. Geometry as ob::costmap::Costmap2D: cell (i, j) covers
//! [origin_x + i·res, origin_x + (i+1)·res) × [origin_y + j·res, ...), row-major, index j·size_x + i.
struct SolidRaster {
  double origin_x = 0.0, origin_y = 0.0;  // [m] world frame, outer corner of cell (0, 0)
  double resolution = 0.05;               // [m/cell]
  unsigned size_x = 0, size_y = 0;        // [cells]
  std::vector<std::uint32_t> cells;       // object id (lowest id where several overlap), 0 = free

  std::uint32_t at(unsigned i, unsigned j) const { return cells[static_cast<std::size_t>(j) * size_x + i]; }
};

class GroundTruth {
 public:
  explicit GroundTruth(const Scene& scene);

  //! Every object, ground included, in id order (objects()[k].id == k + 1).
  const std::vector<ObjectInfo>& objects() const { return objects_; }
  const ObjectInfo* object(std::uint32_t id) const;

  struct Bounds {
    Vec2 min, max;                // [m] the ground rectangle, world frame
    double z_min = 0, z_max = 0;  // [m] lowest ground point, highest object top
  };
  const Bounds& bounds() const { return bounds_; }

  //! SOLID objects rasterised onto a grid: a cell holds an object when the object's footprint
  //! overlaps any part of the cell (conservative: a 5 cm post still fills a 10 cm cell).
  //! `include_hidden` = false leaves out objects flagged `hidden` (lower than the patch they stand
  //! in; ObjectInfo::hidden), whether or not the camera would see parts of them.
  SolidRaster rasterizeSolids(double origin_x, double origin_y, unsigned size_x, unsigned size_y,
                              double resolution, bool include_hidden = true) const;

  //! Distance [m] from `footprint` (a convex polygon in base_link, e.g. Robot::footprint()) placed
  //! at `pose` to the nearest SOLID footprint; 0 when they overlap, +inf when there is no SOLID
  //! object. `nearest` (optional) receives that object's id.
  double minClearance(const msgs::Pose2D& pose, const std::vector<Vec2>& footprint,
                      std::uint32_t* nearest = nullptr) const;

 private:
  std::vector<ObjectInfo> objects_;
  std::vector<std::size_t> solid_;  // indices into objects_
  std::vector<Vec2> centre_;        // per object: footprint centroid-ish (bounding circle centre)
  std::vector<double> radius_;      // per object: bounding circle radius [m]
  Bounds bounds_;
};

}  // namespace ob::sim
