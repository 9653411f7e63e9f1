// The robot: straight and arc motion against the analytic solution, acceleration limits, a
// collision with a rock that stops it and is reported once, vegetation slow-down, odometry.
#include "sim/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/error.hpp"
#include "sim/collision_world.hpp"
#include "sim/scene.hpp"
#include "sim/simulator.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

struct Rig {
  explicit Rig(const WorldConfig& w, std::uint64_t seed = 1)
      : scene(Scene::build(w, seed)), world(scene), robot(w.robot, scene, world, seed) {}
  Scene scene;
  CollisionWorld world;
  Robot robot;
  msgs::Time t;
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / robot.config().step));
    for (int i = 0; i < n; ++i) {
      t = t + msgs::Duration::fromSeconds(robot.config().step);
      robot.step(t);
    }
  }
};

msgs::Twist twist(double v, double w) {
  msgs::Twist t;
  t.linear.x = v;
  t.angular.z = w;
  return t;
}

WorldConfig instantWorld() {
  WorldConfig w = test::emptyWorld(40, 40);
  w.robot.start = {5, 5};
  w.robot.start_yaw = 0.3;
  w.robot.max_linear_accel = 1e6;  // reach the command in one step: the analytic solution is exact
  w.robot.max_angular_accel = 1e6;
  return w;
}

TEST(Robot, StraightLineMatchesTheAnalyticSolution) {
  Rig r(instantWorld());
  r.robot.setCommand(twist(0.8, 0.0));
  r.run(10.0);
  const msgs::Pose2D& p = r.robot.pose();
  EXPECT_NEAR(p.x, 5 + 8.0 * std::cos(0.3), 1e-9);
  EXPECT_NEAR(p.y, 5 + 8.0 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(p.theta, 0.3, 1e-12);
}

TEST(Robot, NonFiniteCommandIsRejectedAndTheOldOneHolds) {
  Rig r(instantWorld());
  r.robot.setCommand(twist(0.8, 0.0));
  const double nan = std::nan(""), inf = INFINITY;
  for (const msgs::Twist& bad : {twist(nan, 0.0), twist(0.0, nan), twist(inf, 0.0), twist(0.0, -inf)}) {
    EXPECT_THROW(r.robot.setCommand(bad), std::invalid_argument);
  }
  r.run(1.0);
  EXPECT_NEAR(r.robot.pose().x, 5 + 0.8 * std::cos(0.3), 1e-9) << "a rejected command changed the robot";
  EXPECT_TRUE(std::isfinite(r.robot.pose().y));
}

TEST(Robot, ArcMatchesTheAnalyticCircle) {
  Rig r(instantWorld());
  const double v = 0.5, w = 0.25, T = 7.0;  // radius 2 m
  r.robot.setCommand(twist(v, w));
  r.run(T);
  const double th = 0.3 + w * T;
  const msgs::Pose2D& p = r.robot.pose();
  EXPECT_NEAR(p.x, 5 + v / w * (std::sin(th) - std::sin(0.3)), 1e-9);
  EXPECT_NEAR(p.y, 5 - v / w * (std::cos(th) - std::cos(0.3)), 1e-9);
  EXPECT_NEAR(p.theta, th, 1e-9);
  // Odometry without drift is the same motion in the odom frame (start pose = origin).
  const msgs::Odometry o = r.robot.odometry(r.t);
  const double dx = p.x - 5, dy = p.y - 5;
  EXPECT_NEAR(o.pose.position.x, std::cos(0.3) * dx + std::sin(0.3) * dy, 1e-9);
  EXPECT_NEAR(o.pose.position.y, -std::sin(0.3) * dx + std::cos(0.3) * dy, 1e-9);
  EXPECT_NEAR(o.pose.orientation.yaw(), w * T, 1e-9);
  EXPECT_EQ(o.header.frame_id, "odom");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_NEAR(o.twist.linear.x, v, 1e-12);
}

TEST(Robot, AccelerationAndVelocityLimits) {
  WorldConfig w = test::emptyWorld(40, 40);
  w.robot.start = {5, 5};
  w.robot.max_linear_accel = 0.5;
  Rig r(w);
  r.robot.setCommand(twist(3.0, 0.0));  // clamped to 1 m/s
  r.run(1.0);
  EXPECT_NEAR(r.robot.linearVelocity(), 0.5, 1e-9);
  r.run(3.0);
  EXPECT_NEAR(r.robot.linearVelocity(), 1.0, 1e-9);
  // Distance: ramp 0 → 1 m/s over 2 s (1 m, discretised: Σ a·dt·k·dt) then 2 s at 1 m/s.
  const double dt = w.robot.step;
  double ramp = 0;
  for (int k = 1; k <= 200; ++k) ramp += std::min(1.0, 0.5 * dt * k) * dt;
  EXPECT_NEAR(r.robot.pose().x, 5 + ramp + 2.0, 1e-9);
}

TEST(Robot, CollisionWithARockStopsItAndIsReportedOnce) {
  WorldConfig w = instantWorld();
  w.robot.start_yaw = 0.0;
  w.obstacles.push_back(test::rock(8, 5, 0.5, 0.5, 0.3));
  Rig r(w);
  r.robot.setCommand(twist(0.5, 0.0));
  std::vector<CollisionEvent> events;
  for (int i = 0; i < 1000; ++i) {  // 10 s: it would drive 5 m without the rock
    r.run(0.01);
    for (const auto& e : r.robot.takeCollisionEvents()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].kind, ObjectKind::kRock);
  EXPECT_EQ(r.scene.object(events[0].object_id)->info.kind, ObjectKind::kRock);
  EXPECT_TRUE(r.robot.blocked());
  EXPECT_EQ(r.robot.linearVelocity(), 0.0);
  // Stopped with its front (x + 0.495) at the rock's near side (about 8 - 0.25, lumpy).
  EXPECT_GT(r.robot.pose().x + 0.495, 8 - 0.25 * 1.2);
  EXPECT_LT(r.robot.pose().x + 0.495, 8 - 0.25 * 0.8);
  // Backing off frees it; driving in again is a new event.
  r.robot.setCommand(twist(-0.5, 0.0));
  r.run(1.0);
  EXPECT_FALSE(r.robot.blocked());
  EXPECT_TRUE(r.robot.takeCollisionEvents().empty());
  r.robot.setCommand(twist(0.5, 0.0));
  r.run(3.0);
  EXPECT_EQ(r.robot.takeCollisionEvents().size(), 1U);
  EXPECT_EQ(r.robot.collisionCount(), 2U);
}

TEST(Robot, GrassIsPassableAndSlowsItDown) {
  WorldConfig w = instantWorld();
  w.robot.start_yaw = 0.0;
  PatchConfig g = test::grass(7, 2, 12, 8, 60, 0.4, 0.05);
  g.slowdown = 0.5;
  w.patches.push_back(g);
  Rig r(w);
  r.robot.setCommand(twist(1.0, 0.0));
  r.run(1.0);  // 1 m, still before the grass (front at 6.495)
  EXPECT_DOUBLE_EQ(r.robot.slowdown(), 1.0);
  r.run(2.0);  // into the grass
  EXPECT_DOUBLE_EQ(r.robot.slowdown(), 0.5);
  EXPECT_NEAR(r.robot.linearVelocity(), 0.5, 1e-12);
  EXPECT_FALSE(r.robot.blocked());
  EXPECT_EQ(r.robot.collisionCount(), 0U);
  r.run(10.0);
  EXPECT_GT(r.robot.pose().x, 12.0);  // through it
}

TEST(Robot, OdometryDriftIsSeededAndBounded) {
  WorldConfig w = instantWorld();
  w.robot.odometry_drift = true;
  Rig a(w, 3), b(w, 3), c(w, 4);
  for (Rig* r : {&a, &b, &c}) {
    r->robot.setCommand(twist(0.6, 0.1));
    r->run(20.0);
  }
  const msgs::Odometry oa = a.robot.odometry(a.t), ob = b.robot.odometry(b.t), oc = c.robot.odometry(c.t);
  EXPECT_EQ(oa.pose.position.x, ob.pose.position.x);
  EXPECT_EQ(oa.pose.position.y, ob.pose.position.y);
  EXPECT_NE(oa.pose.position.x, oc.pose.position.x);
  // Ground truth is the same for all three; odometry is off it, but by metres, not tens.
  EXPECT_EQ(a.robot.pose().x, c.robot.pose().x);
  const double dx = oa.pose.position.x, dy = oa.pose.position.y;
  EXPECT_GT(std::hypot(dx, dy), 1.0);
  EXPECT_LT(std::abs(std::hypot(dx, dy) - std::hypot(a.robot.pose().x - 5, a.robot.pose().y - 5)), 3.0);
}

TEST(Robot, OdometrySlipsWithTheVegetationsDragAndInTurns) {
  // No random drift: the slip alone, against the analytic over-read.
  WorldConfig w = instantWorld();
  w.robot.start_yaw = 0.0;
  w.patches.push_back(test::grass(6, 3, 20, 7, 20, 0.3, 0.0));
  w.patches.back().slowdown = 0.5;
  w.robot.odom_drag_slip = 0.2;  // over-reads by 0.2 × (1 − 0.5) = 10 % in the grass
  w.robot.odom_turn_slip = 0.05;
  Rig r(w);
  r.robot.setCommand(twist(1.0, 0.0));
  r.run(3.0);
  const double true_dx = r.robot.pose().x - 5.0;
  const double odom_dx = r.robot.odometry(r.t).pose.position.x;
  ASSERT_GT(true_dx, 1.5);
  // Outside the grass (the first metre) the odometry is exact; inside it reads 10 % more.
  const double in_grass = true_dx - (6.0 - 0.495 - 5.0);  // the front of the footprint enters at x = 6
  EXPECT_GT(odom_dx, true_dx + 0.09 * in_grass) << "true " << true_dx << " odom " << odom_dx;
  EXPECT_LT(odom_dx, true_dx + 0.11 * in_grass + 0.01) << "true " << true_dx << " odom " << odom_dx;

  // Turning in place outside vegetation: 5 % more yaw than turned.
  Rig t(instantWorld());
  t.robot.setCommand(twist(0.0, 0.5));
  t.run(1.0);
  const double turned = t.robot.pose().theta - 0.3;
  EXPECT_NEAR(t.robot.odometry(t.t).pose.orientation.yaw(), turned, 1e-12);  // slip off: exact
  WorldConfig ws = instantWorld();
  ws.robot.odom_turn_slip = 0.05;
  Rig u(ws);
  u.robot.setCommand(twist(0.0, 0.5));
  u.run(1.0);
  EXPECT_NEAR(u.robot.odometry(u.t).pose.orientation.yaw(), 1.05 * turned, 1e-9);
}

TEST(Robot, AStartInsideASolidObjectIsAScenarioError) {
  WorldConfig w = test::emptyWorld();
  w.file = "w.yaml";
  w.robot.line = 12;
  w.robot.start = {5, 5};
  w.obstacles.push_back(test::post(5.3, 5.1, 0.05, 1.0));
  SensorsConfig s;
  s.camera.enabled = false;
  try {
    Simulator sim(w, s, 3);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              "w.yaml:12: world.robot.start: expected a pose clear of SOLID objects, got one inside post 2 "
              "(seed 3)");
  }
}

TEST(Robot, SimulatorRejectsANonFiniteCommand) {
  SensorsConfig s;
  s.camera.enabled = false;
  Simulator sim(instantWorld(), s, 1);
  EXPECT_THROW(sim.setCommand(twist(std::nan(""), 0.0)), std::invalid_argument);
  EXPECT_NO_THROW(sim.setCommand(twist(0.5, 0.1)));
}

TEST(Robot, FollowsTheGroundSlope) {
  WorldConfig w = instantWorld();
  w.ground.slope_x = 0.1;
  Rig r(w);
  const Eigen::Isometry3d t = r.robot.pose3d();
  EXPECT_NEAR(t.translation().z(), 0.5, 1e-12);  // 0.1 * x with x = 5
  EXPECT_NEAR(t.linear().col(2).dot(r.scene.ground().normal()), 1.0, 1e-12);
  EXPECT_NEAR(t.linear().col(0).dot(r.scene.ground().normal()), 0.0, 1e-12);
}

}  // namespace
}  // namespace ob::sim
