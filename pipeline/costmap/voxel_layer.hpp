#pragma once

#include "common/yaml_params.hpp"
#include "pipeline/costmap/obstacle_layer.hpp"
#include "pipeline/costmap/voxel_grid.hpp"

namespace ob::costmap {

//! Parameters of nav2_costmap_2d::VoxelLayer: the obstacle layer's plus the voxel grid's.
struct VoxelLayerConfig {
  ObstacleLayerConfig obstacle;  // enabled, footprint_clearing_enabled, max_obstacle_height 2.0,
                                 // combination_method, observation_sources
  int z_voxels = 10;             // [voxels], 1..16
  double origin_z = 0.0;         // [m], global frame: bottom of the voxel grid
  double z_resolution = 0.2;     // [m/voxel]
  int unknown_threshold = 15;    // [voxels] a column with more unknown voxels clears to NO_INFORMATION
  int mark_threshold = 0;        // [voxels] a column with more marked voxels is LETHAL_OBSTACLE

  static VoxelLayerConfig fromParams(const ob::YamlParams& params);
  void validate() const;
};

//! The obstacle layer in 3-D — nav2_costmap_2d::VoxelLayer ("nav2_costmap_2d::VoxelLayer").
//! Marking sets voxels (points below origin_z count at origin_z; 3-D range from the sensor); a
//! cell is LETHAL_OBSTACLE once its column holds more than mark_threshold marked voxels.
//! Clearing traces 3-D rays from the sensor to 2 cells short of each point; each column a ray
//! crosses becomes FREE_SPACE when it keeps <= mark_threshold marked and <= unknown_threshold
//! (+ 16 − z_voxels) unknown voxels, NO_INFORMATION when more are unknown.
class VoxelLayer : public ObstacleLayer {
 public:
  explicit VoxelLayer(VoxelLayerConfig config = {});

  void reset() override;
  bool isClearable() const override { return true; }
  void matchSize() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;

  const VoxelGrid& voxelGrid() const { return voxel_grid_; }
  const VoxelLayerConfig& voxelConfig() const { return voxel_config_; }

  //! World point [m] to voxel, false when outside the grid (worldToMap3D).
  bool worldToMap3D(double wx, double wy, double wz, unsigned int& mx, unsigned int& my,
                    unsigned int& mz) const;
  //! The same in fractional voxel coordinates (worldToMap3DFloat).
  bool worldToMap3DFloat(double wx, double wy, double wz, double& mx, double& my, double& mz) const;
  //! Height of the grid [m], Nav2's (z_voxels − 1 + 0.5) · z_resolution.
  double getSizeInMetersZ() const { return (voxel_config_.z_voxels - 1 + 0.5) * voxel_config_.z_resolution; }

 protected:
  void onInitialize() override;
  void raytraceFreespace(const Observation& clearing_observation, double* min_x, double* min_y, double* max_x,
                         double* max_y) override;
  void updateLayerOrigin(double new_origin_x, double new_origin_y) override;

 private:
  VoxelLayerConfig voxel_config_;
  VoxelGrid voxel_grid_;
  unsigned int unknown_threshold_ = 0;  // the parameter + (16 − z_voxels)
};

}  // namespace ob::costmap
