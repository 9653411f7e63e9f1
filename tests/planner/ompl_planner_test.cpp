// OMPL planners tested OMPL's way (tests/geometric/2d/2dmap_simple.cpp): success rate and a
// length bound over N seeded runs, never an exact path.
#include "planner/ompl_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "planner/grid_planners.hpp"
#include "tests/planner/orchard_map.hpp"
#include "tests/support/ascii_path.hpp"

namespace ob::planner {
namespace {

using costmap::Costmap2D;

//! Across two tree rows: the robot must find the gaps between trunks.
struct OrchardProblem : ::testing::Test {
  test::OrchardMapSpec spec = test::smallOrchardSpec();
  Costmap2D map;
  msgs::Pose2D start{1.0, 0.75, 0.0};
  msgs::Pose2D goal{9.0, 5.25, 0.0};
  double astar_length = 0.0;

  void SetUp() override {
    map = test::makeOrchardMap(spec);
    const auto r = SmacPlanner2D().plan(map, start, goal);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << test::drawPath(map, r.path.poses);
    astar_length = r.length;
  }

  //! Every pose of the path valid for a circle robot (below INSCRIBED) and consecutive poses at
  //! most a cell apart (interpolated at the costmap's resolution).
  void expectValid(const PlanResult& r) const {
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      const auto& p = r.path.poses[i];
      unsigned mx, my;
      ASSERT_TRUE(map.worldToMap(p.x, p.y, mx, my));
      EXPECT_LT(map.getCost(mx, my), costmap::INSCRIBED_INFLATED_OBSTACLE) << i;
      if (i > 0) {
        EXPECT_LE(std::hypot(p.x - r.path.poses[i - 1].x, p.y - r.path.poses[i - 1].y),
                  spec.resolution * 1.01);
      }
    }
  }
};

struct Rate {
  int solved = 0;
  int within_bound = 0;
};

Rate runSeeds(const Costmap2D& map, OmplPlannerConfig config, const msgs::Pose2D& s, const msgs::Pose2D& g,
              double max_length, int runs, const OrchardProblem* problem) {
  Rate rate;
  OmplPlanner planner(config);
  for (int seed = 1; seed <= runs; ++seed) {
    planner.setSeed(seed);
    const PlanResult r = planner.plan(map, s, g);
    if (r.status != PlanStatus::kSuccess) continue;
    ++rate.solved;
    if (r.length <= max_length) ++rate.within_bound;
    if (problem) problem->expectValid(r);
    EXPECT_NEAR(r.path.poses.front().x, s.x, 1e-9);
    EXPECT_LE(std::hypot(r.path.poses.back().x - g.x, r.path.poses.back().y - g.y),
              config.goal_tolerance + 1e-9);
  }
  return rate;
}

//! Planner name and iteration budget; each planner must solve >= 11 of 12 seeded runs and keep
//! >= 10 of them within 1.15 x the A* path.
struct SuccessCase {
  const char* planner;
  long max_iterations;
};

class OmplSuccessRate : public OrchardProblem, public ::testing::WithParamInterface<SuccessCase> {};

TEST_P(OmplSuccessRate, SucceedsAndStaysWithin15PercentOfAStar) {
  OmplPlannerConfig c;
  c.planner = GetParam().planner;
  c.max_iterations = GetParam().max_iterations;
  const Rate r = runSeeds(map, c, start, goal, 1.15 * astar_length, 12, this);
  EXPECT_GE(r.solved, 11) << c.planner << ", A* length " << astar_length;
  EXPECT_GE(r.within_bound, 10) << c.planner << ", A* length " << astar_length;
}

INSTANTIATE_TEST_SUITE_P(Planners, OmplSuccessRate,
                         ::testing::Values(SuccessCase{"rrtstar", 1500},
                                           SuccessCase{"informed_rrtstar", 1500},
                                           SuccessCase{"bitstar", 1500}, SuccessCase{"lazyprmstar", 1000}),
                         [](const auto& info) { return std::string(info.param.planner); });

TEST_F(OrchardProblem, PrmStarWithATimeBudgetSucceeds) {
  OmplPlannerConfig c;
  c.planner = "prmstar";
  c.termination = OmplTermination::kTime;
  c.max_planning_time = 0.2;
  const Rate r = runSeeds(map, c, start, goal, 1.3 * astar_length, 10, this);
  EXPECT_GE(r.solved, 9);
  EXPECT_GE(r.within_bound, 8) << "A* length " << astar_length;
}

TEST_F(OrchardProblem, Se2WithAFootprintSucceeds) {
  OmplPlannerConfig c;
  c.planner = "rrtstar";
  c.state_space = "se2";
  c.collision_model = "footprint";
  // A 0.6 x 0.4 m box: fits the rows' gaps only when it is not across them.
  c.footprint = {{0.3, 0.2}, {0.3, -0.2}, {-0.3, -0.2}, {-0.3, 0.2}};
  c.max_iterations = 1500;
  const Rate r = runSeeds(map, c, start, goal, 1.3 * astar_length, 4, nullptr);
  EXPECT_GE(r.solved, 3);
}

TEST_F(OrchardProblem, SameSeedSamePathWithTheIterationBudget) {
  for (const std::string name : {"rrtstar", "informed_rrtstar", "bitstar", "lazyprmstar"}) {
    OmplPlannerConfig c;
    c.planner = name;
    c.max_iterations = 600;
    OmplPlanner a(c), b(c);
    const auto r1 = a.plan(map, start, goal);
    const auto r_other = a.plan(map, {1.0, 3.5, 0.0}, goal);  // draws from OMPL's RNG in between
    const auto r2 = b.plan(map, start, goal);
    ASSERT_EQ(r1.status, r2.status) << name;
    ASSERT_EQ(r1.path.size(), r2.path.size()) << name;
    for (std::size_t i = 0; i < r1.path.size(); ++i) {
      ASSERT_EQ(r1.path.poses[i].x, r2.path.poses[i].x) << name << " pose " << i;
      ASSERT_EQ(r1.path.poses[i].y, r2.path.poses[i].y) << name << " pose " << i;
    }
    EXPECT_EQ(r1.iterations, r2.iterations) << name;
    (void)r_other;
    b.setSeed(c.seed + 1);
    const auto r3 = b.plan(map, start, goal);
    if (r3.hasPath() && r1.hasPath()) {
      EXPECT_NE(r1.length, r3.length) << name << ": the seed changes the samples";
    }
  }
}

TEST_F(OrchardProblem, IterationBudgetIsHonoured) {
  OmplPlannerConfig c;
  c.planner = "rrtstar";
  c.max_iterations = 5000;
  OmplPlanner p(c);
  PlanBudget budget;
  budget.max_iterations = 250;
  const auto r = p.plan(map, start, goal, budget);
  EXPECT_EQ(r.iterations, 250);
}

TEST_F(OrchardProblem, StopOnFirstSolutionStopsEarly) {
  OmplPlannerConfig c;
  c.planner = "rrtstar";
  c.max_iterations = 20000;
  c.stop_on_first_solution = true;
  OmplPlanner p(c);
  const auto r = p.plan(map, start, goal);
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  EXPECT_LT(r.iterations, 20000);
  EXPECT_GE(p.lastTimeToFirstSolution(), 0.0);
}

TEST_F(OrchardProblem, TypedFailures) {
  OmplPlannerConfig c;
  OmplPlanner p(c);
  EXPECT_EQ(p.plan(map, {-1.0, 0.5, 0.0}, goal).status, PlanStatus::kStartOutsideMapBounds);
  EXPECT_EQ(p.plan(map, start, {50.0, 0.5, 0.0}).status, PlanStatus::kGoalOutsideMapBounds);
  const msgs::Pose2D trunk{spec.margin_x, spec.first_row_y, 0.0};
  EXPECT_EQ(p.plan(map, trunk, goal).status, PlanStatus::kStartOccupied);
  EXPECT_EQ(p.plan(map, start, trunk).status, PlanStatus::kGoalOccupied);
  // A goal walled in: no exact solution within the budget.
  Costmap2D walled = map;
  unsigned gx, gy;
  ASSERT_TRUE(walled.worldToMap(goal.x, goal.y, gx, gy));
  for (int dy = -6; dy <= 6; ++dy) {
    for (int dx = -6; dx <= 6; ++dx) {
      if (std::max(std::abs(dx), std::abs(dy)) == 6)
        walled.setCost(gx + dx, gy + dy, costmap::LETHAL_OBSTACLE);
    }
  }
  // OMPL returns the tree's state nearest the goal as an APPROXIMATE_SOLUTION; a path that ends
  // outside the goal region is no path to the goal: a failure with no path, for every planner.
  for (const std::string planner : {"rrtstar", "informed_rrtstar", "bitstar", "lazyprmstar"}) {
    c.planner = planner;
    c.max_iterations = 300;
    const auto r = OmplPlanner(c).plan(walled, start, goal);
    EXPECT_EQ(r.status, PlanStatus::kTimeout)
        << planner << ": " << planStatusName(r.status) << ", " << r.message << "\n"
        << test::drawPath(walled, r.path.poses);
    EXPECT_FALSE(r.hasPath()) << planner;
    EXPECT_TRUE(r.path.poses.empty()) << planner;
    // RRT*'s tree always has a state nearest the goal (BIT* and LazyPRM* report plain TIMEOUT).
    if (planner == "rrtstar") {
      EXPECT_NE(r.message.find("approximate solution ends"), std::string::npos) << r.message;
    }
  }
}

// A limit <= 0 would let an optimising planner run forever, and PRM* cannot stop at an iteration
// count: both are the caller's error, thrown before any planning, not a planner failure.
TEST_F(OrchardProblem, BudgetsItCannotHonourAreUserErrors) {
  OmplPlannerConfig c;
  OmplPlanner rrtstar(c);
  for (const long n : {0L, -1L}) {
    PlanBudget budget;
    budget.max_iterations = n;
    EXPECT_THROW(rrtstar.validateBudget(budget), UserError) << n;
    EXPECT_THROW(rrtstar.plan(map, start, goal, budget), UserError) << n;
  }
  for (const double t : {0.0, -0.5}) {
    PlanBudget budget;
    budget.max_planning_time = t;
    EXPECT_THROW(rrtstar.plan(map, start, goal, budget), UserError) << t;
  }
  c.planner = "prmstar";
  c.termination = OmplTermination::kTime;
  OmplPlanner prmstar(c);
  PlanBudget iterations;
  iterations.max_iterations = 100;
  try {
    prmstar.plan(map, start, goal, iterations);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("prmstar: max_iterations: prmstar takes a time budget only"),
              std::string::npos)
        << e.what();
  }
  PlanBudget time;
  time.max_planning_time = 0.05;
  EXPECT_NO_THROW(prmstar.validateBudget(time));
  // The grid planners read <= 0 as Nav2's -1 (no limit): their search ends by itself.
  PlanBudget unlimited;
  unlimited.max_iterations = 0;
  EXPECT_NO_THROW(SmacPlanner2D().validateBudget(unlimited));
  EXPECT_EQ(SmacPlanner2D().plan(map, start, goal, unlimited).status, PlanStatus::kSuccess);
}

TEST(OmplPlannerConfig, BadValuesAreUserErrors) {
  OmplPlannerConfig c;
  c.planner = "rrt_star";
  EXPECT_THROW(c.validate(), UserError);
  c = {};
  c.collision_model = "footprint";  // r2 + footprint
  EXPECT_THROW(c.validate(), UserError);
  c = {};
  c.planner = "prmstar";  // iterations by default in the struct
  EXPECT_THROW(c.validate(), UserError);
  const auto yaml = YamlParams::fromString("state_space: se3\n", "p.yaml");
  try {
    OmplPlannerConfig::fromParams(yaml, "rrtstar");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:1: state_space"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OmplPlannerConfig::fromParams(YamlParams::fromString("termination: iterations\n"), "prmstar"),
               UserError);
  EXPECT_NO_THROW(
      OmplPlannerConfig::fromParams(YamlParams::fromString("max_planning_time: 0.5\n"), "prmstar"));
}

}  // namespace
}  // namespace ob::planner
