// Camera geometry and the stereo depth error model.
#include "sim/camera_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "common/random.hpp"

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

//! The noise models as first written (four doubles summed; the pixel offset computed per channel
//! in 64-bit fixed point): the references the faster ones must equal bit for bit.
void referencePixelNoise(std::vector<std::uint8_t>& rgb, double std, std::uint64_t seed) {
  if (std <= 0) return;
  const std::uint64_t key = deriveSeed(seed, "camera.pixel_noise");
  const auto scale = static_cast<std::int64_t>(std::lround(std * std::sqrt(6.0) / 1024.0 * 65536.0));
  const std::size_t n = rgb.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t h = splitMix64(key + i * 0x9E3779B97F4A7C15ULL);
    for (int c = 0; c < 3; ++c) {
      const auto a = static_cast<std::int64_t>(h & 1023U), b = static_cast<std::int64_t>((h >> 10) & 1023U);
      h >>= 20;
      const std::int64_t v = rgb[3 * i + c] + (((a + b - 1023) * scale + 32768) >> 16);
      rgb[3 * i + c] = static_cast<std::uint8_t>(std::clamp<std::int64_t>(v, 0, 255));
    }
  }
}

std::vector<float> referenceDepthModel(const CameraConfig& c, double fx, int width, int height,
                                       const std::vector<float>& truth, std::uint64_t seed) {
  std::vector<float> out(truth.size(), 0.0F);
  const double fb = fx * c.baseline;
  const std::uint64_t noise_key = deriveSeed(seed, "depth.noise");
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double z = truth[i];
    if (z <= 0) continue;
    double zm = z;
    if (c.disparity_noise > 0) {
      const std::uint64_t h = splitMix64(noise_key + i * 0x9E3779B97F4A7C15ULL);
      const double sum = static_cast<double>(h & 0xFFFF) + static_cast<double>((h >> 16) & 0xFFFF) +
                         static_cast<double>((h >> 32) & 0xFFFF) + static_cast<double>(h >> 48);
      const double g = (sum / 65536.0 - 2.0) * std::sqrt(3.0);
      const double d = fb / z + c.disparity_noise * g;
      zm = d > 0 ? fb / d : 0.0;
    }
    if (zm >= c.depth_min && zm <= c.depth_max) out[i] = static_cast<float>(zm);
  }
  if (c.speckle_probability <= 0) return out;
  const std::uint64_t speckle_key = deriveSeed(seed, "depth.speckle");
  const auto threshold = static_cast<std::uint64_t>(c.speckle_probability * 18446744073709551615.0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const std::uint64_t h = splitMix64(speckle_key + i * 0x9E3779B97F4A7C15ULL);
      if (h >= threshold) continue;
      const int r = static_cast<int>(splitMix64(h) % static_cast<std::uint64_t>(c.speckle_radius + 1));
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int uu = u + du, vv = v + dv;
          if (du * du + dv * dv > r * r || uu < 0 || vv < 0 || uu >= width || vv >= height) continue;
          out[static_cast<std::size_t>(vv) * width + uu] = 0.0F;
        }
      }
    }
  }
  return out;
}

TEST(CameraModel, PixelNoiseEqualsTheFixedPointReferenceBitForBit) {
  std::mt19937_64 rng(5);
  // Not a whole number of 256-pixel blocks, and an odd last block (the SSE2 path's pairs).
  std::vector<std::uint8_t> image(3 * (640 * 40 + 7));
  for (auto& b : image) b = static_cast<std::uint8_t>(rng());
  image[0] = 0;  // both clamps are reached: dark and bright pixels under strong noise
  image[1] = 255;
  // 300: a scale beyond 16 bits, which the SSE2 path leaves to the table.
  for (const double std : {0.0, 0.4, 2.0, 7.5, 50.0, 208.0, 300.0}) {
    for (const std::uint64_t seed : {0ULL, 17ULL}) {
      std::vector<std::uint8_t> got = image, want = image;
      applyPixelNoise(got, std, seed);
      referencePixelNoise(want, std, seed);
      ASSERT_EQ(got, want) << "std " << std << ", seed " << seed;
      if (std > 0) EXPECT_NE(got, image) << "std " << std;
    }
  }
}

TEST(CameraModel, DepthModelEqualsThePixelByPixelReferenceBitForBit) {
  CameraConfig c;
  const int w = 641, h = 41;  // not a whole number of 256-pixel blocks, an odd last one
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<float> depth(0.0F, 12.0F);
  std::vector<float> truth(static_cast<std::size_t>(w) * h);
  for (auto& z : truth) z = rng() % 7 == 0 ? 0.0F : depth(rng);
  for (const double noise : {0.0, 0.1, 1.5}) {
    for (const double speckles : {0.0, 0.002, 0.05}) {
      c.disparity_noise = noise;
      c.speckle_probability = speckles;
      std::vector<float> got;
      applyDepthModel(c, 440.0, w, h, truth, 23, got);
      const std::vector<float> want = referenceDepthModel(c, 440.0, w, h, truth, 23);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < want.size(); ++i)
        ASSERT_EQ(got[i], want[i]) << "pixel " << i << ", truth " << truth[i] << ", noise " << noise
                                   << ", speckles " << speckles;
    }
  }
}

}  // namespace
}  // namespace ob::sim
