// The navigator's behaviour tree semantics with a scripted fake robot and costmaps.
#include "navigation/navigator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "planner/grid_planners.hpp"
#include "planner/ompl_planner.hpp"
#include "tests/navigation/fake_robot.hpp"
#include "tests/support/ascii_path.hpp"
#include "tests/support/helpers.hpp"

namespace ob::navigation {
namespace {

using costmap::Costmap2D;

//! A 10 x 3 m corridor at 0.05 m, walls along both long sides (one cell lethal, then a band of
//! inscribed cells: a circular robot of radius 0.2 m on an inflated map).
Costmap2D corridor() {
  Costmap2D map(200, 60, 0.05, 0.0, 0.0);
  for (unsigned x = 0; x < 200; ++x) {
    for (unsigned y = 0; y < 60; ++y) {
      if (y == 0 || y == 59) {
        map.setCost(x, y, costmap::LETHAL_OBSTACLE);
      } else if (y <= 4 || y >= 55) {
        map.setCost(x, y, costmap::INSCRIBED_INFLATED_OBSTACLE);
      }
    }
  }
  return map;
}

//! A wall across the corridor at x = 5 m.
void addCrossWall(Costmap2D& map) {
  for (unsigned y = 0; y < 60; ++y) {
    for (unsigned x = 98; x <= 102; ++x)
      map.setCost(x, y, x == 100 ? costmap::LETHAL_OBSTACLE : costmap::INSCRIBED_INFLATED_OBSTACLE);
  }
}

struct Scenario {
  test::FakeRobot robot{{1.0, 1.5, 0.0}};
  test::FakeCostmap global{corridor(), 0.2};
  test::FakeCostmap local{corridor(), 0.2};
  planner::SmacPlanner2D planner;
  planner::GlobalPlanner* other_planner = nullptr;  // used instead of `planner` when set
  NavigatorConfig config;
  std::unique_ptr<Navigator> nav;
  double t = 0.0;

  //! Steps the loop at 100 Hz until the navigator ends or `limit` [s] of sim time pass.
  NavState run(msgs::Pose2D goal, double limit = 300.0) {
    nav = std::make_unique<Navigator>(config, other_planner ? *other_planner : planner, robot, global, local);
    nav->setGoal(goal, msgs::Time::fromSeconds(t));
    const double dt = 0.01;
    while (t < limit) {
      const NavState s = nav->step(msgs::Time::fromSeconds(t));
      if (s != NavState::kNavigating) return s;
      robot.advance(dt);
      t += dt;
    }
    return nav->state();
  }

  std::string eventLog() const {
    std::ostringstream out;
    for (const auto& e : nav->events()) out << navEventToJson(e) << "\n";
    return out.str();
  }

  int count(NavEventType type, const std::string& detail = "") const {
    int n = 0;
    for (const auto& e : nav->events()) n += e.type == type && (detail.empty() || e.detail == detail);
    return n;
  }
};

TEST(Navigator, ReachesAGoalInAnOpenCorridor) {
  Scenario s;
  const msgs::Pose2D goal{8.0, 1.5, 0.5};
  ASSERT_EQ(s.run(goal), NavState::kSucceeded) << s.eventLog();
  const auto pose = s.robot.pose();
  EXPECT_LT(std::hypot(pose.x - goal.x, pose.y - goal.y), 0.25);
  EXPECT_LT(std::abs(planner::shortestAngularDistance(pose.theta, goal.theta)), 0.25);
  EXPECT_EQ(s.nav->stats().recoveries, 0);
  EXPECT_EQ(s.nav->stats().plan_failures, 0);
  // Replanning at 1 Hz: one plan per second of the ~15 s drive (7 m at <= 0.5 m/s).
  EXPECT_NEAR(s.nav->stats().plans, s.t, 1.5) << s.eventLog();
  EXPECT_EQ(s.count(NavEventType::kFollowPathStarted), 1);
  EXPECT_DOUBLE_EQ(s.robot.lastCommand().linear.x, 0.0) << "stopped at the goal";
  EXPECT_LE(s.robot.max_speed, 0.5 + 1e-9);
}

TEST(Navigator, BlockedCorridorAbortsAfterTheRecoverySequence) {
  Scenario s;
  addCrossWall(s.global.map());
  addCrossWall(s.local.map());
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kAborted) << s.eventLog();
  const NavigatorStats& st = s.nav->stats();
  EXPECT_EQ(s.nav->abortReason(), AbortReason::kPlannerFailed) << s.eventLog();
  if (std::getenv("OB_PRINT_LOG")) std::cout << s.eventLog();  // to read the sequence
  EXPECT_EQ(s.nav->lastPlanStatus(), planner::PlanStatus::kNoValidPath);
  // 7 pipeline failures (the 6 retries + the last), each two planning attempts with a global
  // clear between them; 6 recoveries round-robin: clear, spin, wait, backup, clear, spin.
  EXPECT_EQ(st.plans, 14) << s.eventLog();
  EXPECT_EQ(st.plan_failures, 14);
  EXPECT_EQ(s.count(NavEventType::kClearGlobalCostmap, "ComputePathToPose"), 7);
  EXPECT_EQ(st.recoveries, 6);
  EXPECT_EQ(st.recovery_failures, 0) << s.eventLog();
  EXPECT_EQ(st.clearing_recoveries, 2);
  EXPECT_EQ(st.spins, 2);
  EXPECT_EQ(st.waits, 1);
  EXPECT_EQ(st.backups, 1);
  EXPECT_EQ(st.global_clears, 7 + 2);
  EXPECT_EQ(st.local_clears, 2);
  EXPECT_EQ(st.controller_failures, 0);
  EXPECT_EQ(s.global.clears, st.global_clears);
  const NavEvent& last = s.nav->events().back();
  EXPECT_EQ(last.type, NavEventType::kAborted);
  EXPECT_EQ(last.retry, 6);
  EXPECT_NE(navEventToJson(last).find("\"plan_status\":\"NoValidPath\""), std::string::npos)
      << navEventToJson(last);
  // Recovery order in the log.
  std::vector<std::string> order;
  for (const auto& e : s.nav->events()) {
    if (e.type == NavEventType::kRecoveryStarted) order.push_back(e.detail);
  }
  EXPECT_EQ(order,
            (std::vector<std::string>{"clear_costmaps", "spin", "wait", "backup", "clear_costmaps", "spin"}));
  // The robot turned 2 x 1.57 rad and backed up 0.3 m, within a few cells of where it began.
  EXPECT_LT(std::hypot(s.robot.pose().x - 1.0, s.robot.pose().y - 1.5), 0.35);
}

// OMPL's approximate solution ends at the wall: following it and "reaching" its end is no success.
TEST(Navigator, OmplPlannerOnABlockedCorridorAborts) {
  Scenario s;
  addCrossWall(s.global.map());
  addCrossWall(s.local.map());
  planner::OmplPlannerConfig c;
  c.planner = "rrtstar";
  c.max_iterations = 300;
  planner::OmplPlanner rrtstar(c);
  s.other_planner = &rrtstar;
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kAborted) << s.eventLog();
  EXPECT_EQ(s.nav->abortReason(), AbortReason::kPlannerFailed) << s.eventLog();
  EXPECT_EQ(s.nav->lastPlanStatus(), planner::PlanStatus::kTimeout);
  EXPECT_EQ(s.count(NavEventType::kFollowPathStarted), 0) << s.eventLog();
  EXPECT_LT(s.robot.pose().x, 5.0);
}

TEST(Navigator, CorridorThatOpensAfterAClearSucceeds) {
  Scenario s;
  // A stale obstacle in the global costmap: gone once the costmap is cleared and refilled.
  addCrossWall(s.global.map());
  s.global.on_clear = [](Costmap2D& map) { map = corridor(); };
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kSucceeded) << s.eventLog();
  const NavigatorStats& st = s.nav->stats();
  EXPECT_EQ(st.plan_failures, 1);
  EXPECT_EQ(st.global_clears, 1);
  EXPECT_EQ(st.recoveries, 0) << "the ComputePathToPose RecoveryNode handled it";
  EXPECT_EQ(s.nav->events()[1].type, NavEventType::kPlanFailed);
  EXPECT_EQ(s.nav->events()[2].type, NavEventType::kClearGlobalCostmap);
  EXPECT_EQ(s.nav->events()[3].type, NavEventType::kPlanSucceeded);
  EXPECT_GT(s.nav->events()[3].stamp, s.nav->events()[2].stamp) << "replanned on the refilled costmap";
}

TEST(Navigator, StuckRobotTripsTheProgressChecker) {
  Scenario s;
  s.robot.stuck = true;
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kAborted) << s.eventLog();
  EXPECT_EQ(s.nav->abortReason(), AbortReason::kNoProgress);
  const NavigatorStats& st = s.nav->stats();
  // First failure once 10 s have passed without 0.5 m of movement.
  const NavEvent* first = nullptr;
  for (const auto& e : s.nav->events()) {
    if (e.type == NavEventType::kControllerFailed) {
      first = &e;
      break;
    }
  }
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->reason, AbortReason::kNoProgress);
  EXPECT_NEAR(first->stamp.seconds(), 10.0, 0.11) << s.eventLog();
  EXPECT_EQ(first->detail, "Failed to make progress");
  // Each of the 7 pipeline failures: FollowPath fails, local clear, fails again.
  EXPECT_EQ(st.controller_failures, 14);
  EXPECT_EQ(s.count(NavEventType::kClearLocalCostmap, "FollowPath"), 7);
  // A stuck robot cannot spin or back up (time allowance), so the round robin passes to the
  // next behaviour: clear | spin x, wait | backup x, clear | spin x, wait | backup x, clear | spin x, wait.
  EXPECT_EQ(st.recoveries, 6);
  EXPECT_EQ(st.recovery_failures, 5) << s.eventLog();
  EXPECT_EQ(st.clearing_recoveries, 3);
  EXPECT_EQ(st.waits, 3);
  EXPECT_EQ(st.spins, 3);
  EXPECT_EQ(st.backups, 2);
}

TEST(Navigator, OverallTimeoutAborts) {
  Scenario s;
  s.config.max_navigation_time = 5.0;
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kAborted);
  EXPECT_EQ(s.nav->abortReason(), AbortReason::kTimeout);
  EXPECT_NEAR(s.t, 5.0, 0.06);
}

TEST(Navigator, ObstacleOnlyTheLocalCostmapSeesAbortsAsCollisionAhead) {
  Scenario s;
  addCrossWall(s.local.map());  // the global map does not know it: the plan goes straight through
  ASSERT_EQ(s.run({8.0, 1.5, 0.0}), NavState::kAborted) << s.eventLog();
  EXPECT_EQ(s.nav->abortReason(), AbortReason::kCollisionAhead) << s.eventLog();
  EXPECT_LT(s.robot.pose().x, 4.8) << "stopped before the wall";
}

TEST(Navigator, SameInputsSameEventLog) {
  Scenario a, b;
  addCrossWall(a.global.map());
  addCrossWall(b.global.map());
  a.run({8.0, 1.5, 0.0});
  b.run({8.0, 1.5, 0.0});
  EXPECT_EQ(a.eventLog(), b.eventLog());
}

TEST(NavigatorConfig, ReadsANav2ParamsFile) {
  const auto root = YamlParams::fromString(R"(
controller_server:
  ros__parameters:
    controller_frequency: 10.0
    goal_checker_plugins: ["general_goal_checker"]
    progress_checker:
      plugin: "nav2_controller::SimpleProgressChecker"
      required_movement_radius: 0.4
      movement_time_allowance: 8.0
    general_goal_checker:
      plugin: "nav2_controller::SimpleGoalChecker"
      xy_goal_tolerance: 0.3
    FollowPath:
      plugin: "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController"
      desired_linear_vel: 0.7
behavior_server:
  ros__parameters:
    cycle_frequency: 5.0
)",
                                           "nav2.yaml");
  const auto c = NavigatorConfig::fromNav2Params(root);
  EXPECT_DOUBLE_EQ(c.controller_frequency, 10.0);
  EXPECT_DOUBLE_EQ(c.progress_checker.required_movement_radius, 0.4);
  EXPECT_DOUBLE_EQ(c.progress_checker.movement_time_allowance, 8.0);
  EXPECT_DOUBLE_EQ(c.goal_checker.xy_goal_tolerance, 0.3);
  EXPECT_DOUBLE_EQ(c.controller.desired_linear_vel, 0.7);
  EXPECT_DOUBLE_EQ(c.behavior_cycle_frequency, 5.0);
  const auto dwb = YamlParams::fromString(
      "controller_server:\n  ros__parameters:\n    FollowPath:\n      plugin: dwb_core::DWBLocalPlanner\n",
      "n.yaml");
  EXPECT_THROW(NavigatorConfig::fromNav2Params(dwb), UserError);
}

//! controller_server's part of a Nav2 params file, `body` at 4 spaces (its lines from 3 on).
std::string controllerServerError(const std::string& body) {
  return test::errorOf([&] {
    NavigatorConfig::fromNav2Params(
        YamlParams::fromString("controller_server:\n  ros__parameters:\n" + body, "c.yaml"));
  });
}

const std::string kRpp =
    "    FollowPath:\n      plugin: nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController\n";

//! The checkers and the controller are the ones the lists name, as controller_server reads them
//! (Humble: progress_checker_plugin, goal_checker_plugins, controller_plugins; Jazzy's
//! progress_checker_plugins too), with Nav2's default ids and types when a list is absent.
TEST(NavigatorConfig, ReadsThePluginsTheListsName) {
  const auto read = [](const std::string& body) {
    return NavigatorConfig::fromNav2Params(
        YamlParams::fromString("controller_server:\n  ros__parameters:\n" + body, "c.yaml"));
  };
  // Listed ids, Humble's spellings.
  NavigatorConfig c = read(R"(    controller_plugins: ["Rpp"]
    progress_checker_plugin: "slow_progress"
    goal_checker_plugins: ["coarse"]
    slow_progress:
      plugin: "nav2_controller::SimpleProgressChecker"
      movement_time_allowance: 30.0
    coarse:
      plugin: "nav2_controller::SimpleGoalChecker"
      xy_goal_tolerance: 0.8
    Rpp:
      plugin: "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController"
      desired_linear_vel: 0.3
)");
  EXPECT_DOUBLE_EQ(c.progress_checker.movement_time_allowance, 30.0);
  EXPECT_DOUBLE_EQ(c.goal_checker.xy_goal_tolerance, 0.8);
  EXPECT_DOUBLE_EQ(c.controller.desired_linear_vel, 0.3);
  // Jazzy's list of progress checkers.
  c = read(
      "    progress_checker_plugins: [\"p\"]\n    p:\n      plugin: nav2_controller::SimpleProgressChecker\n"
      "      required_movement_radius: 0.2\n" +
      kRpp);
  EXPECT_DOUBLE_EQ(c.progress_checker.required_movement_radius, 0.2);
  // No lists: Nav2's default ids (progress_checker, goal_checker); a section under another id is
  // not loaded, so its values do not apply (as on a robot).
  c = read(
      "    goal_checker:\n      xy_goal_tolerance: 0.5\n    general_goal_checker:\n      "
      "xy_goal_tolerance: 0.9\n" +
      kRpp);
  EXPECT_DOUBLE_EQ(c.goal_checker.xy_goal_tolerance, 0.5);
  // Humble's `pkg/Name` spelling and Jazzy's `pkg::Name` name the same class.
  c = read("    goal_checker:\n      plugin: nav2_controller/SimpleGoalChecker\n      stateful: false\n" +
           kRpp);
  EXPECT_FALSE(c.goal_checker.stateful);
}

//! Nav2's own bringup files (tests/fixtures/nav2): their controllers (DWB on Humble, MPPI on the
//! main branch) are not implemented, which is one line naming the key; with FollowPath swapped for
//! RPP, everything else of the controller and behaviour servers loads (Nav2's unmodelled keys warn).
TEST(NavigatorConfig, ReadsNav2sBringupFilesOfHumbleAndMain) {
  struct Fixture {
    const char* file;
    const char* controller;
  } fixtures[] = {{"tests/fixtures/nav2/humble_nav2_params.yaml", "dwb_core::DWBLocalPlanner"},
                  {"tests/fixtures/nav2/main_nav2_params.yaml", "nav2_mppi_controller::MPPIController"}};
  for (const auto& f : fixtures) {
    const YamlParams root = YamlParams::loadFile(f.file);
    const std::string e = test::errorOf([&] { NavigatorConfig::fromNav2Params(root); });
    EXPECT_NE(e.find("controller_server.ros__parameters.FollowPath.plugin: expected one of: "
                     "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController (the types "
                     "implemented here), got \"" +
                     std::string(f.controller) + "\""),
              std::string::npos)
        << e;
    YAML::Node doc = YAML::LoadFile(f.file);
    YAML::Node rpp(YAML::NodeType::Map);
    rpp["plugin"] = "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController";
    doc["controller_server"]["ros__parameters"]["FollowPath"] = rpp;
    const NavigatorConfig c = NavigatorConfig::fromNav2Params(YamlParams(doc, f.file, ""));
    EXPECT_DOUBLE_EQ(c.controller_frequency, 20.0) << f.file;
    EXPECT_DOUBLE_EQ(c.goal_checker.xy_goal_tolerance, 0.25) << f.file;
    EXPECT_DOUBLE_EQ(c.progress_checker.required_movement_radius, 0.5) << f.file;
    EXPECT_DOUBLE_EQ(c.behavior_cycle_frequency, 10.0) << f.file;
  }
}

TEST(NavigatorConfig, PluginListsAndTypesThatCannotWorkAreOneLineErrors) {
  struct Case {
    std::string body;
    std::string expected;  // the start of the message
  } cases[] = {
      // Humble's default controller type is DWB, which is not implemented here.
      {"    controller_frequency: 20.0\n",
       "c.yaml:3: controller_server.ros__parameters.FollowPath.plugin: expected one of: "
       "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController (the types implemented here), "
       "got \"dwb_core::DWBLocalPlanner\" (Nav2's default type for \"FollowPath\""},
      {"    goal_checker:\n      plugin: nav2_controller::StoppedGoalChecker\n" + kRpp,
       "c.yaml:4: controller_server.ros__parameters.goal_checker.plugin: expected one of: "
       "nav2_controller::SimpleGoalChecker (the types implemented here), got "
       "\"nav2_controller::StoppedGoalChecker\""},
      {"    goal_checker_plugins: [\"a\", \"b\"]\n    a: {plugin: nav2_controller::SimpleGoalChecker}\n"
       "    b: {plugin: nav2_controller::SimpleGoalChecker}\n" +
           kRpp,
       "c.yaml:3: controller_server.ros__parameters.goal_checker_plugins: expected one plugin id (the "
       "navigator's FollowPath requests name no goal checker"},
      {"    goal_checker_plugins: [\"precise\"]\n" + kRpp,
       "c.yaml:3: controller_server.ros__parameters.precise.plugin: missing key"},
      {"    progress_checker_plugin: p\n    progress_checker_plugins: [p]\n" + kRpp,
       "c.yaml:4: controller_server.ros__parameters.progress_checker_plugins: expected either "
       "progress_checker_plugin (Humble) or progress_checker_plugins (Jazzy), not both"},
      {"    controller_frequncy: 10.0\n" + kRpp,
       "c.yaml:3: controller_server.ros__parameters.controller_frequncy: unknown key, did you mean "
       "`controller_frequency`?"},
      {"    goal_checker:\n      xy_goal_tolerence: 0.3\n" + kRpp,
       "c.yaml:4: controller_server.ros__parameters.goal_checker.xy_goal_tolerence: unknown key, did you "
       "mean "
       "`xy_goal_tolerance`?"},
  };
  for (const auto& c : cases) {
    const std::string e = controllerServerError(c.body);
    EXPECT_EQ(e.rfind(c.expected, 0), 0U) << "params:\n"
                                          << c.body << "error:    " << e << "\nexpected: " << c.expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // Nav2's own keys that are not modelled (Humble's bringup sets them) only warn.
  EXPECT_EQ(controllerServerError("    min_x_velocity_threshold: 0.001\n    failure_tolerance: 0.3\n"
                                  "    goal_checker:\n      symmetric_yaw_tolerance: false\n" +
                                  kRpp),
            test::kNoError);
}

}  // namespace
}  // namespace ob::navigation

namespace ob::navigation {
namespace {

TEST(NavEvent, JsonLineCarriesOnlyTheFieldsThatApply) {
  NavEvent plan;
  plan.stamp = msgs::Time::fromSeconds(1.25);
  plan.type = NavEventType::kPlanSucceeded;
  plan.value = 7.5;
  plan.pose = {1.0, 2.0, 0.5};
  EXPECT_EQ(
      navEventToJson(plan),
      R"({"t":1.25,"event":"plan_succeeded","plan_status":"Success","path_length":7.5,"retry":0,"x":1.0,"y":2.0,"yaw":0.5})");
  NavEvent abort;
  abort.stamp = msgs::Time::fromSeconds(30.0);
  abort.type = NavEventType::kAborted;
  abort.reason = AbortReason::kNoProgress;
  abort.retry = 6;
  EXPECT_EQ(navEventToJson(abort),
            R"({"t":30.0,"event":"aborted","reason":"no_progress","retry":6,"x":0.0,"y":0.0,"yaw":0.0})");
}

}  // namespace
}  // namespace ob::navigation
