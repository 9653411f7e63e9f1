#include "pipeline/perception/depth_cloud.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "pipeline/perception/rigid_transform.hpp"

namespace ob::perception {
namespace {

// depth_image_proc/depth_traits.hpp: how each encoding marks and scales depth.
struct MillimetreTraits {
  using T = std::uint16_t;
  static bool valid(T d) { return d != 0; }
  static float toMeters(T d) { return static_cast<float>(d) * 0.001F; }
  static T fromMeters(float m) { return static_cast<T>(m * 1000.0F + 0.5F); }
};
struct MetreTraits {
  using T = float;
  static bool valid(T d) { return std::isfinite(d); }
  static float toMeters(T d) { return d; }
  static T fromMeters(float m) { return m; }
};

//! depth_image_proc's back-projection of pixel (u, v) with raw depth d, in its float arithmetic,
//! so clouds match it bit for bit.
template <class Traits>
struct Projection {
  using T = typename Traits::T;
  explicit Projection(const Pinhole& cam)
      : center_x(static_cast<float>(cam.cx)),
        center_y(static_cast<float>(cam.cy)),
        constant_x(static_cast<float>(static_cast<double>(Traits::toMeters(T(1))) / cam.fx)),
        constant_y(static_cast<float>(static_cast<double>(Traits::toMeters(T(1))) / cam.fy)) {}
  void operator()(std::uint32_t u, std::uint32_t v, T d, msgs::Point32& out) const {
    out.x = (static_cast<float>(u) - center_x) * d * constant_x;
    out.y = (static_cast<float>(v) - center_y) * d * constant_y;
    out.z = Traits::toMeters(d);
  }
  float center_x, center_y, constant_x, constant_y;
};

template <class Traits>
void convertDepth(const msgs::Image& depth, const Pinhole& cam, double invalid_depth,
                  msgs::PointCloud& cloud) {
  using T = typename Traits::T;
  const Projection<Traits> project(cam);
  const float bad_point = std::numeric_limits<float>::quiet_NaN();
  const bool use_invalid_depth = invalid_depth != 0.0;
  const T invalid_depth_cvt =
      use_invalid_depth ? Traits::fromMeters(static_cast<float>(invalid_depth)) : T(0);
  msgs::Point32* out = cloud.points.data();
  for (std::uint32_t v = 0; v < depth.height; ++v) {
    const T* row = depth.row<T>(v);
    for (std::uint32_t u = 0; u < depth.width; ++u, ++out) {
      T d = row[u];
      if (!Traits::valid(d)) {
        if (!use_invalid_depth) {
          out->x = out->y = out->z = bad_point;
          continue;
        }
        d = invalid_depth_cvt;
      }
      project(u, v, d, *out);
    }
  }
}

//! convertDepth() + cropRange() in one pass: the valid points in range, unorganised.
template <class Traits>
void convertDepthInRange(const msgs::Image& depth, const Pinhole& cam, double min_range, double max_range,
                         msgs::PointCloud& cloud) {
  using T = typename Traits::T;
  const Projection<Traits> project(cam);
  const double min2 = min_range * min_range;
  const double max2 = max_range > 0.0 ? max_range * max_range : std::numeric_limits<double>::infinity();
  std::size_t valid = 0;
  for (std::uint32_t v = 0; v < depth.height; ++v) {
    const T* row = depth.row<T>(v);
    for (std::uint32_t u = 0; u < depth.width; ++u) valid += Traits::valid(row[u]) ? 1 : 0;
  }
  cloud.points.reserve(valid);
  for (std::uint32_t v = 0; v < depth.height; ++v) {
    const T* row = depth.row<T>(v);
    for (std::uint32_t u = 0; u < depth.width; ++u) {
      const T d = row[u];
      if (!Traits::valid(d)) continue;
      msgs::Point32 p;
      project(u, v, d, p);
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
      const double r2 =
          static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y + static_cast<double>(p.z) * p.z;
      if (r2 >= min2 && r2 <= max2) cloud.points.push_back(p);
    }
  }
}

bool finite(const msgs::Point32& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

Pinhole pinholeFromCameraInfo(const msgs::CameraInfo& info, std::uint32_t width, std::uint32_t height) {
  Pinhole cam;
  const bool has_p = info.p[0] != 0.0 || info.p[5] != 0.0;
  cam.fx = has_p ? info.p[0] : info.k[0];
  cam.fy = has_p ? info.p[5] : info.k[4];
  cam.cx = has_p ? info.p[2] : info.k[2];
  cam.cy = has_p ? info.p[6] : info.k[5];
  if (!(cam.fx > 0.0) || !(cam.fy > 0.0)) {
    throw UserError("camera info" + (info.header.frame_id.empty() ? "" : " of " + info.header.frame_id) +
                    ": expected a calibrated pinhole camera (fx, fy > 0 in K or P), got fx " +
                    std::to_string(cam.fx) + ", fy " + std::to_string(cam.fy) +
                    " (is the camera info missing?)");
  }
  if (width != 0 && (info.width != width || info.height != height)) {
    throw UserError("camera info" + (info.header.frame_id.empty() ? "" : " of " + info.header.frame_id) +
                    ": expected a " + std::to_string(width) + "x" + std::to_string(height) + " camera, got " +
                    std::to_string(info.width) + "x" + std::to_string(info.height));
  }
  return cam;
}

msgs::PointCloud depthToPointCloud(const msgs::Image& depth, const msgs::CameraInfo& info,
                                   double invalid_depth) {
  const Pinhole cam = pinholeFromCameraInfo(info, depth.width, depth.height);
  msgs::PointCloud cloud;
  cloud.header = depth.header;
  cloud.height = depth.height;
  cloud.width = depth.width;
  cloud.is_dense = false;
  cloud.points.resize(static_cast<std::size_t>(depth.width) * depth.height);
  if (depth.encoding == msgs::encodings::k16UC1 || depth.encoding == msgs::encodings::kMono16) {
    convertDepth<MillimetreTraits>(depth, cam, invalid_depth, cloud);
  } else if (depth.encoding == msgs::encodings::k32FC1) {
    convertDepth<MetreTraits>(depth, cam, invalid_depth, cloud);
  } else {
    throw UserError("depth image: expected encoding 16UC1, mono16 or 32FC1, got '" + depth.encoding + "'");
  }
  return cloud;
}

msgs::PointCloud depthToCloudInRange(const msgs::Image& depth, const msgs::CameraInfo& info, double min_range,
                                     double max_range) {
  const Pinhole cam = pinholeFromCameraInfo(info, depth.width, depth.height);
  msgs::PointCloud cloud;
  cloud.header = depth.header;
  if (depth.encoding == msgs::encodings::k16UC1 || depth.encoding == msgs::encodings::kMono16) {
    convertDepthInRange<MillimetreTraits>(depth, cam, min_range, max_range, cloud);
  } else if (depth.encoding == msgs::encodings::k32FC1) {
    convertDepthInRange<MetreTraits>(depth, cam, min_range, max_range, cloud);
  } else {
    throw UserError("depth image: expected encoding 16UC1, mono16 or 32FC1, got '" + depth.encoding + "'");
  }
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

msgs::PointCloud cropRange(const msgs::PointCloud& cloud, double min_range, double max_range) {
  msgs::PointCloud out;
  out.header = cloud.header;
  out.points.reserve(cloud.points.size());
  const double min2 = min_range * min_range;
  const double max2 = max_range > 0.0 ? max_range * max_range : std::numeric_limits<double>::infinity();
  for (const auto& p : cloud.points) {
    if (!finite(p)) continue;
    const double r2 =
        static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y + static_cast<double>(p.z) * p.z;
    if (r2 >= min2 && r2 <= max2) out.points.push_back(p);
  }
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  out.is_dense = true;
  return out;
}

msgs::PointCloud voxelDownsample(const msgs::PointCloud& cloud, double leaf) {
  if (leaf <= 0.0) return cropRange(cloud, 0.0, 0.0);
  struct Sum {
    double x = 0, y = 0, z = 0;
    std::uint32_t n = 0;
  };
  // Voxels in the order their first point came (that order is the output's), found through an
  // open-addressing table of (key, position in sums): a frame's 20 000 points cost no
  // allocation per voxel, as an std::unordered_map's nodes did. Per thread, reused.
  struct Slot {
    std::uint64_t key;
    std::uint32_t at;
  };
  constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // keys use 63 bits
  thread_local std::vector<Sum> sums;
  thread_local std::vector<Slot> table;
  sums.clear();
  std::size_t bits = 10;
  while ((std::size_t{1} << bits) < cloud.points.size() / 2 && bits < 30) ++bits;
  table.assign(std::size_t{1} << bits, Slot{kEmpty, 0});
  std::size_t mask = table.size() - 1;
  const auto slotOf = [&](std::uint64_t key) {
    std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> (64 - bits));
    while (table[i].key != kEmpty && table[i].key != key) i = (i + 1) & mask;
    return i;
  };
  const double inv = 1.0 / leaf;
  for (const auto& p : cloud.points) {
    if (!finite(p)) continue;
    // 21 bits per axis around 0 covers +-1e6 voxels: +-50 km at 5 cm, far beyond any sensor.
    const auto ix = static_cast<std::int64_t>(std::floor(p.x * inv)) + (1 << 20);
    const auto iy = static_cast<std::int64_t>(std::floor(p.y * inv)) + (1 << 20);
    const auto iz = static_cast<std::int64_t>(std::floor(p.z * inv)) + (1 << 20);
    const std::uint64_t key = (static_cast<std::uint64_t>(ix) & 0x1FFFFF) |
                              ((static_cast<std::uint64_t>(iy) & 0x1FFFFF) << 21) |
                              ((static_cast<std::uint64_t>(iz) & 0x1FFFFF) << 42);
    std::size_t i = slotOf(key);
    if (table[i].key == kEmpty) {
      if (2 * (sums.size() + 1) > table.size()) {  // at most half full: short probes
        ++bits;
        std::vector<Slot> old(table.size() * 2, Slot{kEmpty, 0});
        old.swap(table);
        mask = table.size() - 1;
        for (const Slot& s : old)
          if (s.key != kEmpty) table[slotOf(s.key)] = s;
        i = slotOf(key);
      }
      table[i] = {key, static_cast<std::uint32_t>(sums.size())};
      sums.emplace_back();
    }
    Sum& s = sums[table[i].at];
    s.x += p.x;
    s.y += p.y;
    s.z += p.z;
    ++s.n;
  }
  msgs::PointCloud out;
  out.header = cloud.header;
  out.points.reserve(sums.size());
  for (const auto& s : sums) {
    out.points.push_back(
        {static_cast<float>(s.x / s.n), static_cast<float>(s.y / s.n), static_cast<float>(s.z / s.n)});
  }
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  out.is_dense = true;
  return out;
}

msgs::PointCloud transformCloud(msgs::PointCloud cloud, const msgs::Pose& cloud_frame_in_target,
                                const std::string& target_frame) {
  msgs::PointCloud out = std::move(cloud);
  out.header.frame_id = target_frame;
  // Rotation matrix once, rather than a quaternion product per point.
  const msgs::Quaternion& q = cloud_frame_in_target.orientation;
  const msgs::Vector3 ex = rotate(q, {1, 0, 0});
  const msgs::Vector3 ey = rotate(q, {0, 1, 0});
  const msgs::Vector3 ez = rotate(q, {0, 0, 1});
  const msgs::Point& t = cloud_frame_in_target.position;
  for (auto& p : out.points) {
    const double x = p.x, y = p.y, z = p.z;  // NaN propagates
    p.x = static_cast<float>(ex.x * x + ey.x * y + ez.x * z + t.x);
    p.y = static_cast<float>(ex.y * x + ey.y * y + ez.y * z + t.y);
    p.z = static_cast<float>(ex.z * x + ey.z * y + ez.z * z + t.z);
  }
  return out;
}

}  // namespace ob::perception
