#pragma once
// The Bullet side of the scene: one btCollisionWorld holding the objects' triangle meshes
// (btBvhTriangleMeshShape; a grass patch is one mesh of all its blades; a rough ground is the
// mesh of its grid, see sim/ground.hpp) in the collision groups of sim/scene.hpp. The simulator's
// world holds the ground and SOLID objects only (what its queries ask for); tests may add the
// vegetation meshes. Bullet stays inside collision_world.cpp; this header is Bullet-free.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sim/scene.hpp"

namespace ob::sim {

//! A ray from `origin` along the unit vector `direction`, up to `max_range` [m], world frame.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double max_range = 1.0;
};

//! The first surface a ray meets.
struct RayHit {
  bool hit = false;
  double distance = std::numeric_limits<double>::infinity();  // [m] along the ray
  std::uint32_t object_id = 0;                                // Scene object id, 0 when no hit
};

class CollisionWorld {
 public:
  //! Builds the world from the meshes of the scene's objects whose group is in `groups` (copied:
  //! the scene may go away afterwards). Objects of other groups are left out, and no query can
  //! then meet them.
  explicit CollisionWorld(const Scene& scene, int groups = kGroupGround | kGroupSolid | kGroupVegetation);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  //! First hit among objects whose group is in `group_mask` (Group bits).
  RayHit castRay(const Ray& ray, int group_mask) const;
  //! castRay() for a batch; `hits` is resized to rays.size(). One callback object is reused.
  void castRays(const std::vector<Ray>& rays, int group_mask, std::vector<RayHit>& hits) const;

  //! Ids of the objects in `group_mask` that an oriented box penetrates (sorted, unique).
  //! `pose` places the box centre; `half_extents` [m] along the box's own axes.
  std::vector<std::uint32_t> boxContacts(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
                                         int group_mask) const;

  std::size_t objectCount() const;
  std::size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ob::sim
