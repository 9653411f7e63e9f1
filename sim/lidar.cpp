#include "sim/lidar.hpp"

#include <algorithm>
#include <cmath>

namespace ob::sim {
namespace {

constexpr int kSolidMask = kGroupSolid | kGroupGround;
constexpr std::size_t kAzimuthBinningMinBeams = 256;  // a sweep: the LMS111 (541 beams), a VLP-16
constexpr int kAzimuthBins = 720;                     // 0.5° each

//! Range of one beam: the nearer of the SOLID/ground hit and a vegetation return, plus noise.
//! Returns +inf when nothing lies within max_range.
double measure(const Ray& ray, const RayHit& hit, const VegetationModel& veg, const BeamModel& beam,
               const std::vector<std::size_t>& candidates, double noise, double bias, Rng& rng,
               BeamReturn& what, std::uint32_t& object_id) {
  const double solid = hit.hit ? hit.distance : ray.max_range;
  double r = solid;
  bool returned = hit.hit;
  what = hit.hit ? BeamReturn::kSolid : BeamReturn::kNone;
  object_id = hit.hit ? hit.object_id : 0;
  if (!candidates.empty()) {
    const auto v = veg.sampleReturn(ray, solid, beam, candidates, rng);
    if (v.distance < r) {
      r = v.distance;
      returned = true;
      what = BeamReturn::kVegetation;
      object_id = v.object_id;
    }
  }
  if (!returned) return std::numeric_limits<double>::infinity();
  std::normal_distribution<double> n(bias, noise > 0 ? noise : 1.0);
  return r + (noise > 0 ? n(rng) : bias);
}

}  // namespace

void castBeams(const std::vector<Eigen::Vector3d>& directions, const Eigen::Isometry3d& pose,
               double range_max, const BeamModel& beam, double noise, double bias,
               const CollisionWorld& world, const VegetationModel& vegetation, Rng& rng, BeamScratch& scratch,
               std::vector<double>& ranges) {
  castBeams(directions, pose, range_max, beam, noise, bias, world, vegetation, rng, scratch, ranges, nullptr,
            nullptr);
}

void castBeams(const std::vector<Eigen::Vector3d>& directions, const Eigen::Isometry3d& pose,
               double range_max, const BeamModel& beam, double noise, double bias,
               const CollisionWorld& world, const VegetationModel& vegetation, Rng& rng, BeamScratch& scratch,
               std::vector<double>& ranges, std::vector<BeamReturn>* returns,
               std::vector<std::uint32_t>* object_ids) {
  scratch.rays.resize(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
    scratch.rays[i] = Ray{pose.translation(), pose.linear() * directions[i], range_max};
  world.castRays(scratch.rays, kSolidMask, scratch.hits);
  const Vec2 origin{pose.translation().x(), pose.translation().y()};
  const auto candidates = vegetation.near(origin, range_max);
  ranges.resize(directions.size());
  if (returns != nullptr) returns->resize(directions.size());
  if (object_ids != nullptr) object_ids->resize(directions.size());
  // A sweep (the LMS111's 541 beams, a VLP-16's 28 800) splits the candidates by azimuth: the
  // same returns and draws, each beam testing only the volumes it can reach
  // (VegetationModel::candidatesByAzimuth). In the orchard this took the LMS111's interval
  // search from 6.3 % of a run to 3.5 % (binning included).
  const bool binned = directions.size() >= kAzimuthBinningMinBeams && candidates.size() > 1;
  if (binned) vegetation.candidatesByAzimuth(origin, candidates, kAzimuthBins, scratch.by_azimuth);
  const auto& by_azimuth = scratch.by_azimuth;
  BeamReturn what = BeamReturn::kNone;
  std::uint32_t object_id = 0;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Ray& ray = scratch.rays[i];
    const auto& mine =
        binned
            ? by_azimuth[static_cast<std::size_t>(VegetationModel::azimuthBin(ray.direction, kAzimuthBins))]
            : candidates;
    ranges[i] = measure(ray, scratch.hits[i], vegetation, beam, mine, noise, bias, rng, what, object_id);
    if (returns != nullptr) (*returns)[i] = what;
    if (object_ids != nullptr) (*object_ids)[i] = object_id;
  }
}

float lidarIntensity(BeamReturn what, double range) {
  double reflectivity = 0.0;
  switch (what) {
    case BeamReturn::kSolid:
      reflectivity = kSolidReflectivity;
      break;
    case BeamReturn::kVegetation:
      reflectivity = kVegetationReflectivity;
      break;
    case BeamReturn::kNone:
      return 0.0F;
  }
  return static_cast<float>(255.0 * reflectivity * std::exp(-kIntensityAttenuation * std::max(range, 0.0)));
}

Lidar2d::Lidar2d(const LidarConfig& config, const CollisionWorld& world, const VegetationModel& vegetation)
    : config_(config), world_(world), vegetation_(vegetation) {
  // A sector has a beam at both ends; a full circle has no last beam, which would repeat the first
  // direction (the next revolution's first sample). As Lidar3d below.
  const bool full_circle = config.fov >= 2 * M_PI - 1e-9;
  const int n = static_cast<int>(std::lround(config.fov / config.resolution)) + (full_circle ? 0 : 1);
  for (int i = 0; i < n; ++i) {
    const double a = -config.fov / 2 + i * config.resolution;
    directions_.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
}

msgs::LaserScan Lidar2d::scan(const Eigen::Isometry3d& pose, msgs::Time stamp, Rng& rng) const {
  msgs::LaserScan s;
  s.header.stamp = stamp;
  s.header.frame_id = msgs::frames::kLaser;
  s.angle_min = static_cast<float>(-config_.fov / 2);
  s.angle_increment = static_cast<float>(config_.resolution);
  s.angle_max = static_cast<float>(-config_.fov / 2 + (directions_.size() - 1) * config_.resolution);
  s.scan_time = static_cast<float>(1.0 / config_.timing.rate);
  // A rotating mirror sweeps 360° per period; the beams of the sector take their share of it.
  s.time_increment = static_cast<float>(config_.resolution / (2 * M_PI) / config_.timing.rate);
  s.range_min = static_cast<float>(config_.range_min);
  s.range_max = static_cast<float>(config_.range_max);

  castBeams(directions_, pose, config_.range_max, {config_.beam_exit_diameter, config_.beam_divergence},
            config_.range_noise, config_.range_bias, world_, vegetation_, rng, scratch_, measured_);
  s.ranges.resize(directions_.size());
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    const double r = measured_[i];
    if (!std::isfinite(r) || r > config_.range_max) {
      s.ranges[i] = std::numeric_limits<float>::infinity();
    } else if (r < config_.range_min) {
      s.ranges[i] = -std::numeric_limits<float>::infinity();
    } else {
      s.ranges[i] = static_cast<float>(r);
    }
  }
  return s;
}

Lidar3d::Lidar3d(const Lidar3dConfig& config, const CollisionWorld& world, const VegetationModel& vegetation)
    : config_(config), world_(world), vegetation_(vegetation) {
  const bool full_circle = config.hfov >= 2 * M_PI - 1e-9;
  columns_ = static_cast<int>(std::lround(config.hfov / config.resolution)) + (full_circle ? 0 : 1);
  for (int r = 0; r < config.rings; ++r) {
    const double el = config.rings == 1
                          ? config.vfov_min
                          : config.vfov_min + (config.vfov_max - config.vfov_min) * r / (config.rings - 1);
    for (int c = 0; c < columns_; ++c) {
      const double az = -config.hfov / 2 + c * config.resolution;
      directions_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
}

msgs::PointCloud Lidar3d::scan(const Eigen::Isometry3d& pose, msgs::Time stamp, Rng& rng,
                               std::vector<std::uint32_t>* object_ids) const {
  msgs::PointCloud cloud;
  cloud.header.stamp = stamp;
  cloud.header.frame_id = kLidar3dFrame;
  cloud.height = static_cast<std::uint32_t>(config_.rings);
  cloud.width = static_cast<std::uint32_t>(columns_);
  cloud.is_dense = false;
  castBeams(directions_, pose, config_.range_max, {config_.beam_exit_diameter, config_.beam_divergence},
            config_.range_noise, 0.0, world_, vegetation_, rng, scratch_, measured_, &returns_, object_ids);
  const std::size_t n = directions_.size();
  cloud.points.resize(n);
  cloud.intensity.resize(n);
  cloud.ring.resize(n);
  cloud.time.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The head sweeps the columns in order over one period: column c is measured c / columns of
  // the way through the sweep (every ring of a column fires together, as a VLP-16's firing
  // sequence does to within 2.3 us).
  const double column_time = 1.0 / (config_.timing.rate * columns_);  // [s]
  for (std::size_t i = 0; i < n; ++i) {
    const int c = static_cast<int>(i % static_cast<std::size_t>(columns_));
    cloud.ring[i] = static_cast<std::uint16_t>(i / static_cast<std::size_t>(columns_));
    cloud.time[i] = static_cast<float>(c * column_time);
    const double r = measured_[i];
    if (!std::isfinite(r) || r < config_.range_min || r > config_.range_max) {
      cloud.points[i] = {nan, nan, nan};
      cloud.intensity[i] = 0.0F;
      if (object_ids != nullptr) (*object_ids)[i] = 0;
      continue;
    }
    const Eigen::Vector3d p = directions_[i] * r;
    cloud.points[i] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
    cloud.intensity[i] = lidarIntensity(returns_[i], r);
  }
  return cloud;
}

}  // namespace ob::sim
