#pragma once
// The scene description: every object of the orchard, drawn once from the world config and the
// seed, with its world-frame triangle mesh. The collision world, the renderer, the LiDAR's
// vegetation model and the ground truth are all built from this one description, so they cannot
// disagree about where anything is.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/labels.hpp"
#include "sim/ground.hpp"
#include "sim/mesh.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! What an object is. Its label (camera class) and collision group follow from the kind.
enum class ObjectKind : std::uint8_t {
  kGround,
  kTrunk,
  kCanopy,
  kGrass,        // one object per patch: all its blades
  kWeeds,        // likewise
  kBushFoliage,  // one per bush plant
  kBushStem,     // the woody core of a bush plant
  kRock,
  kPost,
  kCrate,
  kBranch,
};
const char* toString(ObjectKind k);

//! Collision groups, as bit masks (Bullet's collision filter groups use the same bits).
enum Group : int {
  kGroupGround = 1 << 0,
  kGroupSolid = 1 << 1,       // trunks, rocks, posts, crates, branches, bush stems: a collision
  kGroupVegetation = 1 << 2,  // grass, weeds, bush foliage, canopies: passable
  kGroupRobot = 1 << 3,
};

msgs::Label labelOf(ObjectKind k);
Group groupOf(ObjectKind k);

//! Ground-truth facts of one object (what the runner and the metrics may know).
struct ObjectInfo {
  std::uint32_t id = 0;  // 1-based, unique in the scene; 0 means "no object" (sky)
  ObjectKind kind = ObjectKind::kGround;
  Group group = kGroupGround;
  msgs::Label label = msgs::Label::kGround;
  msgs::Pose pose;      // base centre on the ground and heading, world (map) frame
  double height = 0.0;  // [m] top of the object above the ground at its pose
  double bottom = 0.0;  // [m] its lowest point above the ground there (< 0: buried)
  // [m] outline on the ground plane, counter-clockwise: the convex hull of a SOLID object's
  // above-ground part, a patch's polygon, a foliage ellipse.
  std::vector<Vec2> footprint;
  // A SOLID object (not a trunk or bush stem) lower than the mean height of a patch its centre
  // lies in: mostly covered by the vegetation, though the camera may see parts of it between the
  // blades. A height rule (Scene::markHidden), not a visibility test.
  bool hidden = false;
  double slowdown = 1.0;  // [-] robot speed factor while touching it (VEGETATION)
};

//! A volume the LiDAR's stochastic vegetation model sees (perception.md, stem-density model).
struct VegetationVolume {
  enum class Shape { kPrism, kEllipsoid };
  std::uint32_t object_id = 0;
  Shape shape = Shape::kPrism;
  // kPrism: stems standing on the ground inside `polygon`; heights ~ N(mean, std) truncated at
  // `height_min`; extinction k·n·(d + w) per metre where a stem is taller than the beam.
  std::vector<Vec2> polygon;
  Vec2 bbox_min, bbox_max;                                       // [m] of the polygon (or of the ellipsoid)
  double height_mean = 0.0, height_std = 0.0, height_min = 0.0;  // [m]
  double stem_density = 0.0;                                     // n [1/m²]
  double stem_width = 0.0;                                       // d [m]
  double k = 1.0;                                                // [-]
  // kEllipsoid: foliage with a constant extinction coefficient.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();  // [m] axis-aligned semi-axes
  double extinction = 0.0;                          // [1/m]
};

struct SceneObject {
  ObjectInfo info;
  Mesh mesh;  // world frame
};

//! The drawn world. Build once; read by everything else.
class Scene {
 public:
  //! Draws the ground, trees, patches and obstacles from `config` with the random streams of
  //! `seed` ("world.ground.roughness", "world.rows", "world.patch.<i>", "world.obstacle.<i>": a
  //! change to one patch leaves the others' draws alone).
  static Scene build(const WorldConfig& config, std::uint64_t seed);

  const WorldConfig& config() const { return config_; }
  std::uint64_t seed() const { return seed_; }
  const Ground& ground() const { return ground_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  //! The object with `id`, or nullptr.
  const SceneObject* object(std::uint32_t id) const;
  const std::vector<VegetationVolume>& vegetation() const { return vegetation_; }
  //! Number of grass and weed blades in all patches.
  std::size_t bladeCount() const { return blade_count_; }

 private:
  SceneObject& add(ObjectKind kind, Mesh mesh, const Eigen::Vector3d& base, double yaw);
  //! [m/m] how much the ground rises or falls within `radius` of (x, y): the plane's
  //! |slope_x| + |slope_y|, or on a rough ground the largest |Δz|/radius over a ring of samples
  //! (an object sinks by radius · this, so no gap shows under it).
  double slopeUnder(double x, double y, double radius) const;
  //! A foliage ellipsoid (canopy or bush): its mesh, outline and LiDAR volume.
  SceneObject& addFoliage(ObjectKind kind, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                          double extinction, const ColourRange& colour, Rng& rng);
  void addTrees(Rng& rng);
  void addPatch(std::size_t index, const PatchConfig& patch, Rng& rng);
  void addObstacle(const ObstacleConfig& o, Vec2 position, double yaw, double scale, Rng& rng);
  void markHidden();

  WorldConfig config_;
  std::uint64_t seed_ = 0;
  Ground ground_;
  std::vector<SceneObject> objects_;
  std::vector<VegetationVolume> vegetation_;
  std::size_t blade_count_ = 0;
};

//! Lower truncation bound of a patch's blade heights: heights are drawn from N(mean, std) and
//! redrawn below this, and the LiDAR model uses the same truncated distribution.
double bladeHeightMin(double mean, double std);

}  // namespace ob::sim
