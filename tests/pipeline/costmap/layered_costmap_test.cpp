#include "pipeline/costmap/layered_costmap.hpp"

#include <gtest/gtest.h>

#include "pipeline/costmap/obstacle_layer.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::normalize;
using test::toAscii;

//! Records the calls it gets and marks one cell, touching only that cell's bounds.
class RecordingLayer : public Layer {
 public:
  RecordingLayer(std::vector<std::string>* log, double wx, double wy, std::uint8_t cost)
      : log_(log), wx_(wx), wy_(wy), cost_(cost) {}
  void reset() override { log_->push_back(name_ + ".reset"); }
  bool isClearable() const override { return false; }
  void updateBounds(double, double, double, double* min_x, double* min_y, double* max_x,
                    double* max_y) override {
    log_->push_back(name_ + ".updateBounds");
    CostmapLayer::touch(wx_, wy_, min_x, min_y, max_x, max_y);
  }
  void updateCosts(Costmap2D& master, int min_i, int min_j, int max_i, int max_j) override {
    log_->push_back(name_ + ".updateCosts [" + std::to_string(min_i) + "," + std::to_string(max_i) + ")x[" +
                    std::to_string(min_j) + "," + std::to_string(max_j) + ")");
    unsigned mx = 0, my = 0;
    if (master.worldToMap(wx_, wy_, mx, my)) master.setCost(mx, my, cost_);
  }
  void onFootprintChanged() override { log_->push_back(name_ + ".onFootprintChanged"); }
  void matchSize() override { log_->push_back(name_ + ".matchSize"); }
  void setCurrent(bool c) { current_ = c; }

 protected:
  void onInitialize() override {
    enabled_ = true;
    current_ = true;
  }

 private:
  std::vector<std::string>* log_;
  double wx_, wy_;
  std::uint8_t cost_;
};

RecordingLayer& add(LayeredCostmap& layered, const std::string& name, std::vector<std::string>* log,
                    double wx, double wy, std::uint8_t cost) {
  return test::addLayer<RecordingLayer>(layered, name, log, wx, wy, cost);
}

TEST(LayeredCostmap, RunsBoundsThenCostsInPluginOrderOnTheUnionWindow) {
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(6, 4, 1.0, 0.0, 0.0);
  std::vector<std::string> log;
  add(layered, "a", &log, 1.5, 1.5, LETHAL_OBSTACLE);
  add(layered, "b", &log, 3.5, 2.5, 100);
  log.clear();
  layered.updateMap(0.0, 0.0, 0.0, msgs::Time::fromSeconds(2.0));
  // Bounds [1.5, 3.5] x [1.5, 2.5] cover cells [1, 3] x [1, 2]: window [1, 4) x [1, 3).
  const std::vector<std::string> expected = {"a.updateBounds", "b.updateBounds", "a.updateCosts [1,4)x[1,3)",
                                             "b.updateCosts [1,4)x[1,3)"};
  EXPECT_EQ(log, expected);
  unsigned x0, xn, y0, yn;
  layered.getBounds(&x0, &xn, &y0, &yn);
  EXPECT_EQ(x0, 1U);
  EXPECT_EQ(xn, 4U);
  EXPECT_EQ(y0, 1U);
  EXPECT_EQ(yn, 3U);
  EXPECT_EQ(layered.now(), msgs::Time::fromSeconds(2.0));
  EXPECT_TRUE(layered.isInitialized());
  EXPECT_EQ(toAscii(*layered.getCostmap()), normalize(R"(
    ......
    ...4..
    .#....
    ......
  )"));
}

TEST(LayeredCostmap, ResetsOnlyTheWindowToTheDefaultValue) {
  LayeredCostmap layered("map", false, true);
  layered.resizeMap(4, 3, 1.0, 0.0, 0.0);
  std::vector<std::string> log;
  add(layered, "a", &log, 1.5, 1.5, LETHAL_OBSTACLE);
  Costmap2D& master = *layered.getCostmap();
  master.resetMapToValue(0, 0, 4, 3, 100);  // what earlier updates left outside the window
  layered.updateMap(0.0, 0.0, 0.0, {});
  EXPECT_EQ(toAscii(master), normalize(R"(
    4444
    4#44
    4444
  )")) << toAscii(master);
  // A wider window: reset to NO_INFORMATION (track_unknown_space) before the layer writes.
  add(layered, "b", &log, 3.5, 0.5, FREE_SPACE);
  layered.updateMap(0.0, 0.0, 0.0, {});
  EXPECT_EQ(toAscii(master), normalize(R"(
    4444
    4#??
    4??.
  )")) << toAscii(master);
}

TEST(LayeredCostmap, RollingWindowFollowsTheRobotAndKeepsCellsInPlace) {
  LayeredCostmap layered("odom", true, false);
  layered.resizeMap(10, 10, 0.5, 0.0, 0.0);
  ObstacleLayerConfig config;
  ObservationSourceConfig source;
  source.name = source.topic = "cloud";
  source.data_type = SourceDataType::PointCloud2;
  source.max_obstacle_height = 2.0;
  source.obstacle_max_range = 10.0;
  config.observation_sources = {source};
  config.footprint_clearing_enabled = false;
  auto& layer = test::addLayer<ObstacleLayer>(layered, "obstacle_layer", config);

  // Robot at (2.5, 2.5): window [0.25, 5.0) (size in metres is Nav2's (10 - 1 + 0.5) * 0.5).
  layer.onPointCloud("cloud", test::makeCloud({{3.1F, 3.1F, 0.5F}}), {2.5, 2.5, 0.5});
  layered.updateMap(2.5, 2.5, 0.0, {});
  const Costmap2D& master = *layered.getCostmap();
  EXPECT_DOUBLE_EQ(master.getOriginX(), 0.0);  // floor((2.5 - 2.375) / 0.5) = 0 cells
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(master.worldToMap(3.1, 3.1, mx, my));
  EXPECT_EQ(master.getCost(mx, my), LETHAL_OBSTACLE);

  // Robot 1.6 m further in +x and -0.9 m in y: the origin moves by whole cells, the obstacle stays
  // at the same world position in both the master and the layer.
  layered.updateMap(4.1, 1.6, 0.0, {});
  EXPECT_DOUBLE_EQ(master.getOriginX(), 1.5);   // floor((4.1 - 2.375) / 0.5) = 3 cells
  EXPECT_DOUBLE_EQ(master.getOriginY(), -1.0);  // floor((1.6 - 2.375) / 0.5) = -2 cells
  ASSERT_TRUE(master.worldToMap(3.1, 3.1, mx, my));
  EXPECT_EQ(master.getCost(mx, my), LETHAL_OBSTACLE);
  ASSERT_TRUE(layer.worldToMap(3.1, 3.1, mx, my));
  EXPECT_EQ(layer.getCost(mx, my), LETHAL_OBSTACLE);
  EXPECT_DOUBLE_EQ(layer.getOriginX(), master.getOriginX());
  EXPECT_DOUBLE_EQ(layer.getOriginY(), master.getOriginY());
  int lethal = 0;
  for (auto c : master.data()) lethal += c == LETHAL_OBSTACLE;
  EXPECT_EQ(lethal, 1);

  // Far away: the obstacle leaves the window.
  layered.updateMap(40.0, 40.0, 0.0, {});
  lethal = 0;
  for (auto c : master.data()) lethal += c == LETHAL_OBSTACLE;
  for (auto c : layer.data()) lethal += c == LETHAL_OBSTACLE;
  EXPECT_EQ(lethal, 0);
}

TEST(LayeredCostmap, IsCurrentIgnoresDisabledLayers) {
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(2, 2, 1.0, 0.0, 0.0);
  std::vector<std::string> log;
  auto& a = add(layered, "a", &log, 0.5, 0.5, 0);
  auto& b = add(layered, "b", &log, 0.5, 0.5, 0);
  EXPECT_TRUE(layered.isCurrent());
  b.setCurrent(false);
  EXPECT_FALSE(layered.isCurrent());
  b.setEnabled(false);
  EXPECT_TRUE(layered.isCurrent());
  a.setCurrent(false);
  EXPECT_FALSE(layered.isCurrent());
}

TEST(LayeredCostmap, FootprintSetsRadiiAndNotifiesLayers) {
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(2, 2, 1.0, 0.0, 0.0);
  std::vector<std::string> log;
  add(layered, "a", &log, 0.5, 0.5, 0);
  log.clear();
  layered.setFootprint({{0.5, 0.3}, {0.5, -0.3}, {-0.5, -0.3}, {-0.5, 0.3}});
  EXPECT_NEAR(layered.getInscribedRadius(), 0.3, 1e-12);
  EXPECT_NEAR(layered.getCircumscribedRadius(), std::hypot(0.5, 0.3), 1e-12);
  EXPECT_EQ(log, std::vector<std::string>{"a.onFootprintChanged"});
  layered.resizeMap(3, 3, 1.0, 0.0, 0.0);
  EXPECT_EQ(log.back(), "a.matchSize");
}

TEST(LayeredCostmap, NothingToUpdateLeavesTheMasterAlone) {
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(3, 3, 1.0, 0.0, 0.0);
  layered.getCostmap()->setCost(1, 1, 42);
  layered.updateMap(1.0, 1.0, 0.0, {});  // no plugins
  EXPECT_EQ(layered.getCostmap()->getCost(1, 1), 42);
  EXPECT_FALSE(layered.isInitialized());
}

}  // namespace
}  // namespace ob::costmap
