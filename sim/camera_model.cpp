#include "sim/camera_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/random.hpp"

namespace ob::sim {
namespace {

constexpr std::size_t kBlock = 256;  // pixels whose hashes are drawn at a time

//! out[j] = splitMix64(key + (i0 + j) · golden), j < m: each pixel's hash depends on its index
//! alone. A loop of nothing but 64-bit multiplies, shifts and xors, built for AVX-512 and AVX2 as
//! well as the baseline and picked at load time (the same integers whichever runs): SSE2 has no
//! 64-bit multiply to vectorise it with.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#endif
void hashBlock(std::uint64_t key, std::size_t i0, std::size_t m, std::uint64_t* out) {
  for (std::size_t j = 0; j < m; ++j) out[j] = splitMix64(key + (i0 + j) * 0x9E3779B97F4A7C15ULL);
}

//! One pixel of the disparity noise: the measured depth [m] of true depth z, 0 where invalid.
//! Irwin–Hall: the sum of four 16-bit uniforms of the pixel's hash h, centred and scaled to unit
//! variance, is a Gaussian to within 1 % of its density out to ±3σ (bounded at ±3.46σ), at a
//! fraction of Box–Muller's cost for 256 000 pixels a frame.
float noisyDepth(float z, std::uint64_t h, double fb, double noise, double depth_min, double depth_max) {
  if (!(z > 0)) return 0.0F;
  // The four are summed as integers and converted once: every partial sum is an integer below
  // 2^18, exact in a double, so this is the sum of the four doubles to the bit.
  const double sum =
      static_cast<double>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) + ((h >> 32) & 0xFFFF) + (h >> 48));
  const double g = (sum / 65536.0 - 2.0) * std::sqrt(3.0);
  const double d = fb / static_cast<double>(z) + noise * g;
  const double zm = d > 0 ? fb / d : 0.0;
  return zm >= depth_min && zm <= depth_max ? static_cast<float>(zm) : 0.0F;
}

//! noisyDepth() of pixels [0, m): `truth` and `out` the block's pixels, `hashes` theirs.
void noisyDepths(const float* truth, const std::uint64_t* hashes, std::size_t m, double fb, double noise,
                 double depth_min, double depth_max, float* out) {
  std::size_t j = 0;
#if defined(__SSE2__)
  // Two pixels at a time, in the same IEEE operations as noisyDepth(): the division by 65536 is a
  // multiplication by its exact inverse, masks stand for the branches (a masked-off lane's
  // infinities and NaNs go nowhere).
  const __m128d vfb = _mm_set1_pd(fb), vnoise = _mm_set1_pd(noise), vmin = _mm_set1_pd(depth_min),
                vmax = _mm_set1_pd(depth_max), zero = _mm_setzero_pd(), inv = _mm_set1_pd(1.0 / 65536.0),
                two = _mm_set1_pd(2.0), root3 = _mm_set1_pd(std::sqrt(3.0));
  const __m128i low16 = _mm_set1_epi64x(0x0000FFFF0000FFFFLL);
  for (; j + 2 <= m; j += 2) {
    const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(hashes + j));
    // Per 64-bit lane: 32-bit lanes (f0 + f1, f2 + f3), then their sum in the low one.
    __m128i s = _mm_add_epi32(_mm_and_si128(h, low16), _mm_and_si128(_mm_srli_epi64(h, 16), low16));
    s = _mm_add_epi32(s, _mm_srli_epi64(s, 32));
    const __m128d sum = _mm_cvtepi32_pd(_mm_shuffle_epi32(s, _MM_SHUFFLE(3, 1, 2, 0)));
    const __m128d g = _mm_mul_pd(_mm_sub_pd(_mm_mul_pd(sum, inv), two), root3);
    const __m128d z =
        _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(truth + j))));
    const __m128d d = _mm_add_pd(_mm_div_pd(vfb, z), _mm_mul_pd(vnoise, g));
    const __m128d zm = _mm_and_pd(_mm_div_pd(vfb, d), _mm_cmpgt_pd(d, zero));
    const __m128d valid =
        _mm_and_pd(_mm_cmpgt_pd(z, zero), _mm_and_pd(_mm_cmpge_pd(zm, vmin), _mm_cmple_pd(zm, vmax)));
    _mm_storel_pi(reinterpret_cast<__m64*>(out + j), _mm_cvtpd_ps(_mm_and_pd(zm, valid)));
  }
#endif
  for (; j < m; ++j) out[j] = noisyDepth(truth[j], hashes[j], fb, noise, depth_min, depth_max);
}

#if defined(__SSE2__)
//! applyPixelNoise()'s offsets of m pixels (`hashes`) added to their 3·m channels at `px`, eight
//! channels at a time. `offsets` holds 3·m + 1 lanes.
void addOffsets(const std::uint64_t* hashes, std::size_t m, std::int16_t scale, std::int16_t* offsets,
                std::uint8_t* px) {
  // A pair of hashes gives two pixels' a + b as 16-bit lanes (c0, c1, c2, ·) per 64-bit lane:
  // spread() moves bits 0–9, 20–29 and 40–49 to lanes 0, 1 and 2, the same of h >> 10 adds b.
  const __m128i lane0 = _mm_set1_epi64x(0x3FF), lane1 = _mm_set1_epi64x(0x3FFLL << 16),
                lane2 = _mm_set1_epi64x(0x3FFLL << 32);
  const auto spread = [&](__m128i h) {
    return _mm_or_si128(_mm_and_si128(h, lane0), _mm_or_si128(_mm_and_si128(_mm_srli_epi64(h, 4), lane1),
                                                              _mm_and_si128(_mm_srli_epi64(h, 8), lane2)));
  };
  const __m128i vscale = _mm_set1_epi16(scale), centre = _mm_set1_epi16(1023), limit = _mm_set1_epi16(255),
                neg_limit = _mm_set1_epi16(-255);
  const auto offsetOf = [&](__m128i ab) {
    // (x · scale + 2^15) >> 16 from the product's two halves: the high half, plus one where the
    // low half reaches 2^15 (its sign bit).
    const __m128i x = _mm_sub_epi16(ab, centre);
    const __m128i hi = _mm_mulhi_epi16(x, vscale), lo = _mm_mullo_epi16(x, vscale);
    return _mm_max_epi16(neg_limit, _mm_min_epi16(limit, _mm_sub_epi16(hi, _mm_srai_epi16(lo, 15))));
  };
  std::size_t j = 0;
  for (; j + 2 <= m; j += 2) {
    const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(hashes + j));
    const __m128i o = offsetOf(_mm_add_epi16(spread(h), spread(_mm_srli_epi64(h, 10))));
    // Pixel j's three lanes and a fourth that pixel j + 1's store overwrites.
    _mm_storel_epi64(reinterpret_cast<__m128i*>(offsets + 3 * j), o);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(offsets + 3 * j + 3), _mm_unpackhi_epi64(o, o));
  }
  if (j < m) {
    const __m128i h = _mm_set_epi64x(0, static_cast<long long>(hashes[j]));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(offsets + 3 * j),
                     offsetOf(_mm_add_epi16(spread(h), spread(_mm_srli_epi64(h, 10)))));
  }
  const std::size_t channels = 3 * m;
  const __m128i zero = _mm_setzero_si128();
  std::size_t k = 0;
  for (; k + 16 <= channels; k += 16) {
    const __m128i p = _mm_loadu_si128(reinterpret_cast<const __m128i*>(px + k));
    const __m128i a = _mm_add_epi16(_mm_unpacklo_epi8(p, zero),
                                    _mm_loadu_si128(reinterpret_cast<const __m128i*>(offsets + k)));
    const __m128i b = _mm_add_epi16(_mm_unpackhi_epi8(p, zero),
                                    _mm_loadu_si128(reinterpret_cast<const __m128i*>(offsets + k + 8)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(px + k), _mm_packus_epi16(a, b));
  }
  for (; k < channels; ++k) px[k] = static_cast<std::uint8_t>(std::clamp(px[k] + offsets[k], 0, 255));
}
#endif

}  // namespace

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
  // A block of pixels' hashes at a time (hashBlock), then the pixels in their order.
  std::array<std::uint64_t, kBlock> hashes{};
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    if (c.disparity_noise > 0) {
      hashBlock(noise_key, i0, m, hashes.data());
      noisyDepths(truth.data() + i0, hashes.data(), m, fb, c.disparity_noise, c.depth_min, c.depth_max,
                  out.data() + i0);
      continue;
    }
    for (std::size_t j = 0; j < m; ++j) {
      const float z = truth[i0 + j];
      if (z > 0 && z >= c.depth_min && z <= c.depth_max) out[i0 + j] = z;
    }
  }
  if (c.speckle_probability <= 0) return;
  const auto threshold = static_cast<std::uint64_t>(c.speckle_probability * 18446744073709551615.0);
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    hashBlock(speckle_key, i0, m, hashes.data());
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
  // are 10-bit (channel c of a pixel takes bits 20c … 20c + 19 of its hash), the scale has 16
  // fractional bits, the offset of a + b is ((a + b − 1023) · scale + 2^15) >> 16 (round to
  // nearest: half an LSB before the arithmetic shift), clamped to ±255, beyond which every pixel
  // clamps the same.
  const auto scale = static_cast<std::int64_t>(std::lround(std * std::sqrt(6.0) / 1024.0 * 65536.0));
  const std::size_t n = rgb.size() / 3;
  std::uint8_t* px = rgb.data();
  // The pixels' hashes a block at a time (hashBlock).
  std::array<std::uint64_t, kBlock> hashes{};
#if defined(__SSE2__)
  // With SSE2 and a scale of 16 bits (std < 209), eight channels at a time: the offsets by the
  // arithmetic above in 16-bit lanes, then each channel plus its offset saturated to 0 … 255.
  const bool vector = scale <= 32767;
  std::array<std::int16_t, 3 * kBlock + 4> offsets{};  // a pixel's 8-byte store writes one lane past it
#else
  const bool vector = false;
#endif
  // Otherwise a table: the offset depends on a + b alone (0 … 2046).
  std::array<std::int16_t, 2047> offset{};
  if (!vector) {
    for (std::int64_t ab = 0; ab < 2047; ++ab)
      offset[static_cast<std::size_t>(ab)] =
          static_cast<std::int16_t>(std::clamp<std::int64_t>(((ab - 1023) * scale + 32768) >> 16, -255, 255));
  }
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - i0);
    hashBlock(key, i0, m, hashes.data());
#if defined(__SSE2__)
    if (vector) {
      addOffsets(hashes.data(), m, static_cast<std::int16_t>(scale), offsets.data(), px);
      px += 3 * m;
      continue;
    }
#endif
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
