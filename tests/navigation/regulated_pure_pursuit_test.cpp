// Regulated Pure Pursuit on a perfect unicycle: convergence on straight and curved paths, the
// regulations, rotate-to-heading and the collision look-ahead.
#include "navigation/regulated_pure_pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "msgs/pose2d.hpp"
#include "tests/navigation/fake_robot.hpp"

namespace ob::navigation {
namespace {

planner::Path straightPath(double x0, double x1, double y, double step = 0.05) {
  planner::Path p;
  for (double x = x0; x <= x1 + 1e-9; x += step) p.poses.push_back({x, y, 0.0});
  return p;
}

planner::Path arcPath(double radius, double angle, double step = 0.05) {
  // Counter-clockwise arc from (0, 0) heading +x, centre (0, radius).
  planner::Path p;
  const int n = static_cast<int>(radius * angle / step);
  for (int i = 0; i <= n; ++i) {
    const double a = angle * i / n;
    p.poses.push_back({radius * std::sin(a), radius - radius * std::cos(a), a});
  }
  return p;
}

//! Distance from a point to the polyline [m].
double crossTrack(const planner::Path& path, double x, double y) {
  double best = 1e9;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto& a = path.poses[i - 1];
    const auto& b = path.poses[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - (a.x + t * dx), y - (a.y + t * dy)));
  }
  return best;
}

struct FollowRun {
  bool reached = false;
  double max_cross_track = 0.0;
  double max_speed = 0.0;
  double min_cruise_speed = 1e9;  // while farther than 0.7 m from the end (no approach scaling)
  int steps = 0;
};

FollowRun follow(const planner::Path& path, msgs::Pose2D start, const test::FakeCostmap& local,
                 RegulatedPurePursuitConfig c = {}, double settle_from = 0.0) {
  RegulatedPurePursuit rpp(c, 20.0);
  rpp.setPlan(path);
  test::FakeRobot robot(start);
  FollowRun run;
  const msgs::Pose2D end = path.poses.back();
  for (int i = 0; i < 20 * 120; ++i) {
    const auto pose = robot.pose();
    if (std::hypot(pose.x - end.x, pose.y - end.y) < 0.25 &&
        std::abs(planner::shortestAngularDistance(pose.theta, end.theta)) < 0.25) {
      run.reached = true;
      break;
    }
    const ControlResult r = rpp.computeVelocityCommands(pose, robot.velocity(), local, 0.25);
    EXPECT_EQ(r.status, ControlResult::Status::kOk) << r.message;
    if (r.status != ControlResult::Status::kOk) break;
    robot.command(r.cmd);
    robot.advance(0.05);
    ++run.steps;
    const auto p = robot.pose();
    const double travelled = std::hypot(p.x - start.x, p.y - start.y);
    if (travelled >= settle_from)
      run.max_cross_track = std::max(run.max_cross_track, crossTrack(path, p.x, p.y));
    run.max_speed = std::max(run.max_speed, r.cmd.linear.x);
    if (std::hypot(p.x - end.x, p.y - end.y) > 0.7 && r.cmd.linear.x > 0.0) {
      run.min_cruise_speed = std::min(run.min_cruise_speed, r.cmd.linear.x);
    }
  }
  return run;
}

test::FakeCostmap freeLocalCostmap() {
  return test::FakeCostmap(costmap::Costmap2D(200, 200, 0.05, -3.0, -5.0), 0.2);
}

TEST(RegulatedPurePursuit, ConvergesOntoAStraightPathFromAnOffset) {
  const auto local = freeLocalCostmap();
  const planner::Path path = straightPath(0.0, 6.0, 0.0);
  const FollowRun r = follow(path, {0.0, 0.2, 0.0}, local, {}, 2.0);
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.max_cross_track, 0.02) << "after the first 2 m";
  EXPECT_NEAR(r.max_speed, 0.5, 1e-9) << "desired_linear_vel";
  EXPECT_NEAR(r.min_cruise_speed, 0.5, 0.05) << "a straight path needs no regulation";
}

TEST(RegulatedPurePursuit, FollowsACurveWithoutRegulationAboveTheMinRadius) {
  const auto local = freeLocalCostmap();
  const planner::Path path = arcPath(2.0, M_PI / 2);
  const FollowRun r = follow(path, {0.0, 0.0, 0.0}, local);
  EXPECT_TRUE(r.reached);
  // Pure pursuit cuts the corner by about L^2 / (8 R) = 0.0225 m with L = 0.6, R = 2.
  EXPECT_LT(r.max_cross_track, 0.04);
  EXPECT_GT(r.min_cruise_speed, 0.45);
}

TEST(RegulatedPurePursuit, CurvatureRegulationSlowsOnATightArc) {
  const auto local = freeLocalCostmap();
  const planner::Path path = arcPath(0.5, M_PI);
  const FollowRun r = follow(path, {0.0, 0.0, 0.0}, local);
  EXPECT_TRUE(r.reached);
  // radius ~0.5 < 0.9: v = 0.5 * (1 - 0.4 / 0.9) ~ 0.28, never below the 0.25 floor.
  EXPECT_LT(r.min_cruise_speed, 0.35);
  EXPECT_GE(r.min_cruise_speed, 0.25 - 1e-9);
  RegulatedPurePursuitConfig off;
  off.use_regulated_linear_velocity_scaling = false;
  EXPECT_GT(follow(path, {0.0, 0.0, 0.0}, local, off).min_cruise_speed, 0.45);
}

TEST(RegulatedPurePursuit, RotatesInPlaceTowardsAPathBehind) {
  const auto local = freeLocalCostmap();
  RegulatedPurePursuit rpp;
  rpp.setPlan(straightPath(0.0, 3.0, 0.0));
  const ControlResult r = rpp.computeVelocityCommands({0.0, 0.0, M_PI}, {}, local, 0.25);
  ASSERT_EQ(r.status, ControlResult::Status::kOk);
  EXPECT_DOUBLE_EQ(r.cmd.linear.x, 0.0);
  // From standstill the angular speed is limited by max_angular_accel * dt = 3.2 / 20.
  EXPECT_NEAR(std::abs(r.cmd.angular.z), 0.16, 1e-9);
  const FollowRun run = follow(straightPath(0.0, 3.0, 0.0), {0.0, 0.0, M_PI}, local);
  EXPECT_TRUE(run.reached);
}

TEST(RegulatedPurePursuit, ProximityRegulationSlowsNearObstacles) {
  auto local = freeLocalCostmap();
  // The robot's cell and its surroundings at cost 150: about 0.5 m from a lethal cell.
  for (unsigned y = 90; y < 110; ++y) {
    for (unsigned x = 50; x < 70; ++x) local.map().setCost(x, y, 150);
  }
  RegulatedPurePursuit rpp;
  rpp.setPlan(straightPath(0.0, 3.0, 0.0));
  const auto pose = msgs::Pose2D{0.0, 0.0, 0.0};
  const ControlResult r = rpp.computeVelocityCommands(pose, {}, local, 0.25);
  ASSERT_EQ(r.status, ControlResult::Status::kOk);
  // d = -ln(150/252)/3 + 0.2 (inscribed radius of the 16-gon ~ 0.197) ~ 0.37 m < 0.6 m
  EXPECT_LT(r.cmd.linear.x, 0.5 * 0.37 / 0.6 + 0.02);
  EXPECT_GT(r.cmd.linear.x, 0.25);
}

TEST(RegulatedPurePursuit, ApproachScalingSlowsBeforeTheEnd) {
  const auto local = freeLocalCostmap();
  RegulatedPurePursuit rpp;
  rpp.setPlan(straightPath(0.0, 0.4, 0.0));
  const ControlResult r = rpp.computeVelocityCommands({0.0, 0.0, 0.0}, {}, local, 0.25);
  ASSERT_EQ(r.status, ControlResult::Status::kOk);
  // 0.4 m left of a 0.6 m approach distance: 0.5 * 0.4 / 0.6.
  EXPECT_NEAR(r.cmd.linear.x, 0.5 * 0.4 / 0.6, 1e-6);
}

TEST(RegulatedPurePursuit, DetectsACollisionAhead) {
  auto local = freeLocalCostmap();
  unsigned mx, my;
  ASSERT_TRUE(local.costmap().worldToMap(0.5, 0.0, mx, my));
  for (unsigned y = my - 4; y <= my + 4; ++y) local.map().setCost(mx, y, costmap::LETHAL_OBSTACLE);
  RegulatedPurePursuit rpp;
  rpp.setPlan(straightPath(0.0, 3.0, 0.0));
  const ControlResult r = rpp.computeVelocityCommands({0.0, 0.0, 0.0}, {}, local, 0.25);
  EXPECT_EQ(r.status, ControlResult::Status::kCollisionAhead);
  RegulatedPurePursuitConfig c;
  c.use_collision_detection = false;
  RegulatedPurePursuit blind(c);
  blind.setPlan(straightPath(0.0, 3.0, 0.0));
  EXPECT_EQ(blind.computeVelocityCommands({0.0, 0.0, 0.0}, {}, local, 0.25).status,
            ControlResult::Status::kOk);
}

TEST(RegulatedPurePursuit, PrunesThePassedPartOfThePlan) {
  const auto local = freeLocalCostmap();
  RegulatedPurePursuit rpp;
  rpp.setPlan(straightPath(0.0, 3.0, 0.0));
  const std::size_t before = rpp.plan().size();
  rpp.computeVelocityCommands({1.0, 0.0, 0.0}, {}, local, 0.25);
  EXPECT_EQ(rpp.plan().size(), before - 20);  // poses at x < 1.0 are gone
  EXPECT_EQ(RegulatedPurePursuit().computeVelocityCommands({0, 0, 0}, {}, local, 0.25).status,
            ControlResult::Status::kFailed);
}

TEST(RegulatedPurePursuit, FollowsAMapFramePlanFromTheOdomFrameThroughMapToOdom) {
  // The robot in odom at (0.5, 0.3, 0.1); odom lies at (2, -1, 0.4) in map. The plan, given in map,
  // must give the command it gives when the same plan is handed over already in odom.
  const auto local = freeLocalCostmap();
  const msgs::Pose2D map_to_odom{2.0, -1.0, 0.4};
  const planner::Path in_odom = arcPath(3.0, 1.0);
  planner::Path in_map;
  for (const auto& p : in_odom.poses) in_map.poses.push_back(msgs::compose(map_to_odom, p));
  const msgs::Pose2D robot_in_odom{0.5, 0.3, 0.1};
  RegulatedPurePursuit a, b;
  a.setPlan(in_map);
  b.setPlan(in_odom);
  const ControlResult ra = a.computeVelocityCommands(robot_in_odom, {}, local, 0.25, map_to_odom);
  const ControlResult rb = b.computeVelocityCommands(robot_in_odom, {}, local, 0.25);
  ASSERT_EQ(ra.status, ControlResult::Status::kOk) << ra.message;
  EXPECT_NEAR(ra.cmd.linear.x, rb.cmd.linear.x, 1e-9);
  EXPECT_NEAR(ra.cmd.angular.z, rb.cmd.angular.z, 1e-9);
  EXPECT_NEAR(ra.carrot.x, rb.carrot.x, 1e-9);
  EXPECT_NEAR(ra.carrot.y, rb.carrot.y, 1e-9);
  EXPECT_EQ(a.plan().size(), b.plan().size()) << "pruned in the plan's frame alike";
  // Without the transform the robot would be taken for (0.5, 0.3) in map: another command.
  RegulatedPurePursuit c;
  c.setPlan(in_map);
  const ControlResult rc = c.computeVelocityCommands(robot_in_odom, {}, local, 0.25);
  EXPECT_GT(std::abs(rc.cmd.angular.z - rb.cmd.angular.z) + std::abs(rc.cmd.linear.x - rb.cmd.linear.x),
            1e-3);
}

TEST(RegulatedPurePursuitConfig, ReadsNav2NamesAndRejectsReversing) {
  const auto ok = YamlParams::fromString(
      "plugin: nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController\n"
      "desired_linear_vel: 0.8\nlookahead_dist: 0.7\nuse_velocity_scaled_lookahead_dist: true\n",
      "nav2.yaml");
  const auto c = RegulatedPurePursuitConfig::fromParams(ok);
  EXPECT_DOUBLE_EQ(c.desired_linear_vel, 0.8);
  EXPECT_TRUE(c.use_velocity_scaled_lookahead_dist);
  EXPECT_THROW(RegulatedPurePursuitConfig::fromParams(YamlParams::fromString("allow_reversing: true\n")),
               UserError);
  EXPECT_THROW(RegulatedPurePursuitConfig::fromParams(YamlParams::fromString("desired_linear_vell: 1\n")),
               UserError);
}

}  // namespace
}  // namespace ob::navigation
