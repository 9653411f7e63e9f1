// Camera geometry and the stereo depth error model.
#include "sim/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ob::sim {
namespace {

TEST(CameraModel, IntrinsicsFromHfov) {
  const PinholeIntrinsics k = PinholeIntrinsics::fromHfov(640, 400, 72 * M_PI / 180);
  EXPECT_NEAR(k.fx, 320 / std::tan(36 * M_PI / 180), 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 199.5);
  // Vertical FOV of the 16:10 image: 48.8°, the OAK-D's quoted "49°".
  EXPECT_NEAR(2 * std::atan(200 / k.fy) * 180 / M_PI, 48.84, 0.01);
  const msgs::CameraInfo info = k.cameraInfo({msgs::Time::fromSeconds(1), "cam"});
  EXPECT_EQ(info.width, 640U);
  EXPECT_DOUBLE_EQ(info.fx(), k.fx);
  EXPECT_DOUBLE_EQ(info.cy(), 199.5);
  EXPECT_DOUBLE_EQ(info.p[0], k.fx);
  EXPECT_DOUBLE_EQ(info.p[3], 0.0);
  EXPECT_EQ(info.d.size(), 5U);
}

//! σz ≈ z²/(f·B)·σd for Gaussian disparity noise, measured over a flat frame at each depth.
TEST(CameraModel, DepthNoiseGrowsWithTheSquareOfDepth) {
  CameraConfig c;
  c.speckle_probability = 0;
  c.disparity_noise = 0.1;
  const double fx = 440.0;
  const int w = 200, h = 100;
  for (double z : {1.0, 3.0, 6.0}) {
    std::vector<float> truth(w * h, static_cast<float>(z)), out;
    applyDepthModel(c, fx, w, h, truth, 17, out);
    double s = 0, s2 = 0;
    for (float m : out) {
      s += m - z;
      s2 += (m - z) * (m - z);
    }
    const double n = w * h, mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
    const double expected = z * z / (fx * c.baseline) * c.disparity_noise;
    EXPECT_NEAR(sd, expected, 0.05 * expected) << "z = " << z;
  }
}

TEST(CameraModel, RangeLimitsSpecklesAndEncodings) {
  CameraConfig c;
  c.disparity_noise = 0;
  c.speckle_probability = 0.01;
  c.speckle_radius = 1;
  const int w = 100, h = 100;
  std::vector<float> truth(w * h, 2.0F), out;
  truth[0] = 0.3F;   // closer than depth_min
  truth[1] = 12.0F;  // beyond depth_max
  truth[2] = 0.0F;   // sky
  applyDepthModel(c, 440.0, w, h, truth, 3, out);
  EXPECT_EQ(out[0], 0.0F);
  EXPECT_EQ(out[1], 0.0F);
  EXPECT_EQ(out[2], 0.0F);
  const double invalid = std::count(out.begin(), out.end(), 0.0F) / double(w * h);
  EXPECT_GT(invalid, 0.01);  // blobs of up to 5 px around 1 % of the pixels
  EXPECT_LT(invalid, 0.06);
  std::vector<float> again;
  applyDepthModel(c, 440.0, w, h, truth, 3, again);
  EXPECT_EQ(out, again);
  const msgs::Image mm = depthImage(out, w, h, msgs::encodings::k16UC1, {});
  EXPECT_EQ(mm.row<std::uint16_t>(50)[50] == 0 || mm.row<std::uint16_t>(50)[50] == 2000, true);
  const msgs::Image m = depthImage(out, w, h, msgs::encodings::k32FC1, {});
  EXPECT_TRUE(std::isnan(m.row<float>(0)[0]));
}

}  // namespace
}  // namespace ob::sim
