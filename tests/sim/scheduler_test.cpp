// Sensor timing on the sim clock: rates, jitter bounds, drops, latency, RGB/depth stamps that
// differ, and determinism.
#include "sim/scheduler.hpp"

#include <gtest/gtest.h>

#include "sim/simulator.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

TEST(SensorClock, RateJitterAndDrops) {
  const SensorTiming t{25.0, 0.01, 0.002, 0.2};
  SensorClock clock(t, Rng(5), msgs::Time{});
  int captures = 0, drops = 0;
  msgs::Time last{-1};
  const msgs::Duration period = clock.period();
  for (;;) {
    const SensorClock::Capture c = clock.next();
    if (c.stamp > msgs::Time::fromSeconds(100.0)) break;
    const msgs::Time nominal =
        msgs::Time{} + msgs::Duration{period.ns * static_cast<std::int64_t>(c.sequence)};
    EXPECT_LE(std::abs((c.stamp - nominal).seconds()), 1.0 / 25 + 0.4 / 25);  // phase + jitter clip
    EXPECT_GT(c.stamp, last);
    EXPECT_EQ((c.delivery - c.stamp).ns, msgs::Duration::fromSeconds(0.01).ns);
    last = c.stamp;
    ++captures;
    drops += c.dropped;
    clock.advance();
  }
  EXPECT_NEAR(captures, 2500, 1);
  EXPECT_NEAR(static_cast<double>(drops) / captures, 0.2, 4 * std::sqrt(0.2 * 0.8 / captures));
}

TEST(SensorClock, NoCaptureIsStampedBeforeTheStart) {
  // Large jitter (the allowed maximum, 0.4 period) and a phase early in the first period would
  // put slot 0 before the start; it is held at the start instead, and the order is kept.
  const SensorTiming t{10.0, 0.0, 0.04, 0.0};
  const msgs::Time start = msgs::Time::fromSeconds(2.0);
  int at_start = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    SensorClock clock(t, Rng(seed), start);
    const msgs::Time first = clock.next().stamp;
    EXPECT_GE(first, start) << "seed " << seed << ": first stamp " << first.seconds() << " s";
    at_start += first == start;
    clock.advance();
    EXPECT_GT(clock.next().stamp, first) << "seed " << seed;
  }
  EXPECT_GT(at_start, 0) << "no seed drew an early slot: the case is not exercised";
}

TEST(SensorClock, SameSeedSameStamps) {
  const SensorTiming t{15.0, 0.05, 0.003, 0.1};
  SensorClock a(t, Rng(9), msgs::Time{}), b(t, Rng(9), msgs::Time{}), c(t, Rng(10), msgs::Time{});
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.next().stamp, b.next().stamp);
    EXPECT_EQ(a.next().dropped, b.next().dropped);
    differs |= a.next().stamp != c.next().stamp;
    a.advance();
    b.advance();
    c.advance();
  }
  EXPECT_TRUE(differs);
}

TEST(Simulator, DeliversEachSensorAtItsRateAfterItsLatency) {
  WorldConfig w = test::emptyWorld(30, 30);
  w.robot.start = {5, 15};
  SensorsConfig s;
  s.camera.width = 64;
  s.camera.height = 40;
  s.camera.timing = {10.0, 0.05, 0.001, 0.0};
  s.lidar.timing = {25.0, 0.01, 0.0005, 0.0};
  s.odometry.timing = {50.0, 0.0, 0.0, 0.0};
  Simulator sim(w, s, 3);
  msgs::Twist cmd;
  cmd.linear.x = 0.5;
  sim.setCommand(cmd);
  std::vector<CameraFrame> frames;
  std::vector<msgs::LaserScan> scans;
  std::size_t odom = 0;
  for (int i = 0; i < 200; ++i) {  // 2 s in 10 ms steps
    SimOutput out = sim.step(msgs::Duration::fromSeconds(0.01));
    for (auto& f : out.camera) {
      // Delivered after the latency: the stamp is at least 50 ms old.
      EXPECT_GE((sim.now() - f.rgb.header.stamp).seconds(), 0.05 - 1e-9);
      EXPECT_LT((sim.now() - f.rgb.header.stamp).seconds(), 0.05 + 0.01 + 1e-9);
      frames.push_back(std::move(f));
    }
    for (auto& sc : out.scans) scans.push_back(sc.get());
    odom += out.odometry.size();
  }
  EXPECT_NEAR(static_cast<double>(frames.size()), 20.0, 1.0);
  EXPECT_NEAR(static_cast<double>(scans.size()), 50.0, 1.0);
  EXPECT_NEAR(static_cast<double>(odom), 100.0, 1.0);
  for (const auto& f : frames) {
    // RGB and depth of one frame carry different stamps (offset 3 ms ± 1 ms jitter).
    const double d = (f.depth.header.stamp - f.rgb.header.stamp).seconds();
    EXPECT_NE(f.depth.header.stamp, f.rgb.header.stamp);
    EXPECT_GT(d, -0.002);
    EXPECT_LT(d, 0.009);
    EXPECT_EQ(f.labels.header.stamp, f.rgb.header.stamp);
    EXPECT_EQ(f.rgb.header.frame_id, "camera_color_optical_frame");
  }
  for (std::size_t i = 1; i < scans.size(); ++i) EXPECT_GT(scans[i].header.stamp, scans[i - 1].header.stamp);
}

TEST(Simulator, CapturePoseIsInterpolatedAtTheStamp) {
  WorldConfig w = test::emptyWorld(30, 30);
  w.robot.start = {5, 15};
  w.robot.max_linear_accel = 1e6;
  SensorsConfig s = test::exactSensors();
  s.camera.enabled = false;
  s.lidar.timing = {25.0, 0.0, 0.002, 0.0};
  Simulator sim(w, s, 8);
  msgs::Twist cmd;
  cmd.linear.x = 1.0;
  sim.setCommand(cmd);
  for (int i = 0; i < 100; ++i) {
    const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.01));
    for (const auto& o : out.odometry) {
      // Constant 1 m/s along +x from t = 0: the odometry pose at its stamp is x = t.
      EXPECT_NEAR(o.pose.position.x, o.header.stamp.seconds(), 1e-9);
    }
  }
}

TEST(Simulator, StepMustBeAWholeNumberOfRobotSteps) {
  WorldConfig w = test::emptyWorld();
  SensorsConfig s;
  s.camera.enabled = false;
  Simulator sim(w, s, 1);
  EXPECT_THROW(sim.step(msgs::Duration::fromSeconds(0.015)), std::invalid_argument);
  EXPECT_THROW(sim.step(msgs::Duration{0}), std::invalid_argument);
  EXPECT_NO_THROW(sim.step(msgs::Duration::fromSeconds(0.05)));
  EXPECT_EQ(sim.now(), msgs::Time::fromSeconds(0.05));
}

TEST(Simulator, StaticTransformsNameTheFrames) {
  WorldConfig w = test::emptyWorld();
  SensorsConfig s;
  s.camera.enabled = false;
  Simulator sim(w, s, 1);
  const auto tf = sim.staticTransforms();
  ASSERT_EQ(tf.size(), 2U);
  EXPECT_EQ(tf[0].header.frame_id, "base_link");
  EXPECT_EQ(tf[0].child_frame_id, "laser");
  EXPECT_DOUBLE_EQ(tf[0].translation.z, s.lidar.mount.z);
  EXPECT_EQ(tf[1].child_frame_id, "camera_color_optical_frame");
  // Optical z (forward) pitched down by the mount's pitch: its base_link z component is -sin(pitch).
  const Eigen::Quaterniond q(tf[1].rotation.w, tf[1].rotation.x, tf[1].rotation.y, tf[1].rotation.z);
  EXPECT_NEAR((q * Eigen::Vector3d::UnitZ()).z(), -std::sin(s.camera.mount.pitch), 1e-12);
}

}  // namespace
}  // namespace ob::sim
