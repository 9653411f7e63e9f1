#include "pipeline/costmap/footprint.hpp"

#include <gtest/gtest.h>

namespace ob::costmap {
namespace {

TEST(Footprint, ParsesNav2StringAndRejectsMalformed) {
  Footprint fp;
  ASSERT_TRUE(
      makeFootprintFromString("[[0.495, 0.335], [0.495, -0.335], [-0.495, -0.335], [-0.495, 0.335]]", fp));
  ASSERT_EQ(fp.size(), 4U);
  EXPECT_DOUBLE_EQ(fp[1].y, -0.335);
  Footprint untouched = fp;
  EXPECT_FALSE(makeFootprintFromString("[[1, 2], [3, 4]]", fp));  // fewer than 3 points
  EXPECT_FALSE(makeFootprintFromString("[[1, 2], [3, 4], [5]]", fp));
  EXPECT_FALSE(makeFootprintFromString("[[1, 2], [3, 4], [5, 6]] x", fp));
  EXPECT_EQ(fp.size(), untouched.size());
}

TEST(Footprint, HuskyPaddedInscribedRadius) {
  // nav2-semantics.md: a 0.99 x 0.67 m Husky with footprint_padding 0.01 -> inscribed 0.345 m.
  Footprint fp;
  ASSERT_TRUE(
      makeFootprintFromString("[[0.495, 0.335], [0.495, -0.335], [-0.495, -0.335], [-0.495, 0.335]]", fp));
  padFootprint(fp, 0.01);
  double inscribed = 0, circumscribed = 0;
  calculateMinAndMaxDistances(fp, inscribed, circumscribed);
  EXPECT_NEAR(inscribed, 0.345, 1e-12);
  EXPECT_NEAR(circumscribed, std::hypot(0.505, 0.345), 1e-12);
}

TEST(Footprint, RadiusAndTransform) {
  const auto circle = makeFootprintFromRadius(0.5);
  ASSERT_EQ(circle.size(), 16U);
  double inscribed = 0, circumscribed = 0;
  calculateMinAndMaxDistances(circle, inscribed, circumscribed);
  EXPECT_NEAR(circumscribed, 0.5, 1e-12);
  EXPECT_NEAR(inscribed, 0.5 * std::cos(M_PI / 16), 1e-12);
  const auto moved = transformFootprint(1.0, 2.0, M_PI / 2, {{1.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}});
  EXPECT_NEAR(moved[0].x, 1.0, 1e-12);
  EXPECT_NEAR(moved[0].y, 3.0, 1e-12);
  EXPECT_NEAR(moved[1].x, 0.0, 1e-12);
  EXPECT_NEAR(moved[1].y, 2.0, 1e-12);
}

}  // namespace
}  // namespace ob::costmap
