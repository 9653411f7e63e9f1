// bench_costmap: the costmap's two hot paths.
//  - BM_LocalCostmapUpdate: one update of the local costmap of assets/params/nav2_params.yaml
//    (10 m x 10 m rolling at 0.05 m: voxel layer, traversability layer, inflation) with a 541-beam
//    LMS111 scan and a 20 000-point traversable cloud, the robot driving along an orchard row.
//    Arg: traversability layer enabled (1) or not (0). Goal: <= 1 ms.
//  - BM_Inflation: InflationLayer::updateCosts over a whole 1000 x 1000 global map (50 m x 50 m
//    at 0.05 m, Husky footprint, inflation_radius 0.70, cost_scaling_factor 3.0). Arg: the map:
//    0 = an orchard (trunks every 4 m in rows 5 m apart), 1 = 2 % random lethal cells.
//    Goal: <= 20 ms.
// Scenes are seeded (ob::makeRng); figures go to results/BENCHMARKS.md, never into assertions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/random.hpp"
#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/layered_costmap.hpp"

namespace ob::costmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kSeed = 42;

//! Trunk discs (x, y, r) of an orchard: rows along x, `row_spacing` apart.
struct Disc {
  double x, y, r;
};
std::vector<Disc> orchard(double length, double width, double row_spacing, double tree_spacing) {
  std::vector<Disc> discs;
  for (double y = row_spacing / 2; y < width; y += row_spacing) {
    for (double x = tree_spacing / 2; x < length; x += tree_spacing) discs.push_back({x, y, 0.15});
  }
  return discs;
}

//! Range along a ray to the nearest disc, +inf when none is within max_range.
float castRay(double ox, double oy, double angle, const std::vector<Disc>& discs, double max_range) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = max_range;
  for (const auto& d : discs) {
    const double px = ox - d.x, py = oy - d.y;
    const double b = px * dx + py * dy;
    const double disc = b * b - (px * px + py * py - d.r * d.r);
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0 && t < best) best = t;
  }
  return best < max_range ? static_cast<float>(best) : std::numeric_limits<float>::infinity();
}

//! One frame of sensor data at a robot pose, already in the odom frame.
struct Frame {
  msgs::Pose2D robot;
  msgs::LaserScan scan;
  msgs::TransformStamped laser;
  msgs::PointCloud cloud;
  msgs::Point camera;
};

//! The robot drives along the middle of a row 5 m wide; tall grass ahead returns LiDAR hits
//! at 1.5..4 m over the front 90 degrees, trunks elsewhere; the camera sees 20 000 grass points
//! in a 70 degree, 0.7..5 m sector.
std::vector<Frame> makeFrames(int n) {
  const auto discs = orchard(100.0, 10.0, 5.0, 4.0);
  auto rng = makeRng(kSeed, "bench_costmap.frames");
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Frame> frames;
  for (int k = 0; k < n; ++k) {
    Frame f;
    // Forward, then back again, so that the sequence can repeat without a jump.
    const int step = k < n / 2 ? k : n - 1 - k;
    f.robot = {10.0 + 0.1 * step, 5.0, 0.0};
    const double lx = f.robot.x + 0.3, ly = f.robot.y;
    f.scan.header.stamp = msgs::Time::fromSeconds(0.2 * k);
    f.scan.header.frame_id = "laser";
    f.scan.angle_min = static_cast<float>(-0.75 * kPi);
    f.scan.angle_increment = static_cast<float>(0.5 * kPi / 180.0);
    f.scan.angle_max = f.scan.angle_min + 540 * f.scan.angle_increment;
    f.scan.range_min = 0.5F;
    f.scan.range_max = 20.0F;
    for (int i = 0; i < 541; ++i) {
      const double a = f.scan.angle(static_cast<std::size_t>(i));
      float r = castRay(lx, ly, a, discs, 20.0);
      if (std::abs(a) < kPi / 4) r = std::min(r, static_cast<float>(1.5 + 2.5 * u(rng)));  // grass
      f.scan.ranges.push_back(r);
    }
    f.laser.header.stamp = f.scan.header.stamp;
    f.laser.translation = {lx, ly, 0.4};
    f.laser.rotation = msgs::Quaternion::fromYaw(0.0);
    f.cloud.header.stamp = f.scan.header.stamp;
    f.cloud.points.reserve(20000);
    for (int i = 0; i < 20000; ++i) {
      const double a = (u(rng) - 0.5) * 70.0 * kPi / 180.0, r = 0.7 + 4.3 * std::sqrt(u(rng));
      f.cloud.points.push_back({static_cast<float>(f.robot.x + 0.4 + r * std::cos(a)),
                                static_cast<float>(f.robot.y + r * std::sin(a)),
                                static_cast<float>(0.5 * u(rng))});
    }
    f.cloud.width = static_cast<std::uint32_t>(f.cloud.points.size());
    f.camera = {f.robot.x + 0.4, f.robot.y, 0.8};
    frames.push_back(std::move(f));
  }
  return frames;
}

void BM_LocalCostmapUpdate(benchmark::State& state) {
  const auto params =
      ob::YamlParams::loadFile(std::string(OB_SOURCE_DIR) + "/assets/params/nav2_params.yaml");
  CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
  local.setLayerEnabled("traversability_layer", state.range(0) != 0);
  const std::vector<Frame> frames = makeFrames(64);
  std::size_t k = 0;
  msgs::Time now;
  for (auto _ : state) {
    const Frame& f = frames[k % frames.size()];
    now = now + msgs::Duration::fromSeconds(0.2);
    local.addLaserScan("/scan", f.scan, f.laser);
    local.addPointCloud("/traversable_cloud", f.cloud, f.camera);
    local.updateMap(f.robot, now);
    benchmark::DoNotOptimize(local.getCostmap().getCharMap());
    ++k;
  }
  state.counters["cells"] = static_cast<double>(local.getCostmap().data().size());
  state.counters["cloud_points"] = 20000;
  state.counters["scan_beams"] = 541;
}
BENCHMARK(BM_LocalCostmapUpdate)->ArgName("traversability")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_Inflation(benchmark::State& state) {
  constexpr unsigned kSize = 1000;
  constexpr double kResolution = 0.05;
  LayeredCostmap layered("map", false, true);
  layered.resizeMap(kSize, kSize, kResolution, 0.0, 0.0);
  InflationLayerConfig config;
  config.inflation_radius = 0.70;
  config.cost_scaling_factor = 3.0;
  auto& layer = static_cast<InflationLayer&>(layered.addPlugin(std::make_unique<InflationLayer>(config)));
  layer.initialize(&layered, "inflation_layer");
  layered.setFootprint({{0.505, 0.345}, {0.505, -0.345}, {-0.505, -0.345}, {-0.505, 0.345}});

  Costmap2D& master = *layered.getCostmap();
  master.resetMapToValue(0, 0, kSize, kSize, FREE_SPACE);
  if (state.range(0) == 0) {
    for (const auto& d : orchard(50.0, 50.0, 5.0, 4.0)) {
      int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      master.worldToMapEnforceBounds(d.x - d.r, d.y - d.r, x0, y0);
      master.worldToMapEnforceBounds(d.x + d.r, d.y + d.r, x1, y1);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const WorldPoint c = master.mapToWorld(static_cast<unsigned>(x), static_cast<unsigned>(y));
          if (std::hypot(c.x - d.x, c.y - d.y) <= d.r) {
            master.setCost(static_cast<unsigned>(x), static_cast<unsigned>(y), LETHAL_OBSTACLE);
          }
        }
      }
    }
  } else {
    auto rng = makeRng(kSeed, "bench_costmap.inflation");
    std::bernoulli_distribution lethal(0.02);
    for (unsigned i = 0; i < kSize * kSize; ++i) {
      if (lethal(rng)) master.getCharMap()[i] = LETHAL_OBSTACLE;
    }
  }
  std::size_t lethal_cells = 0;
  for (auto c : master.data()) lethal_cells += c == LETHAL_OBSTACLE;
  // Inflating an inflated map again does the same work and gives the same costs: only lethal
  // cells are sources.
  for (auto _ : state) {
    layer.updateCosts(master, 0, 0, kSize, kSize);
    benchmark::DoNotOptimize(master.getCharMap());
  }
  state.counters["lethal_cells"] = static_cast<double>(lethal_cells);
}
BENCHMARK(BM_Inflation)->ArgName("random")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ob::costmap

BENCHMARK_MAIN();
