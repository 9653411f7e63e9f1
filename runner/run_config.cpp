#include "runner/run_config.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "runner/nav2_params.hpp"

namespace ob::runner {

namespace {

msgs::Pose2D readGoal(const YamlParams& g) {
  msgs::Pose2D p;
  p.x = g.require<double>("x");
  p.y = g.require<double>("y");
  p.theta = g.get<double>("yaw", std::nan(""));
  if (std::isfinite(p.theta) && std::fabs(p.theta) > 2 * M_PI) g.fail("yaw", "an angle in [-2pi, 2pi] [rad]");
  g.rejectUnknownKeys();
  return p;
}

//! Goals of `goals: {traverse_rows: {...}}`: the lanes between the orchard rows, driven as a
//! serpentine — into a lane at one end, out at the other, around the headland into the next.
std::vector<msgs::Pose2D> traverseRows(const YamlParams& t, const sim::WorldConfig& world) {
  const auto& rows = world.rows;
  if (rows.count < 2) t.failHere("traverse_rows needs world.rows.count >= 2 (lanes lie between rows)");
  const double margin = t.getInRange("margin", 2.0, 0.0, 50.0);  // [m] beyond the row ends
  std::vector<int> lanes;
  if (t.has("lanes")) {
    for (const auto l : t.getList<int>("lanes", {})) {
      if (l < 0 || l > rows.count - 2)
        t.fail("lanes", "lane indices in [0, " + std::to_string(rows.count - 2) + "]");
      lanes.push_back(l);
    }
  } else {
    for (int l = 0; l + 1 < rows.count; ++l) lanes.push_back(l);
  }
  t.rejectUnknownKeys();
  if (lanes.empty()) t.fail("lanes", "at least one lane");
  const double c = std::cos(rows.heading), s = std::sin(rows.heading);
  const double length = (rows.trees_per_row - 1) * rows.tree_spacing;
  auto at = [&](double along, double across) {
    msgs::Pose2D p;
    p.x = rows.origin.x + along * c - across * s;
    p.y = rows.origin.y + along * s + across * c;
    return p;
  };
  std::vector<msgs::Pose2D> goals;
  bool forward = true;
  for (const int lane : lanes) {
    const double across = (lane + 0.5) * rows.row_spacing;
    msgs::Pose2D entry = at(forward ? -margin : length + margin, across);
    msgs::Pose2D exit = at(forward ? length + margin : -margin, across);
    entry.theta = exit.theta = rows.heading + (forward ? 0.0 : M_PI);
    entry.theta = std::atan2(std::sin(entry.theta), std::cos(entry.theta));
    exit.theta = entry.theta;
    goals.push_back(entry);
    goals.push_back(exit);
    forward = !forward;
  }
  return goals;
}

//! Goal yaw left out: face along the leg that leads to the goal.
void fillYaws(std::vector<msgs::Pose2D>& goals, const sim::WorldConfig& world) {
  msgs::Pose2D prev{world.robot.start.x, world.robot.start.y, world.robot.start_yaw};
  for (auto& g : goals) {
    if (!std::isfinite(g.theta)) g.theta = std::atan2(g.y - prev.y, g.x - prev.x);
    prev = g;
  }
}

}  // namespace

RunConfig buildRunConfig(const Scenario& scenario, std::uint64_t seed, const Variant& variant) {
  RunConfig rc;
  rc.scenario_name = scenario.name();
  rc.scenario_hash = scenario.hash();
  rc.seed = seed;
  rc.variant = variant;
  rc.mode = scenario.mode();
  rc.resolved = scenario.resolve(seed, variant);
  const YamlParams root = scenario.paramsOf(rc.resolved, variant);
  for (const char* k : {"include", "name", "description", "mode", "seeds", "variants"}) root.markUsed(k);

  rc.sim = sim::readSimScenario(root);

  rc.nav2 = composeNav2Params(scenario, root, rc.resolved, variant);

  // --- Goals, limits, static mode, the known map ------------------------------------------------
  if (root.has("goals")) {
    const YAML::Node g = rc.resolved["goals"];
    if (g.IsSequence()) {
      for (const auto& gp : root.childList("goals")) rc.goals.push_back(readGoal(gp));
    } else if (g.IsMap()) {
      const YamlParams gm = root.child("goals");
      rc.goals = traverseRows(gm.requireChild("traverse_rows"), rc.sim.world);
      gm.rejectUnknownKeys();
    } else {
      root.fail("goals", "a list of {x, y, yaw} goals or {traverse_rows: {...}}");
    }
  }
  if (rc.goals.empty()) root.fail("goals", "at least one goal");
  fillYaws(rc.goals, rc.sim.world);
  rc.goals_where = root.fileOf("goals") + ":" + std::to_string(root.line("goals"));
  const auto& b = rc.sim.world.ground;
  for (std::size_t i = 0; i < rc.goals.size(); ++i) {
    const auto& g = rc.goals[i];
    if (g.x < b.origin.x || g.y < b.origin.y || g.x > b.origin.x + b.size.x || g.y > b.origin.y + b.size.y) {
      throw UserError(root.fileOf("goals") + ":" + std::to_string(root.line("goals")) + ": goals[" +
                      std::to_string(i) + "]: expected a goal on the ground rectangle, got (" +
                      std::to_string(g.x) + ", " + std::to_string(g.y) + ")");
    }
  }

  const YamlParams limits = root.child("limits");
  rc.limits.goal_timeout = limits.getInRange("goal_timeout", rc.limits.goal_timeout, 1.0, 1e5);
  rc.limits.control_period = limits.getInRange("control_period", rc.limits.control_period, 0.01, 0.5);
  limits.rejectUnknownKeys();
  const double step = rc.sim.world.robot.step;
  const double steps = rc.limits.control_period / step;
  if (std::fabs(steps - std::round(steps)) > 1e-9) {
    std::ostringstream ss;
    ss << "a whole number of robot steps (world.robot.step = " << step << " s)";
    limits.fail("control_period", ss.str());
  }

  const YamlParams st = root.child("static");
  rc.static_settings.duration = st.getInRange("duration", rc.static_settings.duration, 0.1, 600.0);
  st.rejectUnknownKeys();

  const YamlParams map = root.child("map");
  rc.known_map.kinds = map.getList<std::string>("kinds", rc.known_map.kinds);
  for (const auto& k : rc.known_map.kinds) {
    static const std::vector<std::string> kKinds = {"trunk", "post", "rock", "crate", "branch", "bush_stem"};
    if (std::find(kKinds.begin(), kKinds.end(), k) == kKinds.end()) {
      map.fail("kinds", "a list of: trunk, post, rock, crate, branch, bush_stem");
    }
  }
  rc.known_map.resolution = map.getInRange("resolution", rc.known_map.resolution, 0.01, 1.0);
  map.rejectUnknownKeys();
  return rc;
}

}  // namespace ob::runner
