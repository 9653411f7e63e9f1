// The grid search core and its two wrappers (Smac 2D, NavFn) on ASCII maps.
#include "planner/grid_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "common/random.hpp"
#include "planner/grid_planners.hpp"
#include "tests/support/ascii_path.hpp"

namespace ob::planner {
namespace {

using costmap::Costmap2D;
using costmap::MapLocation;
using test::drawCells;
using test::drawPath;
using test::findChar;
using test::fromAscii;

//! Brute force: Bellman-Ford relaxation over all cells until nothing changes. Slow and obviously
//! right; the reference A* and Dijkstra must match in cost.
double bruteForceCost(const Costmap2D& map, MapLocation s, MapLocation g, const GridSearchParams& p,
                      bool allow_unknown) {
  const int nx = map.getSizeInCellsX(), ny = map.getSizeInCellsY();
  const GridCollisionChecker checker(map, allow_unknown);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(nx * ny, inf);
  d[map.getIndex(s.x, s.y)] = 0.0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const double dc = d[y * nx + x];
        if (dc == inf) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int cx = x + dx, cy = y + dy;
            if ((dx == 0 && dy == 0) || cx < 0 || cy < 0 || cx >= nx || cy >= ny) continue;
            if (checker.inCollision(cy * nx + cx)) continue;
            const double step = GridSearch::stepCost(p.cost_model, p.cost_travel_multiplier,
                                                     map.getCost(cx, cy), dx != 0 && dy != 0);
            if (dc + step < d[cy * nx + cx] - 1e-12) {
              d[cy * nx + cx] = dc + step;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d[map.getIndex(g.x, g.y)];
}

//! Cost of a cell path under the model (checks it is 8-connected and collision free).
double costOfCells(const Costmap2D& map, const std::vector<MapLocation>& cells, const GridSearchParams& p,
                   bool allow_unknown) {
  const GridCollisionChecker checker(map, allow_unknown);
  double cost = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const int dx = static_cast<int>(cells[i].x) - static_cast<int>(cells[i - 1].x);
    const int dy = static_cast<int>(cells[i].y) - static_cast<int>(cells[i - 1].y);
    EXPECT_LE(std::abs(dx), 1);
    EXPECT_LE(std::abs(dy), 1);
    EXPECT_FALSE(checker.inCollision(cells[i].x, cells[i].y));
    cost += GridSearch::stepCost(p.cost_model, p.cost_travel_multiplier, map.getCost(cells[i].x, cells[i].y),
                                 dx != 0 && dy != 0);
  }
  return cost;
}

constexpr const char* kWall = R"(
  ..........
  ..S.......
  ..........
  #######...
  ..........
  ......G...
)";

TEST(GridSearch, FindsTheShortestPathAroundAWall) {
  const Costmap2D map = fromAscii(kWall);
  GridSearch search;
  GridSearchParams p;
  const auto r =
      search.search(GridCollisionChecker(map, true), findChar(kWall, 'S'), findChar(kWall, 'G'), p);
  ASSERT_EQ(r.status, GridSearchStatus::kReachedGoal) << drawCells(map, r.cells);
  // S (2,4) -> around the wall's end (7..9, 2) -> G (6,0): the optimum is 4 diagonals + 2 straights
  // ... checked against the brute force rather than by hand.
  const double expected = bruteForceCost(map, findChar(kWall, 'S'), findChar(kWall, 'G'), p, true);
  EXPECT_NEAR(r.cost, expected, 1e-9) << "path:\n" << drawCells(map, r.cells);
  EXPECT_NEAR(costOfCells(map, r.cells, p, true), r.cost, 1e-9);
  EXPECT_EQ(r.cells.front(), findChar(kWall, 'S'));
  EXPECT_EQ(r.cells.back(), findChar(kWall, 'G'));
}

TEST(GridSearch, OpenSpaceCostIsTheOctileDistance) {
  const Costmap2D map(30, 20, 1.0, 0.0, 0.0);
  GridSearch search;
  const auto r = search.search(GridCollisionChecker(map, true), {1, 2}, {25, 17}, GridSearchParams{});
  ASSERT_EQ(r.status, GridSearchStatus::kReachedGoal);
  EXPECT_NEAR(r.cost, GridSearch::octileDistance(24, 15), 1e-9);
  // The octile heuristic is exact in open space: A* expands a small fraction of what Dijkstra does.
  GridSearchParams dijkstra;
  dijkstra.use_heuristic = false;
  const auto d = search.search(GridCollisionChecker(map, true), {1, 2}, {25, 17}, dijkstra);
  EXPECT_NEAR(d.cost, r.cost, 1e-9);
  EXPECT_LT(r.expansions * 3, d.expansions) << drawCells(map, r.cells);
}

//! A* and Dijkstra, Smac and NavFn costs, against the brute force on many random grids.
TEST(GridSearch, OptimalOnRandomGridsAgainstBruteForceDijkstra) {
  Rng rng = makeRng(7, "grid_search_test");
  std::uniform_int_distribution<int> size(4, 12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0, unreachable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const unsigned nx = size(rng), ny = size(rng);
    Costmap2D map(nx, ny, 0.05, -1.0, 2.0);
    for (unsigned y = 0; y < ny; ++y) {
      for (unsigned x = 0; x < nx; ++x) {
        const double v = u(rng);
        std::uint8_t c = 0;
        if (v < 0.2) {
          c = costmap::LETHAL_OBSTACLE;
        } else if (v < 0.25) {
          c = costmap::INSCRIBED_INFLATED_OBSTACLE;
        } else if (v < 0.3) {
          c = costmap::NO_INFORMATION;
        } else if (v < 0.6) {
          c = static_cast<std::uint8_t>(u(rng) * 252);
        }
        map.setCost(x, y, c);
      }
    }
    const MapLocation s{0, 0}, g{nx - 1, ny - 1};
    map.setCost(s.x, s.y, 0);
    map.setCost(g.x, g.y, 0);
    GridSearchParams p;
    p.cost_model = trial % 2 ? TravelCostModel::kNavFn : TravelCostModel::kSmac;
    p.use_heuristic = trial % 3 != 0;
    p.cost_travel_multiplier = (trial % 5) * 0.7;
    const bool allow_unknown = trial % 4 != 0;
    GridSearch search;
    const auto r = search.search(GridCollisionChecker(map, allow_unknown), s, g, p);
    const double expected = bruteForceCost(map, s, g, p, allow_unknown);
    std::ostringstream what;
    what << "trial " << trial << " model " << (p.cost_model == TravelCostModel::kNavFn ? "navfn" : "smac")
         << " heuristic " << p.use_heuristic << " multiplier " << p.cost_travel_multiplier
         << " allow_unknown " << allow_unknown << "\ninput:\n"
         << test::toAscii(map) << "output:\n"
         << drawCells(map, r.cells) << "brute-force cost " << expected << ", got " << r.cost;
    if (std::isinf(expected)) {
      EXPECT_EQ(r.status, GridSearchStatus::kExhausted) << what.str();
      ++unreachable;
      continue;
    }
    ASSERT_EQ(r.status, GridSearchStatus::kReachedGoal) << what.str();
    EXPECT_NEAR(r.cost, expected, 1e-9 * std::max(1.0, expected)) << what.str();
    EXPECT_NEAR(costOfCells(map, r.cells, p, allow_unknown), r.cost, 1e-9 * std::max(1.0, expected))
        << what.str();
    ++compared;
  }
  // The generator must exercise both outcomes.
  EXPECT_GT(compared, 100);
  EXPECT_GT(unreachable, 10);
}

// --- the wrappers' typed failures --------------------------------------------------------------

constexpr const char* kRoom = R"(
  ############
  #S.........#
  #..........#
  #....##....#
  #....#G....#
  #....###...#
  #..........#
  ############
)";

struct Fixture : ::testing::Test {
  Costmap2D map = fromAscii(kRoom, 0.05, 1.0, -2.0);
  msgs::Pose2D S = test::poseOfChar(map, kRoom, 'S');
  msgs::Pose2D G = test::poseOfChar(map, kRoom, 'G', 1.0);
};

TEST_F(Fixture, SmacReachesTheGoalAndEndsWithItsHeading) {
  SmacPlanner2D smac;
  const auto r = smac.plan(map, S, G);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message << "\n" << drawPath(map, r.path.poses);
  EXPECT_NEAR(r.path.poses.front().x, S.x, 1e-9);
  EXPECT_NEAR(r.path.poses.back().x, G.x, 1e-9);
  EXPECT_NEAR(r.path.poses.back().y, G.y, 1e-9);
  EXPECT_DOUBLE_EQ(r.path.poses.back().theta, 1.0);
  EXPECT_GT(r.iterations, 0);
  EXPECT_NEAR(r.length, pathLength(r.path), 1e-12);
}

TEST_F(Fixture, StartOccupied) {
  SmacPlanner2D smac;
  msgs::Pose2D wall{map.getOriginX() + 0.025, map.getOriginY() + 0.025, 0.0};  // corner cell '#'
  const auto r = smac.plan(map, wall, G);
  EXPECT_EQ(r.status, PlanStatus::kStartOccupied) << r.message;
  EXPECT_TRUE(r.path.empty());
}

TEST_F(Fixture, GoalOccupiedWithoutTolerance) {
  SmacPlanner2DConfig c;
  c.tolerance = 0.0;
  SmacPlanner2D smac(c);
  msgs::Pose2D wall = G;
  wall.x -= 0.05;  // the '#' left of G
  const auto r = smac.plan(map, S, wall);
  EXPECT_EQ(r.status, PlanStatus::kGoalOccupied) << r.message;
}

TEST_F(Fixture, GoalOutsideMapBounds) {
  SmacPlanner2D smac;
  const auto r = smac.plan(map, S, {100.0, 0.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kGoalOutsideMapBounds);
  NavfnPlanner navfn;
  EXPECT_EQ(navfn.plan(map, S, {100.0, 0.0, 0.0}).status, PlanStatus::kGoalOutsideMapBounds);
  EXPECT_EQ(navfn.plan(map, {-100.0, 0.0, 0.0}, G).status, PlanStatus::kStartOutsideMapBounds);
}

TEST(GridPlanners, NoValidPathToAnEnclosedGoal) {
  const char* art = R"(
    S.......
    ....###.
    ....#G#.
    ....###.
  )";
  const Costmap2D map = fromAscii(art, 0.1);
  SmacPlanner2DConfig c;
  c.tolerance = 0.0;
  const auto r = SmacPlanner2D(c).plan(map, test::poseOfChar(map, art, 'S'), test::poseOfChar(map, art, 'G'));
  EXPECT_EQ(r.status, PlanStatus::kNoValidPath) << r.message;
  EXPECT_EQ(r.iterations, 8 * 4 - 8 - 1) << "every reachable free cell is expanded once";
}

TEST_F(Fixture, TimeoutWhenTheIterationBudgetRunsOut) {
  SmacPlanner2DConfig c;
  c.tolerance = 0.0;  // with a tolerance, Smac returns the queued cell nearest the goal instead
  SmacPlanner2D smac(c);
  PlanBudget budget;
  budget.max_iterations = 5;
  const auto r = smac.plan(map, S, G, budget);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << r.message;
  EXPECT_EQ(r.iterations, 5);
}

TEST(GridPlanners, SmacToleranceEndsNextToAnOccupiedGoal) {
  const char* art = R"(
    S.........
    ..........
    .......###
    .......#G#
    .......###
  )";
  const Costmap2D map = fromAscii(art, 0.05);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  SmacPlanner2DConfig c;  // tolerance 0.125 m = 2.5 cells
  const auto r = SmacPlanner2D(c).plan(map, s, g);
  ASSERT_EQ(r.status, PlanStatus::kApproximate) << r.message << "\n" << drawPath(map, r.path.poses);
  const auto& end = r.path.poses.back();
  EXPECT_LT(std::hypot(end.x - g.x, end.y - g.y), 0.125) << drawPath(map, r.path.poses);
  c.tolerance = 0.04;  // less than a cell: nothing close enough; 'G' is free but walled in
  EXPECT_EQ(SmacPlanner2D(c).plan(map, s, g).status, PlanStatus::kNoValidPath);
  Costmap2D lethal_goal = map;
  const auto gc = findChar(art, 'G');
  lethal_goal.setCost(gc.x, gc.y, costmap::LETHAL_OBSTACLE);
  EXPECT_EQ(SmacPlanner2D(c).plan(lethal_goal, s, g).status, PlanStatus::kGoalOccupied);
}

TEST(GridPlanners, NavfnToleranceSearchesTheSquareAroundTheGoal) {
  const char* art = R"(
    S.........
    ..........
    ......####
    ......#G.#
    ......####
  )";
  const Costmap2D map = fromAscii(art, 0.1);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  NavfnPlannerConfig c;  // tolerance 0.5 m = 5 cells
  const auto r = NavfnPlanner(c).plan(map, s, g);
  ASSERT_EQ(r.status, PlanStatus::kApproximate) << r.message << "\n" << drawPath(map, r.path.poses);
  // The nearest reachable cells are two rows up or the column left of the box: 0.2 m away.
  const auto& end = r.path.poses.back();
  EXPECT_NEAR(std::hypot(end.x - g.x, end.y - g.y), 0.2, 1e-9) << drawPath(map, r.path.poses);
  c.tolerance = 0.1;
  EXPECT_EQ(NavfnPlanner(c).plan(map, s, g).status, PlanStatus::kNoValidPath);
}

TEST(GridPlanners, UnknownSpaceIsTraversedOnlyWhenAllowed) {
  const char* art = R"(
    ....?....
    .S..?..G.
    ....?....
  )";
  const Costmap2D map = fromAscii(art, 0.05);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  SmacPlanner2DConfig c;
  c.tolerance = 0.0;
  const auto through = SmacPlanner2D(c).plan(map, s, g);
  EXPECT_EQ(through.status, PlanStatus::kSuccess) << drawPath(map, through.path.poses);
  c.allow_unknown = false;
  EXPECT_EQ(SmacPlanner2D(c).plan(map, s, g).status, PlanStatus::kNoValidPath);
  NavfnPlannerConfig n;
  n.tolerance = 0.0;
  EXPECT_EQ(NavfnPlanner(n).plan(map, s, g).status, PlanStatus::kSuccess);
  n.allow_unknown = false;
  EXPECT_EQ(NavfnPlanner(n).plan(map, s, g).status, PlanStatus::kNoValidPath);
}

TEST(GridPlanners, CostTravelMultiplierTradesDistanceForCost) {
  // A cheap detour around a band of cost 200: a large multiplier takes it, zero goes straight.
  const char* art = R"(
    ...........
    ...........
    S....8....G
    .....8.....
    .....8.....
  )";
  const Costmap2D map = fromAscii(art, 0.1);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  SmacPlanner2DConfig c;
  c.smoother.max_iterations = 0;
  c.cost_travel_multiplier = 0.0;
  const auto straight = SmacPlanner2D(c).plan(map, s, g);
  c.cost_travel_multiplier = 10.0;
  const auto detour = SmacPlanner2D(c).plan(map, s, g);
  ASSERT_TRUE(straight.hasPath() && detour.hasPath());
  EXPECT_NEAR(straight.length, 1.0, 1e-9) << drawPath(map, straight.path.poses);
  EXPECT_GT(detour.length, 1.0) << drawPath(map, detour.path.poses);
  for (const auto& p : detour.path.poses) {
    unsigned mx, my;
    ASSERT_TRUE(map.worldToMap(p.x, p.y, mx, my));
    EXPECT_EQ(map.getCost(mx, my), 0) << drawPath(map, detour.path.poses);
  }
}

TEST(GridPlanners, NavfnPlansFromInsideAnInflatedCell) {
  // NavFn clears the robot's own cell; Smac reports StartOccupied.
  const char* art = R"(
    IIII......
    ISII.....G
    IIII......
  )";
  Costmap2D map = fromAscii(art, 0.1);
  const auto sc = findChar(art, 'S');
  map.setCost(sc.x, sc.y, costmap::INSCRIBED_INFLATED_OBSTACLE);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  EXPECT_EQ(SmacPlanner2D().plan(map, s, g).status, PlanStatus::kStartOccupied);
  NavfnPlannerConfig c;
  c.tolerance = 0.0;
  // The start cell is cleared, but its neighbours are inscribed: no way out.
  EXPECT_EQ(NavfnPlanner(c).plan(map, s, g).status, PlanStatus::kNoValidPath);
  const char* art2 = R"(
    ..........
    .S.......G
    ..........
  )";
  Costmap2D map2 = fromAscii(art2, 0.1);
  map2.setCost(1, 1, costmap::INSCRIBED_INFLATED_OBSTACLE);
  const auto r =
      NavfnPlanner(c).plan(map2, test::poseOfChar(map2, art2, 'S'), test::poseOfChar(map2, art2, 'G'));
  EXPECT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_NEAR(r.path.poses.back().x, test::poseOfChar(map2, art2, 'G').x, 1e-12);
}

TEST(GridPlanners, StartAndGoalInOneCell) {
  const Costmap2D map(10, 10, 0.1, 0.0, 0.0);
  const auto r = SmacPlanner2D().plan(map, {0.51, 0.52, 0.0}, {0.53, 0.54, 2.0});
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_DOUBLE_EQ(r.path.poses[0].x, 0.51);
  EXPECT_DOUBLE_EQ(r.path.poses[0].theta, 2.0);
}

TEST(GridPlanners, SmootherShortensTheGridPathAndStaysOffObstacles) {
  const char* art = R"(
    ..............................
    ..S...........................
    ..............................
    ..........#########...........
    ..........#########...........
    ..............................
    ...........................G..
  )";
  const Costmap2D map = fromAscii(art, 0.05);
  const msgs::Pose2D s = test::poseOfChar(map, art, 'S'), g = test::poseOfChar(map, art, 'G');
  SmacPlanner2DConfig raw_config;
  raw_config.smoother.max_iterations = 0;
  const auto raw = SmacPlanner2D(raw_config).plan(map, s, g);
  const auto smooth = SmacPlanner2D().plan(map, s, g);
  ASSERT_TRUE(raw.hasPath() && smooth.hasPath());
  EXPECT_EQ(raw.path.size(), smooth.path.size());
  EXPECT_LT(smooth.length, raw.length) << "raw:\n"
                                       << drawPath(map, raw.path.poses) << "smoothed:\n"
                                       << drawPath(map, smooth.path.poses);
  for (const auto& p : smooth.path.poses) {
    unsigned mx, my;
    ASSERT_TRUE(map.worldToMap(p.x, p.y, mx, my));
    EXPECT_LT(map.getCost(mx, my), costmap::INSCRIBED_INFLATED_OBSTACLE) << drawPath(map, smooth.path.poses);
  }
  // Endpoints are fixed.
  EXPECT_DOUBLE_EQ(smooth.path.poses.front().x, raw.path.poses.front().x);
  EXPECT_DOUBLE_EQ(smooth.path.poses.back().y, raw.path.poses.back().y);
}

TEST_F(Fixture, SameRequestSamePath) {
  SmacPlanner2D a, b;
  const auto r1 = a.plan(map, S, G);
  const auto r2 = a.plan(map, S, G);
  const auto r3 = b.plan(map, S, G);
  ASSERT_EQ(r1.path.size(), r2.path.size());
  ASSERT_EQ(r1.path.size(), r3.path.size());
  for (std::size_t i = 0; i < r1.path.size(); ++i) {
    EXPECT_EQ(r1.path.poses[i].x, r2.path.poses[i].x);
    EXPECT_EQ(r1.path.poses[i].y, r3.path.poses[i].y);
  }
  EXPECT_EQ(r1.iterations, r3.iterations);
}

}  // namespace
}  // namespace ob::planner
