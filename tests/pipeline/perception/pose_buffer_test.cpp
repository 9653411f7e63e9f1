#include "pipeline/perception/pose_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/perception/rigid_transform.hpp"

namespace ob::perception {
namespace {

using msgs::Time;

msgs::Pose pose2d(double x, double y, double yaw) {
  msgs::Pose p;
  p.position = {x, y, 0.0};
  p.orientation = msgs::Quaternion::fromYaw(yaw);
  return p;
}

TEST(PoseBuffer, InterpolatesPositionLinearlyAndRotationBySlerp) {
  PoseBuffer buffer(10.0);
  buffer.insert(Time::fromSeconds(1.0), pose2d(0.0, 0.0, 0.0));
  buffer.insert(Time::fromSeconds(2.0), pose2d(1.0, 2.0, M_PI / 2));
  const msgs::Pose mid = buffer.lookup(Time::fromSeconds(1.25));
  EXPECT_NEAR(mid.position.x, 0.25, 1e-12);
  EXPECT_NEAR(mid.position.y, 0.5, 1e-12);
  // Slerp turns at a constant rate: a quarter of the way is a quarter of the angle.
  EXPECT_NEAR(mid.orientation.yaw(), M_PI / 8, 1e-12);
  // Exact stamps return the stored pose.
  EXPECT_NEAR(buffer.lookup(Time::fromSeconds(2.0)).orientation.yaw(), M_PI / 2, 1e-12);
}

TEST(PoseBuffer, SlerpTakesTheShortWayRoundAcrossPi) {
  PoseBuffer buffer;
  buffer.insert(Time::fromSeconds(0.0), pose2d(0, 0, M_PI - 0.1));
  buffer.insert(Time::fromSeconds(1.0), pose2d(0, 0, -M_PI + 0.1));
  const double yaw = buffer.lookup(Time::fromSeconds(0.5)).orientation.yaw();
  EXPECT_NEAR(std::abs(yaw), M_PI, 1e-9) << "yaw " << yaw << " went the long way round";
}

TEST(PoseBuffer, ExtrapolationIsAClearError) {
  PoseBuffer buffer(10.0);
  EXPECT_THROW(buffer.lookup(Time::fromSeconds(1.0)), ExtrapolationError);
  buffer.insert(Time::fromSeconds(1.0), pose2d(0, 0, 0));
  buffer.insert(Time::fromSeconds(2.0), pose2d(1, 0, 0));
  try {
    buffer.lookup(Time::fromSeconds(2.5));
    FAIL() << "expected an extrapolation error";
  } catch (const ExtrapolationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("extrapolation into the future"), std::string::npos) << what;
    EXPECT_NE(what.find("2.500000000"), std::string::npos) << what;
    EXPECT_NE(what.find("2.000000000"), std::string::npos) << what;
  }
  try {
    buffer.lookup(Time::fromSeconds(0.5));
    FAIL() << "expected an extrapolation error";
  } catch (const ExtrapolationError& e) {
    EXPECT_NE(std::string(e.what()).find("into the past"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(buffer.canLookup(Time::fromSeconds(2.5)));
  EXPECT_TRUE(buffer.canLookup(Time::fromSeconds(1.5)));
  // Time zero is "latest", as in tf2.
  EXPECT_NEAR(buffer.lookup(Time{}).position.x, 1.0, 1e-12);
}

TEST(PoseBuffer, KeepsOnlyTheBufferLength) {
  PoseBuffer buffer(1.0);
  for (int i = 0; i <= 30; ++i) buffer.insert(Time::fromSeconds(0.1 * i), pose2d(0.1 * i, 0, 0));
  EXPECT_EQ(buffer.oldest(), Time::fromSeconds(2.0));
  EXPECT_EQ(buffer.newest(), Time::fromSeconds(3.0));
  EXPECT_THROW(buffer.lookup(Time::fromSeconds(1.95)), ExtrapolationError);
  // A pose older than the buffer is ignored.
  EXPECT_FALSE(buffer.insert(Time::fromSeconds(0.5), pose2d(0, 0, 0)));
  EXPECT_EQ(buffer.oldest(), Time::fromSeconds(2.0));
}

TEST(PoseBuffer, AcceptsOutOfOrderInsertsAndReplacesEqualStamps) {
  PoseBuffer buffer;
  buffer.insert(Time::fromSeconds(2.0), pose2d(2, 0, 0));
  buffer.insert(Time::fromSeconds(1.0), pose2d(1, 0, 0));
  buffer.insert(Time::fromSeconds(2.0), pose2d(4, 0, 0));
  EXPECT_EQ(buffer.size(), 2U);
  EXPECT_NEAR(buffer.lookup(Time::fromSeconds(1.5)).position.x, 2.5, 1e-12);
}

TEST(RigidTransform, OpticalFrameLooksAlongCameraLinkX) {
  const msgs::Quaternion q = opticalFromCameraLink();
  const msgs::Vector3 z = rotate(q, {0, 0, 1});  // optical forward
  const msgs::Vector3 x = rotate(q, {1, 0, 0});  // optical right
  const msgs::Vector3 y = rotate(q, {0, 1, 0});  // optical down
  EXPECT_NEAR(z.x, 1.0, 1e-12);
  EXPECT_NEAR(x.y, -1.0, 1e-12);
  EXPECT_NEAR(y.z, -1.0, 1e-12);
}

TEST(RigidTransform, ComposeAndInverseRoundTrip) {
  msgs::Pose a;
  a.position = {1.0, -2.0, 0.5};
  a.orientation = msgs::Quaternion::fromRPY(0.1, -0.3, 2.0);
  msgs::Pose b;
  b.position = {0.3, 0.2, 0.9};
  b.orientation = msgs::Quaternion::fromRPY(-1.0, 0.2, 0.4);
  const msgs::Point p{0.7, -0.4, 1.1};
  const msgs::Point direct = transformPoint(a, transformPoint(b, p));
  const msgs::Point composed = transformPoint(compose(a, b), p);
  EXPECT_NEAR(direct.x, composed.x, 1e-12);
  EXPECT_NEAR(direct.y, composed.y, 1e-12);
  EXPECT_NEAR(direct.z, composed.z, 1e-12);
  const msgs::Point back = transformPoint(inverse(a), transformPoint(a, p));
  EXPECT_NEAR(back.x, p.x, 1e-12);
  EXPECT_NEAR(back.y, p.y, 1e-12);
  EXPECT_NEAR(back.z, p.z, 1e-12);
}

}  // namespace
}  // namespace ob::perception
