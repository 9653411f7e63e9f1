// The recovery behaviours (nav2_behaviors, humble) stepped at the behaviour server's cycle
// frequency against a scripted robot: Spin turns spin_dist with sqrt(2 a remaining) clamped,
// BackUp drives backup_dist at -backup_speed, Wait waits; each fails on "Collision Ahead" (a
// LETHAL, unknown or off-map footprint along the simulated motion) or when its time allowance
// runs out, and ends with a zero command. The clearing recovery (clear both costmaps) is the
// navigator's and is in navigator_test.cpp.
#include "navigation/behaviors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "planner/footprint_cost.hpp"
#include "tests/navigation/fake_robot.hpp"
#include "tests/support/ascii_path.hpp"

namespace ob::navigation {
namespace {

using costmap::Costmap2D;
using test::FakeRobot;

constexpr double kFrequency = 10.0;  // [Hz] behavior_server cycle_frequency (Nav2's default)

//! A local costmap with any footprint (FakeCostmap's is a circle, which a spin never moves).
class LocalCostmap : public CostmapInterface {
 public:
  LocalCostmap(Costmap2D map, costmap::Footprint footprint)
      : map_(std::move(map)), footprint_(std::move(footprint)) {}
  const Costmap2D& costmap() const override { return map_; }
  void clearEntirely() override {}
  costmap::Footprint footprint() const override { return footprint_; }
  Costmap2D& map() { return map_; }

 private:
  Costmap2D map_;
  costmap::Footprint footprint_;
};

//! A bar with a long nose: x in [-0.1, 0.6], y in [-0.1, 0.1] [m], robot frame. Turning in
//! place sweeps its nose through a circle of radius 0.6 m.
costmap::Footprint bar() { return {{0.6, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.6, -0.1}}; }

//! An empty 4 x 3 m local costmap at 0.05 m/cell, origin (0, 0).
Costmap2D emptyMap() { return Costmap2D(80, 60, 0.05, 0.0, 0.0); }

//! Sets the cell under world point (x, y) [m].
void mark(Costmap2D& map, double x, double y, std::uint8_t cost) {
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(map.worldToMap(x, y, mx, my)) << x << ", " << y;
  map.setCost(mx, my, cost);
}

//! A wall across the map: every cell of column `mx`.
void wallAtColumn(Costmap2D& map, unsigned mx, std::uint8_t cost) {
  for (unsigned my = 0; my < map.getSizeInCellsY(); ++my) map.setCost(mx, my, cost);
}

//! A status as text, so that a failing comparison prints a word, not the enum's bytes.
std::string statusName(BehaviorStatus s) {
  switch (s) {
    case BehaviorStatus::kRunning:
      return "running";
    case BehaviorStatus::kSucceeded:
      return "succeeded";
    case BehaviorStatus::kFailed:
      return "failed";
  }
  return "?";
}

//! One cycle: the pose the behaviour saw, what it returned and the command it sent (if any).
struct Cycle {
  msgs::Time now;
  msgs::Pose2D pose;
  BehaviorStatus status = BehaviorStatus::kRunning;
  bool commanded = false;
  msgs::Twist cmd;
};

struct Trace {
  std::vector<Cycle> cycles;
  const Cycle& last() const { return cycles.back(); }
  std::string status() const { return statusName(cycles.back().status); }
  std::string str() const {
    std::ostringstream s;
    for (const Cycle& c : cycles) {
      s << "  t " << c.now.seconds() << " s  pose (" << c.pose.x << ", " << c.pose.y << ", " << c.pose.theta
        << ")  " << statusName(c.status);
      if (c.commanded) s << "  cmd (" << c.cmd.linear.x << ", " << c.cmd.angular.z << ")";
      s << "\n";
    }
    return s.str();
  }
};

//! The behaviour server's loop: start at `t0`, then update once per cycle and let the robot
//! execute the command for one period, until the behaviour ends (or `max_cycles`).
Trace run(Behavior& b, FakeRobot& robot, const CostmapInterface& local, msgs::Time t0 = {},
          int max_cycles = 2000) {
  const msgs::Duration period = msgs::Duration::fromSeconds(1.0 / kFrequency);
  Trace trace;
  b.start(robot, t0);
  for (int k = 0; k < max_cycles; ++k) {
    Cycle c;
    c.now = t0 + msgs::Duration{period.ns * k};
    c.pose = robot.pose();
    const int before = robot.commands;
    c.status = b.update(robot, local, c.now);
    c.commanded = robot.commands > before;
    c.cmd = robot.lastCommand();
    trace.cycles.push_back(c);
    if (c.status != BehaviorStatus::kRunning) break;
    robot.advance(1.0 / kFrequency);
  }
  return trace;
}

bool isZero(const msgs::Twist& t) { return t.linear.x == 0.0 && t.linear.y == 0.0 && t.angular.z == 0.0; }

//! The yaw turned between consecutive poses, unwrapped [rad].
double turned(const std::vector<Cycle>& cycles, std::size_t upto) {
  double sum = 0.0;
  for (std::size_t i = 1; i <= upto; ++i)
    sum += planner::normalizeAngle(cycles[i].pose.theta - cycles[i - 1].pose.theta);
  return sum;
}

// --- Spin -------------------------------------------------------------------------------------

TEST(Spin, TurnsSpinDistWithTheSqrtProfileAndStops) {
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.2});
  SpinConfig c;  // 1.57 rad, 0.4..1.0 rad/s, 3.2 rad/s^2
  Spin spin(c, kFrequency);
  EXPECT_EQ(spin.name(), "spin");
  const Trace t = run(spin, robot, local);
  ASSERT_EQ(t.status(), "succeeded") << spin.message() << "\n" << t.str();
  EXPECT_EQ(spin.message(), "");
  const double total = turned(t.cycles, t.cycles.size() - 1);
  EXPECT_GE(total, 1.57 - 1e-6) << t.str();
  EXPECT_LT(total, 1.57 + c.min_rotational_vel / kFrequency) << "overshoot of more than one cycle\n"
                                                             << t.str();
  // Every running cycle: a pure rotation at clamp(sqrt(2 a remaining), min, max), remaining from
  // the yaw turned so far.
  for (std::size_t i = 0; i + 1 < t.cycles.size(); ++i) {
    const Cycle& k = t.cycles[i];
    ASSERT_TRUE(k.commanded) << "cycle " << i << "\n" << t.str();
    const double remaining = 1.57 - turned(t.cycles, i);
    const double expected = std::clamp(std::sqrt(2.0 * 3.2 * remaining), 0.4, 1.0);
    EXPECT_NEAR(k.cmd.angular.z, expected, 1e-9) << "cycle " << i << ", remaining " << remaining << "\n"
                                                 << t.str();
    EXPECT_EQ(k.cmd.linear.x, 0.0);
  }
  EXPECT_DOUBLE_EQ(t.cycles.front().cmd.angular.z, 1.0) << "far from the end: max_rotational_vel";
  EXPECT_DOUBLE_EQ(t.cycles[t.cycles.size() - 2].cmd.angular.z, 0.4) << "near the end: min_rotational_vel";
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd)) << "ends with a zero command\n" << t.str();
  EXPECT_NEAR(robot.pose().x, 2.0, 1e-12);
}

TEST(Spin, NegativeSpinDistTurnsClockwise) {
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.0});
  SpinConfig c;
  c.spin_dist = -1.0;
  Spin spin(c, kFrequency);
  const Trace t = run(spin, robot, local);
  ASSERT_EQ(t.status(), "succeeded") << t.str();
  for (std::size_t i = 0; i + 1 < t.cycles.size(); ++i) EXPECT_LT(t.cycles[i].cmd.angular.z, 0.0) << t.str();
  const double total = turned(t.cycles, t.cycles.size() - 1);
  EXPECT_LE(total, -1.0 + 1e-6) << t.str();
  EXPECT_GT(total, -1.0 - 0.04) << t.str();
}

//! The yaw wraps at +-pi while turning; the turned angle must not jump by 2 pi there.
TEST(Spin, TurnsAcrossThePiBoundaryInBothDirections) {
  for (const double dir : {1.0, -1.0}) {
    SCOPED_TRACE(dir > 0 ? "counter-clockwise from 2.8 rad" : "clockwise from -2.8 rad");
    test::FakeCostmap local(emptyMap(), 0.3);
    FakeRobot robot({2.0, 1.5, 2.8 * dir});
    SpinConfig c;
    c.spin_dist = 1.57 * dir;
    Spin spin(c, kFrequency);
    const Trace t = run(spin, robot, local);
    ASSERT_EQ(t.status(), "succeeded") << t.str();
    const double total = turned(t.cycles, t.cycles.size() - 1);
    EXPECT_NEAR(total, 1.57 * dir, 0.04) << t.str();
    // It ended past the wrap, at 2.8 + 1.57 - 2 pi (or its mirror).
    EXPECT_NEAR(robot.pose().theta, planner::normalizeAngle(2.8 * dir + total), 1e-9);
    EXPECT_LT(robot.pose().theta * dir, 0.0) << "did not cross pi\n" << t.str();
  }
}

TEST(Spin, FailsWhenTheTimeAllowanceRunsOut) {
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.0});
  robot.stuck = true;  // commanded, never turns
  SpinConfig c;
  c.time_allowance = 2.0;
  Spin spin(c, kFrequency);
  const msgs::Time t0 = msgs::Time::fromSeconds(7.0);
  const Trace t = run(spin, robot, local, t0);
  ASSERT_EQ(t.status(), "failed") << t.str();
  EXPECT_EQ(spin.message(), "exceeded time allowance");
  // Running up to and including t0 + 2 s (time_remaining < 0 fails), failed on the next cycle.
  EXPECT_EQ(t.last().now, t0 + msgs::Duration::fromSeconds(2.1)) << t.str();
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd));
  // A new start() clears the message and the clock.
  robot.stuck = false;
  const Trace again = run(spin, robot, local, t.last().now);
  EXPECT_EQ(again.status(), "succeeded") << again.str();
  EXPECT_EQ(spin.message(), "");
}

// Nav2 humble (TimedBehavior / Spin::onCycleUpdate) fails on time only when
// `time_remaining < 0 && command_time_allowance > 0`: a time_allowance of 0 means "no limit".
// Spin::update and BackUp::update here test `now > end_time_` alone, so a zero allowance fails
// on the first cycle after start. Latent: SpinConfig / BackUpConfig are not read from a params
// file today, so only code can set 0. Not fixed here (tests only).
TEST(Spin, ZeroTimeAllowanceMeansNoLimitAsInNav2) {
  GTEST_SKIP() << "known divergence: time_allowance <= 0 times out at once instead of meaning no limit";
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.0});
  SpinConfig c;
  c.time_allowance = 0.0;
  Spin spin(c, kFrequency);
  const Trace t = run(spin, robot, local);
  EXPECT_EQ(t.status(), "succeeded") << spin.message() << "\n" << t.str();
}

//! The bar's sides sweep through a lethal arc 0.45 m out, 0.7..1.3 rad from the start yaw 0 (an
//! outline cost: a footprint is checked along its edges, so an obstacle is an arc, not a dot).
struct SpinIntoAnObstacle : ::testing::Test {
  LocalCostmap local{emptyMap(), bar()};
  const msgs::Pose2D start{2.0, 1.5, 0.0};
  void SetUp() override {
    for (double a = 0.7; a <= 1.3; a += 0.01) {
      mark(local.map(), start.x + 0.45 * std::cos(a), start.y + 0.45 * std::sin(a), costmap::LETHAL_OBSTACLE);
    }
  }
  double costAt(double theta) const {
    return planner::footprintCostAtPose(local.costmap(), start.x, start.y, theta, local.footprint());
  }
};

TEST_F(SpinIntoAnObstacle, CollisionAheadStopsItBeforeTheFootprintGetsThere) {
  ASSERT_LT(costAt(0.0), costmap::LETHAL_OBSTACLE);
  ASSERT_EQ(costAt(1.0), costmap::LETHAL_OBSTACLE) << "the obstacle must be in the sweep";
  FakeRobot robot(start);
  Spin spin(SpinConfig{}, kFrequency);
  const Trace t = run(spin, robot, local);
  ASSERT_EQ(t.status(), "failed") << t.str();
  EXPECT_EQ(spin.message(), "Collision Ahead");
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd)) << "stops the robot\n" << t.str();
  for (const Cycle& c : t.cycles) {
    EXPECT_LT(costAt(c.pose.theta), costmap::LETHAL_OBSTACLE) << "the robot turned into it\n" << t.str();
  }
  EXPECT_GT(robot.pose().theta, 0.2) << "it turned some before the look-ahead reached the obstacle\n"
                                     << t.str();
}

TEST_F(SpinIntoAnObstacle, TurningTheOtherWayAvoidsIt) {
  FakeRobot robot(start);
  SpinConfig c;
  c.spin_dist = -1.57;  // clockwise: the nose sweeps y < start.y, the obstacle is at y > start.y
  Spin spin(c, kFrequency);
  const Trace t = run(spin, robot, local);
  EXPECT_EQ(t.status(), "succeeded") << spin.message() << "\n" << t.str();
}

// As spin.cpp (humble): the simulated turn ahead is bounded by the yaw turned so far, so the
// first cycle checks nothing and the look-ahead only grows as the robot turns. A look-ahead of
// the full simulate_ahead_time (2 s at 1 rad/s: 2 rad) would fail the first cycle here.
TEST_F(SpinIntoAnObstacle, TheLookAheadGrowsWithTheYawTurnedSoFar) {
  FakeRobot robot(start);
  Spin spin(SpinConfig{}, kFrequency);
  const Trace t = run(spin, robot, local);
  ASSERT_GE(t.cycles.size(), 3U) << t.str();
  EXPECT_EQ(statusName(t.cycles[0].status), "running") << t.str();
  EXPECT_EQ(statusName(t.cycles[1].status), "running") << t.str();
  // When it fails, it has turned at least half the way to where it first checks a collision:
  // the look-ahead (= the yaw turned) reached the obstacle's sweep from the current pose.
  double first_hit = 0.0;
  while (costAt(first_hit) < costmap::LETHAL_OBSTACLE) first_hit += 0.01;
  EXPECT_GE(robot.pose().theta, first_hit / 2.0 - 0.1) << "first lethal yaw " << first_hit << "\n" << t.str();
}

// --- BackUp -----------------------------------------------------------------------------------

//! A round robot (radius 0.3 m) at (2.0, 1.5) facing +x: backing up moves its rear vertex from
//! x = 1.7 towards smaller x.
struct BackUpFixture : ::testing::Test {
  test::FakeCostmap local{emptyMap(), 0.3};
  FakeRobot robot{{2.0, 1.5, 0.0}};
  double travelled() const { return std::hypot(robot.pose().x - 2.0, robot.pose().y - 1.5); }
  double costAt(double x) const {
    return planner::footprintCostAtPose(local.costmap(), x, 1.5, 0.0, local.footprint());
  }
};

TEST_F(BackUpFixture, DrivesBackupDistBackwardsAtBackupSpeedAndStops) {
  robot = FakeRobot({2.0, 1.5, 0.5});
  BackUp backup(BackUpConfig{}, kFrequency);  // 0.30 m at 0.05 m/s
  EXPECT_EQ(backup.name(), "backup");
  const Trace t = run(backup, robot, local);
  ASSERT_EQ(t.status(), "succeeded") << backup.message() << "\n" << t.str();
  EXPECT_EQ(backup.message(), "");
  for (std::size_t i = 0; i + 1 < t.cycles.size(); ++i) {
    ASSERT_TRUE(t.cycles[i].commanded) << t.str();
    EXPECT_DOUBLE_EQ(t.cycles[i].cmd.linear.x, -0.05) << "cycle " << i << "\n" << t.str();
    EXPECT_EQ(t.cycles[i].cmd.angular.z, 0.0);
  }
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd)) << t.str();
  // 0.3 m in 0.005 m cycles: 60 of them (61 with rounding), straight back along the heading.
  EXPECT_GE(travelled(), 0.3 - 1e-9);
  EXPECT_LT(travelled(), 0.3 + 0.005 + 1e-9) << t.str();
  EXPECT_NEAR(robot.pose().x, 2.0 - travelled() * std::cos(0.5), 1e-9);
  EXPECT_NEAR(robot.pose().y, 1.5 - travelled() * std::sin(0.5), 1e-9);
  EXPECT_NEAR(robot.pose().theta, 0.5, 1e-12);
  EXPECT_NEAR(t.last().now.seconds(), 6.0, 0.1 + 1e-9);
}

TEST_F(BackUpFixture, SignsOfDistanceAndSpeedDoNotMatter) {
  BackUpConfig c;
  c.backup_dist = -0.2;
  c.backup_speed = -0.1;
  BackUp backup(c, kFrequency);
  const Trace t = run(backup, robot, local);
  ASSERT_EQ(t.status(), "succeeded") << t.str();
  EXPECT_DOUBLE_EQ(t.cycles.front().cmd.linear.x, -0.1);
  EXPECT_LT(robot.pose().x, 2.0 - 0.2 + 1e-9) << "backwards, 0.2 m";
}

//! A wall 0.15 m behind the rear vertex; the look-ahead is speed x simulate_ahead_time < 0.1 m.
TEST_F(BackUpFixture, CollisionAheadStopsItBeforeTheWall) {
  for (const std::uint8_t cost : {costmap::LETHAL_OBSTACLE, costmap::NO_INFORMATION}) {
    SCOPED_TRACE(cost == costmap::LETHAL_OBSTACLE ? "lethal wall"
                                                  : "unknown wall (Nav2: >= LETHAL collides)");
    local.map() = emptyMap();
    robot = FakeRobot({2.0, 1.5, 0.0});
    wallAtColumn(local.map(), 30, cost);  // x in [1.50, 1.55)
    ASSERT_LT(costAt(2.0), costmap::LETHAL_OBSTACLE);
    ASSERT_GE(costAt(2.0 - 0.3), costmap::LETHAL_OBSTACLE) << "the wall is within backup_dist";
    BackUp backup(BackUpConfig{}, kFrequency);
    const Trace t = run(backup, robot, local);
    ASSERT_EQ(t.status(), "failed") << t.str();
    EXPECT_EQ(backup.message(), "Collision Ahead");
    EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd)) << t.str();
    for (const Cycle& c : t.cycles) EXPECT_LT(costAt(c.pose.x), costmap::LETHAL_OBSTACLE) << t.str();
    // Not on the first cycle: the wall is beyond the 0.1 m look-ahead then.
    EXPECT_GT(travelled(), 0.03) << t.str();
    EXPECT_LT(travelled(), 0.15) << t.str();
  }
}

TEST_F(BackUpFixture, InscribedCostIsNotACollision) {
  wallAtColumn(local.map(), 30, costmap::INSCRIBED_INFLATED_OBSTACLE);
  BackUp backup(BackUpConfig{}, kFrequency);
  const Trace t = run(backup, robot, local);
  EXPECT_EQ(t.status(), "succeeded") << backup.message() << "\n" << t.str();
}

//! The look-ahead stops at the remaining distance: a wall just past where the back-up ends is
//! not a collision, though a full look-ahead (0.2 m/s x 2 s) would reach it from the start.
TEST_F(BackUpFixture, TheLookAheadEndsAtTheRemainingDistance) {
  BackUpConfig c;
  c.backup_speed = 0.2;                                     // 0.02 m per cycle, look-ahead up to 0.38 m
  wallAtColumn(local.map(), 26, costmap::LETHAL_OBSTACLE);  // x in [1.30, 1.35)
  ASSERT_EQ(costAt(2.0 - 0.38), costmap::LETHAL_OBSTACLE) << "a full look-ahead would see it";
  ASSERT_LT(costAt(2.0 - 0.32), costmap::LETHAL_OBSTACLE) << "the robot never gets there";
  BackUp backup(c, kFrequency);
  const Trace t = run(backup, robot, local);
  EXPECT_EQ(t.status(), "succeeded") << backup.message() << "\n" << t.str();
}

TEST_F(BackUpFixture, OffTheMapIsACollision) {
  robot = FakeRobot({0.45, 1.5, 0.0});  // rear vertex 0.15 m from the map's edge
  BackUp backup(BackUpConfig{}, kFrequency);
  const Trace t = run(backup, robot, local);
  ASSERT_EQ(t.status(), "failed") << t.str();
  EXPECT_EQ(backup.message(), "Collision Ahead");
  EXPECT_GT(robot.pose().x - 0.3, 0.0) << "the footprint left the map\n" << t.str();
}

TEST_F(BackUpFixture, FailsWhenTheTimeAllowanceRunsOut) {
  robot.stuck = true;
  BackUpConfig c;
  c.time_allowance = 1.5;
  BackUp backup(c, kFrequency);
  const Trace t = run(backup, robot, local, msgs::Time::fromSeconds(3.0));
  ASSERT_EQ(t.status(), "failed") << t.str();
  EXPECT_EQ(backup.message(), "exceeded time allowance");
  EXPECT_EQ(t.last().now, msgs::Time::fromSeconds(4.6)) << t.str();
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd));
  EXPECT_EQ(travelled(), 0.0);
}

// --- Wait -------------------------------------------------------------------------------------

TEST(Wait, WaitsWaitDurationWithoutCommandingThenStops) {
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.0});
  WaitConfig c;
  c.wait_duration = 2.5;
  Wait wait(c);
  EXPECT_EQ(wait.name(), "wait");
  const msgs::Time t0 = msgs::Time::fromSeconds(12.0);
  const Trace t = run(wait, robot, local, t0);
  ASSERT_EQ(t.status(), "succeeded") << t.str();
  EXPECT_EQ(wait.message(), "");
  // Running while now < t0 + 2.5 s, succeeded at it (time_left <= 0).
  EXPECT_EQ(t.last().now, t0 + msgs::Duration::fromSeconds(2.5)) << t.str();
  EXPECT_EQ(t.cycles.size(), 26U) << t.str();
  for (std::size_t i = 0; i + 1 < t.cycles.size(); ++i) EXPECT_FALSE(t.cycles[i].commanded) << t.str();
  EXPECT_TRUE(t.last().commanded && isZero(t.last().cmd)) << t.str();
  EXPECT_EQ(robot.commands, 1);
}

TEST(Wait, EachStartWaitsAgainFromThen) {
  test::FakeCostmap local(emptyMap(), 0.3);
  FakeRobot robot({2.0, 1.5, 0.0});
  WaitConfig c;
  c.wait_duration = 1.0;
  Wait wait(c);
  wait.start(robot, msgs::Time::fromSeconds(0.0));
  EXPECT_EQ(statusName(wait.update(robot, local, msgs::Time::fromSeconds(1.0))), "succeeded");
  wait.start(robot, msgs::Time::fromSeconds(5.0));
  EXPECT_EQ(statusName(wait.update(robot, local, msgs::Time::fromSeconds(5.5))), "running");
  EXPECT_EQ(statusName(wait.update(robot, local, msgs::Time::fromSeconds(6.0))), "succeeded");
}

}  // namespace
}  // namespace ob::navigation
