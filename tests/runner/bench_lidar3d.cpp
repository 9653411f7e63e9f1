// The 3-D LiDAR path per sweep, on one core (issue 13: ≤ 15 ms per 0.1 s sweep): one VLP-16
// revolution (defaults: 16 rings × 1800 columns) cast in the orchard_grass world from inside its
// tall-grass lane, placed in odom by the perception pipeline (pose at the stamp + lidar3d mount,
// NaN returns dropped) and the local costmap of scenarios/params/husky_vlp16_nav2_params.yaml
// updated with it (voxel layer marking + 3-D clearing, then traversability, denoise, inflation).
// The robot drives 0.05 m along the lane per sweep (0.5 m/s), so the rolling window moves.
//
//   build/tests/runner/bench_lidar3d --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/voxel_layer.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "runner/nav2_params.hpp"
#include "sim/collision_world.hpp"
#include "sim/lidar.hpp"
#include "sim/robot.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/scene.hpp"
#include "sim/transforms.hpp"
#include "sim/vegetation_model.hpp"

namespace ob {
namespace {

constexpr const char* kWorld = "scenarios/worlds/orchard_grass.yaml";
constexpr const char* kParams = "scenarios/params/husky_vlp16_nav2_params.yaml";

//! The world of orchard_grass.yaml, built once.
struct World {
  World()
      : sim(sim::loadSimScenario(kWorld)),
        scene(sim::Scene::build(sim.world, sim.seed)),
        collision(scene),
        vegetation(scene) {}
  sim::SimScenario sim;
  sim::Scene scene;
  sim::CollisionWorld collision;
  sim::VegetationModel vegetation;
};

World& world() {
  static World w;
  return w;
}

//! Hands the pipeline's clouds to one costmap stack (what the runner's CostmapFanOut does).
struct StackSink : perception::CostmapSink {
  explicit StackSink(costmap::CostmapStack& s) : stack(s) {}
  void addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud,
                     const msgs::Point& origin) override {
    stack.addPointCloud(topic, cloud, origin);
  }
  void addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                    const msgs::TransformStamped& tf) override {
    stack.addLaserScan(topic, scan, tf);
  }
  costmap::CostmapStack& stack;
};

//! The robot `i` sweeps into the lane: 0.05 m per sweep from x = 8 m, wrapping at 26 m.
msgs::Pose2D robotAt(std::int64_t i) { return {8.0 + 0.05 * static_cast<double>(i % 360), 6.5, 0.0}; }

msgs::Pose pose3(const msgs::Pose2D& p) {
  msgs::Pose out;
  out.position = {p.x, p.y, 0.0};
  out.orientation = msgs::Quaternion::fromYaw(p.theta);
  return out;
}

//! state.range(0): 1 = scan + placement + costmap update (the figure the goal is about);
//! 0 = the scan alone; 2 = placement + update of a cloud scanned before the timing starts.
void BM_Lidar3dSweepAndVoxelUpdate(benchmark::State& state) {
  const int what = static_cast<int>(state.range(0));
  World& w = world();
  sim::Lidar3dConfig lc;  // VLP-16 defaults: 10 Hz
  lc.enabled = true;
  const sim::Lidar3d lidar(lc, w.collision, w.vegetation);
  const YamlParams params = YamlParams::loadFile(kParams);
  costmap::CostmapStack local = costmap::CostmapStack::fromParams(params, runner::kLocalCostmap);
  StackSink sink(local);
  perception::PerceptionConfig pc = perception::PerceptionConfig::fromParams(params, ".");
  pc.lidar3d_mount = lc.mount;
  perception::PerceptionPipeline pipeline(pc, perception::makeSegmenter(pc.segmenter), &sink);
  Rng rng(1);
  const msgs::Duration sweep = msgs::Duration::fromSeconds(1.0 / lc.timing.rate);
  msgs::Time t = msgs::Time::fromSeconds(1.0);
  const msgs::PointCloud fixed = lidar.scan(
      sim::Robot::pose3dAt(robotAt(0), w.scene.ground(), w.sim.world.robot) * sim::mountTransform(lc.mount),
      t, rng);
  std::int64_t i = 0;
  for (auto _ : state) {
    const msgs::Pose2D robot = robotAt(i++);
    t = t + sweep;
    msgs::PointCloud cloud;
    if (what != 2) {
      cloud = lidar.scan(
          sim::Robot::pose3dAt(robot, w.scene.ground(), w.sim.world.robot) * sim::mountTransform(lc.mount), t,
          rng);
    } else {
      cloud = fixed;
      cloud.header.stamp = t;
    }
    if (what == 0) {
      benchmark::DoNotOptimize(cloud.points.data());
      continue;
    }
    pipeline.addPose(t, pose3(robot));
    pipeline.addPointCloud(cloud);
    local.updateMap(robot, t);
    benchmark::DoNotOptimize(local.getCostmap().getCost(0, 0));
  }
  state.counters["points_per_sweep"] = benchmark::Counter(
      static_cast<double>(pipeline.stats().lidar3d_points), benchmark::Counter::kAvgIterations);
  const auto* voxel = local.findLayerOfType<costmap::VoxelLayer>();
  state.counters["voxel_layer"] = voxel != nullptr ? 1 : 0;
}
BENCHMARK(BM_Lidar3dSweepAndVoxelUpdate)->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ob

BENCHMARK_MAIN();
