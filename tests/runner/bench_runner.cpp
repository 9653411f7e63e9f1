// bench_runner: what the robot's estimated frames cost the run loop, per simulated second.
//   BM_FramesPerSimSecond/0  perfect localisation: RobotFrames at every 10 ms step (ground truth),
//                            25 LiDAR scans and 2 traversable clouds of 30 000 points through
//                            CostmapFanOut into an odom and a map costmap (a relabel)
//   BM_FramesPerSimSecond/1  the same with wheel odometry and a 10 Hz localiser: odometry messages
//                            applied, map → odom recorded each step and looked up at each message's
//                            stamp, the scans' poses and the clouds' points moved into map
//   BM_SimStepsPerSimSecond  the simulator's 100 robot steps alone (no sensors), the part of /0 and
//                            /1 that is not the frames' work
// The costmaps have no layers, so only the routing and the transforms are timed. Figures:
// results/BENCHMARKS.md. Never asserted on.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "pipeline/costmap/costmap_stack.hpp"
#include "runner/robot_frames.hpp"
#include "runner/sim_bridge.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {
namespace {

sim::WorldConfig emptyField() {
  sim::WorldConfig w;
  w.file = "bench";
  w.ground.size = {60.0, 60.0};
  w.rows.count = 0;
  w.robot.start = {5.0, 5.0};
  w.robot.odometry_drift = true;
  w.robot.odom_drag_slip = 0.4;
  return w;
}

sim::SensorsConfig odometryOnly() {
  sim::SensorsConfig s;
  s.camera.enabled = false;
  s.lidar.enabled = false;
  s.lidar3d.enabled = false;
  return s;
}

costmap::CostmapStack emptyStack(const char* frame) {
  costmap::CostmapStackConfig c;
  c.global_frame = frame;
  c.plugins.clear();
  return costmap::CostmapStack(c, frame);
}

msgs::PointCloud traversableCloud(msgs::Time stamp) {
  msgs::PointCloud cloud;
  cloud.header = {stamp, msgs::frames::kOdom};
  cloud.width = 30000;
  for (int i = 0; i < 30000; ++i)
    cloud.points.push_back(
        {static_cast<float>(6 + (i % 200) * 0.01), static_cast<float>(4 + (i / 200) * 0.01), 0.02F});
  return cloud;
}

void BM_FramesPerSimSecond(benchmark::State& state) {
  const bool estimated = state.range(0) == 1;
  sim::LocalisationConfig loc;
  if (estimated) {
    loc.mode = sim::LocalisationMode::kCorrected;
    loc.update_min_d = loc.update_min_a = 0.0;
  }
  sim::Simulator sim(emptyField(), odometryOnly(), 1);
  RobotFrames frames(loc, sim, 1);
  costmap::CostmapStack local = emptyStack(msgs::frames::kOdom), global = emptyStack(msgs::frames::kMap);
  CostmapFanOut fan_out({&local, &global}, &frames);
  msgs::Twist cmd;
  cmd.linear.x = 0.8;
  cmd.angular.z = 0.1;
  sim.setCommand(cmd);
  msgs::LaserScan scan;
  scan.header.frame_id = msgs::frames::kLaser;
  scan.ranges.assign(541, 5.0F);
  for (auto _ : state) {
    for (int k = 0; k < 100; ++k) {  // one sim second of 10 ms steps
      sim::SimOutput out = sim.step(sim.stepDuration());
      frames.step(sim.now(), out.odometry);
      const msgs::Time stamp = sim.now() - msgs::Duration::fromSeconds(0.02);
      if (k % 4 == 0) {  // 25 Hz LiDAR
        scan.header.stamp = stamp;
        msgs::TransformStamped tf;
        tf.header = {stamp, msgs::frames::kOdom};
        tf.translation = {frames.odomPose().x, frames.odomPose().y, 0.4};
        tf.rotation = msgs::Quaternion::fromYaw(frames.odomPose().theta);
        fan_out.addLaserScan("scan", scan, tf);
      }
      if (k % 50 == 10) {  // the segmenter's 2 Hz
        state.PauseTiming();
        const msgs::PointCloud cloud = traversableCloud(stamp);
        state.ResumeTiming();
        fan_out.addPointCloud("traversable_cloud", cloud, {frames.odomPose().x, frames.odomPose().y, 0.6});
      }
    }
    benchmark::DoNotOptimize(frames.mapPose());
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FramesPerSimSecond)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SimStepsPerSimSecond(benchmark::State& state) {
  sim::Simulator sim(emptyField(), odometryOnly(), 1);
  msgs::Twist cmd;
  cmd.linear.x = 0.8;
  cmd.angular.z = 0.1;
  sim.setCommand(cmd);
  for (auto _ : state) {
    for (int k = 0; k < 100; ++k) benchmark::DoNotOptimize(sim.step(sim.stepDuration()));
  }
}
BENCHMARK(BM_SimStepsPerSimSecond)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ob::runner

BENCHMARK_MAIN();
