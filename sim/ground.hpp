#pragma once
// The ground surface z(x, y) of the world frame: the plane z = slope_x·x + slope_y·y, plus, when
// `world.ground.roughness.std` > 0, a seeded Gaussian random height field on a regular grid over
// the ground rectangle. Everything that asks for the ground (objects' bases, blades, the robot's
// 3-D pose, the ground truth's bounds) asks this one type; the scene turns the same grid into the
// ground's mesh, which Bullet (a btBvhTriangleMeshShape, like every object) and the renderer
// share, so a height here, a ray cast and a depth pixel agree.
//
// Between grid nodes the height is linear on each of a cell's two triangles, split as Bullet's
// btHeightfieldTerrainShape splits a cell by default (the diagonal from node (i+1, j) to node
// (i, j+1)), not bilinear: bilinear would leave the objects' bases and the robot's wheels up to a
// few millimetres off the collision surface. Bullet gets the grid as a BVH mesh rather than as a
// btHeightfieldTerrainShape: Bullet 3.24's height-field ray test walks every cell along the
// whole ray (no stop at the first hit), 10× slower per LiDAR scan (results/BENCHMARKS.md).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/polygon.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

class Ground {
 public:
  //! The ground of `config`; the height field (if any) is drawn from the stream
  //! "world.ground.roughness" of `seed`. `config` is assumed valid (parseWorldConfig checks it).
  static Ground build(const GroundConfig& config, std::uint64_t seed);

  Vec2 min, max;                        // [m] the ground rectangle, world frame
  double slope_x = 0.0, slope_y = 0.0;  // [m/m] of the plane part

  //! Surface height [m] at (x, y), world frame. Outside the rectangle the grid is clamped to its
  //! border and the plane continues.
  double height(double x, double y) const;
  //! Upward unit normal of the surface at (x, y): the facet's normal (the plane's when flat).
  Eigen::Vector3d normal(double x, double y) const;
  //! The plane part alone: z = slope_x·x + slope_y·y and its normal.
  double planeHeight(double x, double y) const { return slope_x * x + slope_y * y; }
  Eigen::Vector3d planeNormal() const { return Eigen::Vector3d(-slope_x, -slope_y, 1.0).normalized(); }
  bool contains(double x, double y) const { return x >= min.x && x <= max.x && y >= min.y && y <= max.y; }

  //! True when there is a height field (roughness std > 0); false: exactly the plane.
  bool rough() const { return !field_.empty(); }
  //! Grid nodes along x and y (cells + 1); node (i, j) is at (min.x + i·cellX(), min.y + j·cellY()).
  int nodesX() const { return nodes_x_; }
  int nodesY() const { return nodes_y_; }
  double cellX() const { return cell_x_; }  // [m]
  double cellY() const { return cell_y_; }  // [m]
  //! The random part [m] at node (i, j) (row-major, x fastest); 0 when flat.
  double field(int i, int j) const { return field_[static_cast<std::size_t>(j) * nodes_x_ + i]; }
  //! Total height [m] at node (i, j): plane + field.
  double nodeHeight(int i, int j) const;
  //! Smooth vertex normal at node (i, j) (central differences), for shading only.
  Eigen::Vector3d nodeNormal(int i, int j) const;
  //! Lowest and highest surface height [m] over the rectangle (the grid's nodes and the corners).
  double minHeight() const { return min_height_; }
  double maxHeight() const { return max_height_; }

 private:
  //! Cell and local coordinates in [0, 1] of (x, y), clamped to the grid.
  void locate(double x, double y, int& i, int& j, double& fx, double& fy) const;

  int nodes_x_ = 0, nodes_y_ = 0;
  double cell_x_ = 0.0, cell_y_ = 0.0;
  std::vector<double> field_;
  double min_height_ = 0.0, max_height_ = 0.0;
};

//! The grid cell [m] of `r`: its resolution, or when 0 (not set) 0.25 m clamped into
//! [ℓ/64, ℓ/4].
double roughnessResolution(const RoughnessConfig& r);

//! Grid geometry of a ground's roughness: cells per axis, each cell <= the resolution.
struct GroundGrid {
  int cells_x = 0, cells_y = 0;
  double cell_x = 0.0, cell_y = 0.0;  // [m] <= the requested resolution
};
GroundGrid groundGrid(const GroundConfig& config);

}  // namespace ob::sim
