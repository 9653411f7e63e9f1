#include "pipeline/costmap/costmap_2d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/ascii_costmap.hpp"

namespace ob::costmap {
namespace {

using test::fromAscii;
using test::normalize;
using test::toAscii;

TEST(Costmap2D, WorldMapConversionsUseCellCentresAndLowerLeftOrigin) {
  Costmap2D map(10, 5, 0.5, -1.0, 2.0);
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(map.worldToMap(-1.0, 2.0, mx, my));
  EXPECT_EQ(mx, 0U);
  EXPECT_EQ(my, 0U);
  ASSERT_TRUE(map.worldToMap(3.99, 4.49, mx, my));
  EXPECT_EQ(mx, 9U);
  EXPECT_EQ(my, 4U);
  EXPECT_FALSE(map.worldToMap(4.0, 3.0, mx, my));  // right edge is outside
  EXPECT_FALSE(map.worldToMap(-1.01, 3.0, mx, my));
  double wx = 0, wy = 0;
  map.mapToWorld(0, 0, wx, wy);
  EXPECT_DOUBLE_EQ(wx, -0.75);
  EXPECT_DOUBLE_EQ(wy, 2.25);
  int ix = 0, iy = 0;
  map.worldToMapNoBounds(-1.2, 1.9, ix, iy);
  EXPECT_EQ(ix, -1);
  EXPECT_EQ(iy, -1);
  map.worldToMapEnforceBounds(100.0, -100.0, ix, iy);
  EXPECT_EQ(ix, 9);
  EXPECT_EQ(iy, 0);
  EXPECT_EQ(map.cellDistance(1.1), 3U);
}

TEST(Costmap2D, NonFiniteAndHugeCoordinatesAreSafe) {
  Costmap2D map(10, 5, 0.5, -1.0, 2.0);
  unsigned mx = 7, my = 7;
  EXPECT_FALSE(map.worldToMap(std::nan(""), 3.0, mx, my));
  EXPECT_FALSE(map.worldToMap(0.0, std::nan(""), mx, my));
  EXPECT_FALSE(map.worldToMap(1e300, 3.0, mx, my));
  int ix = 0, iy = 0;
  // The bounds of an update no layer touched are +-DBL_MAX: clamped, not undefined.
  map.worldToMapEnforceBounds(std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), ix,
                              iy);
  EXPECT_EQ(ix, 9);
  EXPECT_EQ(iy, 0);
  map.worldToMapNoBounds(-1e300, 1e300, ix, iy);
  EXPECT_EQ(ix, std::numeric_limits<int>::min());
  EXPECT_EQ(iy, std::numeric_limits<int>::max());
}

TEST(Costmap2D, UpdateOriginKeepsOverlapAndResetsTheRest) {
  auto map = fromAscii(R"(
    ....#
    ..#..
    #....
  )");
  map.updateOrigin(2.0, 1.0);  // two cells right, one up
  EXPECT_EQ(toAscii(map), normalize(R"(
    .....
    ..#..
    #....
  )")) << toAscii(map);
  EXPECT_DOUBLE_EQ(map.getOriginX(), 2.0);
  EXPECT_DOUBLE_EQ(map.getOriginY(), 1.0);
}

TEST(Costmap2D, UpdateOriginSnapsToWholeCells) {
  Costmap2D map(4, 4, 0.5, 0.0, 0.0);
  map.setCost(3, 3, LETHAL_OBSTACLE);
  map.updateOrigin(0.74, 0.5);  // floor(1.48) = 1 cell in x, 1 in y
  EXPECT_DOUBLE_EQ(map.getOriginX(), 0.5);
  EXPECT_DOUBLE_EQ(map.getOriginY(), 0.5);
  EXPECT_EQ(map.getCost(2, 2), LETHAL_OBSTACLE);
}

TEST(Costmap2D, ResetWindowAndDefaultValue) {
  Costmap2D map(4, 3, 1.0, 0.0, 0.0, NO_INFORMATION);
  map.resetMapToValue(0, 0, 4, 3, LETHAL_OBSTACLE);
  map.resetMap(1, 1, 3, 2);
  EXPECT_EQ(toAscii(map), normalize(R"(
    ####
    #??#
    ####
  )"));
}

TEST(Costmap2D, RaytraceLineVisitsBresenhamCellsWithLengthLimits) {
  Costmap2D map(10, 10, 1.0, 0.0, 0.0);
  std::vector<unsigned> cells;
  auto collect = [&](unsigned idx) { cells.push_back(idx); };
  map.raytraceLine(collect, 0, 0, 4, 2);
  // Nav2's Bresenham starts with the error at half a step, so the first step is diagonal.
  std::vector<unsigned> expected = {map.getIndex(0, 0), map.getIndex(1, 1), map.getIndex(2, 1),
                                    map.getIndex(3, 2), map.getIndex(4, 2)};
  EXPECT_EQ(cells, expected);
  cells.clear();
  map.raytraceLine(collect, 0, 0, 9, 0, 3);  // max_length 3 cells
  EXPECT_EQ(cells.size(), 4U);
  cells.clear();
  map.raytraceLine(collect, 0, 0, 9, 0, UINT32_MAX, 5);  // skip the first 5 cells
  EXPECT_EQ(cells.front(), map.getIndex(5, 0));
  EXPECT_EQ(cells.back(), map.getIndex(9, 0));
}

TEST(Costmap2D, ConvexPolygonFill) {
  Costmap2D map(7, 7, 1.0, 0.0, 0.0);
  ASSERT_TRUE(map.setConvexPolygonCost({{1.5, 1.5}, {5.5, 1.5}, {5.5, 4.5}, {1.5, 4.5}}, LETHAL_OBSTACLE));
  EXPECT_EQ(toAscii(map), normalize(R"(
    .......
    .......
    .#####.
    .#####.
    .#####.
    .#####.
    .......
  )")) << toAscii(map);
  EXPECT_FALSE(map.setConvexPolygonCost({{-1.0, 0.5}, {2.0, 0.5}, {2.0, 2.0}}, LETHAL_OBSTACLE));
}

TEST(Costmap2D, CopyWindow) {
  auto src = fromAscii(R"(
    ....
    .#..
    ....
  )");
  Costmap2D win;
  ASSERT_TRUE(win.copyWindow(src, 1.0, 1.0, 2.0, 1.0));
  EXPECT_EQ(toAscii(win), normalize("#.\n"));
}

}  // namespace
}  // namespace ob::costmap
