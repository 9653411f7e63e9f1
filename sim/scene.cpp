#include "sim/scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/world_budget.hpp"

namespace ob::sim {

const char* toString(ObjectKind k) {
  switch (k) {
    case ObjectKind::kGround:
      return "ground";
    case ObjectKind::kTrunk:
      return "trunk";
    case ObjectKind::kCanopy:
      return "canopy";
    case ObjectKind::kGrass:
      return "grass";
    case ObjectKind::kWeeds:
      return "weeds";
    case ObjectKind::kBushFoliage:
      return "bush_foliage";
    case ObjectKind::kBushStem:
      return "bush_stem";
    case ObjectKind::kRock:
      return "rock";
    case ObjectKind::kPost:
      return "post";
    case ObjectKind::kCrate:
      return "crate";
    case ObjectKind::kBranch:
      return "branch";
  }
  return "?";
}

msgs::Label labelOf(ObjectKind k) {
  switch (k) {
    case ObjectKind::kGround:
      return msgs::Label::kGround;
    case ObjectKind::kTrunk:
      return msgs::Label::kTrunk;
    case ObjectKind::kCanopy:
      return msgs::Label::kCanopy;
    case ObjectKind::kGrass:
      return msgs::Label::kGrass;
    case ObjectKind::kWeeds:
      return msgs::Label::kWeeds;
    case ObjectKind::kBushFoliage:
    case ObjectKind::kBushStem:
      return msgs::Label::kBush;
    case ObjectKind::kRock:
      return msgs::Label::kRock;
    case ObjectKind::kPost:
    case ObjectKind::kCrate:
    case ObjectKind::kBranch:
      return msgs::Label::kObstacle;
  }
  return msgs::Label::kSky;
}

Group groupOf(ObjectKind k) {
  switch (k) {
    case ObjectKind::kGround:
      return kGroupGround;
    case ObjectKind::kCanopy:
    case ObjectKind::kGrass:
    case ObjectKind::kWeeds:
    case ObjectKind::kBushFoliage:
      return kGroupVegetation;
    default:
      return kGroupSolid;
  }
}

double bladeHeightMin(double mean, double std) { return std::max(0.1 * mean, mean - 2.5 * std); }

namespace {

//! A truncated normal draw (redrawn below `lo`).
double drawTruncated(Rng& rng, double mean, double std, double lo) {
  if (std <= 0) return std::max(mean, lo);
  std::normal_distribution<double> n(mean, std);
  for (int i = 0; i < 64; ++i) {
    const double v = n(rng);
    if (v >= lo) return v;
  }
  return lo;
}

//! A uniform point inside a polygon (rejection from its bounding box).
Vec2 drawInPolygon(const std::vector<Vec2>& polygon, Vec2 lo, Vec2 hi, Rng& rng) {
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
  for (;;) {
    const Vec2 p{ux(rng), uy(rng)};
    if (pointInPolygon(polygon, p)) return p;
  }
}

void polygonBounds(const std::vector<Vec2>& polygon, Vec2& lo, Vec2& hi) {
  lo = hi = polygon.front();
  for (const Vec2& p : polygon) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
}

//! A rough ground's mesh: its grid, each cell split as Ground::height() interpolates it (Bullet's
//! height-field split, diagonal from node (i+1, j) to node (i, j+1)), counter-clockwise from
//! above. Bullet and the renderer both take this mesh.
Mesh roughGroundMesh(const Ground& g, const std::array<std::uint8_t, 3>& c) {
  Mesh m;
  const int nx = g.nodesX(), ny = g.nodesY();
  m.positions.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = g.min.x + i * g.cellX(), y = g.min.y + j * g.cellY();
      m.addVertex(Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y),
                                  static_cast<float>(g.nodeHeight(i, j))),
                  g.nodeNormal(i, j).cast<float>(), c);
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const auto a = static_cast<std::uint32_t>(j * nx + i);  // (i, j)
      const auto b = a + 1, d = a + static_cast<std::uint32_t>(nx), e = d + 1;
      m.addTriangle(a, b, d);
      m.addTriangle(b, e, d);
    }
  }
  return m;
}

//! The ground as a grid of tiles (planar, so the tiling only bounds the triangle size), or the
//! rough ground's height field.
Mesh groundMesh(const Ground& g, const ColourRange& colour) {
  std::array<std::uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<std::uint8_t>(std::lround((colour.min[i] + colour.max[i]) / 2));
  if (g.rough()) return roughGroundMesh(g, c);
  Mesh m;
  const double tile = kGroundTile;  // [m]
  const int nx = std::max(1, static_cast<int>(std::ceil((g.max.x - g.min.x) / tile)));
  const int ny = std::max(1, static_cast<int>(std::ceil((g.max.y - g.min.y) / tile)));
  const Eigen::Vector3f n = g.planeNormal().cast<float>();
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = g.min.x + (g.max.x - g.min.x) * i / nx;
      const double y = g.min.y + (g.max.y - g.min.y) * j / ny;
      m.addVertex(
          Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(g.height(x, y))),
          n, c);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (nx + 1) + i);
      const auto b = a + 1, d = a + static_cast<std::uint32_t>(nx + 1), e = d + 1;
      m.addTriangle(a, b, e);
      m.addTriangle(a, e, d);
    }
  }
  return m;
}

//! Convex outline of the part of `mesh` above the ground.
std::vector<Vec2> aboveGroundHull(const Mesh& mesh, const Ground& g) {
  std::vector<Vec2> pts;
  for (const auto& p : mesh.positions) {
    if (p.z() >= g.height(p.x(), p.y()) - 1e-3) pts.push_back({p.x(), p.y()});
  }
  if (pts.size() < 3) {
    for (const auto& p : mesh.positions) pts.push_back({p.x(), p.y()});
  }
  return convexHull(std::move(pts));
}

}  // namespace

Scene Scene::build(const WorldConfig& config, std::uint64_t seed) {
  Scene s;
  s.config_ = config;
  s.seed_ = seed;
  const GroundConfig& gc = config.ground;
  s.ground_ = Ground::build(gc, seed);

  SceneObject& ground = s.add(
      ObjectKind::kGround, groundMesh(s.ground_, gc.colour),
      Eigen::Vector3d((s.ground_.min.x + s.ground_.max.x) / 2, (s.ground_.min.y + s.ground_.max.y) / 2, 0.0),
      0.0);
  ground.info.footprint = {
      s.ground_.min, {s.ground_.max.x, s.ground_.min.y}, s.ground_.max, {s.ground_.min.x, s.ground_.max.y}};
  ground.info.height = 0.0;

  Rng rows_rng = makeRng(seed, "world.rows");
  s.addTrees(rows_rng);
  for (std::size_t i = 0; i < config.patches.size(); ++i) {
    Rng rng = makeRng(seed, "world.patch." + std::to_string(i));
    s.addPatch(i, config.patches[i], rng);
  }
  for (std::size_t i = 0; i < config.obstacles.size(); ++i) {
    const ObstacleConfig& o = config.obstacles[i];
    Rng rng = makeRng(seed, "world.obstacle." + std::to_string(i));
    if (o.count == 0) {
      s.addObstacle(o, o.position, o.yaw, 1.0, rng);
      continue;
    }
    std::uniform_real_distribution<double> ux(o.region_min.x, o.region_max.x),
        uy(o.region_min.y, o.region_max.y), uyaw(-M_PI, M_PI);
    std::normal_distribution<double> scale(1.0, o.size_jitter);
    for (int k = 0; k < o.count; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      const double yaw = uyaw(rng);
      const double sc = o.size_jitter > 0 ? std::clamp(scale(rng), 0.3, 2.0) : 1.0;
      s.addObstacle(o, p, yaw, sc, rng);
    }
  }
  s.markHidden();
  return s;
}

const SceneObject* Scene::object(std::uint32_t id) const {
  if (id == 0 || id > objects_.size()) return nullptr;
  return &objects_[id - 1];
}

double Scene::slopeUnder(double x, double y, double radius) const {
  if (!ground_.rough()) return std::abs(ground_.slope_x) + std::abs(ground_.slope_y);
  // Samples no further apart than a grid cell, so every facet under the object is seen.
  const double r = std::max(radius, 1e-3);
  const int n = std::clamp(
      static_cast<int>(std::ceil(2 * M_PI * r / std::min(ground_.cellX(), ground_.cellY()))), 8, 64);
  const double z0 = ground_.height(x, y);
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    for (double f : {0.5, 1.0}) {
      const double d = std::abs(ground_.height(x + f * r * std::cos(a), y + f * r * std::sin(a)) - z0);
      worst = std::max(worst, d / (f * r));
    }
  }
  return worst;
}

SceneObject& Scene::add(ObjectKind kind, Mesh mesh, const Eigen::Vector3d& base, double yaw) {
  SceneObject o;
  o.info.id = static_cast<std::uint32_t>(objects_.size() + 1);
  o.info.kind = kind;
  o.info.group = groupOf(kind);
  o.info.label = labelOf(kind);
  o.info.pose.position = {base.x(), base.y(), ground_.height(base.x(), base.y())};
  o.info.pose.orientation = msgs::Quaternion::fromYaw(yaw);
  Eigen::Vector3f lo, hi;
  mesh.bounds(lo, hi);
  o.info.height = mesh.empty() ? 0.0 : hi.z() - o.info.pose.position.z;
  o.info.bottom = mesh.empty() ? 0.0 : lo.z() - o.info.pose.position.z;
  if (o.info.group == kGroupSolid) o.info.footprint = aboveGroundHull(mesh, ground_);
  o.mesh = std::move(mesh);
  objects_.push_back(std::move(o));
  return objects_.back();
}

void Scene::addTrees(Rng& rng) {
  const RowsConfig& r = config_.rows;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, r.jitter > 0 ? r.jitter : 1.0);
  const double ch = std::cos(r.heading), sh = std::sin(r.heading);
  for (int row = 0; row < r.count; ++row) {
    for (int t = 0; t < r.trees_per_row; ++t) {
      // Every draw happens for every slot, so one missing tree does not shift the others.
      const double jx = r.jitter > 0 ? jitter(rng) : 0.0, jy = r.jitter > 0 ? jitter(rng) : 0.0;
      const bool missing = u01(rng) < r.missing;
      const double k_trunk = 0.9 + 0.2 * u01(rng), k_canopy = 0.85 + 0.3 * u01(rng),
                   k_height = 0.9 + 0.2 * u01(rng);
      Rng mesh_rng(rng());
      if (missing) continue;
      const double ax = t * r.tree_spacing, ay = row * r.row_spacing;
      const double x = r.origin.x + ch * ax - sh * ay + jx, y = r.origin.y + sh * ax + ch * ay + jy;
      if (!ground_.contains(x, y)) continue;
      const double gz = ground_.height(x, y);
      const double trunk_r = r.trunk_radius * k_trunk;
      const double canopy_h = r.canopy_height * k_height, canopy_r = r.canopy_radius * k_canopy;
      // The trunk starts below the ground (no gap on a slope) and ends inside the canopy.
      const double sink = 0.05 + trunk_r * slopeUnder(x, y, trunk_r);
      Mesh trunk =
          makeCylinder(Eigen::Vector3d(x, y, gz - sink), Eigen::Vector3d::UnitZ(), trunk_r,
                       sink + r.trunk_height + 0.4 * canopy_h, kTrunkSegments, r.trunk_colour, mesh_rng);
      add(ObjectKind::kTrunk, std::move(trunk), Eigen::Vector3d(x, y, gz), 0.0);
      addFoliage(ObjectKind::kCanopy, Eigen::Vector3d(x, y, gz + r.trunk_height + canopy_h / 2),
                 Eigen::Vector3d(canopy_r, canopy_r, canopy_h / 2), r.canopy_extinction, r.canopy_colour,
                 mesh_rng);
    }
  }
}

SceneObject& Scene::addFoliage(ObjectKind kind, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                               double extinction, const ColourRange& colour, Rng& rng) {
  const double gz = ground_.height(centre.x(), centre.y());
  // Axis-aligned, as the LiDAR model's ellipsoid.
  SceneObject& o =
      add(kind, makeEllipsoid(centre, radii, 0.0, kFoliageRings, kFoliageSegments, 0.0, colour, rng),
          Eigen::Vector3d(centre.x(), centre.y(), gz), 0.0);
  std::vector<Vec2> outline;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    outline.push_back({centre.x() + radii.x() * std::cos(a), centre.y() + radii.y() * std::sin(a)});
  }
  o.info.footprint = convexHull(outline);
  VegetationVolume v;
  v.object_id = o.info.id;
  v.shape = VegetationVolume::Shape::kEllipsoid;
  v.centre = centre;
  v.radii = radii;
  v.extinction = extinction;
  v.bbox_min = {centre.x() - radii.x(), centre.y() - radii.y()};
  v.bbox_max = {centre.x() + radii.x(), centre.y() + radii.y()};
  vegetation_.push_back(v);
  return o;
}

void Scene::addPatch(std::size_t index, const PatchConfig& p, Rng& rng) {
  Vec2 lo, hi;
  polygonBounds(p.polygon, lo, hi);
  const double area = polygonArea(p.polygon);
  const auto count = static_cast<std::size_t>(std::llround(p.density * area));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double h_min = bladeHeightMin(p.height_mean, p.height_std);

  if (p.kind == PatchKind::kBush) {
    for (std::size_t i = 0; i < count; ++i) {
      const Vec2 c = drawInPolygon(p.polygon, lo, hi, rng);
      const double h = drawTruncated(rng, p.height_mean, p.height_std, h_min);
      const double rx = p.bush_radius * (0.8 + 0.4 * u01(rng)), ry = p.bush_radius * (0.8 + 0.4 * u01(rng));
      Rng mesh_rng(rng());
      const double gz = ground_.height(c.x, c.y);
      // Woody core (SOLID) inside the foliage (VEGETATION), which starts a little above the ground.
      Mesh stem = makeCylinder(Eigen::Vector3d(c.x, c.y, gz - 0.05), Eigen::Vector3d::UnitZ(), p.stem_radius,
                               0.05 + 0.7 * h, kBushStemSegments, {{70, 55, 40}, {100, 80, 55}}, mesh_rng);
      add(ObjectKind::kBushStem, std::move(stem), Eigen::Vector3d(c.x, c.y, gz), 0.0);
      SceneObject& foliage =
          addFoliage(ObjectKind::kBushFoliage, Eigen::Vector3d(c.x, c.y, gz + 0.55 * h),
                     Eigen::Vector3d(rx, ry, 0.45 * h), p.bush_extinction, p.colour, mesh_rng);
      foliage.info.slowdown = p.slowdown;
    }
    return;
  }

  if (blade_count_ + count > kMaxBlades) {
    throw UserError((p.file.empty() ? config_.file : p.file) + ":" + std::to_string(p.line) +
                    ": world.patches[" + std::to_string(index) + "]: expected at most " +
                    std::to_string(kMaxBlades) + " blades in the world, got " +
                    std::to_string(blade_count_ + count) + " (lower density or area)");
  }
  Mesh mesh;
  mesh.positions.reserve(count * kBladeVertices);
  mesh.normals.reserve(count * kBladeVertices);
  mesh.colours.reserve(count * kBladeVertices);
  mesh.indices.reserve(count * kBladeTriangles * 3);
  constexpr double kRootDepth = 0.02;  // [m] blades start below the ground: no gap on a slope
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 c = drawInPolygon(p.polygon, lo, hi, rng);
    const double h = drawTruncated(rng, p.height_mean, p.height_std, h_min);
    const double yaw = 2 * M_PI * u01(rng);
    const double bend = p.lean * h * (2.0 * u01(rng) - 1.0);
    const double width = p.blade_width * (0.7 + 0.6 * u01(rng));
    const auto colour = drawColour(p.colour, rng);
    const double gz = ground_.height(c.x, c.y);
    appendBlade(mesh, Eigen::Vector3d(c.x, c.y, gz - kRootDepth), yaw, h + kRootDepth, width, bend, colour);
  }
  blade_count_ += count;
  const Vec2 centre{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
  SceneObject& obj = add(p.kind == PatchKind::kGrass ? ObjectKind::kGrass : ObjectKind::kWeeds,
                         std::move(mesh), Eigen::Vector3d(centre.x, centre.y, 0.0), 0.0);
  obj.info.footprint = p.polygon;
  obj.info.height = p.height_mean;
  obj.info.slowdown = p.slowdown;
  VegetationVolume v;
  v.object_id = obj.info.id;
  v.shape = VegetationVolume::Shape::kPrism;
  v.polygon = p.polygon;
  v.bbox_min = lo;
  v.bbox_max = hi;
  v.height_mean = p.height_mean;
  v.height_std = p.height_std;
  v.height_min = h_min;
  v.stem_density = p.density;
  v.stem_width = p.blade_width;
  v.k = p.extinction_k;
  vegetation_.push_back(v);
}

void Scene::addObstacle(const ObstacleConfig& o, Vec2 pos, double yaw, double scale, Rng& rng) {
  const double gz = ground_.height(pos.x, pos.y);
  Rng mesh_rng(rng());
  Mesh mesh;
  ObjectKind kind = ObjectKind::kRock;
  switch (o.kind) {
    case ObstacleKind::kRock: {
      // Half buried: the ellipsoid's equator lies on the ground, `size[2]` above it.
      const Eigen::Vector3d radii(o.size[0] / 2 * scale, o.size[1] / 2 * scale, o.size[2] * scale);
      mesh = makeEllipsoid(Eigen::Vector3d(pos.x, pos.y, gz), radii, yaw, kRockRings, kRockSegments, 0.15,
                           o.colour, mesh_rng);
      kind = ObjectKind::kRock;
      break;
    }
    case ObstacleKind::kPost: {
      const double sink = 0.05 + o.radius * scale * slopeUnder(pos.x, pos.y, o.radius * scale);
      mesh = makeCylinder(Eigen::Vector3d(pos.x, pos.y, gz - sink), Eigen::Vector3d::UnitZ(),
                          o.radius * scale, o.length * scale + sink, kPostSegments, o.colour, mesh_rng);
      kind = ObjectKind::kPost;
      break;
    }
    case ObstacleKind::kCrate: {
      const Eigen::Vector3d size(o.size[0] * scale, o.size[1] * scale, o.size[2] * scale);
      // A rough ground can fall by slopeUnder·r toward a corner at r = half·√2.
      const double half = 0.5 * std::max(size.x(), size.y()), corner = half * std::sqrt(2.0);
      const double sink =
          ground_.rough() ? corner * slopeUnder(pos.x, pos.y, corner) : half * slopeUnder(pos.x, pos.y, half);
      mesh = makeBox(Eigen::Vector3d(pos.x, pos.y, gz - sink), size + Eigen::Vector3d(0, 0, sink), yaw,
                     o.colour, mesh_rng);
      kind = ObjectKind::kCrate;
      break;
    }
    case ObstacleKind::kBranch: {
      const double len = o.length * scale, rad = o.radius * scale;
      const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0.0);
      const double sink = 0.5 * len * slopeUnder(pos.x, pos.y, 0.5 * len);
      const Eigen::Vector3d base = Eigen::Vector3d(pos.x, pos.y, gz + 0.8 * rad - sink) - axis * (len / 2);
      mesh = makeCylinder(base, axis, rad, len, kBranchSegments, o.colour, mesh_rng);
      kind = ObjectKind::kBranch;
      break;
    }
  }
  add(kind, std::move(mesh), Eigen::Vector3d(pos.x, pos.y, gz), yaw);
}

void Scene::markHidden() {
  for (SceneObject& o : objects_) {
    if (o.info.group != kGroupSolid || o.info.kind == ObjectKind::kTrunk ||
        o.info.kind == ObjectKind::kBushStem)
      continue;
    const Vec2 p{o.info.pose.position.x, o.info.pose.position.y};
    for (const PatchConfig& patch : config_.patches) {
      if (patch.height_mean > o.info.height && pointInPolygon(patch.polygon, p)) {
        o.info.hidden = true;
        break;
      }
    }
  }
}

}  // namespace ob::sim
