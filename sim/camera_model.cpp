#include "sim/camera_model.hpp"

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

namespace {

//! Uniform in (0, 1] from a 32-bit half of a hash.
double unit(std::uint64_t bits32) { return (static_cast<double>(bits32) + 1.0) / 4294967296.0; }

}  // namespace

void applyDepthModel(const CameraConfig& c, double fx, int width, int height, const std::vector<float>& truth,
                     std::uint64_t seed, std::vector<float>& out) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  out.assign(n, 0.0F);
  const double fb = fx * c.baseline;  // [px·m]
  const std::uint64_t noise_key = deriveSeed(seed, "depth.noise"),
                      speckle_key = deriveSeed(seed, "depth.speckle");
  for (std::size_t i = 0; i < n; ++i) {
    const double z = truth[i];
    if (z <= 0) continue;
    double zm = z;
    if (c.disparity_noise > 0) {
      const std::uint64_t h = splitMix64(noise_key + i * 0x9E3779B97F4A7C15ULL);
      // Box–Muller from the two 32-bit halves.
      const double g =
          std::sqrt(-2.0 * std::log(unit(h >> 32))) * std::cos(2.0 * M_PI * unit(h & 0xFFFFFFFFULL));
      const double d = fb / z + c.disparity_noise * g;
      zm = d > 0 ? fb / d : 0.0;
    }
    if (zm >= c.depth_min && zm <= c.depth_max) out[i] = static_cast<float>(zm);
  }
  if (c.speckle_probability <= 0) return;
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
      d[i] = m > 0 ? static_cast<std::uint16_t>(std::min(65535L, std::lround(m * 1000.0F))) : 0;
    }
  } else {
    auto* d = reinterpret_cast<float*>(im.data.data());
    for (std::size_t i = 0; i < n; ++i)
      d[i] = metres[i] > 0 ? metres[i] : std::numeric_limits<float>::quiet_NaN();
  }
  return im;
}

}  // namespace ob::sim
