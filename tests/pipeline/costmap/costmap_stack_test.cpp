#include "pipeline/costmap/costmap_stack.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include "common/error.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/layer_factory.hpp"
#include "pipeline/costmap/obstacle_layer.hpp"
#include "pipeline/costmap/static_layer.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "pipeline/costmap/voxel_layer.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"
#include "tests/support/helpers.hpp"

namespace ob::costmap {
namespace {

using test::laserAt;
using test::makeCloud;
using test::makeScan;

const std::string kParams = std::string(OB_SOURCE_DIR) + "/assets/params/nav2_params.yaml";

TEST(CostmapStack, LocalCostmapFromTheProjectParams) {
  const CostmapStack local = CostmapStack::fromParams(ob::YamlParams::loadFile(kParams), "local_costmap");
  const Costmap2D& grid = local.getCostmap();
  EXPECT_EQ(grid.getSizeInCellsX(), 200U);
  EXPECT_EQ(grid.getSizeInCellsY(), 200U);
  EXPECT_DOUBLE_EQ(grid.getResolution(), 0.05);
  EXPECT_EQ(local.getGlobalFrameID(), "odom");
  EXPECT_EQ(local.getBaseFrameID(), "base_link");
  EXPECT_TRUE(local.layered().isRolling());
  EXPECT_FALSE(local.layered().isTrackingUnknown());
  const auto& plugins = local.layered().getPlugins();
  ASSERT_EQ(plugins.size(), 3U);
  EXPECT_EQ(plugins[0]->getName(), "voxel_layer");
  EXPECT_NE(local.findLayer<VoxelLayer>("voxel_layer"), nullptr);
  EXPECT_NE(local.findLayer<TraversabilityLayer>("traversability_layer"), nullptr);
  EXPECT_EQ(local.findLayer<VoxelLayer>("inflation_layer"), nullptr) << "the wrong type gives nullptr";
  EXPECT_EQ(local.findLayer("nothing"), nullptr);
  EXPECT_EQ(local.findLayerOfType<TraversabilityLayer>(), local.findLayer("traversability_layer"));
  // The Husky footprint padded by 1 cm: inscribed radius 0.345 m, which inflation uses.
  EXPECT_NEAR(local.layered().getInscribedRadius(), 0.345, 1e-12);
  const auto* inflation = local.findLayer<InflationLayer>("inflation_layer");
  EXPECT_NEAR(inflation->inscribedRadius(), 0.345, 1e-12);
  EXPECT_EQ(inflation->cellInflationRadius(), 14U);
  EXPECT_DOUBLE_EQ(local.getRobotFootprint()[0].x, 0.505);
  EXPECT_DOUBLE_EQ(local.getUnpaddedRobotFootprint()[0].x, 0.495);
  EXPECT_EQ(local.topics(), (std::vector<std::string>{"obstacle_cloud", "scan", "traversable_cloud"}));
  EXPECT_EQ(local.updatePeriod(), msgs::Duration::fromSeconds(0.2));
  const auto& voxel = local.findLayer<VoxelLayer>("voxel_layer")->voxelConfig();
  EXPECT_EQ(voxel.z_voxels, 16);
  EXPECT_DOUBLE_EQ(voxel.z_resolution, 0.05);
  ASSERT_EQ(voxel.obstacle.observation_sources.size(), 1U);
  EXPECT_EQ(voxel.obstacle.observation_sources[0].topic, "scan");
  EXPECT_DOUBLE_EQ(voxel.obstacle.observation_sources[0].obstacle_max_range, 4.5);
}

TEST(CostmapStack, GlobalCostmapFromTheProjectParams) {
  const CostmapStack global = CostmapStack::fromParams(ob::YamlParams::loadFile(kParams), "global_costmap");
  EXPECT_FALSE(global.layered().isRolling());
  EXPECT_TRUE(global.layered().isTrackingUnknown());
  EXPECT_NE(global.findLayer<StaticLayer>("static_layer"), nullptr);
  EXPECT_NE(global.findLayer<ObstacleLayer>("obstacle_layer"), nullptr);
  EXPECT_EQ(global.findLayer<VoxelLayer>("obstacle_layer"), nullptr);
  EXPECT_EQ(global.findLayer<StaticLayer>("static_layer")->mapTopic(), "map");
}

TEST(CostmapStack, SetMapReachesEveryStaticLayer) {
  CostmapStack global = CostmapStack::fromParams(ob::YamlParams::loadFile(kParams), "global_costmap");
  OccupancyGrid map;
  map.resolution = 0.5F;
  map.width = 8;
  map.height = 2;
  map.origin.position = {1.0, 2.0, 0.0};
  map.data = {0, 100, -1, 0, 0, 0, 0, 0, /* second row */ 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(global.setMap(map), 1);
  // The robot stands on the right end (the obstacle layer clears under its footprint).
  global.updateMap({4.5, 2.5, 0.0}, {});
  const Costmap2D& grid = global.getCostmap();
  EXPECT_EQ(grid.getSizeInCellsX(), 8U);
  EXPECT_DOUBLE_EQ(grid.getOriginX(), 1.0);
  EXPECT_EQ(grid.getCost(1, 0), LETHAL_OBSTACLE);
  EXPECT_EQ(grid.getCost(2, 0), NO_INFORMATION) << "track_unknown_space: inflation leaves unknown cells";
  EXPECT_EQ(grid.getCost(0, 0), 158) << "0.5 m from the trunk: 252 e^(-3 (0.5 - 0.345))";
}

TEST(CostmapStack, Nav2DefaultsWhenNothingIsSet) {
  const auto root = ob::YamlParams::fromString("c:\n  c:\n    ros__parameters: {}\n", "min.yaml");
  const CostmapStack stack = CostmapStack::fromParams(root, "c");
  const CostmapStackConfig& c = stack.config();
  EXPECT_EQ(c.global_frame, "map");
  EXPECT_EQ(c.width, 5);
  EXPECT_DOUBLE_EQ(c.resolution, 0.1);
  EXPECT_FALSE(c.rolling_window);
  EXPECT_DOUBLE_EQ(c.update_frequency, 5.0);
  EXPECT_DOUBLE_EQ(c.robot_radius, 0.1);
  EXPECT_DOUBLE_EQ(c.footprint_padding, 0.01);
  EXPECT_EQ(stack.getCostmap().getSizeInCellsX(), 50U);
  // Nav2's default plugins and types.
  ASSERT_EQ(stack.layered().getPlugins().size(), 3U);
  EXPECT_NE(stack.findLayer<StaticLayer>("static_layer"), nullptr);
  EXPECT_NE(stack.findLayer<ObstacleLayer>("obstacle_layer"), nullptr);
  EXPECT_NE(stack.findLayer<InflationLayer>("inflation_layer"), nullptr);
  // robot_radius 0.1 as a 16-gon, padded by 0.01 along each axis.
  EXPECT_EQ(stack.getRobotFootprint().size(), 16U);
  EXPECT_DOUBLE_EQ(stack.getRobotFootprint()[0].x, 0.11);
  const auto& inflation = stack.findLayer<InflationLayer>("inflation_layer")->config();
  EXPECT_DOUBLE_EQ(inflation.inflation_radius, 0.55);
  EXPECT_DOUBLE_EQ(inflation.cost_scaling_factor, 10.0);
}

//! A scan with one beam straight ahead of a robot at the origin of odom, hitting grass at
//! x = 2.32 m (the middle of cell [2.30, 2.35)), and the segmenter's traversable points on it.
struct GrassScene {
  msgs::LaserScan scan = makeScan({2.02F}, 0.0F, 0.01F, 20.0F, 0.5F, 1.0);
  msgs::TransformStamped laser = laserAt(0.3, 0.0, 0.4, 0.0, 1.0);
  msgs::PointCloud grass = makeCloud({{2.31F, 0.01F, 0.2F}, {2.33F, -0.02F, 0.4F}}, 1.0);
  msgs::Point camera{0.4, 0.0, 0.8};

  //! Cost of the cell the beam hit, after one update with or without the camera.
  std::uint8_t run(CostmapStack& stack, bool with_camera) const {
    stack.addLaserScan("/scan", scan, laser);
    if (with_camera) stack.addPointCloud("/traversable_cloud", grass, camera);
    stack.updateMap({0.0, 0.0, 0.0}, msgs::Time::fromSeconds(1.0));
    unsigned mx = 0, my = 0;
    EXPECT_TRUE(stack.getCostmap().worldToMap(2.32, 0.0, mx, my));
    return stack.getCostmap().getCost(mx, my);
  }
};

TEST(CostmapStack, TheTraversableCloudClearsWhatTheLidarMarkedAndTheSwitchTurnsItOff) {
  const auto params = ob::YamlParams::loadFile(kParams);
  GrassScene scene;
  {
    CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
    EXPECT_EQ(scene.run(local, false), LETHAL_OBSTACLE) << "the LiDAR alone marks the grass";
  }
  {
    CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
    EXPECT_EQ(scene.run(local, true), FREE_SPACE) << "the paper's layer clears it (and inflation follows)";
    const auto* layer = local.findLayerOfType<TraversabilityLayer>();
    ASSERT_EQ(layer->lastModifiedCells().size(), 1U);
    unsigned mx = 0, my = 0;
    local.getCostmap().indexToCells(layer->lastModifiedCells()[0], mx, my);
    EXPECT_NEAR(local.getCostmap().mapToWorld(mx, my).x, 2.325, 1e-9);
  }
  {
    CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
    ASSERT_TRUE(local.setLayerEnabled("traversability_layer", false));
    EXPECT_EQ(scene.run(local, true), LETHAL_OBSTACLE) << "disabled: the paired run without the layer";
  }
}

TEST(CostmapStack, TopicsWithAndWithoutTheLeadingSlashAreTheSame) {
  const auto params = ob::YamlParams::loadFile(kParams);
  CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
  GrassScene scene;
  local.addLaserScan("scan", scene.scan, scene.laser);
  local.addLaserScan("/not_subscribed", scene.scan, scene.laser);  // dropped with a warning
  local.updateMap({0.0, 0.0, 0.0}, msgs::Time::fromSeconds(1.0));
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(local.getCostmap().worldToMap(2.32, 0.0, mx, my));
  EXPECT_EQ(local.getCostmap().getCost(mx, my), LETHAL_OBSTACLE);
}

TEST(CostmapStack, ResetLayersAndClearRegions) {
  const auto params = ob::YamlParams::loadFile(kParams);
  CostmapStack local = CostmapStack::fromParams(params, "local_costmap");
  GrassScene scene;
  scene.run(local, false);
  auto count_lethal = [&] {
    int n = 0;
    for (auto c : local.getCostmap().data()) n += c == LETHAL_OBSTACLE;
    return n;
  };
  ASSERT_EQ(count_lethal(), 1);

  // clear_around_robot with a 6 m square: the mark 2.3 m ahead goes; the latest scan stays
  // buffered (Nav2) and marks it again at the next update.
  local.clearAroundRobot(6.0);
  local.updateMap({0.0, 0.0, 0.0}, msgs::Time::fromSeconds(1.1));
  EXPECT_EQ(count_lethal(), 1);
  const auto* voxel = local.findLayer<VoxelLayer>("voxel_layer");
  local.clearAroundRobot(6.0);
  int unknown = 0;
  for (auto c : voxel->data()) unknown += c == NO_INFORMATION;
  EXPECT_GT(unknown, 100 * 100) << "the layer's cells inside the square are unknown now";

  // clear_except_region with a 2 m square keeps nothing 2.3 m away.
  CostmapStack other = CostmapStack::fromParams(params, "local_costmap");
  scene.run(other, false);
  other.clearExceptRegion(2.0);
  const auto* v2 = other.findLayer<VoxelLayer>("voxel_layer");
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(v2->worldToMap(2.32, 0.0, mx, my));
  EXPECT_EQ(v2->getCost(mx, my), NO_INFORMATION);

  // clear_entirely.
  local.resetLayers();
  EXPECT_EQ(count_lethal(), 0);
  for (auto c : local.getCostmap().data()) ASSERT_EQ(c, FREE_SPACE);
}

TEST(CostmapStack, IsMovableAndTheLayersFollow) {
  const auto params = ob::YamlParams::loadFile(kParams);
  CostmapStack a = CostmapStack::fromParams(params, "local_costmap");
  CostmapStack b = std::move(a);
  GrassScene scene;
  EXPECT_EQ(scene.run(b, true), FREE_SPACE);
}

TEST(CostmapStack, EnsureStaticLayerPrependsOneWhenMissing) {
  const auto params = ob::YamlParams::loadFile(kParams);
  CostmapStackOptions options;
  options.ensure_static_layer = true;
  const CostmapStack local = CostmapStack::fromParams(params, "local_costmap", options);
  ASSERT_EQ(local.layered().getPlugins().size(), 4U);
  EXPECT_NE(dynamic_cast<StaticLayer*>(local.layered().getPlugins()[0].get()), nullptr);
  const CostmapStack global = CostmapStack::fromParams(params, "global_costmap", options);
  EXPECT_EQ(global.layered().getPlugins().size(), 3U) << "already has one";
}

TEST(CostmapStack, BuiltFromCode) {
  CostmapStackConfig config;
  config.width = 4;
  config.height = 2;
  config.resolution = 0.5;
  config.robot_radius = 0.2;
  CostmapStack stack(config, "code");
  InflationLayerConfig inflation;
  inflation.inflation_radius = 0.5;
  stack.addLayer("inflation", std::make_unique<InflationLayer>(inflation));
  EXPECT_EQ(stack.getCostmap().getSizeInCellsX(), 8U);
  EXPECT_NE(stack.findLayer<InflationLayer>("inflation"), nullptr);
  EXPECT_THROW(stack.addLayer("inflation", std::make_unique<InflationLayer>()), std::invalid_argument);
  config.resolution = 0.0;
  EXPECT_THROW(CostmapStack(config, "bad"), ob::UserError);
  EXPECT_TRUE(LayerFactory::instance().hasType("orchard_bench::TraversabilityLayer"));
}

//! Nav2's rule: a misspelling of a key this project reads is an error with a hint; a key it does
//! not know (Nav2 ignores undeclared parameters) is a warning.
TEST(CostmapStack, MisspelledKeysAreErrorsWithAHint) {
  const auto misspelt = [](const std::string& body) {
    return ob::test::errorOf([&] {
      CostmapStack::fromParams(
          ob::YamlParams::fromString("c:\n  c:\n    ros__parameters:\n" + body, "typo.yaml"), "c");
    });
  };
  const std::string w = misspelt("      wdith: 3\n");
  EXPECT_EQ(
      w.rfind("typo.yaml:4: c.c.ros__parameters.wdith: unknown key, did you mean `width`? (expected one of: ",
              0),
      0U)
      << w;
  const std::string e = misspelt(
      "      plugins: [\"inflation_layer\"]\n      inflation_layer:\n        plugin: "
      "nav2_costmap_2d::InflationLayer\n        inflation_radus: 0.5\n");
  EXPECT_EQ(e.rfind("typo.yaml:7: c.c.ros__parameters.inflation_layer.inflation_radus: unknown key, did you "
                    "mean `inflation_radius`?",
                    0),
            0U)
      << e;
}

TEST(CostmapStack, UnknownKeysWarnWithFileLineAndKey) {
  std::ostringstream log;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  auto logger = std::make_shared<spdlog::logger>("capture", sink);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(logger);
  const auto root = ob::YamlParams::fromString(R"(c:
  c:
    ros__parameters:
      paint_colour: 3
      plugins: ["inflation_layer"]
      inflation_layer:
        plugin: nav2_costmap_2d::InflationLayer
        num_threads: 2
      publish_frequency: 2.0
)",
                                               "typo.yaml");
  CostmapStack::fromParams(root, "c");
  spdlog::set_default_logger(previous);
  const std::string text = log.str();
  EXPECT_NE(
      text.find(
          "typo.yaml:8: c.c.ros__parameters.inflation_layer.num_threads: a Nav2 parameter this project does "
          "not model, ignored"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("typo.yaml:4: c.c.ros__parameters.paint_colour: unknown parameter, ignored (Nav2 ignores "
                "parameters nobody declares)"),
      std::string::npos)
      << text;
  EXPECT_EQ(text.find("publish_frequency"), std::string::npos)
      << "a Nav2 parameter without effect is accepted";
}

//! A params file with `body` under `c: c: ros__parameters:` (its lines from 4 on).
std::string paramsFileOf(const std::string& body) {
  std::string text = "c:\n  c:\n    ros__parameters:\n";
  std::istringstream lines(body);
  std::string line;
  while (std::getline(lines, line)) text += "      " + line + "\n";
  return text;
}

//! The error a params body gives (test::kNoError when it is accepted).
std::string errorOf(const std::string& body) {
  return test::errorOf(
      [&] { CostmapStack::fromParams(ob::YamlParams::fromString(paramsFileOf(body), "bad.yaml"), "c"); });
}

TEST(CostmapStack, BadParamsFilesFailWithTheExactLineAndKey) {
  const std::string p = "bad.yaml:";
  const std::string k = "c.c.ros__parameters.";
  struct Case {
    std::string body, error;
  };
  const std::vector<Case> cases = {
      {"width: 3.5", p + "4: " + k + "width: expected an integer, got \"3.5\""},
      {"width: 0", p + "4: " + k + "width: expected an integer in [1, 1000000], got \"0\""},
      {"resolution: -0.05", p + "4: " + k + "resolution: expected a number > 0 [m/cell], got \"-0.05\""},
      {"rolling_window: sometimes",
       p + "4: " + k + "rolling_window: expected a boolean (true/false), got \"sometimes\""},
      {"robot_radius: -1", p + "4: " + k + "robot_radius: expected a number >= 0, got \"-1\""},
      {"footprint: \"[[0, 0], [1, 1]]\"", p + "4: " + k +
                                              "footprint: expected a polygon \"[[x0, y0], [x1, y1], [x2, "
                                              "y2], ...]\" with at least 3 points, got "
                                              "\"[[0, 0], [1, 1]]\""},
      {"plugins: [a, a]\na: {plugin: nav2_costmap_2d::InflationLayer}",
       p + "4: " + k + "plugins: expected distinct plugin names (\"a\" twice), got a list"},
      {"plugins: [foo]",
       p + "4: " + k +
           "foo.plugin: missing key (expected the plugin type, one of: "
           "nav2_costmap_2d::DenoiseLayer, nav2_costmap_2d::InflationLayer, "
           "nav2_costmap_2d::ObstacleLayer, "
           "nav2_costmap_2d::StaticLayer, nav2_costmap_2d::VoxelLayer, "
           "orchard_bench::TraversabilityLayer, orchard_costmap_plugins::TraversabilityLayer)"},
      {"plugins: [foo]\nfoo:\n  plugin: nav2_costmap_2d::FooLayer",
       p + "6: " + k +
           "foo.plugin: expected one of: nav2_costmap_2d::DenoiseLayer, nav2_costmap_2d::InflationLayer, "
           "nav2_costmap_2d::ObstacleLayer, "
           "nav2_costmap_2d::StaticLayer, nav2_costmap_2d::VoxelLayer, orchard_bench::TraversabilityLayer, "
           "orchard_costmap_plugins::TraversabilityLayer, got "
           "\"nav2_costmap_2d::FooLayer\""},
      {"plugins: [o]\no:\n  plugin: nav2_costmap_2d::ObstacleLayer\n  combination_method: 3",
       p + "7: " + k + "o.combination_method: expected an integer in [0, 2], got \"3\""},
      {"plugins: [o]\no:\n  plugin: nav2_costmap_2d::ObstacleLayer\n  observation_sources: scan scan",
       p + "7: " + k +
           "o.observation_sources: expected distinct source names (\"scan\" is listed twice), got \"scan "
           "scan\""},
      {"plugins: [o]\no:\n  plugin: nav2_costmap_2d::ObstacleLayer\n  observation_sources: scan\n  scan:\n"
       "    data_type: LaserScan2",
       p + "9: " + k + "o.scan.data_type: expected one of: LaserScan, PointCloud2, got \"LaserScan2\""},
      {"plugins: [o]\no:\n  plugin: nav2_costmap_2d::ObstacleLayer\n  observation_sources: scan\n  scan:\n"
       "    obstacle_max_range: -2.5",
       p + "9: " + k + "o.scan.obstacle_max_range: expected a number >= 0, got \"-2.5\""},
      {"plugins: [v]\nv:\n  plugin: nav2_costmap_2d::VoxelLayer\n  z_voxels: 17",
       p + "7: " + k + "v.z_voxels: expected an integer in [1, 16], got \"17\""},
      {"plugins: [v]\nv:\n  plugin: nav2_costmap_2d::VoxelLayer\n  z_resolution: 0",
       p + "7: " + k + "v.z_resolution: expected a number > 0, got \"0\""},
      {"plugins: [i]\ni:\n  plugin: nav2_costmap_2d::InflationLayer\n  inflation_radius: -0.1",
       p + "7: " + k + "i.inflation_radius: expected a number >= 0, got \"-0.1\""},
      {"plugins: [i]\ni:\n  plugin: nav2_costmap_2d::InflationLayer\n  inflate_unknown: 2",
       p + "7: " + k + "i.inflate_unknown: expected a boolean (true/false), got \"2\""},
      {"plugins: [t]\nt:\n  plugin: orchard_bench::TraversabilityLayer\n  clearing_policy: burn",
       p + "7: " + k +
           "t.clearing_policy: expected one of: clear, reduce, respect_obstacles, decay, got \"burn\""},
      {"plugins: [t]\nt:\n  plugin: orchard_bench::TraversabilityLayer\n  reduced_cost: 253",
       p + "7: " + k + "t.reduced_cost: expected an integer in [0, 252], got \"253\""},
      {"plugins: [t]\nt:\n  plugin: orchard_bench::TraversabilityLayer\n  expiry_time: 0",
       p + "7: " + k + "t.expiry_time: expected a number > 0, got \"0\""},
      {"plugins: [t]\nt:\n  plugin: orchard_bench::TraversabilityLayer\n  min_points_per_cell: 0",
       p + "7: " + k + "t.min_points_per_cell: expected an integer in [1, 65535], got \"0\""},
      {"plugins: [s]\ns:\n  plugin: nav2_costmap_2d::StaticLayer\nunknown_cost_value: 300",
       p + "7: " + k + "unknown_cost_value: expected an integer in [0, 255], got \"300\""},
  };
  for (const Case& c : cases) EXPECT_EQ(errorOf(c.body), c.error) << "params:\n" << c.body;

  // Where the costmap is missing altogether.
  try {
    CostmapStack::fromParams(ob::YamlParams::fromString("other: {}\n", "bad.yaml"), "local_costmap");
    ADD_FAILURE() << "no error";
  } catch (const ob::UserError& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:1: local_costmap: missing key (expected a mapping)");
  }
}

}  // namespace
}  // namespace ob::costmap
