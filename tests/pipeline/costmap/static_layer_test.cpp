#include "pipeline/costmap/static_layer.hpp"

#include <gtest/gtest.h>

#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::normalize;
using test::toAscii;

//! An OccupancyGrid from rows of occupancy values (top row first), at 1 m/cell.
OccupancyGrid grid(const std::vector<std::vector<int>>& rows, double origin_x = 0.0, double origin_y = 0.0) {
  OccupancyGrid map;
  map.header.frame_id = "map";
  map.resolution = 1.0F;
  map.width = static_cast<std::uint32_t>(rows[0].size());
  map.height = static_cast<std::uint32_t>(rows.size());
  map.origin.position = {origin_x, origin_y, 0.0};
  map.data.resize(static_cast<std::size_t>(map.width) * map.height);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t x = 0; x < rows[r].size(); ++x) {
      map.data[(map.height - 1 - r) * map.width + x] = static_cast<std::int8_t>(rows[r][x]);
    }
  }
  return map;
}

struct StaticFixture {
  StaticFixture(StaticLayerConfig config, bool track_unknown, bool rolling = false)
      : layered(rolling ? "odom" : "map", rolling, track_unknown) {
    layered.resizeMap(4, 3, 1.0, 0.0, 0.0);
    layer = &test::addLayer<StaticLayer>(layered, "static_layer", config);
  }
  LayeredCostmap layered;
  StaticLayer* layer = nullptr;
};

TEST(StaticLayer, InterpretValueAsNav2) {
  StaticLayerConfig c;
  StaticFixture trinary(c, true);
  EXPECT_EQ(trinary.layer->interpretValue(255), NO_INFORMATION);  // -1
  EXPECT_EQ(trinary.layer->interpretValue(100), LETHAL_OBSTACLE);
  EXPECT_EQ(trinary.layer->interpretValue(99), FREE_SPACE);
  EXPECT_EQ(trinary.layer->interpretValue(0), FREE_SPACE);
  StaticFixture untracked(c, false);
  EXPECT_EQ(untracked.layer->interpretValue(255), FREE_SPACE);

  c.trinary_costmap = false;
  c.lethal_cost_threshold = 80;
  StaticFixture scaled(c, true);
  EXPECT_EQ(scaled.layer->interpretValue(80), LETHAL_OBSTACLE);
  EXPECT_EQ(scaled.layer->interpretValue(40), 127);  // 40 / 80 * 254
  EXPECT_EQ(scaled.layer->interpretValue(1), 3);     // 3.175 truncated
}

TEST(StaticLayer, ANonRollingCostmapTakesTheMapsGeometry) {
  StaticFixture f({}, true);
  f.layer->onMap("map", grid({{0, 100, -1, 0, 0}, {0, 0, 0, 100, 0}}, -1.0, 2.0));
  f.layered.updateMap(0.0, 0.0, 0.0, {});
  const Costmap2D& master = *f.layered.getCostmap();
  EXPECT_EQ(master.getSizeInCellsX(), 5U);
  EXPECT_EQ(master.getSizeInCellsY(), 2U);
  EXPECT_DOUBLE_EQ(master.getOriginX(), -1.0);
  EXPECT_DOUBLE_EQ(master.getOriginY(), 2.0);
  EXPECT_TRUE(f.layered.isSizeLocked());
  EXPECT_EQ(toAscii(master), normalize(R"(
    .#?..
    ...#.
  )")) << toAscii(master);
}

TEST(StaticLayer, IgnoresOtherTopicsAndAppliesALaterMapAtTheNextUpdate) {
  StaticLayerConfig c;
  c.map_topic = "static_map";
  StaticFixture f(c, false);
  EXPECT_EQ(f.layer->subscribedTopics(), std::vector<std::string>{"static_map"});
  f.layer->onMap("map", grid({{100}}));
  EXPECT_FALSE(f.layer->mapReceived());
  f.layer->onMap("static_map", grid({{100, 0}}));
  f.layered.updateMap(0, 0, 0, {});
  EXPECT_EQ(toAscii(*f.layered.getCostmap()), normalize("#.\n"));
  f.layer->onMap("static_map", grid({{0, 100}}));
  EXPECT_EQ(toAscii(*f.layered.getCostmap()), normalize("#.\n")) << "buffered until the next update";
  f.layered.updateMap(0, 0, 0, {});
  EXPECT_EQ(toAscii(*f.layered.getCostmap()), normalize(".#\n"));
}

TEST(StaticLayer, UseMaximumKeepsHigherCostsOfEarlierLayers) {
  for (bool use_maximum : {false, true}) {
    LayeredCostmap layered("map", false, false);
    layered.resizeMap(3, 1, 1.0, 0.0, 0.0);
    test::addLayer<test::PaintLayer>(layered, "paint", "4?4");
    StaticLayerConfig c;
    c.use_maximum = use_maximum;
    auto& layer = test::addLayer<StaticLayer>(layered, "static_layer", c);
    layer.onMap("map", grid({{0, 0, 100}}));
    layered.updateMap(0, 0, 0, {});
    EXPECT_EQ(toAscii(*layered.getCostmap()), normalize(use_maximum ? "4.#" : "..#"))
        << "use_maximum " << use_maximum;
  }
}

TEST(StaticLayer, ARollingCostmapCopiesTheMapCellUnderEachCellCentre) {
  StaticFixture f({}, true, /*rolling=*/true);
  f.layer->onMap("map", grid({{0, 0, 0, 0, 0, 0}, {0, 100, 0, 0, 100, 0}, {0, 0, 0, 0, 0, 0}}));
  // The 4 x 3 window around (3.75, 1.75): origin (2, 0) (whole cells from the old origin).
  f.layered.updateMap(3.75, 1.75, 0.0, {});
  const Costmap2D& master = *f.layered.getCostmap();
  EXPECT_EQ(master.getSizeInCellsX(), 4U) << "a rolling costmap keeps its own size";
  EXPECT_DOUBLE_EQ(master.getOriginX(), 2.0);
  EXPECT_EQ(toAscii(master), normalize(R"(
    ....
    ..#.
    ....
  )")) << toAscii(master);
  // Past the map's right edge: unknown.
  f.layered.updateMap(5.75, 1.75, 0.0, {});
  EXPECT_EQ(toAscii(master), normalize(R"(
    ..??
    #.??
    ..??
  )")) << toAscii(master);
}

TEST(StaticLayer, RejectsAMalformedMap) {
  StaticFixture f({}, false);
  OccupancyGrid bad = grid({{0, 0}});
  bad.data.pop_back();
  f.layer->onMap("map", bad);
  EXPECT_FALSE(f.layer->mapReceived());
}

TEST(StaticLayer, ConfigClampsTheLethalThresholdAsNav2) {
  const auto params = ob::YamlParams::fromString("static_layer: {plugin: x}\nlethal_cost_threshold: 150\n");
  EXPECT_EQ(StaticLayerConfig::fromParams(params.child("static_layer"), params).lethal_cost_threshold, 100);
}

}  // namespace
}  // namespace ob::costmap
