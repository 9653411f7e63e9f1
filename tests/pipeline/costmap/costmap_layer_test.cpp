#include "pipeline/costmap/costmap_layer.hpp"

#include <gtest/gtest.h>

#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::fromAscii;
using test::normalize;
using test::PaintLayer;
using test::toAscii;

// One master row against one layer row: unknown (?), free (.), low (2 = 50), high (8 = 200) and
// lethal (#) layer cells over unknown, free, low and high master cells.
constexpr const char* kMaster = "??????.....22222888888";
constexpr const char* kLayer = "?.28#?.28#?.28#.28#?2?";

struct CombinationCase {
  const char* name;
  void (PaintLayer::*combine)(Costmap2D&, int, int, int, int) const;
  const char* expected;
};

void PrintTo(const CombinationCase& c, std::ostream* os) { *os << c.name; }

class CombinationTest : public ::testing::TestWithParam<CombinationCase> {};

TEST_P(CombinationTest, MatchesNav2) {
  const CombinationCase& c = GetParam();
  LayeredCostmap layered("map", false, true);
  layered.resizeMap(22, 1, 1.0, 0.0, 0.0);
  PaintLayer& layer = test::addLayer<PaintLayer>(layered, "paint", kLayer);
  Costmap2D master = fromAscii(kMaster);
  (layer.*c.combine)(master, 0, 0, 22, 1);
  EXPECT_EQ(toAscii(master), normalize(c.expected))
      << c.name << "\nmaster:   " << kMaster << "\nlayer:    " << kLayer << "\noutput:   " << toAscii(master)
      << "expected: " << c.expected;
}

// Expected rows worked out from nav2_costmap_2d/src/costmap_layer.cpp, cell by cell.
INSTANTIATE_TEST_SUITE_P(
    Nav2, CombinationTest,
    ::testing::Values(
        // Max: a layer ? never writes; a master ? takes the layer value; else the larger one.
        CombinationCase{"updateWithMax", &PaintLayer::updateWithMax, "?.28#?.28#.228#288#888"},
        // Same, but a master ? stays ?.
        CombinationCase{"updateWithMaxWithoutUnknownOverwrite",
                        &PaintLayer::updateWithMaxWithoutUnknownOverwrite, "??????.28#.228#288#888"},
        // Overwrite: every layer cell but ? replaces the master.
        CombinationCase{"updateWithOverwrite", &PaintLayer::updateWithOverwrite, "?.28#?.28#..28#.28#828"},
        // True overwrite: the layer, ? included.
        CombinationCase{"updateWithTrueOverwrite", &PaintLayer::updateWithTrueOverwrite, kLayer}),
    [](const ::testing::TestParamInfo<CombinationCase>& info) { return std::string(info.param.name); });

TEST(CostmapLayer, UpdateWithAdditionSumsAndCapsBelowInscribed) {
  LayeredCostmap layered("map", false, true);
  layered.resizeMap(5, 1, 1.0, 0.0, 0.0);
  PaintLayer& layer = test::addLayer<PaintLayer>(layered, "paint", "?22#2");
  Costmap2D master = fromAscii("2?842");
  layer.updateWithAddition(master, 0, 0, 5, 1);
  // ? in the layer: skipped; ? in the master: the layer value; 200 + 50 = 250; 200 + 254 and
  // 50 + 50 = 100.
  EXPECT_EQ(master.getCost(0, 0), 50);
  EXPECT_EQ(master.getCost(1, 0), 50);
  EXPECT_EQ(master.getCost(2, 0), 250);
  EXPECT_EQ(master.getCost(3, 0), MAX_NON_OBSTACLE);
  EXPECT_EQ(master.getCost(4, 0), 100);
}

TEST(CostmapLayer, HelpersStayInsideTheWindowAndDoNothingWhenDisabled) {
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(4, 3, 1.0, 0.0, 0.0);
  PaintLayer& layer = test::addLayer<PaintLayer>(layered, "paint", R"(
    ####
    ####
    ####
  )");
  Costmap2D master(4, 3, 1.0, 0.0, 0.0);
  layer.updateWithMax(master, 1, 0, 3, 2);
  EXPECT_EQ(toAscii(master), normalize(R"(
    ....
    .##.
    .##.
  )")) << toAscii(master);
  layer.setEnabled(false);
  Costmap2D untouched(4, 3, 1.0, 0.0, 0.0);
  layer.updateWithTrueOverwrite(untouched, 0, 0, 4, 3);
  EXPECT_EQ(toAscii(untouched), normalize("....\n....\n....\n"));
}

TEST(CostmapLayer, ClearAreaKeepsOrClearsTheInsideAndAddsExtraBounds) {
  const std::string art = R"(
    #####
    #####
    #####
    #####
    #####
  )";
  LayeredCostmap layered("map", false, false);
  layered.resizeMap(5, 5, 1.0, 0.0, 0.0);
  PaintLayer& layer = test::addLayer<PaintLayer>(layered, "paint", art);
  // Strictly inside (0, 4) x (0, 4): cells 1..3.
  layer.clearArea(0, 0, 4, 4, false);
  EXPECT_EQ(toAscii(layer), normalize(R"(
    #####
    #???#
    #???#
    #???#
    #####
  )")) << toAscii(layer);
  layer.paint(art);
  layer.clearArea(0, 0, 4, 4, true);
  EXPECT_EQ(toAscii(layer), normalize(R"(
    ?????
    ?###?
    ?###?
    ?###?
    ?????
  )")) << toAscii(layer);
  EXPECT_FALSE(layer.isCurrent());
}

TEST(CostmapLayer, TouchGrowsBounds) {
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  CostmapLayer::touch(1.0, -2.0, &min_x, &min_y, &max_x, &max_y);
  CostmapLayer::touch(-3.0, 4.0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_EQ(min_x, -3.0);
  EXPECT_EQ(min_y, -2.0);
  EXPECT_EQ(max_x, 1.0);
  EXPECT_EQ(max_y, 4.0);
}

}  // namespace
}  // namespace ob::costmap
