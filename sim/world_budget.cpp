#include "sim/world_budget.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/random.hpp"
#include "sim/ground.hpp"
#include "sim/mesh.hpp"
#include "sim/polygon.hpp"

namespace ob::sim {
namespace {

struct Part {
  std::uint64_t vertices = 0, triangles = 0;
};

//! Vertex and triangle counts of one mesh kind, from a mesh made once (so the counts follow
//! sim/mesh.cpp whatever it does); the values of the mesh do not matter.
Part cylinder(int segments) {
  Rng rng = makeRng(0, "world.budget.sample_mesh");  // the values do not matter, the counts do
  const Mesh m = makeCylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 1.0, segments, {}, rng);
  return {m.vertexCount(), m.triangleCount()};
}
Part ellipsoid(int rings, int segments) {
  Rng rng = makeRng(0, "world.budget.sample_mesh");  // the values do not matter, the counts do
  const Mesh m =
      makeEllipsoid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0, rings, segments, 0.0, {}, rng);
  return {m.vertexCount(), m.triangleCount()};
}
Part box() {
  Rng rng = makeRng(0, "world.budget.sample_mesh");  // the values do not matter, the counts do
  const Mesh m = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0, {}, rng);
  return {m.vertexCount(), m.triangleCount()};
}

//! Saturating: a config can ask for more than 2^64 of anything only by overflowing the estimate.
std::uint64_t mulSat(double count, std::uint64_t each) {
  const double v = count * static_cast<double>(each);
  return v >= 1.8e19 ? ~0ull : static_cast<std::uint64_t>(v);
}

struct Weighed {
  std::string key;  // under `world`
  int line = 0;     // 0: the key's line in the file
  WorldBudget budget;
};

void add(WorldBudget& b, double count, std::uint64_t objects_each, const Part& p) {
  b.objects += mulSat(count, objects_each);
  b.vertices += mulSat(count, p.vertices);
  b.triangles += mulSat(count, p.triangles);
}

std::vector<Weighed> weigh(const WorldConfig& w) {
  std::vector<Weighed> out;
  {
    Weighed g{"ground", 0, {}};
    double nx = 0, ny = 0;
    if (w.ground.roughness.std > 0) {
      const GroundGrid grid = groundGrid(w.ground);
      nx = grid.cells_x;
      ny = grid.cells_y;
    } else {
      nx = std::max(1.0, std::ceil(w.ground.size.x / kGroundTile));
      ny = std::max(1.0, std::ceil(w.ground.size.y / kGroundTile));
    }
    add(g.budget, 1, 1, {mulSat((nx + 1) * (ny + 1), 1), mulSat(2 * nx * ny, 1)});
    out.push_back(g);
  }
  {
    Weighed r{"rows", 0, {}};
    const double trees = static_cast<double>(w.rows.count) * w.rows.trees_per_row;
    const Part trunk = cylinder(kTrunkSegments), canopy = ellipsoid(kFoliageRings, kFoliageSegments);
    add(r.budget, trees, 2, {trunk.vertices + canopy.vertices, trunk.triangles + canopy.triangles});
    out.push_back(r);
  }
  for (std::size_t i = 0; i < w.patches.size(); ++i) {
    const PatchConfig& p = w.patches[i];
    Weighed pw{"patches[" + std::to_string(i) + "]", p.line, {}};
    const double count = std::llround(p.density * polygonArea(p.polygon));
    if (p.kind == PatchKind::kBush) {
      const Part stem = cylinder(kBushStemSegments), foliage = ellipsoid(kFoliageRings, kFoliageSegments);
      add(pw.budget, count, 2, {stem.vertices + foliage.vertices, stem.triangles + foliage.triangles});
    } else {
      add(pw.budget, count, 0, {kBladeVertices, kBladeTriangles});
      pw.budget.objects += 1;
    }
    out.push_back(pw);
  }
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const ObstacleConfig& o = w.obstacles[i];
    Weighed ow{"obstacles[" + std::to_string(i) + "]", o.line, {}};
    const Part mesh = o.kind == ObstacleKind::kRock    ? ellipsoid(kRockRings, kRockSegments)
                      : o.kind == ObstacleKind::kPost  ? cylinder(kPostSegments)
                      : o.kind == ObstacleKind::kCrate ? box()
                                                       : cylinder(kBranchSegments);
    add(ow.budget, o.count > 0 ? o.count : 1, 1, mesh);
    out.push_back(ow);
  }
  return out;
}

std::string gib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / (1ull << 30));
  return buf;
}

}  // namespace

std::uint64_t WorldBudget::bytes() const {
  // Per vertex a position and a normal (2 × 3 floats) and an RGB colour; per triangle 3 indices.
  constexpr double kVertexBytes = 2 * 3 * sizeof(float) + 3, kTriangleBytes = 3 * sizeof(std::uint32_t);
  constexpr double kCopies = 3, kObjectBytes = 2048;
  const double b = kCopies * (kVertexBytes * static_cast<double>(vertices) +
                              kTriangleBytes * static_cast<double>(triangles)) +
                   kObjectBytes * static_cast<double>(objects);
  return b >= 1.8e19 ? ~0ull : static_cast<std::uint64_t>(b);
}

WorldBudget estimateWorld(const WorldConfig& world) {
  WorldBudget total;
  for (const Weighed& w : weigh(world)) {
    total.objects += w.budget.objects;
    total.vertices += w.budget.vertices;
    total.triangles += w.budget.triangles;
  }
  return total;
}

void checkWorldBudget(const WorldConfig& world, const YamlParams& params) {
  std::uint64_t blades = 0;
  for (std::size_t i = 0; i < world.patches.size(); ++i) {
    const PatchConfig& p = world.patches[i];
    if (p.kind == PatchKind::kBush) continue;
    blades += static_cast<std::uint64_t>(std::llround(p.density * polygonArea(p.polygon)));
    if (blades > kMaxBlades) {
      const std::string key = params.keyPath("patches[" + std::to_string(i) + "]");
      throw UserError(params.fileOf(key) + ":" + std::to_string(p.line) + ": " + key + ": expected at most " +
                      std::to_string(kMaxBlades) + " blades in the world, got " + std::to_string(blades) +
                      " (lower density or area)");
    }
  }
  const std::vector<Weighed> parts = weigh(world);
  WorldBudget total;
  const Weighed* heaviest = &parts.front();
  for (const Weighed& w : parts) {
    total.objects += w.budget.objects;
    total.vertices += w.budget.vertices;
    total.triangles += w.budget.triangles;
    if (w.budget.bytes() > heaviest->budget.bytes()) heaviest = &w;
  }
  if (total.bytes() <= kMaxWorldBytes) return;
  const std::string key = params.keyPath(heaviest->key);
  const int line = heaviest->line > 0 ? heaviest->line : params.line(heaviest->key);
  throw UserError(params.fileOf(key) + ":" + std::to_string(line) + ": " + key +
                  ": expected a world of at most " + gib(kMaxWorldBytes) +
                  " (estimated before building it), got about " + gib(total.bytes()) + " (" +
                  std::to_string(total.objects) + " objects, " + std::to_string(total.triangles) +
                  " triangles; " + heaviest->key + " " + gib(heaviest->budget.bytes()) + ")");
}

}  // namespace ob::sim
