#include "pipeline/costmap/voxel_layer.hpp"

#include <gtest/gtest.h>

#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/voxel_grid.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::laserAt;
using test::makeCloud;
using test::makeScan;
using test::normalize;
using test::toAscii;

TEST(VoxelGrid, ColumnsStartUnknownAndCountMarkedAndUnknownVoxels) {
  VoxelGrid grid(3, 2, 16);
  EXPECT_EQ(grid.getVoxel(1, 1, 4), VoxelStatus::UNKNOWN);
  EXPECT_EQ(grid.getVoxelColumn(1, 1, 15, 0), VoxelStatus::UNKNOWN);  // 16 unknown > 15
  EXPECT_EQ(grid.getVoxelColumn(1, 1, 16, 0), VoxelStatus::FREE);
  grid.markVoxel(1, 1, 4);
  EXPECT_EQ(grid.getVoxel(1, 1, 4), VoxelStatus::MARKED);
  EXPECT_EQ(grid.getVoxelColumn(1, 1, 16, 0), VoxelStatus::MARKED);
  EXPECT_EQ(grid.getVoxelColumn(1, 1, 16, 1), VoxelStatus::FREE) << "1 marked voxel is not more than 1";
  grid.clearVoxel(1, 1, 4);
  EXPECT_EQ(grid.getVoxel(1, 1, 4), VoxelStatus::FREE);
  EXPECT_EQ(grid.columns()[grid.sizeX() * 1 + 1], 0x0000FFFFu & ~(1u << 4));
  EXPECT_EQ(grid.getVoxelColumn(5, 5), VoxelStatus::UNKNOWN) << "out of bounds";
  EXPECT_THROW(VoxelGrid(1, 1, 17), std::invalid_argument);
}

TEST(VoxelGrid, BitCountsAreNav2sLoopsForEveryColumnValue) {
  // Nav2's: clear the lowest set bit until none is left.
  auto loop = [](unsigned int n) {
    unsigned int count = 0;
    for (; n; ++count) n &= n - 1;
    return count;
  };
  std::vector<unsigned int> values;
  for (unsigned int n = 0; n <= 0xFFFFU; ++n) values.push_back(n);  // every 16-bit half of a column
  for (unsigned int n = 0; n < 20000; ++n) values.push_back(n * 2654435761U);  // and whole columns
  values.push_back(0xFFFFFFFFU);
  for (const unsigned int n : values) {
    ASSERT_EQ(VoxelGrid::numBits(n), loop(n)) << n;
    for (const unsigned int threshold : {0U, 1U, 2U, 7U, 15U, 16U, 31U, 32U, 100U})
      ASSERT_EQ(VoxelGrid::bitsBelowThreshold(n, threshold), loop(n) <= threshold) << n << ", " << threshold;
  }
}

TEST(VoxelGrid, MarkVoxelInMapReportsWhenTheColumnPassesTheThreshold) {
  VoxelGrid grid(1, 1, 10);
  EXPECT_FALSE(grid.markVoxelInMap(0, 0, 2, 1));
  EXPECT_FALSE(grid.markVoxelInMap(0, 0, 2, 1)) << "the same voxel twice is still one";
  EXPECT_TRUE(grid.markVoxelInMap(0, 0, 5, 1));
  EXPECT_FALSE(grid.markVoxelInMap(0, 0, 10, 0)) << "z out of bounds";
}

TEST(VoxelGrid, LineVisitsTheThreeDimensionalBresenhamVoxels) {
  VoxelGrid grid(6, 1, 8);
  grid.markVoxelLine(0.5, 0.5, 0.5, 3.5, 0.5, 3.5);  // the x-z diagonal
  for (unsigned i = 0; i < 6; ++i) {
    for (unsigned z = 0; z < 8; ++z) {
      const bool on_line = i < 4 && z == i;
      EXPECT_EQ(grid.getVoxel(i, 0, z) == VoxelStatus::MARKED, on_line)
          << "voxel (" << i << ", 0, " << z << ")";
    }
  }
  // z-dominant line: 6 voxels up one column.
  VoxelGrid column(2, 1, 8);
  column.markVoxelLine(0.5, 0.5, 0.5, 0.5, 0.5, 6.5);
  for (unsigned z = 0; z < 8; ++z) EXPECT_EQ(column.getVoxel(0, 0, z) == VoxelStatus::MARKED, z <= 6) << z;
}

TEST(VoxelGrid, ClearLineInMapSetsFreeOrUnknownByTheThresholds) {
  for (unsigned unknown_threshold : {14u, 15u}) {
    VoxelGrid grid(6, 1, 16);
    grid.markVoxel(4, 0, 9);  // a marked voxel above the ray in column 4
    std::vector<std::uint8_t> map(6, 77);
    grid.clearVoxelLineInMap(0.5, 0.5, 2.5, 5.5, 0.5, 2.5, map.data(), unknown_threshold, 0);
    // The ray clears voxel 2 of each column: 15 unknown voxels remain (column 4: 14 and 1 marked).
    const std::uint8_t free_or_unknown = unknown_threshold >= 15 ? FREE_SPACE : NO_INFORMATION;
    for (unsigned i = 0; i < 6; ++i) {
      const std::uint8_t expected = i == 4 ? 77 : free_or_unknown;  // marked columns keep their cost
      EXPECT_EQ(map[i], expected) << "column " << i << ", unknown_threshold " << unknown_threshold;
      EXPECT_EQ(grid.getVoxel(i, 0, 2), VoxelStatus::FREE);
    }
  }
}

ObservationSourceConfig cloudSource(const std::string& name, bool marking, bool clearing) {
  ObservationSourceConfig s;
  s.name = s.topic = name;
  s.data_type = SourceDataType::PointCloud2;
  s.marking = marking;
  s.clearing = clearing;
  s.min_obstacle_height = -1.0;
  s.max_obstacle_height = 5.0;
  s.obstacle_max_range = 20.0;
  s.raytrace_max_range = 20.0;
  return s;
}

ObservationSourceConfig scanSource() {
  ObservationSourceConfig s = cloudSource("scan", true, true);
  s.data_type = SourceDataType::LaserScan;
  return s;
}

//! A 10 x 5 m costmap at 1 m/cell with a voxel layer. The robot (a 0.4 m square) carries the
//! sensors: Nav2's voxel layer grows the bounds over the ray ends and the footprint only, not
//! over the sensor origin, so a robot away from its sensor would leave rays outside the window.
struct VoxelFixture {
  VoxelFixture(VoxelLayerConfig config, bool track_unknown, bool rolling = false)
      : layered("map", rolling, track_unknown) {
    layered.resizeMap(10, 5, 1.0, 0.0, 0.0);
    layered.setFootprint({{0.2, 0.2}, {0.2, -0.2}, {-0.2, -0.2}, {-0.2, 0.2}});
    layer = &test::addLayer<VoxelLayer>(layered, "voxel_layer", config);
  }
  void cloud(const std::string& topic, std::vector<msgs::Point32> points, msgs::Point origin,
             double t = 0.0) {
    layer->onPointCloud(topic, makeCloud(points, t), origin);
  }
  void update(double t = 0.0, double x = 0.5, double y = 2.5) {
    layered.updateMap(x, y, 0.0, msgs::Time::fromSeconds(t));
  }
  std::uint8_t at(double wx, double wy) const {
    unsigned mx = 0, my = 0;
    EXPECT_TRUE(layered.getCostmap()->worldToMap(wx, wy, mx, my));
    return layered.getCostmap()->getCost(mx, my);
  }
  LayeredCostmap layered;
  VoxelLayer* layer = nullptr;
};

VoxelLayerConfig voxelConfig(std::vector<ObservationSourceConfig> sources) {
  VoxelLayerConfig c;
  c.obstacle.observation_sources = std::move(sources);
  c.z_voxels = 10;
  c.z_resolution = 0.2;  // 2 m of column
  return c;
}

TEST(VoxelLayer, MarksPointsIntoVoxelsBelowMaxObstacleHeight) {
  VoxelFixture f(voxelConfig({cloudSource("cloud", true, false)}), false);
  // z 0.3: voxel 1; z -0.5: below the grid, marks voxel 0; z 2.5: above max_obstacle_height 2.0.
  f.cloud("cloud", {{1.5F, 0.5F, 0.3F}, {2.5F, 0.5F, -0.5F}, {3.5F, 0.5F, 2.5F}}, {0.5, 0.5, 0.5});
  f.update();
  EXPECT_EQ(toAscii(*f.layered.getCostmap()), normalize(R"(
    ..........
    ..........
    ..........
    ..........
    .##.......
  )")) << toAscii(*f.layered.getCostmap());
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(1, 0, 1), VoxelStatus::MARKED);
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(2, 0, 0), VoxelStatus::MARKED);
}

TEST(VoxelLayer, MarkThresholdNeedsMoreMarkedVoxelsInTheColumn) {
  auto config = voxelConfig({cloudSource("cloud", true, false)});
  config.mark_threshold = 1;
  VoxelFixture f(config, false);
  f.cloud("cloud", {{1.5F, 0.5F, 0.3F}, {1.5F, 0.5F, 0.7F}, {2.5F, 0.5F, 0.3F}}, {0.5, 0.5, 0.5});
  f.update();
  EXPECT_EQ(f.at(1.5, 0.5), LETHAL_OBSTACLE) << "two marked voxels > mark_threshold 1";
  EXPECT_EQ(f.at(2.5, 0.5), FREE_SPACE) << "one marked voxel is not";
}

TEST(VoxelLayer, ThreeDimensionalClearingOnlyClearsTheVoxelsTheRayCrosses) {
  VoxelFixture f(voxelConfig({cloudSource("marks", true, false), cloudSource("rays", false, true)}), false);
  // An overhanging obstacle at 1.5 m (voxel 7) above cell (5, 2).
  f.cloud("marks", {{5.5F, 2.5F, 1.5F}}, {0.5, 2.5, 1.5});
  f.update();
  ASSERT_EQ(f.at(5.5, 2.5), LETHAL_OBSTACLE);
  f.cloud("marks", {}, {0.5, 2.5, 1.5}, 0.1);  // no more marks

  // A ray at 0.3 m (voxel 1) passes under it: the column keeps its marked voxel.
  f.cloud("rays", {{9.5F, 2.5F, 0.3F}}, {0.5, 2.5, 0.3}, 0.1);
  f.update(0.1);
  EXPECT_EQ(f.at(5.5, 2.5), LETHAL_OBSTACLE) << "a 2-D raytrace would have cleared it";
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(5, 2, 1), VoxelStatus::FREE);
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(5, 2, 7), VoxelStatus::MARKED);

  // A ray at 1.5 m crosses the marked voxel: the column is free now.
  f.cloud("rays", {{9.5F, 2.5F, 1.5F}}, {0.5, 2.5, 1.5}, 0.2);
  f.update(0.2);
  EXPECT_EQ(f.at(5.5, 2.5), FREE_SPACE);
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(5, 2, 7), VoxelStatus::FREE);
}

TEST(VoxelLayer, ClearingStopsTwoCellsShortOfTheHit) {
  VoxelFixture f(voxelConfig({cloudSource("marks", true, false), scanSource()}), false);
  f.cloud("marks", {{6.5F, 2.5F, 0.3F}, {7.5F, 2.5F, 0.3F}}, {0.5, 2.5, 0.3});
  f.update();
  f.cloud("marks", {}, {0.5, 2.5, 0.3}, 0.1);
  // A scan hit at 8.0 m: the ray is shortened to 6.0 m and clears cells 0..6.
  f.layer->onLaserScan("scan", makeScan({8.0F}, 0.0F, 0.01F, 20.0F, 0.0F, 0.1),
                       laserAt(0.5, 2.5, 0.3, 0.0, 0.1));
  f.update(0.1);
  EXPECT_EQ(f.at(6.5, 2.5), FREE_SPACE);
  EXPECT_EQ(f.at(7.5, 2.5), LETHAL_OBSTACLE);
  EXPECT_EQ(f.at(8.5, 2.5), LETHAL_OBSTACLE) << "the hit itself is marked";
}

TEST(VoxelLayer, UnknownThresholdCountsTheVoxelsAboveZVoxelsAsUnknown) {
  // z_voxels 10: 6 voxels of each column are never observed, so the layer adds 16 - 10 = 6 to
  // unknown_threshold. A planar ray clears 1 voxel: 9 + 6 = 15 unknown voxels remain.
  for (int unknown_threshold : {8, 9}) {
    auto config = voxelConfig({scanSource()});
    config.unknown_threshold = unknown_threshold;
    VoxelFixture f(config, /*track_unknown=*/true);
    f.layer->onLaserScan("scan", makeScan({8.0F}, 0.0F, 0.01F), laserAt(0.5, 2.5, 0.3));
    f.update();
    const std::uint8_t expected = unknown_threshold == 9 ? FREE_SPACE : NO_INFORMATION;
    for (double x : {1.5, 3.5, 5.5}) {
      EXPECT_EQ(f.at(x, 2.5), expected) << "x " << x << ", unknown_threshold " << unknown_threshold;
    }
    EXPECT_EQ(f.at(3.5, 0.5), NO_INFORMATION) << "never observed";
  }
}

TEST(VoxelLayer, RollingWindowMovesTheVoxelColumnsWithTheCells) {
  VoxelFixture f(voxelConfig({cloudSource("marks", true, false), cloudSource("rays", false, true)}), false,
                 true);
  // Window at origin 0 for the robot at (4.75, 2.25) ((10 - 1 + 0.5) / 2 = 4.75, (5 - 0.5) / 2 = 2.25).
  f.cloud("marks", {{6.5F, 2.5F, 1.5F}}, {4.75, 2.5, 1.5});
  f.update(0.0, 4.75, 2.25);
  f.cloud("marks", {}, {4.75, 2.5, 1.5}, 0.1);
  // Three cells to the right: the marked column must still sit under (6.5, 2.5).
  f.update(0.1, 7.75, 2.25);
  ASSERT_DOUBLE_EQ(f.layer->getOriginX(), 3.0);
  EXPECT_EQ(f.at(6.5, 2.5), LETHAL_OBSTACLE);
  // Rays back towards -x from the robot, ending 2 cells short of x = 3.5, i.e. at x = 5.5.
  f.cloud("rays", {{3.5F, 2.5F, 0.3F}}, {7.75, 2.5, 0.3}, 0.2);  // under the obstacle
  f.update(0.2, 7.75, 2.25);
  EXPECT_EQ(f.at(6.5, 2.5), LETHAL_OBSTACLE);
  EXPECT_EQ(f.layer->voxelGrid().getVoxel(3, 2, 7), VoxelStatus::MARKED)
      << "column of x = 6.5 in the new window";
  f.cloud("rays", {{3.5F, 2.5F, 1.5F}}, {7.75, 2.5, 1.5}, 0.3);  // through it
  f.update(0.3, 7.75, 2.25);
  EXPECT_EQ(f.at(6.5, 2.5), FREE_SPACE);
}

TEST(VoxelLayer, ResetMakesEveryVoxelUnknown) {
  VoxelFixture f(voxelConfig({cloudSource("cloud", true, false)}), false);
  f.cloud("cloud", {{1.5F, 0.5F, 0.3F}}, {0.5, 0.5, 0.5});
  f.update();
  f.layer->reset();
  for (auto col : f.layer->voxelGrid().columns()) ASSERT_EQ(col, VoxelGrid::kUnknownColumn);
}

}  // namespace
}  // namespace ob::costmap
