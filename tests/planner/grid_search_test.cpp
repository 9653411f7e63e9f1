// The grid search core and its two wrappers (Smac 2D, NavFn) on ASCII maps.
#include "planner/grid_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "common/random.hpp"
#include "planner/grid_planners.hpp"
#include "tests/planner/orchard_map.hpp"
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

//! The search's order written plainly: an ordered set of (f, g, index) keys, f and g in float as
//! the open list keeps them, smallest f first, then the larger g, then the smaller index; a
//! cheaper way to a queued cell erases its key and inserts the new one. Same neighbour order,
//! same strict improvement, no tolerance. Whatever the open list's data structure, the search
//! must expand the same cells in the same order, so end with the same cells, cost and count.
GridSearchResult referenceSearch(const Costmap2D& map, MapLocation s, MapLocation goal,
                                 const GridSearchParams& p, bool allow_unknown) {
  const int nx = static_cast<int>(map.getSizeInCellsX()), ny = static_cast<int>(map.getSizeInCellsY());
  const GridCollisionChecker checker(map, allow_unknown);
  using Key = std::tuple<float, float, unsigned>;
  auto order = [](const Key& a, const Key& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) < std::get<0>(b);
    if (std::get<1>(a) != std::get<1>(b)) return std::get<1>(a) > std::get<1>(b);
    return std::get<2>(a) < std::get<2>(b);
  };
  std::set<Key, decltype(order)> open(order);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<bool> closed(n, false);
  std::vector<Key> key(n);
  std::vector<bool> queued(n, false);
  const double h_scale = p.use_heuristic ? GridSearch::minStepCost(p.cost_model) : 0.0;
  auto push = [&](unsigned i, double gi) {
    const int x = static_cast<int>(i) % nx, y = static_cast<int>(i) / nx;
    const double h =
        h_scale * GridSearch::octileDistance(static_cast<int>(goal.x) - x, static_cast<int>(goal.y) - y);
    if (queued[i]) open.erase(key[i]);
    key[i] = Key{static_cast<float>(gi + h), static_cast<float>(gi), i};
    open.insert(key[i]);
    queued[i] = true;
  };
  GridSearchResult r;
  const unsigned start_i = map.getIndex(s.x, s.y), goal_i = map.getIndex(goal.x, goal.y);
  g[start_i] = 0.0;
  push(start_i, 0.0);
  const int kDx[8] = {-1, 1, 0, 0, -1, 1, -1, 1};
  const int kDy[8] = {0, 0, -1, 1, -1, -1, 1, 1};
  int end = -1;
  r.status = GridSearchStatus::kExhausted;
  while (!open.empty()) {
    if (p.max_iterations > 0 && r.expansions >= p.max_iterations) {
      r.status = GridSearchStatus::kIterationLimit;
      break;
    }
    const unsigned i = std::get<2>(*open.begin());
    open.erase(open.begin());
    queued[i] = false;
    closed[i] = true;
    ++r.expansions;
    if (i == goal_i) {
      end = static_cast<int>(i);
      r.status = GridSearchStatus::kReachedGoal;
      break;
    }
    const int x = static_cast<int>(i) % nx, y = static_cast<int>(i) / nx;
    for (int k = 0; k < 8; ++k) {
      const int cx = x + kDx[k], cy = y + kDy[k];
      if (cx < 0 || cy < 0 || cx >= nx || cy >= ny) continue;
      const unsigned ci = static_cast<unsigned>(cy * nx + cx);
      if (checker.inCollision(ci) || closed[ci]) continue;
      const double gi =
          g[i] + GridSearch::stepCost(p.cost_model, p.cost_travel_multiplier, map.getCost(ci), k >= 4);
      if (gi < g[ci]) {
        g[ci] = gi;
        parent[ci] = static_cast<int>(i);
        push(ci, gi);
      }
    }
  }
  if (end < 0) return r;
  r.cost = g[static_cast<unsigned>(end)];
  for (int i = end; i >= 0; i = parent[static_cast<unsigned>(i)]) {
    MapLocation c;
    map.indexToCells(static_cast<unsigned>(i), c.x, c.y);
    r.cells.insert(r.cells.begin(), c);
  }
  return r;
}

//! Seeded random grids (costs everywhere, walls, unknown) of up to 60 x 60 cells, and the
//! planner benchmark's 400 x 400 orchard: the search against the plain reference, cell for cell.
TEST(GridSearch, ExpandsInTheOrderOfAPlainOrderedSetOpenList) {
  Rng rng = makeRng(11, "grid_search_test.reference_order");
  std::uniform_int_distribution<int> size(5, 60);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int reached = 0, other = 0;
  GridSearch search;  // reused, as the planners do: its buffers must not leak between searches
  auto compare = [&](const Costmap2D& map, MapLocation s, MapLocation g, const GridSearchParams& p,
                     bool allow_unknown, const std::string& what) {
    const auto r = search.search(GridCollisionChecker(map, allow_unknown), s, g, p);
    const auto ref = referenceSearch(map, s, g, p, allow_unknown);
    ASSERT_EQ(static_cast<int>(r.status), static_cast<int>(ref.status)) << what;
    ASSERT_EQ(r.expansions, ref.expansions) << what;
    ASSERT_EQ(r.cells, ref.cells) << what;
    ASSERT_EQ(r.cost, ref.cost) << what;
    (r.status == GridSearchStatus::kReachedGoal ? reached : other)++;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const unsigned nx = size(rng), ny = size(rng);
    Costmap2D map(nx, ny, 0.05, 0.0, 0.0);
    const double walls = u(rng) * 0.3;
    for (unsigned y = 0; y < ny; ++y) {
      for (unsigned x = 0; x < nx; ++x) {
        const double v = u(rng);
        std::uint8_t c = 0;
        if (v < walls) {
          c = costmap::LETHAL_OBSTACLE;
        } else if (v < walls + 0.03) {
          c = costmap::NO_INFORMATION;
        } else if (v < 0.7) {
          c = static_cast<std::uint8_t>(u(rng) * 252);
        }
        map.setCost(x, y, c);
      }
    }
    const MapLocation s{static_cast<unsigned>(u(rng) * nx), static_cast<unsigned>(u(rng) * ny)};
    const MapLocation g{static_cast<unsigned>(u(rng) * nx), static_cast<unsigned>(u(rng) * ny)};
    map.setCost(s.x, s.y, 0);
    map.setCost(g.x, g.y, 0);
    GridSearchParams p;
    p.max_planning_time = std::numeric_limits<double>::infinity();
    p.cost_model = trial % 2 ? TravelCostModel::kNavFn : TravelCostModel::kSmac;
    p.use_heuristic = trial % 3 != 0;
    p.cost_travel_multiplier = (trial % 5) * 0.7;
    if (trial % 7 == 0) p.max_iterations = 1 + trial;  // some end on the budget
    compare(map, s, g, p, trial % 4 != 0, "trial " + std::to_string(trial));
  }
  EXPECT_GT(reached, 100);
  EXPECT_GT(other, 10);

  test::OrchardMapSpec spec;
  spec.size_x = spec.size_y = 400 * spec.resolution;
  const Costmap2D orchard = test::makeOrchardMap(spec);
  const MapLocation s{20, 15}, g{380, 385};  // the benchmark's corner-to-corner request
  for (const double multiplier : {1.0, 2.0}) {
    GridSearchParams p;
    p.max_planning_time = std::numeric_limits<double>::infinity();
    p.cost_travel_multiplier = multiplier;
    compare(orchard, s, g, p, true, "orchard 400, multiplier " + std::to_string(multiplier));
  }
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

namespace smoother_reference {

//! Smac's smoother pass as the plain one-sweep-at-a-time loop (the implementation before the
//! sweeps were pipelined): the reference the pipelined pass must equal bit for bit.
bool admissible(const Costmap2D* map, const msgs::Pose2D& p) {
  if (map == nullptr) return true;
  unsigned int mx = 0, my = 0;
  if (!map->worldToMap(p.x, p.y, mx, my)) return false;
  const std::uint8_t c = map->getCost(mx, my);
  return !(c > costmap::MAX_NON_OBSTACLE && c != costmap::NO_INFORMATION);
}

double& field(msgs::Pose2D& p, int d) { return d == 0 ? p.x : p.y; }

bool pass(const SmootherParams& prm, std::vector<msgs::Pose2D>& path, const Costmap2D* map, int refinement) {
  std::vector<msgs::Pose2D> new_path = path, last_path = path;
  const std::size_t n = path.size();
  int iterations = 0;
  double change = prm.tolerance;
  while (change >= prm.tolerance) {
    ++iterations;
    change = 0.0;
    if (iterations >= prm.max_iterations) {
      path = last_path;
      return false;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      for (int d = 0; d < 2; ++d) {
        const double x_i = field(path[i], d);
        double& y_i = field(new_path[i], d);
        const double y_prev = field(new_path[i - 1], d), y_next = field(new_path[i + 1], d);
        const double before = y_i;
        y_i += prm.w_data * (x_i - y_i) + prm.w_smooth * (y_next + y_prev - 2.0 * y_i);
        change += std::abs(y_i - before);
      }
      if (!admissible(map, new_path[i])) {
        path = last_path;
        return false;
      }
    }
    last_path = new_path;
  }
  bool ok = true;
  if (prm.do_refinement && refinement < 4) ok = pass(prm, new_path, map, refinement + 1);
  path = new_path;
  return ok;
}

bool smooth(const SmootherParams& prm, std::vector<msgs::Pose2D>& poses, const Costmap2D* map) {
  if (prm.max_iterations <= 0) return false;
  if (poses.size() <= 11) return true;
  return pass(prm, poses, map, 0);
}

}  // namespace smoother_reference

TEST(GridSearch, PipelinedSmootherIsTheOneSweepAtATimeLoop) {
  // Random grid paths on random maps (obstacles, unknown, costs), with sweep limits around the
  // pipeline's depth, tolerances that converge early or never, and refinement on and off: the
  // pipelined pass gives the reference's status and every coordinate to the bit.
  Rng rng(20261222);
  std::uniform_int_distribution<int> cell(0, 59), step(-1, 1), length(12, 160), pick(0, 99);
  const int limits[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 50, 1000};
  const double tolerances[] = {1e-10, 1e-6, 1e-3, 1e-1, 10.0};
  int converged = 0, stopped = 0, same_path = 0, edge_rejects = 0, edge_accepts = 0;
  for (int c = 0; c < 3000; ++c) {
    Costmap2D map(60, 60, 0.05, -1.0 + 0.001 * pick(rng), 2.0);
    const int clutter = pick(rng) % 4;  // 0: open ... 3: dense
    for (unsigned y = 0; y < 60; ++y) {
      for (unsigned x = 0; x < 60; ++x) {
        const int r = pick(rng);
        std::uint8_t cost = static_cast<std::uint8_t>(r < 60 ? 0 : r * 2);
        if (r < clutter * 2) cost = costmap::LETHAL_OBSTACLE;
        if (r == 99 && clutter > 0) cost = costmap::NO_INFORMATION;
        if (r == 98 && clutter > 1) cost = costmap::INSCRIBED_INFLATED_OBSTACLE;
        map.setCost(x, y, cost);
      }
    }
    std::vector<msgs::Pose2D> path;
    const bool on_edges = pick(rng) < 15;
    int x = cell(rng), y = cell(rng);
    const int n = length(rng);
    for (int i = 0; i < n; ++i) {
      double wx = 0, wy = 0;
      map.mapToWorld(static_cast<unsigned>(x), static_cast<unsigned>(y), wx, wy);
      if (on_edges) {  // a cell's corner: the admissibility check's division decides the cell
        wx -= 0.025;
        wy -= 0.025;
      }
      path.push_back({wx, wy, 0.01 * i});
      x = std::clamp(x + step(rng), 0, 59);
      y = std::clamp(y + step(rng), 0, 59);
    }
    SmootherParams prm;
    prm.max_iterations = limits[pick(rng) % 12];
    prm.tolerance = tolerances[pick(rng) % 5];
    prm.w_data = 0.05 + 0.004 * pick(rng);
    prm.w_smooth = 0.05 + 0.0045 * pick(rng);
    prm.do_refinement = pick(rng) < 70;
    if (on_edges && pick(rng) < 50) {  // the points stay where they are and are all checked
      prm.w_data = 1.0;
      prm.w_smooth = 0.0;
    }
    const Costmap2D* m = pick(rng) < 90 ? &map : nullptr;
    std::vector<msgs::Pose2D> want = path, got = path;
    const bool want_ok = smoother_reference::smooth(prm, want, m);
    const bool got_ok = PathSmoother(prm).smooth(got, m);
    ASSERT_EQ(got_ok, want_ok) << "case " << c;
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].x, want[i].x) << "case " << c << " point " << i;
      ASSERT_EQ(got[i].y, want[i].y) << "case " << c << " point " << i;
      ASSERT_EQ(got[i].theta, want[i].theta) << "case " << c << " point " << i;
    }
    (want_ok ? converged : stopped) += 1;
    if (on_edges && prm.w_data == 1.0 && m != nullptr && prm.max_iterations > 1)
      (want_ok ? edge_accepts : edge_rejects) += 1;
    bool moved = false;
    for (std::size_t i = 0; i < got.size(); ++i)
      moved = moved || got[i].x != path[i].x || got[i].y != path[i].y;
    if (!moved) ++same_path;
  }
  // Both ends of a pass are exercised, and so are passes that end on their first sweep.
  EXPECT_GT(converged, 300);
  EXPECT_GT(stopped, 300);
  EXPECT_GT(same_path, 30);
  EXPECT_GT(edge_rejects, 20);
  EXPECT_GT(edge_accepts, 20);
}

}  // namespace
}  // namespace ob::planner
