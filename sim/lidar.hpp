#pragma once
// LiDARs: a planar scanner (SICK LMS111 defaults) producing msgs::LaserScan and an optional
// multi-ring spinning one producing an organised msgs::PointCloud. SOLID and ground ranges are
// exact Bullet ray casts (batched); vegetation returns come from VegetationModel; then Gaussian
// range noise. Every beam of one scan is cast from the pose at the scan's stamp (no motion
// distortion within a scan).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/point_cloud.hpp"
#include "sim/collision_world.hpp"
#include "sim/sensor_config.hpp"
#include "sim/vegetation_model.hpp"

namespace ob::sim {

//! Frame of the 3-D LiDAR's clouds.
inline constexpr const char* kLidar3dFrame = "lidar3d";

//! Reusable buffers of one sensor's batch of beams.
struct BeamScratch {
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  std::vector<std::vector<std::size_t>> by_azimuth;  // VegetationModel::candidatesByAzimuth's bins
};

//! What a beam's return came from.
enum class BeamReturn : std::uint8_t {
  kNone,        // nothing within range
  kSolid,       // a SOLID object or the ground (exact ray cast)
  kVegetation,  // the stochastic vegetation model (grass, weeds, foliage)
};

//! The 3-D LiDAR's intensity model [0..255] (the VLP-16's calibrated reflectivity scale):
//! 255 · ρ · exp(−kIntensityAttenuation · range), ρ by what returned — solid surfaces (bark,
//! rock, posts, soil) reflect more of the 905 nm beam than the thin blades and leaves a beam only
//! partly hits. The range fall-off is CARLA's ray-cast lidar's (perception.md). 0 for no return.
inline constexpr double kSolidReflectivity = 0.5;       // [-]
inline constexpr double kVegetationReflectivity = 0.2;  // [-]
inline constexpr double kIntensityAttenuation = 0.004;  // [1/m]
float lidarIntensity(BeamReturn what, double range);

//! Casts one batch of beams (unit `directions` in the sensor frame) from `pose` and returns each
//! beam's measured range [m] in `ranges`: the nearer of the SOLID/ground hit and the vegetation
//! model's return, plus Gaussian noise N(bias, noise); +inf when nothing returns within range_max.
void castBeams(const std::vector<Eigen::Vector3d>& directions, const Eigen::Isometry3d& pose,
               double range_max, const BeamModel& beam, double noise, double bias,
               const CollisionWorld& world, const VegetationModel& vegetation, Rng& rng, BeamScratch& scratch,
               std::vector<double>& ranges);
//! The same, and what each beam's return came from in `returns` and the Scene object id it came
//! from in `object_ids` (0: none), each resized, when not null; the random draws and ranges are
//! those of the call above.
void castBeams(const std::vector<Eigen::Vector3d>& directions, const Eigen::Isometry3d& pose,
               double range_max, const BeamModel& beam, double noise, double bias,
               const CollisionWorld& world, const VegetationModel& vegetation, Rng& rng, BeamScratch& scratch,
               std::vector<double>& ranges, std::vector<BeamReturn>* returns,
               std::vector<std::uint32_t>* object_ids = nullptr);

class Lidar2d {
 public:
  Lidar2d(const LidarConfig& config, const CollisionWorld& world, const VegetationModel& vegetation);

  //! One scan from the sensor pose `sensor_in_world` (x forward, z up). Beam i points at
  //! angle_min + i·angle_increment about the sensor's z axis, angle_min = −fov/2. Ranges:
  //! +inf where nothing returns within range_max, −inf below range_min (REP 117).
  msgs::LaserScan scan(const Eigen::Isometry3d& sensor_in_world, msgs::Time stamp, Rng& rng) const;

  std::size_t beamCount() const { return directions_.size(); }
  const LidarConfig& config() const { return config_; }

 private:
  LidarConfig config_;
  const CollisionWorld& world_;
  const VegetationModel& vegetation_;
  std::vector<Eigen::Vector3d> directions_;  // unit vectors, sensor frame
  mutable BeamScratch scratch_;
  mutable std::vector<double> measured_;
};

class Lidar3d {
 public:
  Lidar3d(const Lidar3dConfig& config, const CollisionWorld& world, const VegetationModel& vegetation);

  //! One revolution: an organised cloud of rings × columns points in the sensor frame, ring 0
  //! the lowest; NaN where no return lies in [range_min, range_max]. Every point carries the
  //! VLP-16 driver's fields: ring, time (column / (columns · rate) [s] after the stamp, the
  //! sweep's start; the points are still cast from the pose at the stamp) and intensity
  //! (lidarIntensity(), 0 where NaN). `object_ids` (when not null): per point the Scene object id
  //! the return came from, 0 where NaN — ground truth for tools (render --pcd's label), not a
  //! field the driver has; the ranges and draws are the same either way.
  msgs::PointCloud scan(const Eigen::Isometry3d& sensor_in_world, msgs::Time stamp, Rng& rng,
                        std::vector<std::uint32_t>* object_ids = nullptr) const;

  int columns() const { return columns_; }
  const Lidar3dConfig& config() const { return config_; }

 private:
  Lidar3dConfig config_;
  const CollisionWorld& world_;
  const VegetationModel& vegetation_;
  int columns_ = 0;
  std::vector<Eigen::Vector3d> directions_;  // ring-major
  mutable BeamScratch scratch_;
  mutable std::vector<double> measured_;
  mutable std::vector<BeamReturn> returns_;
};

}  // namespace ob::sim
