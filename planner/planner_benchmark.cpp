#include "planner/planner_benchmark.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/random.hpp"

namespace ob::planner {

std::string settingText(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}
std::string settingText(bool v) { return v ? "1" : "0"; }

namespace {

void pathCosts(const costmap::Costmap2D& costmap, const Path& path, double& avg, double& max) {
  avg = max = 0.0;
  if (path.empty()) return;
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& p : path.poses) {
    unsigned int mx = 0, my = 0;
    if (!costmap.worldToMap(p.x, p.y, mx, my)) continue;
    const double c = costmap.getCost(mx, my);
    sum += c;
    max = std::max(max, c);
    ++n;
  }
  avg = n ? sum / static_cast<double>(n) : 0.0;
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

}  // namespace

std::vector<std::pair<msgs::Pose2D, msgs::Pose2D>> samplePlannerBenchmarkPairs(
    const costmap::Costmap2D& costmap, const PlannerBenchmarkConfig& config) {
  Rng rng = makeRng(config.seed, "plan-bench.pairs");
  std::uniform_int_distribution<unsigned int> ux(0, costmap.getSizeInCellsX() - 1);
  std::uniform_int_distribution<unsigned int> uy(0, costmap.getSizeInCellsY() - 1);
  auto draw = [&](msgs::Pose2D& p) {
    for (int tries = 0; tries < 100000; ++tries) {
      const unsigned int x = ux(rng), y = uy(rng);
      if (costmap.getCost(x, y) < config.max_endpoint_cost) {
        const auto w = costmap.mapToWorld(x, y);
        p = {w.x, w.y, 0.0};
        return true;
      }
    }
    return false;
  };
  std::vector<std::pair<msgs::Pose2D, msgs::Pose2D>> pairs;
  long attempts = 0;
  while (static_cast<int>(pairs.size()) < config.pairs) {
    msgs::Pose2D s, g;
    if (!draw(s) || !draw(g) || ++attempts > 100000L * config.pairs) {
      throw UserError("plan-bench: the map has too few cells with cost < " +
                      std::to_string(config.max_endpoint_cost) + " more than " + number(config.min_distance) +
                      " m apart");
    }
    if (std::hypot(g.x - s.x, g.y - s.y) <= config.min_distance) continue;
    pairs.emplace_back(s, g);
  }
  return pairs;
}

PlannerBenchmarkResult runPlannerBenchmark(const costmap::Costmap2D& costmap,
                                           const std::vector<GlobalPlanner*>& planners,
                                           const PlannerBenchmarkConfig& config) {
  // A budget some planner cannot honour is the caller's error: thrown before any run, not
  // recorded as that planner's failures (or a run that never ends).
  for (const GlobalPlanner* planner : planners) planner->validateBudget(config.budget);
  const auto t0 = std::chrono::steady_clock::now();
  PlannerBenchmarkResult result;
  result.config = config;
  result.pairs = samplePlannerBenchmarkPairs(costmap, config);
  const std::uint64_t base_seed = deriveSeed(config.seed, "plan-bench");
  for (GlobalPlanner* planner : planners) {
    result.planners.push_back(planner->name());
    result.time_limits.push_back(planner->timeLimit(config.budget));
    for (int p = 0; p < static_cast<int>(result.pairs.size()); ++p) {
      for (int t = 0; t < config.trials; ++t) {
        planner->setSeed(base_seed + static_cast<std::uint64_t>(p) * config.trials + t);
        const PlanResult r =
            planner->plan(costmap, result.pairs[p].first, result.pairs[p].second, config.budget);
        PlannerBenchmarkRun run;
        run.planner = planner->name();
        run.pair = p;
        run.trial = t;
        run.status = r.status;
        run.planning_time = r.planning_time;
        run.iterations = r.iterations;
        run.length = r.length;
        run.cost = r.cost;
        run.poses = r.path.size();
        pathCosts(costmap, r.path, run.avg_cost, run.max_cost);
        result.runs.push_back(run);
        if (config.on_run) config.on_run();
      }
    }
    result.settings.push_back(planner->settings());
  }
  result.total_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string toOmplBenchmarkLog(const PlannerBenchmarkResult& result, const BenchmarkLogInfo& info) {
  std::ostringstream out;
  out << "orchard-bench version " << info.version << "\n";
  std::string name = result.config.experiment_name.empty() ? "NO_NAME" : result.config.experiment_name;
  for (char& c : name) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  out << "Experiment " << name << "\n";
  auto props = info.experiment_properties;
  props.emplace_back("pairs INTEGER", std::to_string(result.config.pairs));
  props.emplace_back("trials INTEGER", std::to_string(result.config.trials));
  props.emplace_back("max_endpoint_cost INTEGER", std::to_string(result.config.max_endpoint_cost));
  props.emplace_back("min_distance REAL", number(result.config.min_distance));
  out << props.size() << " experiment properties\n";
  for (const auto& [name, value] : props) out << name << " = " << value << "\n";
  out << "Running on " << info.host << "\n";
  out << "Starting at " << info.date << "\n";
  out << "<<<|\n" << info.setup << "\n|>>>\n";
  out << "<<<|\n" << info.cpu_info << "\n|>>>\n";
  out << result.config.seed << " is the random seed\n";
  double max_time = 0.0;  // OMPL's maxTime: one limit for the experiment, the largest planner's
  for (const auto& t : result.time_limits) max_time = std::max(max_time, t.value_or(0.0));
  out << number(max_time) << " seconds per run\n";
  out << "0 MB per run\n";
  out << result.config.pairs * result.config.trials << " runs per planner\n";
  out << number(result.total_time) << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (int i = 0; i < kPlanStatusCount; ++i) out << '|' << planStatusName(static_cast<PlanStatus>(i));
  out << "\n";
  out << result.planners.size() << " planners\n";
  static const char* const kProperties[] = {
      "cost REAL",          "iterations INTEGER", "length REAL", "pair INTEGER", "path_avg_cost REAL",
      "path_max_cost REAL", "solved BOOLEAN",     "status ENUM", "time REAL",    "trial INTEGER"};
  for (std::size_t i = 0; i < result.planners.size(); ++i) {
    const std::string& planner = result.planners[i];
    out << planner << "\n";
    // OMPL's ParamSet is a std::map: its log lists the settings sorted by name.
    PlannerSettings settings = i < result.settings.size() ? result.settings[i] : PlannerSettings{};
    if (i < result.time_limits.size() && result.time_limits[i])
      settings.emplace_back("time_limit", number(*result.time_limits[i]));
    std::sort(settings.begin(), settings.end());
    out << settings.size() << " common properties\n";
    for (const auto& [key, value] : settings) out << key << " = " << value << "\n";
    out << std::size(kProperties) << " properties for each run\n";
    for (const char* p : kProperties) out << p << "\n";
    std::size_t n = 0;
    for (const auto& r : result.runs) n += r.planner == planner;
    out << n << " runs\n";
    for (const auto& r : result.runs) {
      if (r.planner != planner) continue;
      const bool solved = r.status == PlanStatus::kSuccess || r.status == PlanStatus::kApproximate;
      // Values of an unsolved run are left empty (NULL in the database), as OMPL does.
      auto when_solved = [&](double v) { return solved ? number(v) : std::string(); };
      out << when_solved(r.cost) << "; " << r.iterations << "; " << when_solved(r.length) << "; " << r.pair
          << "; " << when_solved(r.avg_cost) << "; " << when_solved(r.max_cost) << "; " << (solved ? 1 : 0)
          << "; " << static_cast<int>(r.status) << "; " << number(r.planning_time) << "; " << r.trial
          << "; \n";
    }
    out << ".\n";
  }
  return out.str();
}

std::string toPlannerBenchmarkCsv(const PlannerBenchmarkResult& result) {
  std::ostringstream out;
  out << "planner,pair,trial,start_x,start_y,goal_x,goal_y,status,solved,time_s,iterations,length_m,cost,avg_"
         "cost,"
         "max_cost\n";
  for (const auto& r : result.runs) {
    const auto& [s, g] = result.pairs[static_cast<std::size_t>(r.pair)];
    const bool solved = r.status == PlanStatus::kSuccess || r.status == PlanStatus::kApproximate;
    out << r.planner << ',' << r.pair << ',' << r.trial << ',' << number(s.x) << ',' << number(s.y) << ','
        << number(g.x) << ',' << number(g.y) << ',' << planStatusName(r.status) << ',' << (solved ? 1 : 0)
        << ',' << number(r.planning_time) << ',' << r.iterations << ',' << number(r.length) << ','
        << number(r.cost) << ',' << number(r.avg_cost) << ',' << number(r.max_cost) << '\n';
  }
  return out.str();
}

}  // namespace ob::planner
