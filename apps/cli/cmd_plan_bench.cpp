// orchard-bench plan-bench: the Nav2 planner-benchmark protocol on a costmap built from a map
// and a Nav2 params file — random start/goal pairs, every planner, N trials — written as an OMPL
// benchmark log (for ompl_benchmark_statistics / Planner Arena) and a CSV.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "apps/cli/commands.hpp"
#include "apps/cli/plan_support.hpp"
#include "apps/cli/progress.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/version.hpp"
#include "planner/planner_benchmark.hpp"
#include "planner/planner_factory.hpp"

namespace ob::cli {
namespace {

struct PlanBenchOptions {
  std::string map;
  std::string params;
  std::string node = "global_costmap";
  std::vector<std::string> planners;
  int pairs = 100;
  int trials = 1;
  std::uint64_t seed = 1;
  long max_iterations = 0;
  const CLI::Option* max_iterations_flag = nullptr;  // given on the command line when count() > 0
  std::string out;
  bool quiet = false;
};

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      return line.substr(line.find(':') + 2) + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) +
             " cores";
    }
  }
  return "unknown";
}

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream out;
  out << std::put_time(&tm, "%Y-%m-%dT%H:%M:%S");
  return out.str();
}

int runPlanBench(const PlanBenchOptions& o) {
  if (o.pairs < 1) throw UserError("--pairs: expected >= 1, got " + std::to_string(o.pairs));
  if (o.trials < 1) throw UserError("--trials: expected >= 1, got " + std::to_string(o.trials));
  planner::PlannerBenchmarkConfig config;
  if (o.max_iterations_flag->count() > 0)
    config.budget.max_iterations = checkedMaxIterations(o.max_iterations);
  const YamlParams params = YamlParams::loadFile(o.params);
  std::vector<std::string> names = o.planners.empty() ? planner::plannerNames() : o.planners;
  std::vector<std::unique_ptr<planner::GlobalPlanner>> owned;
  std::vector<planner::GlobalPlanner*> planners;
  for (const auto& n : names) {
    owned.push_back(plannerFromParams(params, n));
    checkBudgetFlags(*owned.back(), config.budget);  // before any run: a usage error, not a failure
    planners.push_back(owned.back().get());
  }
  PlanCostmap costmap = buildPlanCostmap(o.map, params, o.node, msgs::Pose2D{});

  config.pairs = o.pairs;
  config.trials = o.trials;
  config.seed = o.seed;
  config.experiment_name = "plan-bench_" + std::filesystem::path(o.map).stem().string();
  Progress progress("plan-bench", "runs", static_cast<long>(planners.size()) * o.pairs * o.trials, o.quiet);
  config.on_run = [&progress] { progress.advance(); };
  const planner::PlannerBenchmarkResult result =
      planner::runPlannerBenchmark(costmap.stack.getCostmap(), planners, config);
  progress.finish();

  planner::BenchmarkLogInfo info;
  info.version = versionString() + " (" + gitRevision() + ")";
  char host[256] = {0};
  info.host = gethostname(host, sizeof(host) - 1) == 0 ? host : "unknown";
  info.date = nowIso();
  info.setup = "map " + o.map + ", params " + o.params + " (" + o.node + "), seed " + std::to_string(o.seed);
  info.cpu_info = cpuInfo();
  info.experiment_properties = {{"map STRING", o.map}, {"params STRING", o.params}};
  const std::string log = planner::toOmplBenchmarkLog(result, info);
  const std::string csv = planner::toPlannerBenchmarkCsv(result);
  writeFileAtomic(o.out + "/plan_bench.log", log);
  writeFileAtomic(o.out + "/plan_bench.csv", csv);

  // Nav2's planner-benchmark summary per planner.
  std::cout << std::left << std::setw(18) << "planner" << std::right << std::setw(9) << "solved"
            << std::setw(12) << "length_m" << std::setw(12) << "time_ms" << std::setw(10) << "avg_cost"
            << std::setw(10) << "max_cost"
            << "\n";
  for (const auto& name : result.planners) {
    int n = 0, solved = 0;
    double length = 0, time = 0, avg = 0, max = 0;
    for (const auto& r : result.runs) {
      if (r.planner != name) continue;
      ++n;
      time += r.planning_time;
      if (r.status == planner::PlanStatus::kSuccess || r.status == planner::PlanStatus::kApproximate) {
        ++solved;
        length += r.length;
        avg += r.avg_cost;
        max += r.max_cost;
      }
    }
    const double k = solved ? 1.0 / solved : 0.0;
    std::cout << std::left << std::setw(18) << name << std::right << std::setw(5) << solved << "/"
              << std::setw(3) << n << std::fixed << std::setprecision(2) << std::setw(12) << length * k
              << std::setw(12) << 1e3 * time / std::max(1, n) << std::setw(10) << avg * k << std::setw(10)
              << max * k << "\n"
              << std::defaultfloat;
  }
  std::cout << "wrote " << o.out << "/plan_bench.log (ompl_benchmark_statistics " << o.out
            << "/plan_bench.log -d plan_bench.db) and plan_bench.csv\n";
  return 0;
}

}  // namespace

void addPlanBenchCommand(CommandRegistry& registry) {
  auto o = std::make_shared<PlanBenchOptions>();
  CLI::App* sub =
      registry.add("plan-bench",
                   "Nav2's planner benchmark on one map: random start/goal pairs (cost < 210, > 3 m "
                   "apart), every planner, N trials; writes plan_bench.log (OMPL benchmark log) and "
                   "plan_bench.csv",
                   [o] { return runPlanBench(*o); });
  sub->add_option("--map", o->map, "map_server map YAML")->required();
  sub->add_option("--params", o->params, "Nav2 params YAML (global_costmap, planner_server sections)")
      ->required();
  sub->add_option("--planners", o->planners,
                  "planners (plugin ids or names; default all of " + plannerNameList() + ")")
      ->delimiter(',');
  sub->add_option("--pairs", o->pairs, "random start/goal pairs (default 100)");
  sub->add_option("--trials", o->trials, "runs per pair and planner (default 1)");
  sub->add_option("--seed", o->seed, "seed of the pairs and the sampling planners (default 1)")
      ->check(unsignedInteger());
  o->max_iterations_flag =
      sub->add_option("--max-iterations", o->max_iterations,
                      "iteration budget of every request, >= 1 (default: each planner's)");
  sub->add_option("--node", o->node, "costmap node in the params file (default global_costmap)");
  sub->add_option("--out", o->out, "output folder")->required();
  sub->add_flag("--quiet,-q", o->quiet, "No progress output");
}

}  // namespace ob::cli
