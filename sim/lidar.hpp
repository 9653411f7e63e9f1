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
};

//! Casts one batch of beams (unit `directions` in the sensor frame) from `pose` and returns each
//! beam's measured range [m] in `ranges`: the nearer of the SOLID/ground hit and the vegetation
//! model's return, plus Gaussian noise N(bias, noise); +inf when nothing returns within range_max.
void castBeams(const std::vector<Eigen::Vector3d>& directions, const Eigen::Isometry3d& pose,
               double range_max, const BeamModel& beam, double noise, double bias,
               const CollisionWorld& world, const VegetationModel& vegetation, Rng& rng, BeamScratch& scratch,
               std::vector<double>& ranges);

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
  //! the lowest; NaN where no return lies in [range_min, range_max].
  msgs::PointCloud scan(const Eigen::Isometry3d& sensor_in_world, msgs::Time stamp, Rng& rng) const;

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
};

}  // namespace ob::sim
