#include "apps/cli/plan_support.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "pipeline/costmap/map_io.hpp"
#include "pipeline/costmap/static_layer.hpp"
#include "planner/planner_factory.hpp"

namespace ob::cli {

msgs::Pose2D parsePlanPose(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  msgs::Pose2D pose;
  char c1 = 0, c2 = 0;
  bool ok = static_cast<bool>(in >> pose.x >> c1 >> pose.y) && c1 == ',';
  if (ok && !(in >> std::ws).eof()) ok = static_cast<bool>(in >> c2 >> pose.theta) && c2 == ',';
  ok = ok && (in >> std::ws).eof() && std::isfinite(pose.x) && std::isfinite(pose.y) &&
       std::isfinite(pose.theta);
  if (!ok) throw UserError(flag + ": expected X,Y or X,Y,YAW [m, m, rad], got \"" + text + "\"");
  return pose;
}

std::string plannerNameList() {
  std::string out;
  for (const auto& n : planner::plannerNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::unique_ptr<planner::GlobalPlanner> plannerFromParams(const YamlParams& params, const std::string& name) {
  const YamlParams server = params.child("planner_server").child("ros__parameters");
  server.markUsed("planner_plugins");
  server.markUsed("expected_planner_frequency");
  server.markUsed("use_sim_time");
  if (server.has(name)) {
    const YamlParams mapping = server.child(name);
    if (mapping.has("plugin")) return planner::createPlannerFromPlugin(mapping);
    return planner::createPlanner(name, mapping);
  }
  const auto names = planner::plannerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return planner::createPlanner(name);
  throw UserError("--planner: expected a planner_server plugin id of " + params.file() + " or one of " +
                  plannerNameList() + ", got \"" + name + "\"");
}

PlanCostmap buildPlanCostmap(const std::string& map_yaml, const YamlParams& params, const std::string& node,
                             const msgs::Pose2D& robot) {
  costmap::CostmapStackOptions options;
  options.ensure_static_layer = true;
  PlanCostmap out{costmap::CostmapStack::fromParams(params, node, options), ""};
  out.frame_id = out.stack.getGlobalFrameID();
  costmap::OccupancyGrid map = costmap::loadMapFromYaml(map_yaml);
  map.header.frame_id = out.frame_id;  // a map file has no frame: the costmap's global frame
  std::set<std::string> topics;
  for (const auto& plugin : out.stack.layered().getPlugins()) {
    if (const auto* s = dynamic_cast<const costmap::StaticLayer*>(plugin.get())) topics.insert(s->mapTopic());
  }
  for (const auto& topic : topics) out.stack.addMap(topic, map);
  out.stack.updateMap(robot, msgs::Time{});
  return out;
}

long checkedMaxIterations(long n) {
  if (n < 1) throw UserError("--max-iterations: expected >= 1, got " + std::to_string(n));
  return n;
}

void checkBudgetFlags(const planner::GlobalPlanner& planner, const planner::PlanBudget& budget) {
  try {
    planner.validateBudget(budget);
  } catch (const UserError& e) {
    throw UserError(std::string("--max-iterations: ") + e.what());
  }
}

}  // namespace ob::cli
