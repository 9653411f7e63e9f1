// Planner benchmarks on synthetic orchard costmaps (tests/planner/orchard_map.hpp): Smac-2D-like
// A* on 400 x 400 and 1000 x 1000 cells (goals: <= 5 ms and <= 60 ms), the same search core
// alone and in NavFn's Dijkstra mode, and each OMPL planner's time to its first solution.
// Figures go to results/BENCHMARKS.md; nothing here asserts on time.
#include <benchmark/benchmark.h>

#include <limits>
#include <map>
#include <memory>

#include "planner/grid_planners.hpp"
#include "planner/ompl_planner.hpp"
#include "tests/planner/orchard_map.hpp"

namespace {

using ob::costmap::Costmap2D;
using ob::planner::PlanStatus;

//! A square orchard of `cells` x `cells` at 0.05 m: rows 3 m apart, trunks every 1.5 m.
const Costmap2D& orchard(int cells) {
  static std::map<int, Costmap2D> cache;
  auto it = cache.find(cells);
  if (it == cache.end()) {
    ob::test::OrchardMapSpec spec;
    spec.size_x = spec.size_y = cells * spec.resolution;
    it = cache.emplace(cells, ob::test::makeOrchardMap(spec)).first;
  }
  return it->second;
}

//! Corner to corner: across every tree row, through the gaps between trunks.
ob::msgs::Pose2D startOf(const Costmap2D& m) { return {1.0, 0.75, 0.0}; }
ob::msgs::Pose2D goalOf(const Costmap2D& m) {
  return {m.getSizeInCellsX() * m.getResolution() - 1.0, m.getSizeInCellsY() * m.getResolution() - 0.75, 0.0};
}

void reportPlan(benchmark::State& state, const ob::planner::PlanResult& r) {
  state.counters["expansions"] = static_cast<double>(r.iterations);
  state.counters["length_m"] = r.length;
  state.counters["solved"] = r.status == PlanStatus::kSuccess ? 1.0 : 0.0;
}

//! Times planner.plan() corner to corner on the orchard of state.range(0) cells.
void timePlans(benchmark::State& state, ob::planner::GlobalPlanner& planner) {
  const Costmap2D& map = orchard(static_cast<int>(state.range(0)));
  ob::planner::PlanResult r;
  for (auto _ : state) {
    r = planner.plan(map, startOf(map), goalOf(map));
    benchmark::DoNotOptimize(r.path.poses.data());
  }
  reportPlan(state, r);
}

//! SmacPlanner2D::plan: search + smoothing + conversion, as the navigator calls it.
void BM_SmacPlanner2D(benchmark::State& state) {
  ob::planner::SmacPlanner2DConfig c;
  c.max_planning_time = std::numeric_limits<double>::infinity();  // iteration-limited only
  ob::planner::SmacPlanner2D planner(c);
  timePlans(state, planner);
}
BENCHMARK(BM_SmacPlanner2D)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);

//! The same requests with cost_travel_multiplier 0 (distance only): how much of the work above
//! is the cost penalty, which the octile heuristic does not see.
void BM_SmacPlanner2DNoCostPenalty(benchmark::State& state) {
  ob::planner::SmacPlanner2DConfig c;
  c.max_planning_time = std::numeric_limits<double>::infinity();
  c.cost_travel_multiplier = 0.0;
  ob::planner::SmacPlanner2D planner(c);
  timePlans(state, planner);
}
BENCHMARK(BM_SmacPlanner2DNoCostPenalty)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);

//! The search core alone (A*, octile heuristic).
void BM_GridSearchAStar(benchmark::State& state) {
  const Costmap2D& map = orchard(static_cast<int>(state.range(0)));
  ob::planner::GridSearch search;
  ob::planner::GridSearchParams p;
  p.max_planning_time = std::numeric_limits<double>::infinity();
  ob::costmap::MapLocation s, g;
  map.worldToMap(startOf(map).x, startOf(map).y, s.x, s.y);
  map.worldToMap(goalOf(map).x, goalOf(map).y, g.x, g.y);
  const ob::planner::GridCollisionChecker checker(map, true);
  ob::planner::GridSearchResult r;
  for (auto _ : state) {
    r = search.search(checker, s, g, p);
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["expansions"] = static_cast<double>(r.expansions);
}
BENCHMARK(BM_GridSearchAStar)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);

//! NavFn's default: Dijkstra with NavFn's cost function.
void BM_NavfnDijkstra(benchmark::State& state) {
  ob::planner::NavfnPlanner planner;
  timePlans(state, planner);
}
BENCHMARK(BM_NavfnDijkstra)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);

//! Time to the first exact solution of each OMPL planner on the 400 x 400 orchard (R^2, circle
//! robot on the inflated map), a fresh seed per iteration. PRM* runs on a time budget (OMPL's
//! PRM* cannot be iteration-limited), the others on an iteration cap they never reach here.
void BM_OmplTimeToFirstSolution(benchmark::State& state, const std::string& name) {
  const Costmap2D& map = orchard(400);
  ob::planner::OmplPlannerConfig c;
  c.planner = name;
  c.stop_on_first_solution = true;
  c.simplify = false;
  if (name == "prmstar") {
    c.termination = ob::planner::OmplTermination::kTime;
    c.max_planning_time = 10.0;
  } else {
    c.max_iterations = 200000;
  }
  ob::planner::OmplPlanner planner(c);
  std::uint64_t seed = 1;
  int solved = 0, runs = 0;
  double length = 0.0, iterations = 0.0;
  for (auto _ : state) {
    planner.setSeed(seed++);
    const auto r = planner.plan(map, startOf(map), goalOf(map));
    ++runs;
    if (r.status == PlanStatus::kSuccess) {
      ++solved;
      length += r.length;
      iterations += static_cast<double>(r.iterations);
    }
  }
  state.counters["success_rate"] = runs ? static_cast<double>(solved) / runs : 0.0;
  state.counters["length_m"] = solved ? length / solved : 0.0;
  state.counters["iterations"] = solved ? iterations / solved : 0.0;
}
BENCHMARK_CAPTURE(BM_OmplTimeToFirstSolution, rrtstar, std::string("rrtstar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OmplTimeToFirstSolution, informed_rrtstar, std::string("informed_rrtstar"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OmplTimeToFirstSolution, bitstar, std::string("bitstar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OmplTimeToFirstSolution, prmstar, std::string("prmstar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OmplTimeToFirstSolution, lazyprmstar, std::string("lazyprmstar"))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
