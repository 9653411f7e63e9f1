#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/costmap/costmap_2d.hpp"
#include "planner/global_planner.hpp"

namespace ob::planner {

//! The Nav2 planner benchmark protocol (nav2_system_tests/src/planning/benchmark): random
//! start/goal pairs whose cells cost < 210 and that lie > 3 m apart, every planner on every pair,
//! per planner the path length, planning time and the average and maximum cost along the path.
struct PlannerBenchmarkConfig {
  int pairs = 100;  // random start/goal pairs
  int trials = 1;   // runs per pair and planner (a sampling planner gets a new seed each)
  std::uint8_t max_endpoint_cost = 210;  // start and goal cells must cost less
  double min_distance = 3.0;             // [m] between start and goal
  std::uint64_t seed = 1;                // pairs from ob::makeRng(seed, "plan-bench.pairs")
  PlanBudget budget;                     // applied to every request
  //! One word: ompl_benchmark_statistics keeps the last whitespace-separated token of the
  //! "Experiment" line, so the log writes whitespace in it as '_'.
  std::string experiment_name = "plan-bench";
  //! Called after every run (a progress display); no part of the results.
  std::function<void()> on_run;
};

struct PlannerBenchmarkRun {
  std::string planner;
  int pair = 0;
  int trial = 0;
  PlanStatus status = PlanStatus::kNoValidPath;
  double planning_time = 0.0;  // [s]
  long iterations = 0;
  double length = 0.0;    // [m]
  double cost = 0.0;      // the planner's own objective value
  double avg_cost = 0.0;  // mean costmap cost over the path's poses (0..254)
  double max_cost = 0.0;
  std::size_t poses = 0;
};

struct PlannerBenchmarkResult {
  PlannerBenchmarkConfig config;
  std::vector<std::string> planners;  // in run order
  //! Per planner (same order): GlobalPlanner::settings() after its last run, so OMPL's values
  //! are the ones its setup() chose, and its wall-clock limit under the budget [s].
  std::vector<PlannerSettings> settings;
  std::vector<std::optional<double>> time_limits;
  std::vector<std::pair<msgs::Pose2D, msgs::Pose2D>> pairs;
  std::vector<PlannerBenchmarkRun> runs;
  double total_time = 0.0;  // [s] wall clock
};

//! Pairs per the protocol, drawn from the seed; throws UserError when the map has too few
//! suitable cells to draw them (100 000 tries per pair).
std::vector<std::pair<msgs::Pose2D, msgs::Pose2D>> samplePlannerBenchmarkPairs(
    const costmap::Costmap2D& costmap, const PlannerBenchmarkConfig& config);

//! Runs every planner on every pair (trial t of pair p seeds a sampling planner with
//! deriveSeed(seed, "plan-bench") + p * trials + t).
PlannerBenchmarkResult runPlannerBenchmark(const costmap::Costmap2D& costmap,
                                           const std::vector<GlobalPlanner*>& planners,
                                           const PlannerBenchmarkConfig& config);

//! Facts about the run for the log's header.
struct BenchmarkLogInfo {
  std::string version = "0.0.0";  // orchard-bench version
  std::string host = "unknown";
  std::string date;   // "YYYY-MM-DDTHH:MM:SS"
  std::string setup;  // free text: map file, params file, command line
  std::string cpu_info;
  std::vector<std::pair<std::string, std::string>> experiment_properties;  // "name TYPE" -> value
};

//! The result as an OMPL benchmark log (OMPL's doc/markdown/benchmark.md), which OMPL's
//! ompl_benchmark_statistics.py turns into an SQLite database for Planner Arena. As
//! ompl::tools::Benchmark writes it: per planner its settings as "N common properties" lines
//! `name = value`, sorted by name (plannerConfigs.settings in the database); "T seconds per run"
//! the largest wall-clock limit of the planners (0 only when none has one: iteration budgets).
//! Per run:
//! time REAL, solved BOOLEAN, status ENUM (PlanStatus names), length REAL, iterations INTEGER,
//! cost REAL, path_avg_cost REAL, path_max_cost REAL, pair INTEGER, trial INTEGER.
std::string toOmplBenchmarkLog(const PlannerBenchmarkResult& result, const BenchmarkLogInfo& info);

//! One row per run:
//! planner,pair,trial,start_x,start_y,goal_x,goal_y,status,solved,time_s,iterations,length_m,cost,avg_cost,max_cost
std::string toPlannerBenchmarkCsv(const PlannerBenchmarkResult& result);

}  // namespace ob::planner
