#include "runner/run_assembly.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "common/nav2_plugins.hpp"
#include "common/random.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/static_layer.hpp"
#include "pipeline/perception/external_segmenter.hpp"
#include "planner/planner_factory.hpp"
#include "runner/sensor_wiring.hpp"
#include "sim/ground_truth.hpp"

namespace ob::runner {

namespace {

//! The global planner of the params: planner_server's first plugin, read as Nav2 Humble's
//! planner_server reads its list (default ["GridBased"], whose type defaults to NavFn). Every
//! listed planner is built, as Nav2 configures them all, so a bad block fails before the run.
std::unique_ptr<planner::GlobalPlanner> makePlanner(const YamlParams& params) {
  const YamlParams server = params.child("planner_server").child("ros__parameters");
  const auto plugins =
      readNav2Plugins(server, "planner_plugins", {"GridBased"}, "nav2_navfn_planner/NavfnPlanner");
  std::unique_ptr<planner::GlobalPlanner> first;
  for (const auto& p : plugins) {
    auto made = planner::createPlannerFromPlugin(p.params, p.type);
    if (!first) first = std::move(made);
  }
  server.checkNav2Keys({"allow_partial_planning", "costmap_update_timeout"},
                       {"use_sim_time", "expected_planner_frequency", "introspection_mode"});
  return first;
}

// Nav2 nodes that this project does not run: their sections are ignored with a warning.
const std::vector<std::string> kNav2NodesNotRun = {"amcl",
                                                   "bt_navigator",
                                                   "bt_navigator_navigate_through_poses_rclcpp_node",
                                                   "bt_navigator_navigate_to_pose_rclcpp_node",
                                                   "map_server",
                                                   "map_saver",
                                                   "smoother_server",
                                                   "waypoint_follower",
                                                   "velocity_smoother",
                                                   "collision_monitor",
                                                   "docking_server",
                                                   "route_server",
                                                   "robot_state_publisher",
                                                   "loopback_simulator",
                                                   "keepout_filter_mask_server",
                                                   "keepout_costmap_filter_info_server",
                                                   "speed_filter_mask_server",
                                                   "speed_costmap_filter_info_server",
                                                   "lifecycle_manager",
                                                   "opennav_docking",
                                                   "graceful_controller"};

}  // namespace

RunParts assembleRun(const RunConfig& rc) {
  const YamlParams params = rc.nav2.params();
  RunParts parts{costmap::CostmapStack::fromParams(params, kLocalCostmap),
                 costmap::CostmapStack::fromParams(params, kGlobalCostmap),
                 perception::PerceptionConfig::fromParams(params, rc.nav2.dir),
                 nullptr,
                 "",
                 nullptr,
                 {}};
  parts.perception.camera_mount = rc.sim.sensors.camera.mount;
  parts.perception.laser_mount = rc.sim.sensors.lidar.mount;
  parts.perception.lidar3d_mount = rc.sim.sensors.lidar3d.mount;
  parts.perception.segmenter.oracle.seed = deriveSeed(rc.seed, "segmenter");
  parts.perception.segmenter.external.seed = rc.seed;  // HELLO's seed: the run's own
  parts.perception.validate();
  parts.segmenter = perception::makeSegmenter(parts.perception.segmenter);
  parts.segmenter_identity = perception::segmenterIdentity(parts.perception.segmenter);
  if (auto* external = dynamic_cast<perception::ExternalSegmenter*>(parts.segmenter.get())) {
    // The child's stderr goes to the run's log (log.txt in a suite), each line marked as its.
    external->setStderrCallback([](const std::string& line) { spdlog::info("segmenter: {}", line); });
  }
  parts.planner = makePlanner(params);
  parts.planner->setSeed(deriveSeed(rc.seed, "planner"));
  parts.navigator = navigation::NavigatorConfig::fromNav2Params(params);
  parts.navigator.max_navigation_time = rc.limits.goal_timeout;
  params.checkNav2Keys(kNav2NodesNotRun);
  return parts;
}

std::vector<std::string> validateScenario(const Scenario& scenario) {
  std::vector<std::string> identities;
  for (const auto& variant : scenario.variants()) {
    const RunConfig rc = buildRunConfig(scenario, scenario.seeds().front(), variant);
    const RunParts parts = assembleRun(rc);
    checkSensorWiring(rc.sim.sensors, parts.perception,
                      {{&parts.local, kLocalCostmap}, {&parts.global, kGlobalCostmap}},
                      scenario.paramsOf(rc.resolved, variant), rc.nav2.params());
    identities.push_back(parts.segmenter_identity);
  }
  return identities;
}

costmap::OccupancyGrid solidGrid(const sim::GroundTruth& truth, double resolution,
                                 const std::vector<std::string>& kinds) {
  const auto& b = truth.bounds();
  const unsigned sx = static_cast<unsigned>(std::ceil((b.max.x - b.min.x) / resolution));
  const unsigned sy = static_cast<unsigned>(std::ceil((b.max.y - b.min.y) / resolution));
  const sim::SolidRaster raster = truth.rasterizeSolids(b.min.x, b.min.y, sx, sy, resolution, true);
  std::vector<bool> wanted(truth.objects().size() + 1, kinds.empty());
  if (!kinds.empty()) {
    for (const auto& o : truth.objects()) {
      wanted[o.id] = std::find(kinds.begin(), kinds.end(), sim::toString(o.kind)) != kinds.end();
    }
  }
  costmap::OccupancyGrid grid;
  grid.header.frame_id = msgs::frames::kMap;
  grid.resolution = static_cast<float>(resolution);
  grid.width = sx;
  grid.height = sy;
  grid.origin.position = {b.min.x, b.min.y, 0.0};
  grid.data.assign(static_cast<std::size_t>(sx) * sy, costmap::OCC_GRID_FREE);
  for (std::size_t i = 0; i < raster.cells.size(); ++i) {
    const std::uint32_t id = raster.cells[i];
    if (id != 0 && id < wanted.size() && wanted[id]) grid.data[i] = costmap::OCC_GRID_OCCUPIED;
  }
  return grid;
}

costmap::CostmapStack makeTruthCostmap(const costmap::CostmapStack& global, const sim::GroundTruth& truth,
                                       double resolution) {
  costmap::CostmapStackConfig config;
  config.global_frame = msgs::frames::kMap;
  config.rolling_window = false;
  config.resolution = resolution;
  config.track_unknown_space = false;
  config.footprint = global.config().footprint;
  config.robot_radius = global.config().robot_radius;
  config.footprint_padding = global.config().footprint_padding;
  config.plugins = {"static_layer"};
  const auto* inflation = global.findLayerOfType<costmap::InflationLayer>();
  if (inflation != nullptr) config.plugins.push_back("inflation_layer");
  costmap::CostmapStack stack(config, "truth_costmap");
  stack.addLayer("static_layer", std::make_unique<costmap::StaticLayer>());
  if (inflation != nullptr)
    stack.addLayer("inflation_layer", std::make_unique<costmap::InflationLayer>(inflation->config()));
  stack.setMap(solidGrid(truth, resolution, {}));
  stack.updateMap({0, 0, 0}, msgs::Time{});
  return stack;
}

}  // namespace ob::runner
