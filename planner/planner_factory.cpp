#include "planner/planner_factory.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "planner/grid_planners.hpp"
#include "planner/ompl_planner.hpp"

namespace ob::planner {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names = {"smac_2d", "navfn"};
  for (const auto& n : omplPlannerNames()) names.push_back(n);
  return names;
}

std::unique_ptr<GlobalPlanner> createPlanner(const std::string& name, const YamlParams& params) {
  if (name == "smac_2d")
    return std::make_unique<SmacPlanner2D>(SmacPlanner2DConfig::fromParams(params), name);
  if (name == "navfn") return std::make_unique<NavfnPlanner>(NavfnPlannerConfig::fromParams(params), name);
  const auto ompl = omplPlannerNames();
  if (std::find(ompl.begin(), ompl.end(), name) != ompl.end()) {
    return std::make_unique<OmplPlanner>(OmplPlannerConfig::fromParams(params, name), name);
  }
  throw UserError("planner: expected one of " + joined(plannerNames()) + ", got \"" + name + "\"");
}

std::unique_ptr<GlobalPlanner> createPlanner(const std::string& name) {
  return createPlanner(name, YamlParams(YAML::Node(), "<defaults>", ""));
}

std::unique_ptr<GlobalPlanner> createPlannerFromPlugin(const YamlParams& p, const std::string& type) {
  std::string plugin = type.empty() || p.has("plugin") ? p.require<std::string>("plugin") : type;
  for (auto pos = plugin.find("::"); pos != std::string::npos; pos = plugin.find("::"))
    plugin.replace(pos, 2, "/");
  if (plugin == "nav2_smac_planner/SmacPlanner2D") return createPlanner("smac_2d", p);
  if (plugin == "nav2_navfn_planner/NavfnPlanner") return createPlanner("navfn", p);
  if (plugin.rfind("ompl/", 0) == 0) return createPlanner(plugin.substr(5), p);
  p.fail("plugin", "nav2_smac_planner/SmacPlanner2D, nav2_navfn_planner/NavfnPlanner or ompl/<" +
                       joined(omplPlannerNames()) + ">");
}

}  // namespace ob::planner
