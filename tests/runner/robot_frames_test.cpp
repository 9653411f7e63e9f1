// runner/robot_frames: the robot's estimated transform tree — perfect is the ground truth exactly,
// the odometry drifts under a fixed map → odom, a localiser pulls the estimate back, map → odom is
// looked up at a stamp, and base_link carries the body's roll and pitch where the ground is not level.
#include "runner/robot_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulator.hpp"

namespace ob::runner {
namespace {

sim::WorldConfig field(double slope_x = 0.0) {
  sim::WorldConfig w;
  w.file = "test";
  w.ground.size = {40.0, 20.0};
  w.ground.slope_x = slope_x;
  w.rows.count = 0;
  w.robot.start = {5.0, 10.0};
  w.robot.odom_turn_slip = 0.2;  // the odometry over-reads every turn by 20 %
  return w;
}

sim::SensorsConfig noSensors() {
  sim::SensorsConfig s;
  s.camera.enabled = false;
  s.lidar.enabled = false;
  return s;
}

//! Drives an arc for `seconds`, stepping the frames after every sim step as the run loop does.
void drive(sim::Simulator& sim, RobotFrames& frames, double seconds) {
  msgs::Twist cmd;
  cmd.linear.x = 0.8;
  cmd.angular.z = 0.3;
  sim.setCommand(cmd);
  const int n = static_cast<int>(std::lround(seconds / sim.stepDuration().seconds()));
  for (int i = 0; i < n; ++i) {
    const sim::SimOutput out = sim.step(sim.stepDuration());
    frames.step(sim.now(), out.odometry);
  }
}

TEST(RobotFrames, PerfectIsTheGroundTruthAndMapIsOdom) {
  sim::Simulator sim(field(), noSensors(), 1);
  RobotFrames frames({}, sim, 1);
  drive(sim, frames, 5.0);
  const msgs::Pose2D truth = sim.robot().pose();
  EXPECT_EQ(frames.odomPose().x, truth.x);
  EXPECT_EQ(frames.mapPose().y, truth.y);
  EXPECT_EQ(frames.mapPose().theta, truth.theta);
  EXPECT_TRUE(msgs::isIdentity(frames.mapToOdom()));
  EXPECT_EQ(frames.translationError(truth), 0.0);
  EXPECT_FALSE(frames.worldFromEstimated(truth, true).has_value());
  // Level ground: the pose handed to the pipeline is planar, exactly as before frames existed.
  const msgs::Pose p = frames.withAttitude(truth);
  EXPECT_EQ(p.position.z, 0.0);
  EXPECT_EQ(p.orientation.w, msgs::Quaternion::fromYaw(truth.theta).w);
  EXPECT_EQ(p.orientation.x, 0.0);
}

TEST(RobotFrames, OdometryDriftsAndALocaliserPullsTheEstimateBack) {
  sim::LocalisationConfig odometry;
  odometry.mode = sim::LocalisationMode::kOdometry;
  sim::LocalisationConfig corrected;
  corrected.mode = sim::LocalisationMode::kCorrected;
  corrected.sigma_xy = corrected.sigma_yaw = 0.0;
  corrected.update_min_d = corrected.update_min_a = 0.0;
  sim::Simulator a(field(), noSensors(), 1), b(field(), noSensors(), 1);
  RobotFrames drifting(odometry, a, 1), fixed(corrected, b, 1);
  drive(a, drifting, 5.0);
  drive(b, fixed, 5.0);
  const msgs::Pose2D truth = a.robot().pose();
  // 1.5 rad turned, 1.8 rad read: the estimate is off by metres' worth of heading.
  EXPECT_GT(drifting.yawError(truth), 0.25);
  EXPECT_GT(drifting.translationError(truth), 0.2);
  // The noiseless localiser corrected at its last 10 Hz slot: the odometry since then only.
  EXPECT_LT(fixed.translationError(b.robot().pose()), 0.01);
  EXPECT_LT(fixed.yawError(b.robot().pose()), 0.01);
  EXPECT_GT(fixed.corrections(), 40U);
  // map → odom at a stamp in the kept history, none before it.
  const auto at = fixed.mapToOdomAt(b.now() - msgs::Duration::fromSeconds(2.0));
  ASSERT_TRUE(at.has_value());
  EXPECT_GT(std::hypot(at->x - fixed.mapToOdom().x, at->y - fixed.mapToOdom().y) +
                std::abs(at->theta - fixed.mapToOdom().theta),
            1e-3)
      << "the localiser moved map → odom in those 2 s";
  EXPECT_FALSE(fixed.mapToOdomAt(b.now() - msgs::Duration::fromSeconds(11.0)).has_value());
  // Where a map cell really lies: the truth composed with the inverse of the estimate.
  const auto w = drifting.worldFromEstimated(truth, true);
  ASSERT_TRUE(w.has_value());
  const msgs::Pose2D back = msgs::compose(*w, drifting.mapPose());
  EXPECT_NEAR(back.x, truth.x, 1e-9);
  EXPECT_NEAR(back.theta, truth.theta, 1e-9);
}

TEST(RobotFrames, OnASlopeBaseLinkCarriesTheBodysPitch) {
  sim::Simulator sim(field(0.1), noSensors(), 1);  // rising 10 % along +x; the robot faces +x
  RobotFrames frames({}, sim, 1);
  const msgs::Pose p = frames.withAttitude(sim.robot().pose());
  // The body's x axis rises with the slope: nose up, pitch -atan(0.1) in REP 103's convention.
  const msgs::Quaternion& q = p.orientation;
  const double x_axis_z = 2.0 * (q.x * q.z - q.w * q.y);
  EXPECT_NEAR(x_axis_z, 0.1 / std::sqrt(1.01), 1e-6);
  EXPECT_NEAR(q.yaw(), 0.0, 1e-9);
  EXPECT_EQ(p.position.z, 0.0) << "odom has no height: wheel odometry and an IMU give none";
}

}  // namespace
}  // namespace ob::runner
