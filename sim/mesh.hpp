#pragma once
// Triangle meshes in the world frame: the one geometry both the Bullet collision world and the
// GL renderer are built from (so what the camera sees is what a ray hits), plus the builders for
// the orchard's shapes.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "common/random.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! Indexed triangles, world frame [m]. Normals are per vertex (unit length), colours sRGB.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::array<std::uint8_t, 3>> colours;
  std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
  bool empty() const { return indices.empty(); }
  std::uint32_t addVertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                          const std::array<std::uint8_t, 3>& c);
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void append(const Mesh& other);
  //! Axis-aligned bounds of the vertices; empty meshes give min > max.
  void bounds(Eigen::Vector3f& min, Eigen::Vector3f& max) const;
};

//! A colour drawn uniformly per channel in `range`.
std::array<std::uint8_t, 3> drawColour(const ColourRange& range, Rng& rng);
//! `c` scaled by `k` (clamped to 0..255).
std::array<std::uint8_t, 3> scaleColour(const std::array<std::uint8_t, 3>& c, double k);

//! A closed cylinder of `radius` [m] from `base` along the unit vector `axis` for `length` [m],
//! `segments` facets around. Side vertices get colours from `colour` with ±8 % jitter.
Mesh makeCylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius, double length,
                  int segments, const ColourRange& colour, Rng& rng);

//! An ellipsoid of semi-axes `radii` [m] (axis-aligned after a rotation by `yaw` about z),
//! `rings` latitude bands (even, so the equator is a ring) by `segments` longitudes. With
//! `lumpiness` > 0 each vertex's radius is scaled by (1 + lumpiness·noise), noise in [-1, 1]
//! smooth over the surface (rocks).
Mesh makeEllipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii, double yaw, int rings,
                   int segments, double lumpiness, const ColourRange& colour, Rng& rng);

//! A box of full extents `size` [m], base centre at `base` (its bottom face on z = base.z),
//! rotated by `yaw` about z. Flat-shaded (4 vertices per face).
Mesh makeBox(const Eigen::Vector3d& base, const Eigen::Vector3d& size, double yaw, const ColourRange& colour,
             Rng& rng);

//! One grass or weed blade: a tapered ribbon of kBladeSegments segments rising
//! from `base` to `height` [m] above it, its face turned by `yaw`, its tip displaced
//! horizontally by `bend` [m] (quadratic bend when kBladeSegments > 1), `width` [m] at the base. Colour
//! darkens toward the base (self-shadowing inside a sward).
void appendBlade(Mesh& mesh, const Eigen::Vector3d& base, double yaw, double height, double width,
                 double bend, const std::array<std::uint8_t, 3>& colour);
//! One segment: a blade is a single tapered triangle from its base to its (leaning) tip. The
//! triangle count is what bounds llvmpipe's frame rate: at 640 × 400 with 10 000 blades, two
//! segments (3 triangles, a visible bend) cost 13 ms a frame on one core, one segment 9.4 ms.
inline constexpr int kBladeSegments = 1;
inline constexpr int kBladeVertices = 2 * kBladeSegments + 1;
inline constexpr int kBladeTriangles = 2 * kBladeSegments - 1;

//! Facets of the meshes Scene::build makes for each kind of object (segments around, rings of
//! latitude), named so that the world's size can be estimated before it is built (world_budget).
inline constexpr int kTrunkSegments = 24;
inline constexpr int kFoliageRings = 10, kFoliageSegments = 20;  // canopies and bush foliage
inline constexpr int kBushStemSegments = 12;
inline constexpr int kRockRings = 10, kRockSegments = 18;
inline constexpr int kPostSegments = 16;
inline constexpr int kBranchSegments = 12;
//! Side of the planar ground's tiles [m].
inline constexpr double kGroundTile = 4.0;

}  // namespace ob::sim
