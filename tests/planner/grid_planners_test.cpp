// The Nav2-named wrappers over the grid search (SmacPlanner2D, NavfnPlanner): reading the
// GridBased plugin block of a Nav2 params file, bad parameters as one-line UserErrors naming file,
// line and key, and what the wrapper adds to the search: metres to cells (tolerance), typed
// failures, iteration caps from the params or the request, the path's poses, headings and length.
// The search itself (optimality, costs, tolerance modes, unknown space, the smoother) is in
// grid_search_test.cpp.
#include "planner/grid_planners.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "tests/support/ascii_path.hpp"
#include "tests/support/helpers.hpp"

namespace ob::planner {
namespace {

using costmap::Costmap2D;
using test::drawPath;
using test::errorOf;
using test::findChar;
using test::fromAscii;
using test::poseOfChar;

//! The GridBased block of a Nav2 params file, as planner_server reads it.
YamlParams gridBased(const std::string& block, const std::string& file = "nav2_params.yaml") {
  const std::string text =
      "planner_server:\n  ros__parameters:\n    planner_plugins: [\"GridBased\"]\n    GridBased:\n" + block;
  return YamlParams::fromString(text, file)
      .child("planner_server")
      .child("ros__parameters")
      .child("GridBased");
}

//! What a test prints when a plan is not as expected: status, message, the path on the map.
std::string show(const Costmap2D& map, const PlanResult& r) {
  std::ostringstream s;
  s << planStatusName(r.status) << " \"" << r.message << "\", " << r.path.size() << " poses, " << r.iterations
    << " expansions\n"
    << drawPath(map, r.path.poses);
  return s.str();
}

double segmentsLength(const std::vector<msgs::Pose2D>& poses) {
  double sum = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    sum += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  return sum;
}

// --- parameters -------------------------------------------------------------------------------

TEST(SmacPlanner2DConfig, ReadsEveryKeyOfTheGridBasedBlock) {
  const auto p = gridBased(R"(      plugin: "nav2_smac_planner/SmacPlanner2D"
      tolerance: 0.3
      downsample_costmap: false
      downsampling_factor: 1
      allow_unknown: false
      max_iterations: 4321
      max_on_approach_iterations: 77
      max_planning_time: 1.5
      cost_travel_multiplier: 2.5
      use_final_approach_orientation: true
      smoother:
        max_iterations: 250
        w_smooth: 0.4
        w_data: 0.1
        tolerance: 1.0e-6
        do_refinement: false
)");
  const SmacPlanner2DConfig c = SmacPlanner2DConfig::fromParams(p);
  EXPECT_DOUBLE_EQ(c.tolerance, 0.3);
  EXPECT_FALSE(c.allow_unknown);
  EXPECT_EQ(c.max_iterations, 4321);
  EXPECT_EQ(c.max_on_approach_iterations, 77);
  EXPECT_DOUBLE_EQ(c.max_planning_time, 1.5);
  EXPECT_DOUBLE_EQ(c.cost_travel_multiplier, 2.5);
  EXPECT_TRUE(c.use_final_approach_orientation);
  EXPECT_EQ(c.smoother.max_iterations, 250);
  EXPECT_DOUBLE_EQ(c.smoother.w_smooth, 0.4);
  EXPECT_DOUBLE_EQ(c.smoother.w_data, 0.1);
  EXPECT_DOUBLE_EQ(c.smoother.tolerance, 1e-6);
  EXPECT_FALSE(c.smoother.do_refinement);
  EXPECT_TRUE(p.unusedKeys().empty()) << "every key was read, plugin included";
}

TEST(SmacPlanner2DConfig, AbsentKeysKeepNav2Defaults) {
  const SmacPlanner2DConfig c =
      SmacPlanner2DConfig::fromParams(gridBased("      plugin: nav2_smac_planner/SmacPlanner2D\n"));
  // nav2_smac_planner smac_planner_2d.cpp (humble) defaults.
  EXPECT_DOUBLE_EQ(c.tolerance, 0.125);
  EXPECT_DOUBLE_EQ(c.cost_travel_multiplier, 1.0);
  EXPECT_TRUE(c.allow_unknown);
  EXPECT_EQ(c.max_iterations, 1000000);
  EXPECT_EQ(c.max_on_approach_iterations, 1000);
  EXPECT_DOUBLE_EQ(c.max_planning_time, 2.0);
  EXPECT_FALSE(c.use_final_approach_orientation);
  const SmootherParams defaults;
  EXPECT_EQ(c.smoother.max_iterations, defaults.max_iterations);
  EXPECT_DOUBLE_EQ(c.smoother.w_smooth, defaults.w_smooth);
  EXPECT_DOUBLE_EQ(c.smoother.w_data, defaults.w_data);
  EXPECT_EQ(c.smoother.do_refinement, defaults.do_refinement);
}

struct BadParam {
  std::string block;     // lines of the GridBased block (6 spaces of indent)
  std::string expected;  // the start of the error message
};

//! Line numbers count from "planner_server:" (line 1); the block starts at line 5.
TEST(SmacPlanner2DConfig, BadValuesAreOneLineErrorsNamingFileLineAndKey) {
  const std::string key = "planner_server.ros__parameters.GridBased.";
  const std::vector<BadParam> cases = {
      {"      tolerance: -0.1\n", "p.yaml:5: " + key + "tolerance: expected"},
      {"      tolerance: near\n", "p.yaml:5: " + key + "tolerance: expected"},
      {"      plugin: x\n      cost_travel_multiplier: -1.0\n",
       "p.yaml:6: " + key + "cost_travel_multiplier: expected"},
      {"      allow_unknown: maybe\n", "p.yaml:5: " + key + "allow_unknown: expected"},
      {"      max_iterations: 1.5\n", "p.yaml:5: " + key + "max_iterations: expected"},
      {"      max_on_approach_iterations: many\n",
       "p.yaml:5: " + key + "max_on_approach_iterations: expected"},
      {"      max_planning_time: soon\n", "p.yaml:5: " + key + "max_planning_time: expected"},
      {"      use_final_approach_orientation: 3\n",
       "p.yaml:5: " + key + "use_final_approach_orientation: expected"},
      {"      downsample_costmap: true\n", "p.yaml:5: " + key + "downsample_costmap: expected false"},
      {"      downsampling_factor: 2\n", "p.yaml:5: " + key + "downsampling_factor: expected 1"},
      {"      smoother:\n        w_smooth: 1.5\n", "p.yaml:6: " + key + "smoother.w_smooth: expected"},
      {"      smoother:\n        w_data: -0.5\n", "p.yaml:6: " + key + "smoother.w_data: expected"},
      {"      smoother:\n        max_iterations: -1\n",
       "p.yaml:6: " + key + "smoother.max_iterations: expected"},
      {"      smoother:\n        tolerance: -1.0\n", "p.yaml:6: " + key + "smoother.tolerance: expected"},
      {"      smoother:\n        do_refinement: often\n",
       "p.yaml:6: " + key + "smoother.do_refinement: expected"},
      {"      smoother: 3\n", "p.yaml:5: " + key + "smoother: expected"},
      {"      smoother:\n        w_smoth: 0.3\n",
       "p.yaml:6: " + key + "smoother.w_smoth: unknown key, did you mean `w_smooth`?"},
      {"      max_planing_time: 1.0\n",
       "p.yaml:5: " + key + "max_planing_time: unknown key, did you mean `max_planning_time`?"},
      {"      terminal_checking_interval: 0\n", "p.yaml:5: " + key + "terminal_checking_interval: expected"},
  };
  for (const BadParam& c : cases) {
    const std::string e = errorOf([&] { SmacPlanner2DConfig::fromParams(gridBased(c.block, "p.yaml")); });
    EXPECT_EQ(e.rfind(c.expected, 0), 0U)
        << "params:\n"
        << c.block << "error:    " << e << "\nexpected: " << c.expected << "...";
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
}

TEST(NavfnPlannerConfig, ReadsEveryKeyAndDefaultsAsNav2) {
  const NavfnPlannerConfig d =
      NavfnPlannerConfig::fromParams(gridBased("      plugin: nav2_navfn_planner/NavfnPlanner\n"));
  EXPECT_DOUBLE_EQ(d.tolerance, 0.5);
  EXPECT_FALSE(d.use_astar);
  EXPECT_TRUE(d.allow_unknown);
  EXPECT_FALSE(d.use_final_approach_orientation);
  EXPECT_LE(d.max_iterations, 0) << "no limit by default";
  EXPECT_LE(d.max_planning_time, 0.0) << "no limit by default";
  const auto p = gridBased(R"(      plugin: "nav2_navfn_planner/NavfnPlanner"
      tolerance: 0.2
      use_astar: true
      allow_unknown: false
      use_final_approach_orientation: true
      max_iterations: 900
      max_planning_time: 0.5
)");
  const NavfnPlannerConfig c = NavfnPlannerConfig::fromParams(p);
  EXPECT_DOUBLE_EQ(c.tolerance, 0.2);
  EXPECT_TRUE(c.use_astar);
  EXPECT_FALSE(c.allow_unknown);
  EXPECT_TRUE(c.use_final_approach_orientation);
  EXPECT_EQ(c.max_iterations, 900);
  EXPECT_DOUBLE_EQ(c.max_planning_time, 0.5);
}

TEST(NavfnPlannerConfig, BadValuesAreOneLineErrorsNamingFileLineAndKey) {
  const std::string key = "planner_server.ros__parameters.GridBased.";
  const std::vector<BadParam> cases = {
      {"      tolerance: -0.5\n", "p.yaml:5: " + key + "tolerance: expected"},
      {"      use_astar: 2\n", "p.yaml:5: " + key + "use_astar: expected"},
      {"      allow_unknown: perhaps\n", "p.yaml:5: " + key + "allow_unknown: expected"},
      {"      max_iterations: lots\n", "p.yaml:5: " + key + "max_iterations: expected"},
      {"      plugin: x\n      use_astr: true\n",
       "p.yaml:6: " + key + "use_astr: unknown key, did you mean `use_astar`?"},
  };
  for (const BadParam& c : cases) {
    const std::string e = errorOf([&] { NavfnPlannerConfig::fromParams(gridBased(c.block, "p.yaml")); });
    EXPECT_EQ(e.rfind(c.expected, 0), 0U)
        << "params:\n"
        << c.block << "error:    " << e << "\nexpected: " << c.expected << "...";
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
}

//! Nav2 ignores parameters a plugin does not declare: another plugin's keys, Nav2's keys of later
//! distributions (NavFn's max_cycles_factor, as in the main-branch nav2_bringup file) and unknown
//! ones load, with a warning; only misspellings of keys the planner reads are errors.
TEST(GridPlannerConfigs, Nav2KeysThatAreNotModelledAreAccepted) {
  EXPECT_EQ(errorOf([] { NavfnPlannerConfig::fromParams(gridBased("      max_cycles_factor: 4\n")); }),
            test::kNoError);
  EXPECT_EQ(errorOf([] { NavfnPlannerConfig::fromParams(gridBased("      cost_travel_multiplier: 2.0\n")); }),
            test::kNoError);
  EXPECT_EQ(errorOf([] { SmacPlanner2DConfig::fromParams(gridBased("      use_astar: true\n")); }),
            test::kNoError);
  EXPECT_EQ(errorOf([] {
              SmacPlanner2DConfig::fromParams(gridBased("      smoother:\n        refinement_num: 2\n"));
            }),
            test::kNoError);
}

TEST(SmacPlanner2DConfig, ReadsJazzysTerminalCheckingInterval) {
  EXPECT_EQ(SmacPlanner2DConfig{}.terminal_checking_interval, 5000) << "Humble's fixed _timing_interval";
  EXPECT_EQ(SmacPlanner2DConfig::fromParams(gridBased("      terminal_checking_interval: 100\n"))
                .terminal_checking_interval,
            100);
}

//! Configs built in code go through validate() in the constructor: the first bad field is named.
TEST(GridPlannerConfigs, ValidateNamesTheBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SmacPlanner2DConfig s;
  s.tolerance = -0.1;
  EXPECT_EQ(errorOf([&] { SmacPlanner2D{s}; }).rfind("smac_2d: tolerance: expected >= 0", 0), 0U);
  s = {};
  s.cost_travel_multiplier = nan;
  EXPECT_EQ(errorOf([&] { SmacPlanner2D{s}; }).rfind("smac_2d: cost_travel_multiplier: expected >= 0", 0),
            0U);
  s = {};
  s.smoother.max_iterations = -1;
  EXPECT_EQ(errorOf([&] { SmacPlanner2D{s}; }), "smac_2d: smoother.max_iterations: expected >= 0");
  NavfnPlannerConfig n;
  n.tolerance = nan;
  EXPECT_EQ(errorOf([&] { NavfnPlanner{n}; }).rfind("navfn: tolerance: expected >= 0", 0), 0U);
  EXPECT_EQ(errorOf([] { SmacPlanner2D{}; }), test::kNoError);
  EXPECT_EQ(errorOf([] { NavfnPlanner{}; }), test::kNoError);
}

TEST(GridPlanners, StatusNamesAndTheSearchStatusMapping) {
  const std::vector<std::pair<PlanStatus, std::string>> names = {
      {PlanStatus::kSuccess, "Success"},
      {PlanStatus::kApproximate, "Approximate"},
      {PlanStatus::kStartOccupied, "StartOccupied"},
      {PlanStatus::kGoalOccupied, "GoalOccupied"},
      {PlanStatus::kStartOutsideMapBounds, "StartOutsideMapBounds"},
      {PlanStatus::kGoalOutsideMapBounds, "GoalOutsideMapBounds"},
      {PlanStatus::kNoValidPath, "NoValidPath"},
      {PlanStatus::kTimeout, "Timeout"},
  };
  ASSERT_EQ(static_cast<int>(names.size()), kPlanStatusCount);
  for (const auto& [status, name] : names) EXPECT_EQ(planStatusName(status), name);
  // nav2_core's exceptions: an iteration cap and the wall clock are both PlannerTimedOut.
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kReachedGoal)), "Success");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kWithinTolerance)), "Approximate");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kStartInCollision)), "StartOccupied");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kGoalInCollision)), "GoalOccupied");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kExhausted)), "NoValidPath");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kIterationLimit)), "Timeout");
  EXPECT_STREQ(planStatusName(toPlanStatus(GridSearchStatus::kTimeLimit)), "Timeout");
}

// --- plans ------------------------------------------------------------------------------------

constexpr const char* kYard = R"(
  ....................
  .S..........#.......
  ............#.......
  ............#.......
  ....####....#.......
  ....#.......#....G..
  ....#...............
  ....................
)";

//! 0.1 m cells, origin (-1, 0.5): poses are not cell indices.
struct Yard : ::testing::Test {
  Costmap2D map = fromAscii(kYard, 0.1, -1.0, 0.5);
  msgs::Pose2D start = poseOfChar(map, kYard, 'S', 0.3);
  msgs::Pose2D goal = poseOfChar(map, kYard, 'G', -2.0);

  //! Start and end where asked, no pose on a collision cell, headings along the path, the last
  //! one `last_theta`, and `length` the sum of the segments.
  void expectWellFormed(const PlanResult& r, const msgs::Pose2D& end, double last_theta) const {
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << show(map, r);
    ASSERT_GE(r.path.size(), 2U) << show(map, r);
    const auto& poses = r.path.poses;
    EXPECT_NEAR(poses.front().x, start.x, 1e-9) << show(map, r);
    EXPECT_NEAR(poses.front().y, start.y, 1e-9) << show(map, r);
    EXPECT_NEAR(poses.back().x, end.x, 1e-9) << show(map, r);
    EXPECT_NEAR(poses.back().y, end.y, 1e-9) << show(map, r);
    EXPECT_NEAR(poses.back().theta, last_theta, 1e-9) << show(map, r);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      unsigned mx = 0, my = 0;
      ASSERT_TRUE(map.worldToMap(poses[i].x, poses[i].y, mx, my)) << "pose " << i << " off the map\n"
                                                                  << show(map, r);
      EXPECT_LT(map.getCost(mx, my), costmap::INSCRIBED_INFLATED_OBSTACLE) << "pose " << i << "\n"
                                                                           << show(map, r);
      if (i + 1 < poses.size() && (poses[i + 1].x != poses[i].x || poses[i + 1].y != poses[i].y)) {
        const double along = std::atan2(poses[i + 1].y - poses[i].y, poses[i + 1].x - poses[i].x);
        EXPECT_NEAR(shortestAngularDistance(poses[i].theta, along), 0.0, 1e-9) << "pose " << i << "\n"
                                                                               << show(map, r);
        EXPECT_LE(std::hypot(poses[i + 1].x - poses[i].x, poses[i + 1].y - poses[i].y),
                  0.1 * std::sqrt(2.0) + 1e-9)
            << "a jump between poses " << i << " and " << i + 1 << "\n"
            << show(map, r);
      }
    }
    EXPECT_NEAR(r.length, segmentsLength(poses), 1e-9) << show(map, r);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.cost, 0.0);
  }
};

TEST_F(Yard, SmacPathRunsFromStartToGoalAroundTheWalls) {
  SmacPlanner2D smac;
  const PlanResult r = smac.plan(map, start, goal);
  expectWellFormed(r, goal, goal.theta);
  EXPECT_EQ(r.message, "");
  // Around the wall at column 12: at least the straight line, not more than a generous detour.
  const double straight = std::hypot(goal.x - start.x, goal.y - start.y);
  EXPECT_GT(r.length, straight) << show(map, r);
  EXPECT_LT(r.length, 1.5 * straight) << show(map, r);
}

TEST_F(Yard, NavfnPathEndsExactlyAtTheGoalPose) {
  NavfnPlanner navfn;
  // A goal off the cell centre: NavFn's smoothApproachToGoal ends the path on the goal itself.
  for (const double dx : {0.03, -0.04}) {
    SCOPED_TRACE("goal " + std::to_string(dx) + " m off the cell centre");
    msgs::Pose2D g = goal;
    g.x += dx;
    g.y -= 0.02;
    const PlanResult r = navfn.plan(map, start, g);
    expectWellFormed(r, g, g.theta);
    EXPECT_EQ(r.path.poses.back().theta, g.theta);
  }
}

TEST_F(Yard, UseFinalApproachOrientationFacesAlongTheLastSegment) {
  SmacPlanner2DConfig sc;
  sc.use_final_approach_orientation = true;
  NavfnPlannerConfig nc;
  nc.use_final_approach_orientation = true;
  SmacPlanner2D smac(sc);
  NavfnPlanner navfn(nc);
  for (GlobalPlanner* p : std::vector<GlobalPlanner*>{&smac, &navfn}) {
    SCOPED_TRACE(p->name());
    const PlanResult r = p->plan(map, start, goal);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << show(map, r);
    const auto& poses = r.path.poses;
    ASSERT_GE(poses.size(), 2U);
    const auto& a = poses[poses.size() - 2];
    const auto& b = poses.back();
    EXPECT_NEAR(b.theta, std::atan2(b.y - a.y, b.x - a.x), 1e-9) << show(map, r);
    EXPECT_GT(std::abs(shortestAngularDistance(b.theta, goal.theta)), 0.5)
        << "the goal's heading is not the approach's";
  }
}

TEST_F(Yard, ANamedPlannerNamesItselfInItsMessages) {
  SmacPlanner2DConfig c;
  c.tolerance = 0.0;
  SmacPlanner2D smac(c, "GridBased");
  EXPECT_EQ(smac.name(), "GridBased");
  Costmap2D walled = map;
  const auto g = findChar(kYard, 'G');
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      if (dx != 0 || dy != 0) walled.setCost(g.x + dx, g.y + dy, costmap::LETHAL_OBSTACLE);
    }
  }
  const PlanResult r = smac.plan(walled, start, goal);
  EXPECT_EQ(r.status, PlanStatus::kNoValidPath) << show(walled, r);
  EXPECT_EQ(r.message.rfind("GridBased: NoValidPath after ", 0), 0U) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(smac.plan(map, {100.0, 0.0, 0.0}, goal).message, "GridBased: start is off the costmap");
  EXPECT_EQ(NavfnPlanner({}, "nf").plan(map, start, {0.0, -5.0, 0.0}).message, "nf: goal is off the costmap");
}

TEST_F(Yard, IterationCapFromTheParamsIsATimeoutAndTheRequestBudgetOverridesIt) {
  SmacPlanner2DConfig sc =
      SmacPlanner2DConfig::fromParams(gridBased("      max_iterations: 7\n      tolerance: 0.0\n"));
  SmacPlanner2D smac(sc);
  PlanResult r = smac.plan(map, start, goal);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << show(map, r);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_TRUE(r.path.empty());
  PlanBudget more;
  more.max_iterations = 100000;
  r = smac.plan(map, start, goal, more);
  EXPECT_EQ(r.status, PlanStatus::kSuccess) << show(map, r);
  // <= 0: no cap.
  sc.max_iterations = 0;
  EXPECT_STREQ(planStatusName(SmacPlanner2D(sc).plan(map, start, goal).status), "Success");

  NavfnPlannerConfig nc = NavfnPlannerConfig::fromParams(gridBased("      max_iterations: 3\n"));
  NavfnPlanner navfn(nc);
  r = navfn.plan(map, start, goal);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << show(map, r);
  EXPECT_EQ(r.iterations, 3);
  PlanBudget tight;
  tight.max_iterations = 2;
  EXPECT_EQ(NavfnPlanner().plan(map, start, goal, tight).iterations, 2)
      << "a request budget caps an uncapped planner";
}

//! Smac reads the clock before its first expansion (a_star.cpp, humble): a max_planning_time
//! <= 0 fails every plan (a robot's file with 0.0 plans nothing), except the one-cell corner
//! case, which Smac answers before searching. NavFn's limit is ours: <= 0 means none.
TEST_F(Yard, SmacMaxPlanningTimeOfZeroOrLessFailsEveryPlanAsOnARobot) {
  for (const double t : {0.0, -1.0}) {
    SmacPlanner2DConfig c;
    c.max_planning_time = t;
    SmacPlanner2D smac(c);
    const PlanResult r = smac.plan(map, start, goal);
    EXPECT_EQ(r.status, PlanStatus::kTimeout) << "max_planning_time " << t << "\n" << show(map, r);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(smac.plan(map, start, start).status, PlanStatus::kSuccess) << "start == goal: no search";
    PlanBudget budget;
    budget.max_planning_time = 10.0;
    EXPECT_EQ(smac.plan(map, start, goal, budget).status, PlanStatus::kSuccess) << "a request's limit wins";
    NavfnPlannerConfig n;
    n.max_planning_time = t;
    EXPECT_EQ(NavfnPlanner(n).plan(map, start, goal).status, PlanStatus::kSuccess);
  }
  SmacPlanner2DConfig c;  // Smac's default 2 s is far above a plan of this yard
  EXPECT_EQ(SmacPlanner2D(c).plan(map, start, goal).status, PlanStatus::kSuccess);
}

TEST_F(Yard, AStarAndDijkstraNavfnAgreeOnTheCost) {
  NavfnPlannerConfig c;
  const PlanResult dijkstra = NavfnPlanner(c).plan(map, start, goal);
  c.use_astar = true;
  const PlanResult astar = NavfnPlanner(c).plan(map, start, goal);
  ASSERT_EQ(dijkstra.status, PlanStatus::kSuccess) << show(map, dijkstra);
  ASSERT_EQ(astar.status, PlanStatus::kSuccess) << show(map, astar);
  EXPECT_NEAR(astar.cost, dijkstra.cost, 1e-6) << "A*:\n"
                                               << show(map, astar) << "Dijkstra:\n"
                                               << show(map, dijkstra);
  EXPECT_LT(astar.iterations, dijkstra.iterations) << "the heuristic must prune";
}

// --- typed failures ---------------------------------------------------------------------------

TEST(GridPlanners, StartAndGoalInOneLethalCellIsStartOccupiedForBoth) {
  Costmap2D map(10, 10, 0.1, 0.0, 0.0);
  map.setCost(5, 5, costmap::LETHAL_OBSTACLE);
  const msgs::Pose2D s{0.51, 0.52, 0.0}, g{0.58, 0.57, 1.0};
  EXPECT_STREQ(planStatusName(SmacPlanner2D().plan(map, s, g).status), "StartOccupied");
  const PlanResult r = NavfnPlanner().plan(map, s, g);
  EXPECT_STREQ(planStatusName(r.status), "StartOccupied") << r.message;
  EXPECT_EQ(r.message, "navfn: start and goal share a lethal cell");
}

TEST(GridPlanners, OccupiedGoalWithoutToleranceIsGoalOccupiedForBoth) {
  const char* art = R"(
    S.......
    ........
    .....#G.
  )";
  Costmap2D map = fromAscii(art, 0.1);
  const auto gc = findChar(art, 'G');
  map.setCost(gc.x, gc.y, costmap::LETHAL_OBSTACLE);
  const msgs::Pose2D s = poseOfChar(map, art, 'S'), g = poseOfChar(map, art, 'G');
  SmacPlanner2DConfig sc;
  sc.tolerance = 0.0;
  NavfnPlannerConfig nc;
  nc.tolerance = 0.0;
  PlanResult r = SmacPlanner2D(sc).plan(map, s, g);
  EXPECT_EQ(r.status, PlanStatus::kGoalOccupied) << show(map, r);
  EXPECT_TRUE(r.path.empty());
  r = NavfnPlanner(nc).plan(map, s, g);
  EXPECT_EQ(r.status, PlanStatus::kGoalOccupied) << show(map, r);
  // Inscribed is in collision too (cost >= INSCRIBED_INFLATED_OBSTACLE).
  map.setCost(gc.x, gc.y, costmap::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_STREQ(planStatusName(SmacPlanner2D(sc).plan(map, s, g).status), "GoalOccupied");
}

TEST(GridPlanners, AGoalInUnknownSpaceIsReachableOnlyWithAllowUnknown) {
  const char* art = R"(
    S.......
    ......??
    ......?G
  )";
  Costmap2D map = fromAscii(art, 0.1);
  const auto gc = findChar(art, 'G');
  map.setCost(gc.x, gc.y, costmap::NO_INFORMATION);
  const msgs::Pose2D s = poseOfChar(map, art, 'S'), g = poseOfChar(map, art, 'G');
  SmacPlanner2DConfig sc;
  sc.tolerance = 0.0;
  NavfnPlannerConfig nc;
  nc.tolerance = 0.0;
  EXPECT_STREQ(planStatusName(SmacPlanner2D(sc).plan(map, s, g).status), "Success");
  EXPECT_STREQ(planStatusName(NavfnPlanner(nc).plan(map, s, g).status), "Success");
  sc.allow_unknown = false;
  nc.allow_unknown = false;
  EXPECT_STREQ(planStatusName(SmacPlanner2D(sc).plan(map, s, g).status), "GoalOccupied");
  EXPECT_STREQ(planStatusName(NavfnPlanner(nc).plan(map, s, g).status), "GoalOccupied");
}

//! NavFn clears the robot's own cell (clearRobotCell), whatever its cost; Smac does not.
TEST(GridPlanners, NavfnPlansOutOfALethalStartCell) {
  const char* art = R"(
    ..........
    .S.......G
    ..........
  )";
  Costmap2D map = fromAscii(art, 0.1);
  const auto sc = findChar(art, 'S');
  map.setCost(sc.x, sc.y, costmap::LETHAL_OBSTACLE);
  const msgs::Pose2D s = poseOfChar(map, art, 'S'), g = poseOfChar(map, art, 'G');
  EXPECT_STREQ(planStatusName(SmacPlanner2D().plan(map, s, g).status), "StartOccupied");
  const PlanResult r = NavfnPlanner().plan(map, s, g);
  EXPECT_EQ(r.status, PlanStatus::kSuccess) << show(map, r);
}

//! The tolerance is in metres: the same grid at a coarser resolution puts the nearest free cell
//! (2 cells from a walled-in goal) outside Smac's 0.125 m.
TEST(GridPlanners, SmacToleranceIsInMetresNotCells) {
  const char* art = R"(
    S.........
    ..........
    .......###
    .......#G#
    .......###
  )";
  for (const double resolution : {0.05, 0.1}) {
    SCOPED_TRACE("resolution " + std::to_string(resolution));
    const Costmap2D map = fromAscii(art, resolution);
    const msgs::Pose2D s = poseOfChar(map, art, 'S'), g = poseOfChar(map, art, 'G');
    const PlanResult r = SmacPlanner2D().plan(map, s, g);  // tolerance 0.125 m
    if (resolution < 0.07) {
      ASSERT_EQ(r.status, PlanStatus::kApproximate) << show(map, r);
      const auto& end = r.path.poses.back();
      EXPECT_LE(std::hypot(end.x - g.x, end.y - g.y), 0.125) << show(map, r);
      EXPECT_NEAR(r.length, segmentsLength(r.path.poses), 1e-9);
    } else {
      EXPECT_EQ(r.status, PlanStatus::kNoValidPath) << show(map, r);
    }
  }
}

TEST(GridPlanners, NavfnToleranceIsInMetresNotCells) {
  const char* art = R"(
    S.........
    ..........
    ......####
    ......#G.#
    ......####
  )";
  // The nearest reachable cells are 2 cells from G: inside NavFn's 0.5 m at 0.1 m/cell, outside it
  // at 0.3 m/cell (0.6 m).
  for (const double resolution : {0.1, 0.3}) {
    SCOPED_TRACE("resolution " + std::to_string(resolution));
    const Costmap2D map = fromAscii(art, resolution);
    const PlanResult r = NavfnPlanner().plan(map, poseOfChar(map, art, 'S'), poseOfChar(map, art, 'G'));
    EXPECT_STREQ(planStatusName(r.status), resolution < 0.2 ? "Approximate" : "NoValidPath") << show(map, r);
  }
}

//! After the first cell within tolerance, Smac searches max_on_approach_iterations more for a
//! better one, then returns the best it has.
TEST(GridPlanners, SmacMaxOnApproachIterationsBoundsTheSearchNearTheGoal) {
  const char* art = R"(
    S...................
    ....................
    ..............######
    ..............#G...#
    ..............######
  )";
  const Costmap2D map = fromAscii(art, 0.05);
  const msgs::Pose2D s = poseOfChar(map, art, 'S'), g = poseOfChar(map, art, 'G');
  SmacPlanner2DConfig c;
  c.max_on_approach_iterations = 1;
  const PlanResult quick = SmacPlanner2D(c).plan(map, s, g);
  c.max_on_approach_iterations = 0;  // no limit: until the open list is exhausted
  const PlanResult full = SmacPlanner2D(c).plan(map, s, g);
  ASSERT_EQ(quick.status, PlanStatus::kApproximate) << show(map, quick);
  ASSERT_EQ(full.status, PlanStatus::kApproximate) << show(map, full);
  EXPECT_LT(quick.iterations, full.iterations) << "quick:\n"
                                               << show(map, quick) << "full:\n"
                                               << show(map, full);
  for (const PlanResult* r : {&quick, &full}) {
    const auto& end = r->path.poses.back();
    EXPECT_LE(std::hypot(end.x - g.x, end.y - g.y), 0.125) << show(map, *r);
  }
}

}  // namespace
}  // namespace ob::planner
