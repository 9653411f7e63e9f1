// Simulator benchmarks: camera render at 640×400 with 10k and 50k grass blades (goal ≥ 100 fps on
// one core), a full camera frame (render + stereo depth model), the noise models alone, an LMS111 scan from
// inside a grass field (goal ≤ 4 ms), a 16-ring 3-D scan, and one robot step in grass; building a rough
// ground (height field) and a scan over it, each against the plane.
//
// llvmpipe runs on LP_NUM_THREADS rasteriser threads; the benchmarks set 0 (everything on the
// calling thread, i.e. one core) unless the environment already sets it:
//   LP_NUM_THREADS=2 build/tests/sim/bench_sim --benchmark_filter=Render
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "sim/camera.hpp"
#include "sim/collision_world.hpp"
#include "sim/lidar.hpp"
#include "sim/renderer.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/transforms.hpp"
#include "sim/vegetation_model.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

//! A 40 × 40 m orchard block: 4 rows of 8 trees and a 24 × 24 m grass field holding `blades`.
WorldConfig benchWorld(int blades) {
  WorldConfig w = test::emptyWorld(40, 40);
  w.rows.count = 4;
  w.rows.origin = {6, 6};
  w.rows.row_spacing = 8;
  w.rows.tree_spacing = 4;
  w.rows.trees_per_row = 8;
  w.patches.push_back(test::grass(8, 8, 32, 32, blades / (24.0 * 24.0), 0.45, 0.1));
  w.obstacles.push_back(test::rock(20, 21, 0.5, 0.4, 0.3));
  return w;
}

struct World {
  explicit World(int blades)
      : scene(Scene::build(benchWorld(blades), 1)), collision(scene), vegetation(scene) {}
  Scene scene;
  CollisionWorld collision;
  VegetationModel vegetation;
};

World& world(int blades) {
  static std::map<int, std::unique_ptr<World>> cache;
  auto& w = cache[blades];
  if (!w) w = std::make_unique<World>(blades);
  return *w;
}

//! The robot in the grass at the field's edge, looking into it along +x.
const msgs::Pose2D kPose{10.0, 21.5, 0.0};

void BM_Render640x400(benchmark::State& state) {
  World& w = world(static_cast<int>(state.range(0)));
  CameraConfig cc;
  RenderSettings rs;
  rs.intrinsics = PinholeIntrinsics::fromHfov(640, 400, cc.hfov);
  rs.sun = cc.sun;
  Renderer renderer(w.scene, rs);
  const Eigen::Isometry3d cam = Robot::pose3dAt(kPose, w.scene.ground(), w.scene.config().robot) *
                                mountTransform(cc.mount) * opticalInLink();
  RenderOutput out;
  renderer.render(cam, out);  // llvmpipe compiles its shader variants on the first draw
  for (auto _ : state) {
    renderer.render(cam, out);
    benchmark::DoNotOptimize(out.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["blades"] = static_cast<double>(w.scene.bladeCount());
  state.counters["tris_drawn"] = static_cast<double>(renderer.lastTriangleCount());
  state.SetLabel(renderer.glInfo());
}
BENCHMARK(BM_Render640x400)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CameraFrame640x400(benchmark::State& state) {
  World& w = world(10000);
  Camera camera(CameraConfig{}, w.scene);
  const Eigen::Isometry3d cam = Robot::pose3dAt(kPose, w.scene.ground(), w.scene.config().robot) *
                                mountTransform(camera.config().mount) * opticalInLink();
  std::uint64_t seed = 0;
  camera.capture(cam, {}, {}, seed);  // llvmpipe compiles its shader variants on the first draw
  for (auto _ : state) {
    CameraFrame f = camera.capture(cam, {}, {}, ++seed);
    benchmark::DoNotOptimize(f.depth.data.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraFrame640x400)->Unit(benchmark::kMillisecond)->UseRealTime();

//! The camera's noise models alone on one rendered 640 × 400 frame: Arg 0 the stereo depth
//! model (disparity noise and speckle dropouts), Arg 1 the RGB pixel noise.
void BM_CameraNoise640x400(benchmark::State& state) {
  World& w = world(10000);
  const CameraConfig cc;
  RenderSettings rs;
  rs.intrinsics = PinholeIntrinsics::fromHfov(640, 400, cc.hfov);
  rs.sun = cc.sun;
  Renderer renderer(w.scene, rs);
  RenderOutput frame;
  renderer.render(Robot::pose3dAt(kPose, w.scene.ground(), w.scene.config().robot) *
                      mountTransform(cc.mount) * opticalInLink(),
                  frame);
  std::vector<float> depth;
  std::vector<std::uint8_t> rgb;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      applyDepthModel(cc, rs.intrinsics.fx, frame.width, frame.height, frame.depth, ++seed, depth);
      benchmark::DoNotOptimize(depth.data());
    } else {
      rgb = frame.rgb;
      applyPixelNoise(rgb, cc.pixel_noise, ++seed);
      benchmark::DoNotOptimize(rgb.data());
    }
  }
}
BENCHMARK(BM_CameraNoise640x400)->ArgName("rgb")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Lms111ScanInGrass(benchmark::State& state) {
  World& w = world(static_cast<int>(state.range(0)));
  LidarConfig lc;
  const Lidar2d lidar(lc, w.collision, w.vegetation);
  const Eigen::Isometry3d pose =
      Robot::pose3dAt(kPose, w.scene.ground(), w.scene.config().robot) * mountTransform(lc.mount);
  Rng rng(1);
  for (auto _ : state) {
    msgs::LaserScan s = lidar.scan(pose, {}, rng);
    benchmark::DoNotOptimize(s.ranges.data());
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * lidar.beamCount()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lms111ScanInGrass)->Arg(10000)->Arg(50000)->Unit(benchmark::kMicrosecond);

void BM_Lidar3dScan(benchmark::State& state) {
  World& w = world(10000);
  Lidar3dConfig lc;
  lc.enabled = true;
  const Lidar3d lidar(lc, w.collision, w.vegetation);
  const Eigen::Isometry3d pose =
      Robot::pose3dAt(kPose, w.scene.ground(), w.scene.config().robot) * mountTransform(lc.mount);
  Rng rng(1);
  for (auto _ : state) {
    msgs::PointCloud c = lidar.scan(pose, {}, rng);
    benchmark::DoNotOptimize(c.points.data());
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * lc.rings * lidar.columns(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lidar3dScan)->Unit(benchmark::kMillisecond);

//! A 40 × 40 m open field, flat (rough = 0) or with 5 cm / 2 m roughness (rough = 1: a 160 × 160
//! cell height field at 0.25 m).
WorldConfig fieldWorld(bool rough) {
  WorldConfig w = test::emptyWorld(40, 40);
  w.ground.roughness.std = rough ? 0.05 : 0.0;
  w.ground.roughness.correlation_length = 2.0;
  return w;
}

//! Building the ground: the random field (noise + separable Gaussian smoothing), its mesh and
//! its BVH in Bullet, against the plane's 4 m tiles.
void BM_GroundBuild(benchmark::State& state) {
  const WorldConfig w = fieldWorld(state.range(0) != 0);
  for (auto _ : state) {
    const Scene scene = Scene::build(w, 1);
    const CollisionWorld collision(scene);
    benchmark::DoNotOptimize(collision.triangleCount());
  }
}
BENCHMARK(BM_GroundBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

//! The open field's scene, built once per flavour.
const Scene& fieldScene(bool rough) {
  static std::map<bool, std::unique_ptr<Scene>> scenes;
  auto& sc = scenes[rough];
  if (!sc) sc = std::make_unique<Scene>(Scene::build(fieldWorld(rough), 1));
  return *sc;
}

//! An LMS111 scan over the open field, the sensor tilted with the body: on the plane every beam
//! runs out to 20 m; on the rough field the body pitches and beams meet the bumps.
void BM_Lms111ScanOnGround(benchmark::State& state) {
  const Scene& sc = fieldScene(state.range(0) != 0);
  const CollisionWorld collision(sc);
  const VegetationModel vegetation(sc);
  LidarConfig lc;
  const Lidar2d lidar(lc, collision, vegetation);
  const Eigen::Isometry3d pose =
      Robot::pose3dAt({20.0, 20.0, 0.3}, sc.ground(), sc.config().robot) * mountTransform(lc.mount);
  Rng rng(1);
  long hits = 0;
  for (auto _ : state) {
    msgs::LaserScan s = lidar.scan(pose, {}, rng);
    for (float r : s.ranges) hits += std::isfinite(r);
    benchmark::DoNotOptimize(s.ranges.data());
  }
  state.counters["ground_hits"] =
      benchmark::Counter(static_cast<double>(hits) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_Lms111ScanOnGround)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

//! A 16 × 1800 3-D scan over the open field: ground returns from the lower rings either way.
void BM_Lidar3dScanOnGround(benchmark::State& state) {
  const Scene& sc = fieldScene(state.range(0) != 0);
  const CollisionWorld collision(sc);
  const VegetationModel vegetation(sc);
  Lidar3dConfig lc;
  lc.enabled = true;
  const Lidar3d lidar(lc, collision, vegetation);
  const Eigen::Isometry3d pose =
      Robot::pose3dAt({20.0, 20.0, 0.3}, sc.ground(), sc.config().robot) * mountTransform(lc.mount);
  Rng rng(1);
  for (auto _ : state) {
    msgs::PointCloud c = lidar.scan(pose, {}, rng);
    benchmark::DoNotOptimize(c.points.data());
  }
}
BENCHMARK(BM_Lidar3dScanOnGround)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_RobotStepInGrass(benchmark::State& state) {
  World& w = world(50000);
  RobotConfig rc;
  rc.start = {kPose.x, kPose.y};
  Robot robot(rc, w.scene, w.collision, 1);
  msgs::Twist cmd;
  cmd.angular.z = 0.5;  // turn in place: stays in the grass
  robot.setCommand(cmd);
  msgs::Time t;
  for (auto _ : state) {
    t = t + msgs::Duration::fromSeconds(rc.step);
    robot.step(t);
  }
  state.counters["slowdown"] = robot.slowdown();
}
BENCHMARK(BM_RobotStepInGrass)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ob::sim

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
