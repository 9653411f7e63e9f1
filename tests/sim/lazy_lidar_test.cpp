// SimulatorOptions::lazy_lidar: two simulators with the same world, sensors and seed, one eager
// and one lazy, driven alike. Every lazy scan and cloud arrives unmade with the eager message's
// header; made (at once, after the run, in reverse order, or never) it is the eager message byte
// for byte, because each scan draws its noise from a stream of its own.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario_sections.hpp"
#include "sim/sensor_io.hpp"
#include "sim/simulator.hpp"
#include "tests/sim/drive.hpp"

namespace ob::sim {
namespace {

//! The orchard lane with both LiDARs (the 3-D one coarse), timing jitter and dropped scans, so
//! that the schedule and the per-scan seeds vary; no camera.
SimScenario scenario() {
  SimScenario sc = loadSimScenario("scenarios/worlds/orchard_grass.yaml");
  sc.sensors.camera.enabled = false;
  sc.sensors.lidar.timing.jitter = 0.002;
  sc.sensors.lidar.timing.drop_probability = 0.2;
  sc.sensors.lidar3d.enabled = true;
  sc.sensors.lidar3d.resolution = 0.02;  // [rad]
  sc.sensors.lidar3d.timing.drop_probability = 0.1;
  return sc;
}

struct Delivered {
  std::vector<msgs::Lazy<msgs::LaserScan>> scans;
  std::vector<msgs::Lazy<msgs::PointCloud>> clouds;
  std::vector<msgs::Odometry> odometry;
};

//! 1.5 s in 0.05 s steps through the grass, turning half way.
Delivered drive(Simulator& sim) {
  Delivered run;
  test::driveTurningHalfWay(sim, 0.05, [&](SimOutput& out) {
    for (auto& s : out.scans) run.scans.push_back(std::move(s));
    for (auto& c : out.clouds) run.clouds.push_back(std::move(c));
    for (auto& o : out.odometry) run.odometry.push_back(std::move(o));
  });
  return run;
}

bool samePoints(const msgs::PointCloud& a, const msgs::PointCloud& b) {
  return a.points.size() == b.points.size() &&
         std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(msgs::Point32)) == 0 &&
         a.intensity == b.intensity && a.ring == b.ring && a.time == b.time && a.width == b.width &&
         a.height == b.height;
}

TEST(LazyLidar, ScansMadeWheneverOrNeverAreTheEagerScans) {
  const SimScenario sc = scenario();
  Simulator eager(sc.world, sc.sensors, 5);
  SimulatorOptions options;
  options.lazy_lidar = true;
  Simulator lazy(sc.world, sc.sensors, 5, options);
  const Delivered e = drive(eager);
  const Delivered l = drive(lazy);

  ASSERT_GE(e.scans.size(), 25U) << "25 Hz for 1.5 s, less the dropped ones";
  ASSERT_GE(e.clouds.size(), 10U);
  ASSERT_EQ(l.scans.size(), e.scans.size());
  ASSERT_EQ(l.clouds.size(), e.clouds.size());
  for (std::size_t i = 0; i < e.scans.size(); ++i) {
    EXPECT_TRUE(e.scans[i].made());
    EXPECT_FALSE(l.scans[i].made()) << "scan " << i << ": nothing has read it";
    EXPECT_EQ(l.scans[i].header.stamp, e.scans[i].header.stamp) << "scan " << i;
    EXPECT_EQ(l.scans[i].header.frame_id, e.scans[i].header.frame_id) << "scan " << i;
  }
  for (std::size_t i = 0; i < e.clouds.size(); ++i) {
    EXPECT_FALSE(l.clouds[i].made()) << "cloud " << i;
    EXPECT_EQ(l.clouds[i].header.stamp, e.clouds[i].header.stamp) << "cloud " << i;
    EXPECT_EQ(l.clouds[i].header.frame_id, e.clouds[i].header.frame_id) << "cloud " << i;
  }
  // Every third scan is never made; the others newest first, after the run.
  for (std::size_t i = e.scans.size(); i-- > 0;) {
    if (i % 3 == 1) continue;
    SCOPED_TRACE("scan " + std::to_string(i));
    EXPECT_EQ(toJson(l.scans[i].get()), toJson(e.scans[i].get()));
    EXPECT_TRUE(l.scans[i].made());
  }
  for (std::size_t i = e.clouds.size(); i-- > 0;) {
    if (i % 3 == 1) continue;
    SCOPED_TRACE("cloud " + std::to_string(i));
    EXPECT_TRUE(samePoints(l.clouds[i].get(), e.clouds[i].get()));
    EXPECT_EQ(l.clouds[i].get().header.stamp, e.clouds[i].header.stamp);
  }
  // The odometry is not touched by any of it.
  ASSERT_EQ(l.odometry.size(), e.odometry.size());
  for (std::size_t i = 0; i < e.odometry.size(); ++i) {
    EXPECT_EQ(l.odometry[i].header.stamp, e.odometry[i].header.stamp);
    EXPECT_EQ(l.odometry[i].pose.position.x, e.odometry[i].pose.position.x);
  }
}

TEST(LazyLidar, TheSeedOfAScanIsItsIndexNotTheScansBeforeIt) {
  const SimScenario sc = scenario();
  Simulator sim(sc.world, sc.sensors, 5);
  const msgs::Pose2D pose = sim.robot().pose();
  const msgs::Time t = msgs::Time::fromSeconds(1.0);
  const std::string first = toJson(sim.captureScan(pose, t, sim.lidarScanSeed(7)));
  sim.captureScan(pose, t, sim.lidarScanSeed(3));
  sim.captureCloud(pose, t, sim.lidar3dSweepSeed(7));
  EXPECT_EQ(toJson(sim.captureScan(pose, t, sim.lidarScanSeed(7))), first);
  EXPECT_NE(toJson(sim.captureScan(pose, t, sim.lidarScanSeed(8))), first);
  EXPECT_NE(sim.lidarScanSeed(7), sim.lidar3dSweepSeed(7)) << "the two LiDARs draw apart";
  Simulator other_seed(sc.world, sc.sensors, 6);
  EXPECT_NE(other_seed.lidarScanSeed(7), sim.lidarScanSeed(7));
}

TEST(LazyLidar, AScanReadAfterItsSimulatorIsGoneThrows) {
  const SimScenario sc = scenario();
  SimulatorOptions options;
  options.lazy_lidar = true;
  Delivered run;
  {
    Simulator sim(sc.world, sc.sensors, 5, options);
    run = drive(sim);
    ASSERT_FALSE(run.scans.empty());
    run.scans.front().get();  // made while it lived: kept
  }
  EXPECT_FALSE(run.scans.front().get().ranges.empty());
  EXPECT_THROW(run.scans.back().get(), std::logic_error);
  EXPECT_THROW(run.clouds.back().get(), std::logic_error);
}

}  // namespace
}  // namespace ob::sim
