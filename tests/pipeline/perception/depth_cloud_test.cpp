#include "pipeline/perception/depth_cloud.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unordered_map>

#include "common/error.hpp"
#include "pipeline/perception/rigid_transform.hpp"

namespace ob::perception {
namespace {

msgs::CameraInfo camera(std::uint32_t w, std::uint32_t h, double f) {
  msgs::CameraInfo info;
  info.width = w;
  info.height = h;
  info.header.frame_id = msgs::frames::kCameraOptical;
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
  const double k[9] = {f, 0, cx, 0, f, cy, 0, 0, 1};
  const double p[12] = {f, 0, cx, 0, 0, f, cy, 0, 0, 0, 1, 0};
  std::copy(k, k + 9, info.k);
  std::copy(p, p + 12, info.p);
  return info;
}

//! Depth [m] along the optical axis of the plane n . X = d seen through pixel (u, v); NaN when
//! the ray misses it (parallel or behind the camera).
double planeDepth(const msgs::CameraInfo& info, const msgs::Vector3& n, double d, std::uint32_t u,
                  std::uint32_t v) {
  const double rx = (u - info.cx()) / info.fx(), ry = (v - info.cy()) / info.fy();
  const double denom = n.x * rx + n.y * ry + n.z;
  if (std::abs(denom) < 1e-9) return NAN;
  const double z = d / denom;
  return z > 0 ? z : NAN;
}

TEST(DepthToCloud, BackProjectsATiltedPlaneOntoThePlane) {
  const auto info = camera(64, 40, 50.0);
  // A plane tilted about both axes, 3 m in front of the camera.
  const double norm = std::sqrt(0.2 * 0.2 + 0.5 * 0.5 + 1.0);
  const msgs::Vector3 n{0.2 / norm, 0.5 / norm, 1.0 / norm};
  const double d = 3.0;
  auto depth = msgs::Image::make(64, 40, msgs::encodings::k32FC1);
  depth.header.stamp = msgs::Time::fromSeconds(12.5);
  depth.header.frame_id = msgs::frames::kCameraOptical;
  for (std::uint32_t v = 0; v < 40; ++v)
    for (std::uint32_t u = 0; u < 64; ++u)
      depth.row<float>(v)[u] = static_cast<float>(planeDepth(info, n, d, u, v));
  const auto cloud = depthToPointCloud(depth, info);
  ASSERT_EQ(cloud.width, 64U);
  ASSERT_EQ(cloud.height, 40U);
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_EQ(cloud.header.stamp, depth.header.stamp);
  EXPECT_EQ(cloud.header.frame_id, depth.header.frame_id);
  for (std::uint32_t v = 0; v < 40; ++v) {
    for (std::uint32_t u = 0; u < 64; ++u) {
      const auto& p = cloud.points[v * 64 + u];
      ASSERT_TRUE(std::isfinite(p.z));
      EXPECT_NEAR(n.x * p.x + n.y * p.y + n.z * p.z, d, 1e-5) << "pixel (" << u << ", " << v << ")";
      // And it reprojects to its own pixel.
      EXPECT_NEAR(p.x / p.z * info.fx() + info.cx(), u, 1e-3);
      EXPECT_NEAR(p.y / p.z * info.fy() + info.cy(), v, 1e-3);
    }
  }
}

TEST(DepthToCloud, MillimetreDepthOfAGroundPlaneGivesTheCameraHeight) {
  // A level camera 0.6 m above flat ground: below the horizon, Y (down) = 0.6 m.
  const auto info = camera(80, 50, 60.0);
  const double h = 0.6;
  auto depth = msgs::Image::make(80, 50, msgs::encodings::k16UC1);
  for (std::uint32_t v = 0; v < 50; ++v) {
    for (std::uint32_t u = 0; u < 80; ++u) {
      const double z = planeDepth(info, {0, 1, 0}, h, u, v);
      depth.row<std::uint16_t>(v)[u] =
          std::isfinite(z) && z < 65.0 ? static_cast<std::uint16_t>(std::lround(z * 1000)) : 0;
    }
  }
  const auto cloud = depthToPointCloud(depth, info);
  int valid = 0;
  for (std::uint32_t v = 0; v < 50; ++v) {
    for (std::uint32_t u = 0; u < 80; ++u) {
      const auto& p = cloud.points[v * 80 + u];
      if (depth.row<std::uint16_t>(v)[u] == 0) {
        EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z))
            << "pixel (" << u << ", " << v << ")";
        continue;
      }
      ++valid;
      // Depth is rounded to 1 mm: Y inherits at most 0.5 mm * (v - cy) / fy of it.
      EXPECT_NEAR(p.y, h, 0.0005 * std::abs(v - info.cy()) / info.fy() + 1e-6)
          << "pixel (" << u << ", " << v << ")";
    }
  }
  // The lower half of the rows, less the first below the horizon (72 m: beyond 16-bit mm).
  EXPECT_EQ(valid, 80 * 24);
}

TEST(DepthToCloud, InvalidDepthParameterReplacesMissingPixels) {
  const auto info = camera(4, 2, 10.0);
  auto depth = msgs::Image::make(4, 2, msgs::encodings::k16UC1);
  const auto cloud = depthToPointCloud(depth, info, 5.0);
  for (const auto& p : cloud.points) EXPECT_FLOAT_EQ(p.z, 5.0F);
}

TEST(DepthToCloud, ClearErrorsForMissingCameraInfoWrongSizeAndEncoding) {
  auto depth = msgs::Image::make(8, 6, msgs::encodings::k16UC1);
  msgs::CameraInfo missing;  // default: no focal length
  missing.width = 8;
  missing.height = 6;
  try {
    depthToPointCloud(depth, missing);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("camera info missing"), std::string::npos) << e.what();
  }
  try {
    depthToPointCloud(depth, camera(16, 12, 10.0));
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a 8x6 camera, got 16x12"), std::string::npos) << e.what();
  }
  auto rgb = msgs::Image::make(8, 6, msgs::encodings::kRgb8);
  EXPECT_THROW(depthToPointCloud(rgb, camera(8, 6, 10.0)), UserError);
}

TEST(CloudOps, FusedDepthToCloudInRangeEqualsTheTwoSteps) {
  // The pipeline's one-pass path must give exactly depthToPointCloud + cropRange, both encodings,
  // with invalid pixels and points on both sides of the range limits.
  const auto info = camera(64, 40, 50.0);
  std::uint32_t seed = 12345;
  auto next = [&] { return seed = seed * 1664525U + 1013904223U; };
  for (const char* enc : {msgs::encodings::k16UC1, msgs::encodings::k32FC1}) {
    msgs::Image depth = msgs::Image::make(64, 40, enc);
    for (std::uint32_t v = 0; v < 40; ++v) {
      for (std::uint32_t u = 0; u < 64; ++u) {
        const std::uint32_t r = next() % 1000;
        if (depth.encoding == msgs::encodings::k16UC1) {
          depth.row<std::uint16_t>(v)[u] = r < 100 ? 0 : static_cast<std::uint16_t>(200 + r * 8);
        } else {
          depth.row<float>(v)[u] = r < 100 ? NAN : 0.2F + static_cast<float>(r) * 0.008F;
        }
      }
    }
    // [min, max] [m]; max 0 is no upper cap (the pipeline's default).
    for (const auto& [min_range, max_range] :
         {std::pair{1.0, 6.0}, std::pair{0.0, 0.0}, std::pair{2.5, 0.0}}) {
      SCOPED_TRACE(std::string(enc) + " in [" + std::to_string(min_range) + ", " + std::to_string(max_range) +
                   "]");
      const auto two_steps = cropRange(depthToPointCloud(depth, info), min_range, max_range);
      const auto fused = depthToCloudInRange(depth, info, min_range, max_range);
      ASSERT_EQ(fused.points.size(), two_steps.points.size());
      ASSERT_GT(fused.points.size(), 100U);
      for (std::size_t i = 0; i < fused.points.size(); ++i) {
        EXPECT_EQ(fused.points[i].x, two_steps.points[i].x);
        EXPECT_EQ(fused.points[i].y, two_steps.points[i].y);
        EXPECT_EQ(fused.points[i].z, two_steps.points[i].z);
      }
      EXPECT_EQ(fused.width, fused.points.size());
      EXPECT_EQ(fused.height, 1U);
      EXPECT_TRUE(fused.is_dense);
      EXPECT_EQ(fused.header.stamp, depth.header.stamp);
    }
  }
  auto rgb = msgs::Image::make(8, 6, msgs::encodings::kRgb8);
  EXPECT_THROW(depthToCloudInRange(rgb, camera(8, 6, 10.0), 0.0, 0.0), UserError);
}

TEST(CloudOps, CropRangeAndVoxelDownsample) {
  msgs::PointCloud cloud;
  cloud.points = {
      {0.01F, 0.01F, 1.0F}, {0.02F, 0.03F, 1.04F}, {NAN, NAN, NAN}, {0.5F, 0.0F, 4.0F}, {0, 0, 0.1F}};
  cloud.width = 5;
  const auto cropped = cropRange(cloud, 0.2, 3.0);
  ASSERT_EQ(cropped.points.size(), 2U);
  EXPECT_TRUE(cropped.is_dense);
  const auto voxels = voxelDownsample(cloud, 0.1);
  // (0.01, 0.01, 1.0) and (0.02, 0.03, 1.04) share a voxel; the others have their own.
  ASSERT_EQ(voxels.points.size(), 3U);
  EXPECT_NEAR(voxels.points[0].x, 0.015, 1e-6);
  EXPECT_NEAR(voxels.points[0].z, 1.02, 1e-6);
  EXPECT_NEAR(voxels.points[1].z, 4.0, 1e-6);
  // Negative coordinates use floor, not truncation: -0.05 and 0.05 are different voxels.
  msgs::PointCloud pair;
  pair.points = {{-0.05F, 0, 0}, {0.05F, 0, 0}};
  EXPECT_EQ(voxelDownsample(pair, 0.1).points.size(), 2U);
}

//! The voxel filter as it was written first (an std::unordered_map from voxel key to sum), the
//! reference the open-addressing one must equal bit for bit: same voxels, same order (of each
//! voxel's first point), same float centroids.
msgs::PointCloud referenceVoxelDownsample(const msgs::PointCloud& cloud, double leaf) {
  struct Sum {
    double x = 0, y = 0, z = 0;
    std::uint32_t n = 0;
  };
  std::vector<Sum> sums;
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  const double inv = 1.0 / leaf;
  for (const auto& p : cloud.points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    const auto ix = static_cast<std::int64_t>(std::floor(p.x * inv)) + (1 << 20);
    const auto iy = static_cast<std::int64_t>(std::floor(p.y * inv)) + (1 << 20);
    const auto iz = static_cast<std::int64_t>(std::floor(p.z * inv)) + (1 << 20);
    const std::uint64_t key = (static_cast<std::uint64_t>(ix) & 0x1FFFFF) |
                              ((static_cast<std::uint64_t>(iy) & 0x1FFFFF) << 21) |
                              ((static_cast<std::uint64_t>(iz) & 0x1FFFFF) << 42);
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(sums.size()));
    if (inserted) sums.emplace_back();
    Sum& s = sums[it->second];
    s.x += p.x;
    s.y += p.y;
    s.z += p.z;
    ++s.n;
  }
  msgs::PointCloud out;
  for (const auto& s : sums)
    out.points.push_back(
        {static_cast<float>(s.x / s.n), static_cast<float>(s.y / s.n), static_cast<float>(s.z / s.n)});
  return out;
}

TEST(CloudOps, VoxelDownsampleEqualsTheMapBasedFilterBitForBit) {
  std::mt19937_64 rng(7);
  // From a few points (one voxel each) to clouds whose voxels outgrow the first table many
  // times over; spreads from dense (many points a voxel) to sparse, with NaNs and negatives.
  for (const std::size_t n : {1UL, 5UL, 300UL, 5000UL, 40000UL}) {
    for (const double spread : {0.3, 4.0, 60.0}) {
      std::uniform_real_distribution<float> u(static_cast<float>(-spread), static_cast<float>(spread));
      msgs::PointCloud cloud;
      for (std::size_t i = 0; i < n; ++i) {
        if (i % 97 == 3) {
          cloud.points.push_back({NAN, 0.0F, 1.0F});
        } else {
          cloud.points.push_back({u(rng), u(rng), 0.1F * u(rng)});
        }
      }
      const msgs::PointCloud got = voxelDownsample(cloud, 0.05);
      const msgs::PointCloud want = referenceVoxelDownsample(cloud, 0.05);
      ASSERT_EQ(got.points.size(), want.points.size()) << n << " points, spread " << spread;
      for (std::size_t i = 0; i < want.points.size(); ++i) {
        ASSERT_EQ(got.points[i].x, want.points[i].x) << "voxel " << i << " of " << n << " points";
        ASSERT_EQ(got.points[i].y, want.points[i].y) << "voxel " << i << " of " << n << " points";
        ASSERT_EQ(got.points[i].z, want.points[i].z) << "voxel " << i << " of " << n << " points";
      }
      EXPECT_EQ(got.width, want.points.size());
    }
  }
}

TEST(CloudOps, TransformPlacesCameraGroundPointsOnTheOdomGround) {
  // Robot at (2, 1) heading 90 deg in odom; camera_link 0.3 m ahead, 0.6 m up, pitched down 0.2 rad.
  msgs::Pose base_in_odom;
  base_in_odom.position = {2.0, 1.0, 0.0};
  base_in_odom.orientation = msgs::Quaternion::fromYaw(M_PI / 2);
  msgs::Pose link_in_base;
  link_in_base.position = {0.3, 0.0, 0.6};
  link_in_base.orientation = msgs::Quaternion::fromRPY(0.0, 0.2, 0.0);
  msgs::Pose optical_in_link;
  optical_in_link.orientation = opticalFromCameraLink();
  const msgs::Pose optical_in_odom = compose(base_in_odom, compose(link_in_base, optical_in_link));

  // Depth of the odom ground (z = 0) seen by that camera, then back-projected and transformed.
  const auto info = camera(40, 30, 30.0);
  const msgs::Pose odom_in_optical = inverse(optical_in_odom);
  // The ground z_odom = 0 in optical coordinates: n . X = d, n = odom z axis seen from the camera.
  const msgs::Vector3 n = rotate(odom_in_optical.orientation, {0, 0, 1});
  const double d = -optical_in_odom.position.z;
  auto depth = msgs::Image::make(40, 30, msgs::encodings::k32FC1);
  for (std::uint32_t v = 0; v < 30; ++v)
    for (std::uint32_t u = 0; u < 40; ++u)
      depth.row<float>(v)[u] = static_cast<float>(planeDepth(info, n, d, u, v));
  const auto cloud = transformCloud(depthToPointCloud(depth, info), optical_in_odom, "odom");
  EXPECT_EQ(cloud.header.frame_id, "odom");
  int on_ground = 0;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.z)) continue;
    ++on_ground;
    EXPECT_NEAR(p.z, 0.0, 1e-4);
    EXPECT_GT(p.y, 1.0 + 0.29);  // in front of the camera, i.e. north of the robot
  }
  EXPECT_GT(on_ground, 40 * 10);
}

}  // namespace
}  // namespace ob::perception
