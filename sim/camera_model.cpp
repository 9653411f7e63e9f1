#include "sim/camera_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/random.hpp"

namespace ob::sim {

PinholeIntrinsics PinholeIntrinsics::fromHfov(int width, int height, double hfov) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = (width / 2.0) / std::tan(hfov / 2.0);
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  return k;
}

msgs::CameraInfo PinholeIntrinsics::cameraInfo(const msgs::Header& header) const {
  msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(width);
  info.height = static_cast<std::uint32_t>(height);
  info.d = {0.0, 0.0, 0.0, 0.0, 0.0};
  const double k[9] = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  std::memcpy(info.k, k, sizeof(k));
  const double p[12] = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  std::memcpy(info.p, p, sizeof(p));
  return info;
}

void applyDepthModel(const CameraConfig& c, double fx, int width, int height, const std::vector<float>& truth,
                     std::uint64_t seed, std::vector<float>& out) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  out.assign(n, 0.0F);
  const double fb = fx * c.baseline;  // [px·m]
  const std::uint64_t noise_key = deriveSeed(seed, "depth.noise"),
                      speckle_key = deriveSeed(seed, "depth.speckle");
  // Each pixel's hash depends on its index alone: a block of them at a time, in a loop of
  // nothing but splitMix64 that the compiler vectorises, then the pixels in their order.
  constexpr std::size_t kBlock = 256;
  std::array<std::uint64_t, kBlock> hashes{};
  const auto hashBlock = [&hashes](std::uint64_t key, std::size_t i0, std::size_t m) {
    for (std::size_t j = 0; j < m; ++j) hashes[j] = splitMix64(key + (i0 + j) * 0x9E3779B97F4A7C15ULL);
  };
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    if (c.disparity_noise > 0) hashBlock(noise_key, i0, m);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = i0 + j;
      const double z = truth[i];
      if (z <= 0) continue;
      double zm = z;
      if (c.disparity_noise > 0) {
        // Irwin–Hall: the sum of four 16-bit uniforms, centred and scaled to unit variance, is a
        // Gaussian to within 1 % of its density out to ±3σ (bounded at ±3.46σ), at a fraction of
        // Box–Muller's cost for 256 000 pixels a frame.
        const std::uint64_t h = hashes[j];
        // The four are summed as integers and converted once: every partial sum is an integer
        // below 2^18, exact in a double, so this is the sum of the four doubles to the bit.
        const double sum =
            static_cast<double>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) + ((h >> 32) & 0xFFFF) + (h >> 48));
        const double g = (sum / 65536.0 - 2.0) * std::sqrt(3.0);
        const double d = fb / z + c.disparity_noise * g;
        zm = d > 0 ? fb / d : 0.0;
      }
      if (zm >= c.depth_min && zm <= c.depth_max) out[i] = static_cast<float>(zm);
    }
  }
  if (c.speckle_probability <= 0) return;
  const auto threshold = static_cast<std::uint64_t>(c.speckle_probability * 18446744073709551615.0);
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    hashBlock(speckle_key, i0, m);
    for (std::size_t j = 0; j < m; ++j) {
      const std::uint64_t h = hashes[j];
      if (h >= threshold) continue;
      const std::size_t i = i0 + j;
      const int v = static_cast<int>(i / static_cast<std::size_t>(width)),
                u = static_cast<int>(i % static_cast<std::size_t>(width));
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
}

void applyPixelNoise(std::vector<std::uint8_t>& rgb, double std, std::uint64_t seed) {
  if (std <= 0) return;
  const std::uint64_t key = deriveSeed(seed, "camera.pixel_noise");
  // a + b − 1 for a, b uniform on [0, 1) has a standard deviation of 1/√6. Fixed point: a and b
  // are 10-bit, the scale has 16 fractional bits.
  const auto scale = static_cast<std::int64_t>(std::lround(std * std::sqrt(6.0) / 1024.0 * 65536.0));
  // The offset depends on a + b alone (0 … 2046): a table of the 2047 offsets, each in the
  // fixed-point arithmetic above (round to nearest: half an LSB before the arithmetic shift),
  // clamped to ±255, beyond which every pixel clamps the same.
  std::array<std::int16_t, 2047> offset{};
  for (std::int64_t ab = 0; ab < 2047; ++ab)
    offset[static_cast<std::size_t>(ab)] =
        static_cast<std::int16_t>(std::clamp<std::int64_t>(((ab - 1023) * scale + 32768) >> 16, -255, 255));
  const std::size_t n = rgb.size() / 3;
  std::uint8_t* px = rgb.data();
  // The pixels' hashes a block at a time: a loop of nothing but splitMix64, which the compiler
  // vectorises; the table look-ups that follow cannot be.
  constexpr std::size_t kBlock = 256;
  std::array<std::uint64_t, kBlock> hashes{};
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    for (std::size_t j = 0; j < m; ++j) hashes[j] = splitMix64(key + (i0 + j) * 0x9E3779B97F4A7C15ULL);
    for (std::size_t j = 0; j < m; ++j, px += 3) {
      std::uint64_t h = hashes[j];
      for (int c = 0; c < 3; ++c) {
        const std::size_t ab = (h & 1023U) + ((h >> 10) & 1023U);
        h >>= 20;
        const int v = px[c] + offset[ab];
        px[c] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
    }
  }
}

msgs::Image depthImage(const std::vector<float>& metres, int width, int height, const std::string& encoding,
                       const msgs::Header& header) {
  msgs::Image im = msgs::Image::make(static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height),
                                     encoding, header);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (encoding == msgs::encodings::k16UC1) {
    auto* d = reinterpret_cast<std::uint16_t*>(im.data.data());
    for (std::size_t i = 0; i < n; ++i) {
      const float m = metres[i];
      // +0.5 and truncation: round to nearest for the positive depths.
      d[i] = m > 0 ? static_cast<std::uint16_t>(std::min(65535.0F, m * 1000.0F + 0.5F)) : 0;
    }
  } else {
    auto* d = reinterpret_cast<float*>(im.data.data());
    for (std::size_t i = 0; i < n; ++i)
      d[i] = metres[i] > 0 ? metres[i] : std::numeric_limits<float>::quiet_NaN();
  }
  return im;
}

msgs::Image depthInMillimetres(const msgs::Image& depth) {
  if (depth.encoding == msgs::encodings::k16UC1) return depth;
  const std::size_t n = static_cast<std::size_t>(depth.width) * depth.height;
  std::vector<float> m(n);
  for (std::uint32_t v = 0; v < depth.height; ++v) {
    const float* row = depth.row<float>(v);
    for (std::uint32_t u = 0; u < depth.width; ++u)
      m[v * depth.width + u] = std::isfinite(row[u]) ? row[u] : 0.0F;
  }
  return depthImage(m, static_cast<int>(depth.width), static_cast<int>(depth.height), msgs::encodings::k16UC1,
                    depth.header);
}

}  // namespace ob::sim
