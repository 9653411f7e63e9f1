// The Nav2 planner-benchmark protocol and its OMPL benchmark log, read back by OMPL's own
// ompl_benchmark_statistics when it is installed (Debian ompl-demos).
#include "planner/planner_benchmark.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "planner/grid_planners.hpp"
#include "planner/ompl_planner.hpp"
#include "tests/planner/orchard_map.hpp"

namespace ob::planner {
namespace {

struct BenchFixture : ::testing::Test {
  costmap::Costmap2D map;
  void SetUp() override { map = test::makeOrchardMap(test::smallOrchardSpec()); }
};

TEST_F(BenchFixture, PairsFollowTheProtocolAndTheSeed) {
  PlannerBenchmarkConfig c;
  c.pairs = 50;
  const auto pairs = samplePlannerBenchmarkPairs(map, c);
  ASSERT_EQ(pairs.size(), 50u);
  for (const auto& [s, g] : pairs) {
    unsigned sx, sy, gx, gy;
    ASSERT_TRUE(map.worldToMap(s.x, s.y, sx, sy));
    ASSERT_TRUE(map.worldToMap(g.x, g.y, gx, gy));
    EXPECT_LT(map.getCost(sx, sy), 210);
    EXPECT_LT(map.getCost(gx, gy), 210);
    EXPECT_GT(std::hypot(g.x - s.x, g.y - s.y), 3.0);
  }
  const auto again = samplePlannerBenchmarkPairs(map, c);
  EXPECT_EQ(again.front().first.x, pairs.front().first.x);
  c.seed = 2;
  EXPECT_NE(samplePlannerBenchmarkPairs(map, c).front().first.x, pairs.front().first.x);
}

TEST_F(BenchFixture, TooSmallAMapIsAUserError) {
  const costmap::Costmap2D tiny(20, 20, 0.05, 0.0, 0.0);  // 1 m across: no pair 3 m apart
  PlannerBenchmarkConfig c;
  c.pairs = 1;
  EXPECT_THROW(samplePlannerBenchmarkPairs(tiny, c), UserError);
}

// A budget one of the planners cannot honour is a UserError before any run, not a column of
// that planner's failures (PRM* + iterations) or a benchmark that never ends (a limit <= 0).
TEST_F(BenchFixture, ABudgetAPlannerCannotHonourIsAUserError) {
  SmacPlanner2D smac;
  OmplPlannerConfig pc;
  pc.planner = "prmstar";
  pc.termination = OmplTermination::kTime;
  OmplPlanner prmstar(pc);
  OmplPlanner rrtstar{OmplPlannerConfig{}};
  PlannerBenchmarkConfig c;
  c.pairs = 2;
  c.budget.max_iterations = 50;
  EXPECT_THROW(runPlannerBenchmark(map, {&smac, &prmstar}, c), UserError);
  c.budget.max_iterations = 0;
  EXPECT_THROW(runPlannerBenchmark(map, {&smac, &rrtstar}, c), UserError);
  c.budget.max_iterations.reset();
  c.budget.max_planning_time = -1.0;
  EXPECT_THROW(runPlannerBenchmark(map, {&rrtstar}, c), UserError);
}

std::string runLog(const costmap::Costmap2D& map, PlannerBenchmarkResult* out = nullptr) {
  SmacPlanner2D smac;
  NavfnPlanner navfn;
  OmplPlannerConfig oc;
  oc.planner = "rrtstar";
  oc.max_iterations = 300;
  OmplPlanner rrt(oc);
  PlannerBenchmarkConfig c;
  c.pairs = 6;
  c.trials = 2;
  c.experiment_name = "plan-bench synthetic orchard";  // the log makes it one word
  const auto result = runPlannerBenchmark(map, {&smac, &navfn, &rrt}, c);
  if (out) *out = result;
  BenchmarkLogInfo info;
  info.version = "0.1.0";
  info.host = "test";
  info.date = "2026-01-01T00:00:00";
  info.setup = "synthetic orchard";
  info.experiment_properties = {{"map STRING", "synthetic"}};
  return toOmplBenchmarkLog(result, info);
}

TEST_F(BenchFixture, EveryPlannerRunsEveryPairAndTrial) {
  PlannerBenchmarkResult r;
  const std::string log = runLog(map, &r);
  ASSERT_EQ(r.runs.size(), 3u * 6 * 2);
  EXPECT_EQ(r.planners, (std::vector<std::string>{"smac_2d", "navfn", "rrtstar"}));
  for (const auto& run : r.runs) {
    if (run.planner == "smac_2d") {
      EXPECT_EQ(run.status, PlanStatus::kSuccess) << "pair " << run.pair;
    }
  }
  EXPECT_NE(log.find("3 planners\n"), std::string::npos);
  EXPECT_NE(log.find("status|Success|Approximate|StartOccupied"), std::string::npos);
  const std::string csv = toPlannerBenchmarkCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 36);
}

// As ompl::tools::Benchmark: each planner's settings as "N common properties" (`name = value`,
// sorted), OMPL's own ParamSet after setup() for the OMPL planners (the range it chose for 0),
// and the largest wall-clock limit (Smac's default max_planning_time 2 s) as the time per run.
TEST_F(BenchFixture, TheLogRecordsEachPlannersSettingsAndTheTimeLimit) {
  const std::string log = runLog(map);
  EXPECT_NE(log.find("\nExperiment plan-bench_synthetic_orchard\n"), std::string::npos) << log.substr(0, 400);
  EXPECT_NE(log.find("\n2 seconds per run\n"), std::string::npos) << log.substr(0, 800);
  const auto block = [&](const std::string& planner) {
    const auto at = log.find("\n" + planner + "\n");
    EXPECT_NE(at, std::string::npos) << planner;
    const auto end = log.find(" properties for each run", at);
    return log.substr(at, end - at);
  };
  const std::string smac = block("smac_2d"), navfn = block("navfn"), rrt = block("rrtstar");
  EXPECT_NE(smac.find("common properties\nallow_unknown = 1\ncost_travel_multiplier = 1\n"),
            std::string::npos)
      << smac;
  EXPECT_NE(smac.find("\nmax_planning_time = 2\n"), std::string::npos) << smac;
  EXPECT_NE(smac.find("\ntime_limit = 2\n"), std::string::npos) << smac;
  EXPECT_EQ(navfn.find("time_limit"), std::string::npos) << "navfn has no limit (-1):\n" << navfn;
  EXPECT_NE(rrt.find("\nmax_iterations = 300\n"), std::string::npos) << rrt;
  EXPECT_NE(rrt.find("\nompl.goal_bias = 0.05"), std::string::npos) << rrt;
  EXPECT_NE(rrt.find("\nompl.rewire_factor = "), std::string::npos) << rrt;
  // range 0 in our config: OMPL's setup() chose 0.2 x the space's extent, which is what it used.
  const auto r = rrt.find("\nompl.range = ");
  ASSERT_NE(r, std::string::npos) << rrt;
  EXPECT_GT(std::stod(rrt.substr(r + 14)), 0.0) << rrt;
  // Sorted by name, as OMPL's std::map prints them.
  std::vector<std::string> keys;
  std::istringstream in(rrt);
  for (std::string line; std::getline(in, line);) {
    if (line.find(" = ") != std::string::npos) keys.push_back(line.substr(0, line.find(" = ")));
  }
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
}

TEST_F(BenchFixture, OmplBenchmarkStatisticsReadsTheLog) {
  const char* tool = "/usr/bin/ompl_benchmark_statistics";
  if (!std::filesystem::exists(tool) || std::system("python3 -c 'import sqlite3' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian ompl-demos) or python3 not installed";
  }
  const auto dir = std::filesystem::temp_directory_path() / ("ob_plan_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto log = dir / "bench.log", db = dir / "bench.db";
  std::ofstream(log) << runLog(map);
  const std::string cmd = std::string(tool) + " " + log.string() + " -d " + db.string() + " > " +
                          (dir / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << (dir / "out.txt");
  // Query the database it wrote: 12 runs per planner, statuses from our enum.
  const std::string query =
      "python3 -c \"import sqlite3,sys; c=sqlite3.connect('" + db.string() +
      "'); r=c.execute('select p.name, count(*), sum(solved) from runs join plannerConfigs p "
      "on runs.plannerid=p.id group by p.name order by p.name').fetchall(); "
      "e=c.execute('select description from enums where name=\\\"status\\\" and value=0').fetchone(); "
      "xp=c.execute('select name, timelimit from experiments').fetchone(); "
      "s=dict(c.execute('select name, settings from plannerConfigs').fetchall()); "
      "print(r, e, xp, s); sys.exit(0 if [y[1] for y in r]==[12,12,12] and e[0]=='Success' "
      "and xp==('plan-bench_synthetic_orchard', 2.0) and 'ompl.range = ' in s['rrtstar'] "
      "and 'tolerance = 0.125\\n;' in s['smac_2d'] else 1)\" > " +
      (dir / "query.txt").string();
  EXPECT_EQ(std::system(query.c_str()), 0) << "see " << (dir / "query.txt");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ob::planner
