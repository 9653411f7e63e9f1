#include "pipeline/costmap/laser_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::laserAt;
using test::makeScan;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(LaserProjection, BeamsBecomePointsInTheGlobalFrame) {
  // Beams at -90, 0 and +90 degrees, laser at (1, 2, 0.4) facing +y.
  const auto scan = makeScan({1.0F, 2.0F, 3.0F}, static_cast<float>(-M_PI / 2), static_cast<float>(M_PI / 2));
  const auto points = projectLaserScan(scan, laserAt(1.0, 2.0, 0.4, M_PI / 2), false);
  ASSERT_EQ(points.size(), 3U);
  // -90 deg in the laser frame is +x in the global frame (the laser faces +y).
  EXPECT_NEAR(points[0].x, 2.0, 1e-5);
  EXPECT_NEAR(points[0].y, 2.0, 1e-5);
  EXPECT_NEAR(points[1].x, 1.0, 1e-5);
  EXPECT_NEAR(points[1].y, 4.0, 1e-5);
  EXPECT_NEAR(points[2].x, -2.0, 1e-5);
  EXPECT_NEAR(points[2].y, 2.0, 1e-5);
  for (const auto& p : points) EXPECT_NEAR(p.z, 0.4, 1e-6);
}

TEST(LaserProjection, KeepsRangeMinToBelowRangeMaxAndDropsNaNAndInf) {
  const auto scan = makeScan({0.4F, 0.5F, 9.99F, 10.0F, kNaN, kInf, -kInf}, 0.0F, 0.1F, 10.0F, 0.5F);
  const auto points = projectLaserScan(scan, laserAt(0, 0), false);
  ASSERT_EQ(points.size(), 2U) << "0.5 (= range_min) and 9.99 stay; 0.4, 10 (= range_max), NaN and inf go";
  EXPECT_NEAR(std::hypot(points[0].x, points[0].y), 0.5, 1e-6);
  EXPECT_NEAR(std::hypot(points[1].x, points[1].y), 9.99, 1e-5);
}

TEST(LaserProjection, InfIsValidTurnsPositiveInfinityIntoRangeMaxMinusATenthOfAMillimetre) {
  const auto scan = makeScan({kInf, -kInf, kNaN}, 0.0F, 0.1F, 10.0F, 0.5F);
  const auto points = projectLaserScan(scan, laserAt(0, 0), true);
  ASSERT_EQ(points.size(), 1U);
  EXPECT_NEAR(points[0].x, 10.0 - 0.0001, 1e-5);
  EXPECT_NEAR(points[0].y, 0.0, 1e-6);
}

TEST(LaserProjection, TiltedLaser) {
  // Pitched 30 degrees down (positive pitch about y): a 2 m beam ends 1 m lower.
  msgs::TransformStamped tf = laserAt(0.0, 0.0, 1.5);
  tf.rotation = msgs::Quaternion::fromRPY(0.0, M_PI / 6, 0.0);
  const auto points = projectLaserScan(makeScan({2.0F}, 0.0F, 0.1F), tf, false);
  ASSERT_EQ(points.size(), 1U);
  EXPECT_NEAR(points[0].x, 2.0 * std::cos(M_PI / 6), 1e-5);
  EXPECT_NEAR(points[0].z, 1.5 - 1.0, 1e-5);
}

}  // namespace
}  // namespace ob::costmap
