#include "pipeline/costmap/traversability_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::laserAt;
using test::makeCloud;
using test::makeScan;
using test::normalize;
using test::pointsAt;
using test::sideBySide;
using test::toAscii;

// What the LiDAR layer below leaves in the master: '#' is grass (and one real obstacle) it sees.
const std::string kLidar = R"(
  .####.
  .####.
  ......
)";

ObservationSourceConfig source(const std::string& name, SourceDataType type = SourceDataType::PointCloud2) {
  ObservationSourceConfig s = TraversabilityLayerConfig::defaultTraversableSource();
  s.name = s.topic = name;
  s.data_type = type;
  s.obstacle_max_range = 50.0;
  return s;
}

TraversabilityLayerConfig policy(ClearingPolicy p) {
  TraversabilityLayerConfig c;
  c.clearing_policy = p;
  c.observation_sources = {source("traversable")};
  c.obstacle_sources = {source("obstacles"), source("lidar", SourceDataType::LaserScan)};
  c.expiry_time = 2.0;
  return c;
}

//! The layers below (painted), the traversability layer, optionally inflation, on a 6 x 3 grid
//! of 1 m cells (non-rolling unless asked).
struct Fixture {
  explicit Fixture(TraversabilityLayerConfig config, const std::string& below = kLidar,
                   bool with_inflation = false, bool rolling = false)
      : layered("odom", rolling, false) {
    const auto rows = test::splitRows(below);
    layered.resizeMap(static_cast<unsigned>(rows[0].size()), static_cast<unsigned>(rows.size()), 1.0, 0.0,
                      0.0);
    paint = &test::addLayer<test::PaintLayer>(layered, "voxel_layer", below);
    layer = &test::addLayer<TraversabilityLayer>(layered, "traversability_layer", config);
    if (with_inflation) {
      InflationLayerConfig ic;
      ic.inflation_radius = 1.0;
      ic.cost_scaling_factor = 1.0;
      test::addLayer<InflationLayer>(layered, "inflation_layer", ic);
      layered.setFootprint({{0.4, 0.4}, {0.4, -0.4}, {-0.4, -0.4}, {-0.4, 0.4}});
    }
  }
  //! Traversable points at the 'T' cells of `art` (z = 0.3 m), seen from above the grid.
  void traversable(const std::string& art, double t = 0.0, int per_cell = 1) {
    layer->onPointCloud("traversable", makeCloud(pointsAt(art, 'T', 1.0, 0.0, 0.0, 0.3F, per_cell), t),
                        {0.5, 0.5, 1.0});
  }
  //! Obstacle-class points at the 'O' cells of `art`.
  void obstacles(const std::string& art, double t = 0.0) {
    layer->onPointCloud("obstacles", makeCloud(pointsAt(art, 'O', 1.0, 0.0, 0.0, 0.3F), t), {0.5, 0.5, 1.0});
  }
  void update(double t = 0.0) { layered.updateMap(2.5, 1.5, 0.0, msgs::Time::fromSeconds(t)); }
  std::string master() const { return toAscii(*layered.getCostmap()); }

  LayeredCostmap layered;
  test::PaintLayer* paint = nullptr;
  TraversabilityLayer* layer = nullptr;
};

const std::string kGrass = R"(
  ..TT..
  ..TTTT
  ......
)";

std::vector<unsigned> sorted(std::vector<unsigned> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(TraversabilityLayer, ClearSetsTheCellsOfTraversablePointsFreeAndReportsThem) {
  Fixture f(policy(ClearingPolicy::Clear));
  f.traversable(kGrass);
  f.update();
  const std::string expected = R"(
    .#..#.
    .#....
    ......
  )";
  EXPECT_EQ(f.master(), normalize(expected))
      << sideBySide(kLidar + "traversable:\n" + kGrass, *f.layered.getCostmap(), expected);
  // Lowered cells only: (5, 1) was already free.
  const Costmap2D& m = *f.layered.getCostmap();
  EXPECT_EQ(
      sorted(f.layer->lastModifiedCells()),
      sorted({m.getIndex(2, 2), m.getIndex(3, 2), m.getIndex(2, 1), m.getIndex(3, 1), m.getIndex(4, 1)}));
  EXPECT_EQ(f.layer->lastModifiedCellCenters().size(), 5U);
  EXPECT_EQ(f.layer->clearedCellCount(), 6U);
}

TEST(TraversabilityLayer, ClearedCellsStayClearedWhenTheCameraLooksElsewhere) {
  Fixture f(policy(ClearingPolicy::Clear));
  f.traversable(kGrass);
  f.update();
  f.traversable(R"(
    .T....
    ......
    ......
  )",
                0.5);
  f.update(0.5);
  EXPECT_EQ(f.master(), normalize(R"(
    ....#.
    .#....
    ......
  )")) << f.master();
  EXPECT_EQ(f.layer->lastModifiedCells().size(), 6U)
      << "the layer overrides the LiDAR marks again each update";
}

TEST(TraversabilityLayer, ReduceSetsReducedCostAndNeverRaisesACost) {
  auto config = policy(ClearingPolicy::Reduce);
  config.reduced_cost = 100;  // '4' in the art
  Fixture f(config);
  f.traversable(kGrass);
  f.update();
  EXPECT_EQ(f.master(), normalize(R"(
    .#44#.
    .#444.
    ......
  )")) << "the free cell (5, 1) stays free\n"
       << f.master();
}

TEST(TraversabilityLayer, RespectObstaclesKeepsCellsWithObstacleEvidence) {
  auto config = policy(ClearingPolicy::RespectObstacles);
  config.obstacle_sources.push_back(source("lidar_high", SourceDataType::LaserScan));
  config.max_clear_height = 0.6;
  Fixture f(config);
  f.traversable(kGrass);
  f.obstacles(R"(
    ...O..
    ......
    ......
  )");
  // A LiDAR return at 0.3 m in (2, 1) is grass-height: no veto. One at 1.0 m in (4, 1) vetoes.
  f.layer->onLaserScan("lidar", makeScan({2.0F}, 0.0F, 0.01F), laserAt(0.5, 1.5, 0.3));
  f.layer->onLaserScan("lidar_high", makeScan({4.0F}, 0.0F, 0.01F), laserAt(0.5, 1.5, 1.0));
  f.update();
  EXPECT_EQ(f.master(), normalize(R"(
    .#.##.
    .#..#.
    ......
  )")) << f.master();
}

TEST(TraversabilityLayer, RespectObstaclesRevokesAClearWhenEvidenceAppears) {
  Fixture f(policy(ClearingPolicy::RespectObstacles));
  f.traversable(kGrass);
  f.update();
  ASSERT_EQ(f.master(), normalize(".#..#.\n.#....\n......\n"));
  f.traversable("......\n......\n......\n", 0.5);  // the camera looks away
  f.obstacles(R"(
    ..O...
    ......
    ......
  )",
              0.5);  // and something is now in (2, 2)
  f.update(0.5);
  EXPECT_EQ(f.master(), normalize(R"(
    .##.#.
    .#....
    ......
  )")) << f.master();
}

TEST(TraversabilityLayer, DecayReturnsCellsToTheUnderlyingCostAfterExpiryTime) {
  Fixture f(policy(ClearingPolicy::Decay));  // expiry_time 2 s
  f.traversable(R"(
    ..T...
    ......
    ......
  )",
                0.0);
  f.update(0.0);
  f.traversable(R"(
    ...T..
    ......
    ......
  )",
                1.0);
  f.update(1.0);
  EXPECT_EQ(f.master(), normalize(".#..#.\n.####.\n......\n")) << "both cleared at t = 1\n" << f.master();
  f.update(2.5);  // (2, 2) last seen at 0.0: expired; (3, 2) at 1.0: not yet
  EXPECT_EQ(f.master(), normalize(".##.#.\n.####.\n......\n")) << f.master();
  f.update(3.5);  // the last cloud is still buffered, but it was taken at 1.0
  EXPECT_EQ(f.master(), normalize(kLidar)) << f.master();
  f.traversable(R"(
    ..T...
    ......
    ......
  )",
                4.0);
  f.update(4.0);
  EXPECT_EQ(f.master(), normalize(".#.##.\n.####.\n......\n")) << "seen again\n" << f.master();
}

TEST(TraversabilityLayer, MinPointsPerCellIsANoiseGuard) {
  auto config = policy(ClearingPolicy::Clear);
  config.min_points_per_cell = 3;
  Fixture f(config);
  f.traversable(R"(
    ..T...
    ......
    ......
  )",
                0.0, 2);
  f.update();
  EXPECT_EQ(f.master(), normalize(kLidar)) << "2 points < 3";
  f.traversable(R"(
    ..T...
    ......
    ......
  )",
                0.1, 3);
  f.update(0.1);
  EXPECT_EQ(f.master(), normalize(".#.##.\n.####.\n......\n")) << f.master();
}

TEST(TraversabilityLayer, PointsOutsideTheHeightBandOrTheRangeDoNotClear) {
  auto config = policy(ClearingPolicy::Clear);
  config.observation_sources[0].max_obstacle_height = 1.0;
  config.observation_sources[0].obstacle_max_range = 3.0;  // from the sensor at (0.5, 0.5, 1.0)
  Fixture f(config);
  f.layer->onPointCloud("traversable",
                        makeCloud({{2.5F, 2.5F, 1.5F},    // too high
                                   {4.5F, 2.5F, 0.3F},    // 4.6 m away
                                   {2.5F, 1.5F, 0.3F}}),  // 2.3 m: clears
                        {0.5, 0.5, 1.0});
  f.update();
  EXPECT_EQ(f.master(), normalize(".####.\n.#.##.\n......\n")) << f.master();
}

TEST(TraversabilityLayer, RunsBeforeInflationSoClearedCellsAreNotInflated) {
  Fixture f(policy(ClearingPolicy::Clear), R"(
    ......
    ..##..
    ......
  )",
            /*with_inflation=*/true);
  f.traversable(R"(
    ......
    ..T...
    ......
  )");
  f.update();
  // Only (3, 1) is still lethal. Inscribed radius 0.4 m, radius 1 cell: its neighbours get
  // 252 e^-(1 - 0.4) = 138, nothing farther.
  const Costmap2D& m = *f.layered.getCostmap();
  EXPECT_EQ(m.getCost(3, 1), LETHAL_OBSTACLE);
  EXPECT_EQ(m.getCost(2, 1), 138) << "inflated from (3, 1), not lethal any more";
  EXPECT_EQ(m.getCost(1, 1), FREE_SPACE) << "next to the cleared cell: not inflated";
  EXPECT_EQ(m.getCost(2, 2), FREE_SPACE);
}

TEST(TraversabilityLayer, DisabledDoesNothing) {
  auto config = policy(ClearingPolicy::Clear);
  config.enabled = false;
  Fixture f(config);
  f.traversable(kGrass);
  f.update();
  EXPECT_EQ(f.master(), normalize(kLidar));
  EXPECT_TRUE(f.layer->lastModifiedCells().empty());
  f.layer->setEnabled(true);
  f.update(0.1);
  EXPECT_EQ(f.master(), normalize(".#..#.\n.#....\n......\n")) << "the buffered cloud applies once enabled";
}

TEST(TraversabilityLayer, DisablingRestoresTheUnderlyingCostsEverywhere) {
  // A layer below that only touches one cell: without the extra bounds, the cleared cells
  // elsewhere would keep their cleared cost in the master.
  class OneCell : public test::PaintLayer {
   public:
    using PaintLayer::PaintLayer;
    void updateBounds(double, double, double, double* min_x, double* min_y, double* max_x,
                      double* max_y) override {
      touch(0.5, 0.5, min_x, min_y, max_x, max_y);
    }
  };
  LayeredCostmap layered("odom", false, false);
  layered.resizeMap(6, 3, 1.0, 0.0, 0.0);
  test::addLayer<OneCell>(layered, "voxel_layer", kLidar);
  auto& layer =
      test::addLayer<TraversabilityLayer>(layered, "traversability_layer", policy(ClearingPolicy::Clear));
  layered.getCostmap()->resetMapToValue(0, 0, 6, 3, FREE_SPACE);
  layer.setEnabled(false);  // first update: the whole window, the LiDAR marks land in the master
  layered.updateMap(2.5, 1.5, 0.0, {});
  ASSERT_EQ(toAscii(*layered.getCostmap()), normalize(kLidar));
  layer.setEnabled(true);
  layer.onPointCloud("traversable", makeCloud(pointsAt(kGrass, 'T', 1.0, 0.0, 0.0, 0.3F)), {0.5, 0.5, 1.0});
  layered.updateMap(2.5, 1.5, 0.0, {});
  ASSERT_EQ(toAscii(*layered.getCostmap()), normalize(".#..#.\n.#....\n......\n"));
  layer.setEnabled(false);
  layered.updateMap(2.5, 1.5, 0.0, {});
  EXPECT_EQ(toAscii(*layered.getCostmap()), normalize(kLidar)) << toAscii(*layered.getCostmap());
}

TEST(TraversabilityLayer, ResetForgetsClearedCells) {
  Fixture f(policy(ClearingPolicy::Clear));
  f.traversable(kGrass);
  f.update();
  f.layer->reset();
  EXPECT_EQ(f.layer->clearedCellCount(), 0U);
  EXPECT_TRUE(f.layer->lastModifiedCells().empty());
  EXPECT_FALSE(f.layer->isCurrent());
  f.update(0.1);
  EXPECT_TRUE(f.layer->isCurrent());
}

TEST(TraversabilityLayer, ClearedCellsFollowTheRollingWindow) {
  const std::string below = R"(
    ##########
    ##########
    ##########
    ##########
  )";
  Fixture f(policy(ClearingPolicy::Clear), below, false, /*rolling=*/true);
  // Window 10 x 4: origin = robot - (4.75, 1.75).
  f.layer->onPointCloud("traversable", makeCloud({{6.5F, 2.5F, 0.3F}}), {5.0, 2.0, 1.0});
  f.layered.updateMap(4.75, 1.75, 0.0, {});
  ASSERT_DOUBLE_EQ(f.layered.getCostmap()->getOriginX(), 0.0);
  f.layer->onPointCloud("traversable", makeCloud({}, 0.1), {5.0, 2.0, 1.0});
  f.layered.updateMap(6.75, 1.75, 0.0, msgs::Time::fromSeconds(0.1));  // 2 cells to the right
  ASSERT_DOUBLE_EQ(f.layered.getCostmap()->getOriginX(), 2.0);
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(f.layer->worldToMap(6.5, 2.5, mx, my));
  EXPECT_TRUE(f.layer->isCleared(mx, my));
  EXPECT_EQ(f.layer->clearedCellCount(), 1U);
  EXPECT_EQ(f.layered.getCostmap()->getCost(mx, my), FREE_SPACE);
}

TEST(TraversabilityLayer, ConfigFromParams) {
  const auto params = ob::YamlParams::fromString(R"(
layer:
  plugin: orchard_bench::TraversabilityLayer
  clearing_policy: decay
  expiry_time: 3.5
  min_points_per_cell: 4
  observation_sources: cam
  cam: {topic: /traversable}
  obstacle_sources: scan
  scan: {topic: /scan, data_type: LaserScan}
)");
  const auto c = TraversabilityLayerConfig::fromParams(params.child("layer"));
  EXPECT_EQ(c.clearing_policy, ClearingPolicy::Decay);
  EXPECT_DOUBLE_EQ(c.expiry_time, 3.5);
  EXPECT_EQ(c.min_points_per_cell, 4);
  ASSERT_EQ(c.observation_sources.size(), 1U);
  EXPECT_EQ(c.observation_sources[0].topic, "traversable");
  EXPECT_EQ(c.observation_sources[0].data_type, SourceDataType::PointCloud2);
  EXPECT_DOUBLE_EQ(c.observation_sources[0].max_obstacle_height, 2.0)
      << "the layer's own default, not Nav2's 0";
  ASSERT_EQ(c.obstacle_sources.size(), 1U);
  EXPECT_EQ(c.obstacle_sources[0].data_type, SourceDataType::LaserScan);
}

}  // namespace
}  // namespace ob::costmap
