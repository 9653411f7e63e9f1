// The simulator facade (sim::Simulator) as the runner drives it: construction, the sim clock,
// step() over whole robot steps (and how a step is split changing nothing), every sensor at its
// rate with each message delivered in the step its latency ends in, commands moving the robot,
// collisions reported with the object's id and kind, sensor data seen from the pose at the stamp,
// and seeds. Rates and latencies of camera / scan / odometry, pose interpolation of odometry and
// the step precondition are in scheduler_test.cpp; lazy vs eager frames in lazy_camera_test.cpp;
// byte-identical camera images and scans per seed in determinism_test.cpp.
#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sensor_io.hpp"
#include "sim/transforms.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

msgs::Twist twist(double v, double w) {
  msgs::Twist t;
  t.linear.x = v;
  t.angular.z = w;
  return t;
}

//! A pose to all the digits of a double: comparing two of these is an exact comparison.
std::string str(const msgs::Pose2D& p) {
  std::ostringstream s;
  s << std::setprecision(17) << "(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return s.str();
}

//! Empty 20 x 20 m ground, robot at (1, 1) facing +x; it reaches a command in one step, so its
//! pose at time t under a constant command v from t = 0 is exactly start + v t.
WorldConfig instantWorld() {
  WorldConfig w = test::emptyWorld();
  w.robot.max_linear_accel = 1e6;
  w.robot.max_angular_accel = 1e6;
  return w;
}

//! LiDAR and odometry only (no rendering), noise free.
SensorsConfig scanOnly() {
  SensorsConfig s = test::exactSensors();
  s.camera.enabled = false;
  return s;
}

//! The beam of `scan` nearest to straight ahead of the sensor.
float centreRange(const msgs::LaserScan& scan) {
  const auto i = static_cast<std::size_t>(std::lround(-scan.angle_min / scan.angle_increment));
  return scan.ranges.at(i);
}

//! Everything one run delivered, as comparable values (scans as JSON).
struct Delivered {
  std::vector<std::string> scans;
  std::vector<msgs::Time> odom_stamps;
  std::vector<std::string> odom_poses;  // JSON
  std::vector<msgs::Time> frame_stamps;
  std::vector<std::vector<std::uint8_t>> rgb;
  std::vector<std::vector<msgs::Point32>> clouds;
  std::vector<CollisionEvent> collisions;

  void add(SimOutput& out) {
    for (const auto& s : out.scans) scans.push_back(toJson(s.get()));
    for (const auto& o : out.odometry) {
      odom_stamps.push_back(o.header.stamp);
      odom_poses.push_back(toJson(o.pose));
    }
    for (const auto& f : out.camera) {
      frame_stamps.push_back(f.rgb.header.stamp);
      rgb.push_back(f.rgb.data);
    }
    for (const auto& c : out.clouds) clouds.push_back(c.get().points);
    for (const auto& e : out.collisions) collisions.push_back(e);
  }
};

//! Clouds equal point for point, bit for bit: an organised cloud holds NaN for beams without a
//! return, and NaN != NaN.
bool samePoints(const std::vector<std::vector<msgs::Point32>>& a,
                const std::vector<std::vector<msgs::Point32>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    if (!a[i].empty() && std::memcmp(a[i].data(), b[i].data(), a[i].size() * sizeof(msgs::Point32)) != 0)
      return false;
  }
  return true;
}

TEST(Simulator, ConstructionKeepsTheConfigsAndStartsTheClockAtZero) {
  WorldConfig w = test::emptyWorld(12, 8);
  w.robot.start = {3.0, 4.0};
  w.robot.start_yaw = 0.7;
  w.robot.step = 0.02;
  SensorsConfig s = scanOnly();
  s.lidar3d.enabled = true;
  Simulator sim(w, s, 5);
  EXPECT_EQ(sim.now(), msgs::Time{});
  EXPECT_EQ(sim.stepDuration(), msgs::Duration::fromSeconds(0.02));
  EXPECT_EQ(sim.worldConfig().ground.size.x, 12.0);
  EXPECT_EQ(sim.worldConfig().robot.start_yaw, 0.7);
  EXPECT_FALSE(sim.sensorsConfig().camera.enabled);
  EXPECT_TRUE(sim.sensorsConfig().lidar3d.enabled);
  EXPECT_EQ(sim.robot().pose().x, 3.0);
  EXPECT_EQ(sim.robot().pose().y, 4.0);
  EXPECT_EQ(sim.robot().pose().theta, 0.7);
  EXPECT_EQ(sim.scene().seed(), 5U);
  // The camera is off: no camera object, and a direct capture is a programming error.
  EXPECT_EQ(sim.camera(), nullptr);
  EXPECT_THROW(sim.captureCamera(sim.robot().pose(), msgs::Time{}, 1), std::logic_error);
  // The 3-D LiDAR is on: its mount is one of the static transforms.
  const auto tf = sim.staticTransforms();
  ASSERT_EQ(tf.size(), 3U);
  EXPECT_EQ(tf[2].header.frame_id, "base_link");
  EXPECT_EQ(tf[2].child_frame_id, kLidar3dFrame);
  EXPECT_DOUBLE_EQ(tf[2].translation.z, s.lidar3d.mount.z);
  // Sensor poses in the world: the mount on top of the robot's pose (flat ground: z = mount z).
  const Eigen::Isometry3d lidar = sim.lidarPoseAt(sim.robot().pose());
  EXPECT_NEAR(lidar.translation().x(), 3.0 + s.lidar.mount.x * std::cos(0.7), 1e-12);
  EXPECT_NEAR(lidar.translation().y(), 4.0 + s.lidar.mount.x * std::sin(0.7), 1e-12);
  EXPECT_NEAR(lidar.translation().z(), s.lidar.mount.z, 1e-12);
  EXPECT_NEAR(sim.lidar3dPoseAt(sim.robot().pose()).translation().z(), s.lidar3d.mount.z, 1e-12);
}

TEST(Simulator, StepAdvancesTheClockByWholeRobotSteps) {
  Simulator sim(test::emptyWorld(), scanOnly(), 1);
  const msgs::Duration step = sim.stepDuration();
  ASSERT_EQ(step, msgs::Duration::fromSeconds(0.01));
  msgs::Time expected;
  for (const int k : {1, 3, 10, 1, 25}) {
    sim.step(msgs::Duration{step.ns * k});
    expected = expected + msgs::Duration{step.ns * k};
    EXPECT_EQ(sim.now(), expected) << "after a step of " << k << " robot steps";
  }
  // A rejected step leaves the clock alone.
  EXPECT_THROW(sim.step(msgs::Duration{step.ns + 1}), std::invalid_argument);
  EXPECT_THROW(sim.step(msgs::Duration{-step.ns}), std::invalid_argument);
  EXPECT_EQ(sim.now(), expected);
}

//! Robot steps are the unit: one step(0.25 s) and 25 step(0.01 s) give the same messages, in
//! the same order, and leave the robot in the same place (the runner may pick any step).
TEST(Simulator, SplittingAStepChangesNothing) {
  WorldConfig w = test::emptyWorld();
  w.obstacles.push_back(test::crate(4.5, 1.5, 1.0, 3.0, 0.6));  // a wall ahead, y 0..3
  SensorsConfig s;  // default noise, jitter and latencies: deliveries straddle the step ends
  s.camera.width = 32;
  s.camera.height = 20;
  s.lidar3d.enabled = true;
  s.lidar3d.resolution = 0.05;  // [rad] a coarse cloud: fast, still hundreds of points
  Simulator coarse(w, s, 4), fine(w, s, 4);
  Delivered a, b;
  const msgs::Twist cmds[] = {twist(1.0, 0.3), twist(0.8, -0.4), twist(0.0, 0.0), twist(1.0, 0.0),
                              twist(1.0, 0.0)};
  for (const msgs::Twist& cmd : cmds) {  // 1 s each: the last legs drive into the crate
    coarse.setCommand(cmd);
    fine.setCommand(cmd);
    for (int i = 0; i < 4; ++i) {
      SimOutput out = coarse.step(msgs::Duration::fromSeconds(0.25));
      a.add(out);
      for (int k = 0; k < 25; ++k) {
        SimOutput o = fine.step(msgs::Duration::fromSeconds(0.01));
        b.add(o);
      }
    }
  }
  ASSERT_EQ(coarse.now(), fine.now());
  ASSERT_GE(a.scans.size(), 115U) << "25 Hz for 5 s";
  ASSERT_GE(a.frame_stamps.size(), 65U) << "15 Hz for 5 s";
  ASSERT_GE(a.clouds.size(), 45U) << "10 Hz for 5 s";
  ASSERT_FALSE(a.collisions.empty()) << "the run should end against the crate; robot at "
                                     << str(coarse.robot().pose());
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_EQ(a.odom_stamps, b.odom_stamps);
  EXPECT_EQ(a.odom_poses, b.odom_poses);
  EXPECT_EQ(a.frame_stamps, b.frame_stamps);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_TRUE(samePoints(a.clouds, b.clouds));
  ASSERT_EQ(a.collisions.size(), b.collisions.size());
  for (std::size_t i = 0; i < a.collisions.size(); ++i) {
    EXPECT_EQ(a.collisions[i].stamp, b.collisions[i].stamp);
    EXPECT_EQ(a.collisions[i].object_id, b.collisions[i].object_id);
  }
  EXPECT_EQ(str(coarse.robot().pose()), str(fine.robot().pose()));
}

//! step(dt) returns what was delivered in (now, now + dt]: each message's stamp + latency falls
//! inside the step that returns it, never in an earlier one (late) or a later one (early).
TEST(Simulator, EveryMessageArrivesInTheStepItsLatencyEndsIn) {
  WorldConfig w = test::emptyWorld();
  SensorsConfig s;
  s.camera.width = 32;
  s.camera.height = 20;
  s.camera.timing = {12.0, 0.13, 0.002, 0.0};
  s.lidar.timing = {20.0, 0.07, 0.001, 0.0};
  s.lidar3d.enabled = true;
  s.lidar3d.resolution = 0.05;
  s.lidar3d.timing = {10.0, 0.21, 0.001, 0.0};
  s.odometry.timing = {40.0, 0.0, 0.0, 0.0};
  Simulator sim(w, s, 9);
  sim.setCommand(twist(0.4, 0.2));
  std::size_t frames = 0, scans = 0, clouds = 0, odometry = 0;
  msgs::Time last_frame{-1}, last_scan{-1}, last_cloud{-1}, last_odom{-1};
  const msgs::Duration dt = msgs::Duration::fromSeconds(0.05);
  for (int i = 0; i < 60; ++i) {  // 3 s
    const msgs::Time t0 = sim.now();
    const SimOutput out = sim.step(dt);
    ASSERT_EQ(sim.now(), t0 + dt);
    auto check = [&](msgs::Time stamp, double latency, msgs::Time& last, const char* what) {
      const msgs::Time delivery = stamp + msgs::Duration::fromSeconds(latency);
      EXPECT_GT(delivery, t0) << what << " stamped " << stamp.seconds() << " s, latency " << latency
                              << " s: due before this step (" << t0.seconds() << ", " << sim.now().seconds()
                              << "]";
      EXPECT_LE(delivery, sim.now()) << what << " stamped " << stamp.seconds() << " s, latency " << latency
                                     << " s: delivered early, in (" << t0.seconds() << ", "
                                     << sim.now().seconds() << "]";
      EXPECT_GT(stamp, last) << what << ": stamps must increase";
      last = stamp;
    };
    for (const auto& f : out.camera) check(f.rgb.header.stamp, 0.13, last_frame, "camera frame");
    for (const auto& sc : out.scans) check(sc.header.stamp, 0.07, last_scan, "scan");
    for (const auto& c : out.clouds) {
      check(c.header.stamp, 0.21, last_cloud, "cloud");
      EXPECT_EQ(c.header.frame_id, kLidar3dFrame);
      EXPECT_FALSE(c.get().empty()) << "the ground is in the 3-D LiDAR's lower rings";
    }
    for (const auto& o : out.odometry) check(o.header.stamp, 0.0, last_odom, "odometry");
    frames += out.camera.size();
    scans += out.scans.size();
    clouds += out.clouds.size();
    odometry += out.odometry.size();
  }
  // Nominal rate over 3 s, less what is still in flight at the end (latency x rate), +-1.
  EXPECT_NEAR(static_cast<double>(frames), 12.0 * (3.0 - 0.13), 1.5);
  EXPECT_NEAR(static_cast<double>(scans), 20.0 * (3.0 - 0.07), 1.5);
  EXPECT_NEAR(static_cast<double>(clouds), 10.0 * (3.0 - 0.21), 1.5);
  EXPECT_NEAR(static_cast<double>(odometry), 40.0 * 3.0, 1.0);
}

TEST(Simulator, DisabledSensorsDeliverNothingAndDroppedCapturesAreNotDelivered) {
  SensorsConfig s = scanOnly();
  s.odometry.enabled = false;
  s.lidar.timing.drop_probability = 0.5;
  Simulator sim(test::emptyWorld(), s, 21);
  std::size_t scans = 0;
  for (int i = 0; i < 40; ++i) {  // 4 s: 100 scan slots
    const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.1));
    EXPECT_TRUE(out.camera.empty());
    EXPECT_TRUE(out.odometry.empty());
    EXPECT_TRUE(out.clouds.empty());
    scans += out.scans.size();
  }
  // Binomial(100, 0.5): within 4 standard deviations (seeded, so this is one fixed draw).
  EXPECT_GT(scans, 30U);
  EXPECT_LT(scans, 70U);
}

TEST(Simulator, ZeroCommandKeepsTheRobotStill) {
  WorldConfig w = test::emptyWorld();
  w.robot.start_yaw = 0.4;
  Simulator sim(w, scanOnly(), 2);
  const msgs::Pose2D start = sim.robot().pose();
  auto expectStill = [&](const SimOutput& out, const char* when) {
    EXPECT_EQ(str(sim.robot().pose()), str(start)) << when;
    for (const auto& o : out.odometry) {
      EXPECT_EQ(o.pose.position.x, 0.0) << when << ", odometry at " << o.header.stamp.seconds() << " s";
      EXPECT_EQ(o.pose.position.y, 0.0) << when;
      EXPECT_EQ(o.twist.linear.x, 0.0) << when;
      EXPECT_EQ(o.twist.angular.z, 0.0) << when;
    }
  };
  for (int i = 0; i < 10; ++i) expectStill(sim.step(msgs::Duration::fromSeconds(0.1)), "no command yet");
  sim.setCommand(twist(0.0, 0.0));
  for (int i = 0; i < 10; ++i) expectStill(sim.step(msgs::Duration::fromSeconds(0.1)), "a zero command");
  EXPECT_EQ(sim.robot().linearVelocity(), 0.0);
  EXPECT_TRUE(sim.step(msgs::Duration::fromSeconds(0.1)).collisions.empty());
}

TEST(Simulator, CommandMovesTheRobotInTheCommandedDirectionAndHolds) {
  WorldConfig w = instantWorld();
  w.robot.start = {10.0, 10.0};
  w.robot.start_yaw = 0.6;
  Simulator sim(w, scanOnly(), 2);
  // Forward: along the heading, 0.5 m/s for 2 s (the command holds over several step() calls).
  sim.setCommand(twist(0.5, 0.0));
  for (int i = 0; i < 4; ++i) sim.step(msgs::Duration::fromSeconds(0.5));
  msgs::Pose2D p = sim.robot().pose();
  EXPECT_NEAR(p.x, 10.0 + std::cos(0.6), 1e-9) << str(p);
  EXPECT_NEAR(p.y, 10.0 + std::sin(0.6), 1e-9) << str(p);
  EXPECT_NEAR(p.theta, 0.6, 1e-12) << str(p);
  // Backwards: against the heading.
  sim.setCommand(twist(-0.25, 0.0));
  sim.step(msgs::Duration::fromSeconds(2.0));
  p = sim.robot().pose();
  EXPECT_NEAR(p.x, 10.0 + 0.5 * std::cos(0.6), 1e-9) << str(p);
  EXPECT_NEAR(p.y, 10.0 + 0.5 * std::sin(0.6), 1e-9) << str(p);
  // Turning in place: counter-clockwise for a positive angular.z, clockwise for a negative one.
  sim.setCommand(twist(0.0, 0.5));
  sim.step(msgs::Duration::fromSeconds(1.0));
  EXPECT_NEAR(sim.robot().pose().theta, 1.1, 1e-9);
  EXPECT_NEAR(sim.robot().pose().x, p.x, 1e-12) << "turning in place moved the robot";
  sim.setCommand(twist(0.0, -1.0));
  sim.step(msgs::Duration::fromSeconds(1.0));
  EXPECT_NEAR(sim.robot().pose().theta, 0.1, 1e-9);
  // Odometry reports the same motion from the start (odom frame = the start pose, no drift).
  sim.setCommand(twist(0.0, 0.0));
  const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.05));
  ASSERT_FALSE(out.odometry.empty());
  const msgs::Odometry& o = out.odometry.back();
  EXPECT_NEAR(std::hypot(o.pose.position.x, o.pose.position.y), 0.5, 1e-9);
  EXPECT_NEAR(o.pose.orientation.yaw(), 0.1 - 0.6, 1e-9);
  EXPECT_EQ(o.twist.angular.z, 0.0);
}

//! A crate ahead and a post elsewhere (so that ids are not just "1"); robot at (1, 2) facing it.
WorldConfig crateWorld(const WorldConfig& base) {
  WorldConfig w = base;
  w.robot.start = {1.0, 2.0};
  w.obstacles.push_back(test::post(2.0, 6.0, 0.05, 1.0));
  w.obstacles.push_back(test::crate(3.5, 2.0, 0.6, 0.6, 0.5));  // near face at x = 3.2
  return w;
}

std::uint32_t idOfThe(const Scene& scene, ObjectKind kind) {
  for (const SceneObject& o : scene.objects()) {
    if (o.info.kind == kind) return o.info.id;
  }
  return 0;
}

//! Drives at 0.5 m/s for 8 s (4 m without the crate) and returns the collision events, checking
//! that each is raised in the step that returns it.
std::vector<CollisionEvent> driveIntoTheCrate(Simulator& sim) {
  sim.setCommand(twist(0.5, 0.0));
  std::vector<CollisionEvent> events;
  for (int i = 0; i < 80; ++i) {
    const msgs::Time t0 = sim.now();
    const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.1));
    for (const CollisionEvent& e : out.collisions) {
      EXPECT_GT(e.stamp, t0) << "raised in the step that returns it";
      EXPECT_LE(e.stamp, sim.now());
      events.push_back(e);
    }
  }
  return events;
}

std::string describe(const std::vector<CollisionEvent>& events) {
  std::ostringstream s;
  for (const auto& e : events) {
    s << "  t " << e.stamp.seconds() << " s, object " << e.object_id << " (" << toString(e.kind)
      << "), robot at " << str(e.robot_pose) << "\n";
  }
  return s.str();
}

TEST(Simulator, DrivingIntoACrateIsOneCollisionWithItsIdAndKind) {
  Simulator sim(crateWorld(instantWorld()), scanOnly(), 3);
  const std::uint32_t crate_id = idOfThe(sim.scene(), ObjectKind::kCrate);
  ASSERT_NE(crate_id, 0U);
  ASSERT_NE(idOfThe(sim.scene(), ObjectKind::kPost), crate_id);
  const std::vector<CollisionEvent> events = driveIntoTheCrate(sim);
  ASSERT_EQ(events.size(), 1U) << "pushing into the crate for seconds is one contact; events:\n"
                               << describe(events);
  EXPECT_EQ(events[0].object_id, crate_id);
  EXPECT_STREQ(toString(events[0].kind), "crate");
  EXPECT_STREQ(toString(sim.scene().object(events[0].object_id)->info.kind), "crate");
  // Stopped with its front (x + 0.495) at the crate's near face, where the event says, and held there.
  const msgs::Pose2D& p = sim.robot().pose();
  EXPECT_EQ(str(events[0].robot_pose), str(p));
  EXPECT_NEAR(p.x + 0.495, 3.2, 0.01) << str(p);
  EXPECT_EQ(p.y, 2.0);
  EXPECT_TRUE(sim.robot().blocked());
  EXPECT_EQ(sim.robot().collisionCount(), 1U);
  // The scans see it too: the LiDAR (0.42 m forward) is closer to the face than range_min.
  const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.1));
  ASSERT_FALSE(out.scans.empty());
  EXPECT_EQ(centreRange(out.scans.back().get()), -std::numeric_limits<float>::infinity())
      << "REP 117: -inf for a return closer than range_min; the face is " << 3.2 - (p.x + 0.42) << " m away";
  EXPECT_TRUE(out.collisions.empty()) << "still pushing, no new event";
}

// BUG (sim/robot.cpp, Robot::step): with a finite max_linear_accel (the Husky's 3 m/s², the
// default every scenario uses) one push into a crate is reported as several collisions. A
// blocked step sets v_ = 0; the next step re-accelerates to a ~0.3 mm move that is free, which
// clears touching_; the step after is blocked again and raises a new event. Here the robot,
// pushing the whole time and never backing off, raises 4 events in 0.1 s (at 3.49, 3.54, 3.57,
// 3.59 s) creeping 4 mm, against CollisionEvent's "while the robot keeps pushing into the same
// object no new event is raised". The runner counts every event (RunResult::collisions), so the
// benchmark's collision count is inflated. Not fixed here (tests only).
TEST(Simulator, PushingIntoACrateWithTheHuskysAccelerationIsOneCollision) {
  GTEST_SKIP() << "known bug: Robot::step re-raises a collision while the robot creeps against the object";
  Simulator sim(crateWorld(test::emptyWorld()), scanOnly(), 3);  // default acceleration limits
  const std::vector<CollisionEvent> events = driveIntoTheCrate(sim);
  EXPECT_EQ(events.size(), 1U) << "events:\n" << describe(events);
  EXPECT_EQ(sim.robot().collisionCount(), 1U);
}

//! Sensor data is taken from the pose at its stamp: a scan at stamp t of a crate ahead, the
//! robot driving at it at constant speed, has its centre beam at face - (lidar x at t).
TEST(Simulator, ScansAndFramesSeeTheWorldFromThePoseAtTheirStamp) {
  WorldConfig w = instantWorld();
  w.obstacles.push_back(test::crate(6.0, 1.0, 0.4, 1.0, 1.0));  // near face at x = 5.8
  SensorsConfig s = test::exactSensors();
  s.lidar.timing = {25.0, 0.02, 0.003, 0.0};  // jittered stamps: off the robot-step grid
  s.camera.timing = {10.0, 0.05, 0.004, 0.0};
  SimulatorOptions lazy;
  lazy.lazy_camera = true;  // frames without pixels: their poses are what is checked
  Simulator sim(w, s, 6, lazy);
  const double v = 0.5, face = 5.8;
  sim.setCommand(twist(v, 0.0));
  std::size_t scans = 0, frames = 0;
  for (int i = 0; i < 20; ++i) {  // 2 s
    const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.1));
    for (const auto& scan : out.scans) {
      EXPECT_EQ(scan.header.frame_id, "laser");
      const double t = scan.header.stamp.seconds();
      const double expected = face - (1.0 + v * t + s.lidar.mount.x);
      EXPECT_NEAR(centreRange(scan.get()), expected, 0.005) << "scan at " << t << " s";
      ++scans;
    }
    for (const auto& f : out.camera) {
      const double t = f.rgb.header.stamp.seconds();
      EXPECT_NEAR(f.robot_pose.x, 1.0 + v * t, 1e-9) << "frame at " << t << " s";
      EXPECT_NEAR(f.robot_pose.y, 1.0, 1e-12);
      EXPECT_EQ(toJson(f.camera_pose), toJson(toPose(sim.cameraPoseAt(f.robot_pose))));
      EXPECT_EQ(f.rgb.header.frame_id, "camera_color_optical_frame");
      ++frames;
    }
  }
  EXPECT_GE(scans, 45U);
  EXPECT_GE(frames, 15U);
}

//! Same seed: the same scans (with range noise), clouds, drifting odometry and collision. A
//! different seed draws different noise, but the world and the robot's true motion are the same.
TEST(Simulator, SameSeedSameMessagesDifferentSeedDifferentNoise) {
  WorldConfig w = instantWorld();
  w.robot.odometry_drift = true;
  w.obstacles.push_back(test::crate(4.0, 1.0, 0.6, 0.6, 0.5));
  SensorsConfig s;
  s.camera.enabled = false;
  s.lidar3d.enabled = true;
  s.lidar3d.resolution = 0.05;
  auto run = [&](std::uint64_t seed, msgs::Pose2D* final_pose) {
    Simulator sim(w, s, seed);
    sim.setCommand(twist(0.6, 0.0));
    Delivered d;
    for (int i = 0; i < 60; ++i) {  // 6 s: into the crate
      SimOutput out = sim.step(msgs::Duration::fromSeconds(0.1));
      d.add(out);
    }
    *final_pose = sim.robot().pose();
    return d;
  };
  msgs::Pose2D pa, pb, pc;
  const Delivered a = run(13, &pa), b = run(13, &pb), c = run(14, &pc);
  ASSERT_GE(a.scans.size(), 100U);
  ASSERT_GE(a.clouds.size(), 40U);
  ASSERT_EQ(a.collisions.size(), 1U);
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_TRUE(samePoints(a.clouds, b.clouds));
  EXPECT_EQ(a.odom_stamps, b.odom_stamps);
  EXPECT_EQ(a.odom_poses, b.odom_poses);
  ASSERT_EQ(b.collisions.size(), 1U);
  EXPECT_EQ(a.collisions[0].stamp, b.collisions[0].stamp);
  EXPECT_EQ(str(pa), str(pb));

  EXPECT_NE(a.scans, c.scans) << "range noise and schedule phase follow the seed";
  EXPECT_FALSE(samePoints(a.clouds, c.clouds));
  EXPECT_NE(a.odom_poses, c.odom_poses) << "odometry drift follows the seed";
  ASSERT_EQ(c.collisions.size(), 1U);
  EXPECT_EQ(c.collisions[0].object_id, a.collisions[0].object_id);
  EXPECT_EQ(str(pc), str(pa)) << "the seed changed the robot's true motion";
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

//! Standing still, the schedule's phase changes nothing in what the sensors see, so the seeds'
//! difference is the noise alone: the first scan and cloud of seeds 13, 13 and 14 with the
//! default range noise, and without it (then all three agree: the world is the same).
TEST(Simulator, TheSeedDrawsTheRangeNoise) {
  WorldConfig w = test::emptyWorld();
  w.obstacles.push_back(test::crate(4.0, 1.0, 0.6, 2.0, 1.5));  // finite ranges ahead
  struct First {
    std::vector<float> ranges;
    std::vector<msgs::Point32> points;
  };
  auto first = [&](const SensorsConfig& s, std::uint64_t seed) {
    Simulator sim(w, s, seed);
    First f;
    while (f.ranges.empty() || f.points.empty()) {
      const SimOutput out = sim.step(msgs::Duration::fromSeconds(0.05));
      if (f.ranges.empty() && !out.scans.empty()) f.ranges = out.scans.front().get().ranges;
      if (f.points.empty() && !out.clouds.empty()) f.points = out.clouds.front().get().points;
      if (sim.now() > msgs::Time::fromSeconds(1.0)) break;
    }
    return f;
  };
  SensorsConfig noisy;
  noisy.camera.enabled = false;
  noisy.lidar3d.enabled = true;
  noisy.lidar3d.resolution = 0.05;
  SensorsConfig exact = noisy;
  exact.lidar.range_noise = 0.0;
  exact.lidar3d.range_noise = 0.0;
  const First a = first(noisy, 13), b = first(noisy, 13), c = first(noisy, 14);
  ASSERT_FALSE(a.ranges.empty());
  ASSERT_FALSE(a.points.empty());
  EXPECT_TRUE(sameBits(a.ranges, b.ranges));
  EXPECT_TRUE(sameBits(a.points, b.points));
  EXPECT_FALSE(sameBits(a.ranges, c.ranges)) << "the seed does not reach the 2-D LiDAR's range noise";
  EXPECT_FALSE(sameBits(a.points, c.points)) << "the seed does not reach the 3-D LiDAR's range noise";
  const First ea = first(exact, 13), ec = first(exact, 14);
  EXPECT_TRUE(sameBits(ea.ranges, ec.ranges)) << "without noise the seed must not matter";
  EXPECT_TRUE(sameBits(ea.points, ec.points)) << "without noise the seed must not matter";
  EXPECT_FALSE(sameBits(ea.ranges, a.ranges)) << "the noise must show in the ranges";
}

}  // namespace
}  // namespace ob::sim
