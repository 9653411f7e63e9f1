// End to end through the costmap: a frame of grass in front of the robot, through sync, the
// oracle, the mask AND depth rule, depth_image_proc and the pose buffer, into a CostmapStack
// whose TraversabilityLayer clears exactly the cells the grass covers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <set>

#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "pipeline/perception/rigid_transform.hpp"
#include "runner/sim_bridge.hpp"
#include "tests/pipeline/perception/ground_frame.hpp"
#include "tests/support/ascii_costmap.hpp"

namespace ob::perception {
namespace {

//! The pipeline of a params file, its oracle seeded with 1, handing on to `sink` — the runner's
//! CostmapFanOut, the one adapter from the pipeline's output to costmap stacks.
std::unique_ptr<PerceptionPipeline> makePipeline(const YamlParams& root, const std::string& base_dir,
                                                 CostmapSink* sink) {
  PerceptionConfig config = PerceptionConfig::fromParams(root, base_dir);
  config.segmenter.oracle.seed = 1;
  return std::make_unique<PerceptionPipeline>(config, makeSegmenter(config.segmenter), sink);
}

// The local costmap knows nothing (track_unknown_space) except what the traversability layer
// clears, so the cleared cells are exactly the FREE_SPACE ones.
const char* kParams = R"(
local_costmap:
  local_costmap:
    ros__parameters:
      global_frame: odom
      robot_base_frame: base_link
      rolling_window: true
      width: 6
      height: 6
      resolution: 0.1
      track_unknown_space: true
      plugins: ["traversability_layer"]
      traversability_layer:
        plugin: "orchard_bench::TraversabilityLayer"
        observation_sources: traversable_cloud
        traversable_cloud:
          topic: /traversable_cloud
          data_type: "PointCloud2"
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
perception:
  ros__parameters:
    segmenter: oracle
    traversable_topic: /traversable_cloud
    camera_pose: [0.3, 0.0, 0.6, 0.0, 0.35, 0.0]
)";

std::set<std::pair<int, int>> freeCells(const costmap::Costmap2D& grid) {
  std::set<std::pair<int, int>> out;
  for (unsigned y = 0; y < grid.getSizeInCellsY(); ++y)
    for (unsigned x = 0; x < grid.getSizeInCellsX(); ++x)
      if (grid.getCost(x, y) == costmap::FREE_SPACE) {
        const auto c = grid.mapToWorld(x, y);
        out.insert({static_cast<int>(std::floor(c.x / grid.getResolution())),
                    static_cast<int>(std::floor(c.y / grid.getResolution()))});
      }
  return out;
}

std::string expectedArt(const costmap::Costmap2D& grid, const std::set<std::pair<int, int>>& cells) {
  costmap::Costmap2D map(grid.getSizeInCellsX(), grid.getSizeInCellsY(), grid.getResolution(),
                         grid.getOriginX(), grid.getOriginY(), costmap::NO_INFORMATION);
  map.resetMap();
  for (const auto& [cx, cy] : cells) {
    unsigned mx = 0, my = 0;
    if (map.worldToMap((cx + 0.5) * grid.getResolution(), (cy + 0.5) * grid.getResolution(), mx, my))
      map.setCost(mx, my, costmap::FREE_SPACE);
  }
  return test::toAscii(map);
}

void runFrame(costmap::CostmapStack& local, PerceptionPipeline& pipeline, const test::GroundFrame& g,
              const msgs::Pose& base) {
  pipeline.setCameraInfo(g.frame.camera_info);
  pipeline.addPose(msgs::Time::fromSeconds(0.0), base);
  pipeline.addPose(msgs::Time::fromSeconds(2.0), base);
  const msgs::Time t = msgs::Time::fromSeconds(1.0);
  auto share = [&](msgs::Image im) {
    im.header.stamp = t;
    return std::make_shared<const msgs::Image>(std::move(im));
  };
  pipeline.addImage(share(g.frame.rgb));
  pipeline.addLabels(share(g.frame.labels));
  pipeline.addDepth(share(g.frame.depth));
  local.updateMap({base.position.x, base.position.y, base.orientation.yaw()}, t);
}

TEST(PerceptionToCostmap, AFrameOfGrassInFrontOfTheRobotClearsExactlyThoseCells) {
  const auto root = YamlParams::fromString(kParams, "params.yaml");
  costmap::CostmapStack local = costmap::CostmapStack::fromParams(root, "local_costmap");
  runner::CostmapFanOut sink({&local});
  auto pipeline = makePipeline(root, "", &sink);
  msgs::Pose base;
  base.position = {1.0, 2.0, 0.0};
  base.orientation = msgs::Quaternion::fromYaw(0.3);
  // Grass 1.2..2.2 m ahead and across the view, cut by the image border (odom, cell-aligned).
  const test::GroundFrame g = test::renderGroundFrame(compose(base, pipeline->config().cameraOpticalInBase()),
                                                      2.2, 0.5, 3.2, 4.5, 0.1);
  ASSERT_GT(g.grass_cells.size(), 20U);
  runFrame(local, *pipeline, g, base);
  ASSERT_EQ(pipeline->stats().traversable_clouds, 1U);
  const costmap::Costmap2D& grid = local.getCostmap();
  EXPECT_EQ(freeCells(grid), g.grass_cells) << "costmap:\n"
                                            << test::toAscii(grid) << "expected (the grass cells '.'):\n"
                                            << expectedArt(grid, g.grass_cells);
  // Every other cell is still unknown: nothing else was touched.
  for (unsigned i = 0; i < grid.getSizeInCellsX() * grid.getSizeInCellsY(); ++i) {
    const auto c = grid.getCost(i);
    EXPECT_TRUE(c == costmap::FREE_SPACE || c == costmap::NO_INFORMATION)
        << "cell " << i << " cost " << int(c);
  }
}

TEST(PerceptionToCostmap, WithTheLayerDisabledNothingIsCleared) {
  const auto root = YamlParams::fromString(kParams, "params.yaml");
  costmap::CostmapStack local = costmap::CostmapStack::fromParams(root, "local_costmap");
  ASSERT_TRUE(local.setLayerEnabled("traversability_layer", false));
  runner::CostmapFanOut sink({&local});
  auto pipeline = makePipeline(root, "", &sink);
  msgs::Pose base;
  base.position = {1.0, 2.0, 0.0};
  base.orientation = msgs::Quaternion::fromYaw(0.3);
  const test::GroundFrame g = test::renderGroundFrame(compose(base, pipeline->config().cameraOpticalInBase()),
                                                      2.2, 0.5, 3.2, 4.5, 0.1);
  runFrame(local, *pipeline, g, base);
  EXPECT_TRUE(freeCells(local.getCostmap()).empty()) << test::toAscii(local.getCostmap());
}

// The paper's Fig. 8 in miniature, with the project's params file (voxel layer on the LiDAR, the
// traversability layer, inflation): the scan returns from the front of a grass patch are marked
// lethal; the camera's traversable cloud of the same frame clears them, and touches no cell
// outside the grass.
TEST(PerceptionToCostmap, TheProjectParamsClearWhatTheLidarMarksInTheGrass) {
  const auto root = YamlParams::loadFile("assets/params/nav2_params.yaml");
  const msgs::Pose base;  // the robot at the odom origin, facing +x
  const double res = 0.05;
  auto run = [&](bool with_layer, std::set<std::pair<int, int>>* grass_cells) {
    auto local =
        std::make_unique<costmap::CostmapStack>(costmap::CostmapStack::fromParams(root, "local_costmap"));
    local->setLayerEnabled("traversability_layer", with_layer);
    runner::CostmapFanOut sink({local.get()});
    auto pipeline = makePipeline(root, "assets/params", &sink);
    const test::GroundFrame g = test::renderGroundFrame(
        compose(base, pipeline->config().cameraOpticalInBase()), 1.5, -1.0, 2.5, 1.0, res);
    if (grass_cells) *grass_cells = g.grass_cells;
    // A horizontal scan from the laser mount: returns where the beam meets the patch's front
    // (x = 1.52 m, inside the first row of grass cells), nothing elsewhere.
    const msgs::SensorMount& laser = pipeline->config().laser_mount;
    msgs::LaserScan scan;
    scan.header.stamp = msgs::Time::fromSeconds(1.0);
    scan.header.frame_id = "laser";
    scan.angle_min = -0.6F;
    scan.angle_increment = 0.01F;
    scan.range_min = 0.5F;
    scan.range_max = 20.0F;
    for (int i = 0; i <= 120; ++i) {
      const double a = scan.angle(static_cast<std::size_t>(i));
      const double r = (1.52 - laser.x) / std::cos(a);
      scan.ranges.push_back(std::abs(r * std::sin(a)) < 0.95 ? static_cast<float>(r)
                                                             : std::numeric_limits<float>::infinity());
    }
    scan.angle_max = scan.angle(scan.ranges.size() - 1);
    pipeline->setCameraInfo(g.frame.camera_info);
    pipeline->addPose(msgs::Time::fromSeconds(0.0), base);
    pipeline->addPose(msgs::Time::fromSeconds(2.0), base);
    pipeline->addLaserScan(scan);
    const msgs::Time t = msgs::Time::fromSeconds(1.0);
    auto share = [&](msgs::Image im) {
      im.header.stamp = t;
      return std::make_shared<const msgs::Image>(std::move(im));
    };
    pipeline->addImage(share(g.frame.rgb));
    pipeline->addLabels(share(g.frame.labels));
    pipeline->addDepth(share(g.frame.depth));
    local->updateMap({0.0, 0.0, 0.0}, t);
    return local;
  };
  std::set<std::pair<int, int>> grass;
  const auto without = run(false, &grass);
  const auto with = run(true, nullptr);
  const costmap::Costmap2D& a = without->getCostmap();
  const costmap::Costmap2D& b = with->getCostmap();
  std::size_t marked = 0;
  for (unsigned y = 0; y < a.getSizeInCellsY(); ++y) {
    for (unsigned x = 0; x < a.getSizeInCellsX(); ++x) {
      const auto c = a.mapToWorld(x, y);
      const std::pair<int, int> cell{static_cast<int>(std::floor(c.x / res)),
                                     static_cast<int>(std::floor(c.y / res))};
      if (a.getCost(x, y) == costmap::LETHAL_OBSTACLE) {
        ++marked;
        EXPECT_TRUE(grass.count(cell))
            << "the LiDAR marked a cell outside the grass at " << c.x << ", " << c.y;
        EXPECT_EQ(b.getCost(x, y), costmap::FREE_SPACE) << "not cleared at " << c.x << ", " << c.y;
      }
    }
  }
  EXPECT_GT(marked, 20U) << "the LiDAR should mark the front of the patch";
  // What the layer itself lowered lies in the grass (the inflation around the cleared cells
  // drops too, by the inflation layer's doing).
  const auto* layer = with->findLayerOfType<costmap::TraversabilityLayer>();
  ASSERT_NE(layer, nullptr);
  EXPECT_FALSE(layer->lastModifiedCells().empty());
  for (const unsigned index : layer->lastModifiedCells()) {
    unsigned mx = 0, my = 0;
    b.indexToCells(index, mx, my);
    const auto c = b.mapToWorld(mx, my);
    EXPECT_TRUE(
        grass.count({static_cast<int>(std::floor(c.x / res)), static_cast<int>(std::floor(c.y / res))}))
        << "the layer lowered a cell outside the grass at " << c.x << ", " << c.y;
  }
}

}  // namespace
}  // namespace ob::perception
