// orchard-bench plan: one global plan on a costmap built from a map_server map and a Nav2 params
// file; writes the path as CSV and JSON and a PNG of it over the costmap.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "apps/cli/commands.hpp"
#include "apps/cli/plan_support.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/yaml_params.hpp"
#include "msgs/image_codecs_cv.hpp"
#include "pipeline/costmap/costmap_export.hpp"
#include "planner/planner_factory.hpp"

namespace ob::cli {
namespace {

struct PlanOptions {
  std::string map;
  std::string params;
  std::string node = "global_costmap";
  std::string start;
  std::string goal;
  std::string planner = "smac_2d";
  std::string out;
  long max_iterations = 0;
  std::uint64_t seed = 42;
  const CLI::Option* max_iterations_flag = nullptr;  // given on the command line when count() > 0
  const CLI::Option* seed_flag = nullptr;
};

//! The PNG of the costmap (RViz palette) with the path (red), start (green) and goal (blue)
//! drawn in, scaled up by a whole factor to about 800 pixels across so one cell stays visible.
std::string pathPng(const costmap::Costmap2D& costmap, const planner::Path& path, const msgs::Pose2D& start,
                    const msgs::Pose2D& goal) {
  const std::string png = costmap::encodeCostmapPng(costmap);
  const cv::Mat raw = msgs::codecs::imdecode(
      cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_COLOR);
  if (raw.empty()) throw std::runtime_error("plan: could not decode the costmap PNG");
  const int scale = std::max(1, 800 / std::max(1, raw.cols));
  cv::Mat image;
  cv::resize(raw, image, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const int h = static_cast<int>(costmap.getSizeInCellsY());
  auto pixel = [&](double x, double y) {
    // Continuous map coordinates [cells] to pixels; row 0 is the largest y, as in the PNG.
    const double mx = (x - costmap.getOriginX()) / costmap.getResolution();
    const double my = (y - costmap.getOriginY()) / costmap.getResolution();
    return cv::Point(static_cast<int>(std::lround(mx * scale)),
                     static_cast<int>(std::lround((h - my) * scale)));
  };
  std::vector<cv::Point> line;
  for (const auto& p : path.poses) line.push_back(pixel(p.x, p.y));
  const int thickness = std::max(1, scale / 2);
  if (line.size() > 1) cv::polylines(image, line, false, cv::Scalar(0, 0, 255), thickness, cv::LINE_AA);
  const int r = std::max(3, static_cast<int>(0.15 / costmap.getResolution() * scale));
  cv::circle(image, pixel(start.x, start.y), r, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  cv::circle(image, pixel(goal.x, goal.y), r, cv::Scalar(255, 0, 0), cv::FILLED, cv::LINE_AA);
  std::vector<unsigned char> bytes;
  if (!msgs::codecs::imencode(".png", image, bytes)) throw std::runtime_error("plan: PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

int runPlan(const PlanOptions& o) {
  const msgs::Pose2D start = parsePlanPose(o.start, "--start");
  const msgs::Pose2D goal = parsePlanPose(o.goal, "--goal");
  planner::PlanBudget budget;
  if (o.max_iterations_flag->count() > 0) budget.max_iterations = checkedMaxIterations(o.max_iterations);
  const YamlParams params = YamlParams::loadFile(o.params);
  std::unique_ptr<planner::GlobalPlanner> planner = plannerFromParams(params, o.planner);
  checkBudgetFlags(*planner, budget);
  // Without --seed the params file's seed (or the planner's default) stands.
  if (o.seed_flag->count() > 0) planner->setSeed(o.seed);
  PlanCostmap costmap = buildPlanCostmap(o.map, params, o.node, start);

  planner::PlanResult result = planner->plan(costmap.stack.getCostmap(), start, goal, budget);
  result.path.frame_id = costmap.frame_id;

  std::ostringstream csv;
  csv.precision(10);
  csv << "index,x,y,yaw\n";
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    const auto& p = result.path.poses[i];
    csv << i << ',' << p.x << ',' << p.y << ',' << p.theta << '\n';
  }
  nlohmann::ordered_json j;
  j["planner"] = planner->name();
  j["status"] = planner::planStatusName(result.status);
  j["frame_id"] = costmap.frame_id;
  j["start"] = {start.x, start.y, start.theta};
  j["goal"] = {goal.x, goal.y, goal.theta};
  j["planning_time_s"] = result.planning_time;
  j["iterations"] = result.iterations;
  j["length_m"] = result.length;
  j["cost"] = result.cost;
  j["message"] = result.message;
  j["map"] = o.map;
  j["params"] = o.params;
  nlohmann::json poses = nlohmann::json::array();
  for (const auto& p : result.path.poses) poses.push_back({p.x, p.y, p.theta});
  j["poses"] = poses;
  // Encode everything before writing anything: no half-written output.
  const std::string png = pathPng(costmap.stack.getCostmap(), result.path, start, goal);
  const std::string json = dumpJson(j, 2) + "\n";
  writeFileAtomic(o.out + "/path.csv", csv.str());
  writeFileAtomic(o.out + "/path.json", json);
  writeFileAtomic(o.out + "/path.png", png);

  std::cout << planner->name() << ": " << planner::planStatusName(result.status) << ", " << result.length
            << " m, " << result.path.size() << " poses, " << result.iterations << " iterations, "
            << result.planning_time * 1e3 << " ms; wrote " << o.out << "/path.csv, path.json, path.png\n";
  return result.hasPath() ? 0 : 1;
}

}  // namespace

void addPlanCommand(CommandRegistry& registry) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* sub =
      registry.add("plan",
                   "plan one global path on a costmap built from a map_server map and a Nav2 params "
                   "file; writes path.csv, path.json and path.png (exit 1 when no path was found)",
                   [o] { return runPlan(*o); });
  sub->add_option("--map", o->map, "map_server map YAML")->required();
  sub->add_option("--params", o->params, "Nav2 params YAML (global_costmap, planner_server sections)")
      ->required();
  sub->add_option("--start", o->start, "start X,Y[,YAW] [m, m, rad] in the costmap's frame")->required();
  sub->add_option("--goal", o->goal, "goal X,Y[,YAW] [m, m, rad]")->required();
  sub->add_option("--planner", o->planner,
                  "a planner_server plugin id of the params file (e.g. GridBased) or a planner name: " +
                      plannerNameList() + " (default smac_2d)");
  sub->add_option("--node", o->node, "costmap node in the params file (default global_costmap)");
  o->max_iterations_flag = sub->add_option("--max-iterations", o->max_iterations,
                                           "iteration budget of this request, >= 1 (default: the planner's)");
  o->seed_flag = sub->add_option("--seed", o->seed,
                                 "seed of a sampling planner (default: the params file's seed, else 42)")
                     ->check(unsignedInteger());
  sub->add_option("--out", o->out, "output folder")->required();
}

}  // namespace ob::cli
