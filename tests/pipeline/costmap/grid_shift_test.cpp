#include "pipeline/costmap/grid_shift.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ob::costmap {
namespace {

TEST(GridShift, ShiftIsFloorOfWholeCells) {
  const GridShift s = computeGridShift(1.0, 2.0, 0.5, 2.26, 1.74);
  EXPECT_EQ(s.cells_x, 2);   // floor(1.26 / 0.5)
  EXPECT_EQ(s.cells_y, -1);  // floor(-0.26 / 0.5)
  EXPECT_DOUBLE_EQ(s.new_origin_x, 2.0);
  EXPECT_DOUBLE_EQ(s.new_origin_y, 1.5);
  EXPECT_TRUE(computeGridShift(0, 0, 1.0, 0.99, 0.0).none());
}

TEST(GridShift, InPlaceShiftMatchesCopyingIntoAFreshGrid) {
  std::mt19937 rng(7);
  const unsigned w = 7, h = 5;
  for (int dy = -6; dy <= 6; ++dy) {
    for (int dx = -8; dx <= 8; ++dx) {
      std::vector<int> cells(w * h);
      for (auto& c : cells) c = static_cast<int>(rng() % 1000);
      std::vector<int> expected(w * h, -1);
      for (int y = 0; y < static_cast<int>(h); ++y) {
        for (int x = 0; x < static_cast<int>(w); ++x) {
          const int ox = x + dx, oy = y + dy;  // the old cell now at (x, y)
          if (ox >= 0 && oy >= 0 && ox < static_cast<int>(w) && oy < static_cast<int>(h)) {
            expected[static_cast<std::size_t>(y) * w + x] = cells[static_cast<std::size_t>(oy) * w + ox];
          }
        }
      }
      GridShift s;
      s.cells_x = dx;
      s.cells_y = dy;
      shiftCells(cells, w, h, s, -1);
      ASSERT_EQ(cells, expected) << "shift (" << dx << ", " << dy << ")";
    }
  }
}

}  // namespace
}  // namespace ob::costmap
