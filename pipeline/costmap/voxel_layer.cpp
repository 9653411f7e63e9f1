#include "pipeline/costmap/voxel_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "pipeline/costmap/grid_shift.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

VoxelLayerConfig VoxelLayerConfig::fromParams(const ob::YamlParams& p) {
  VoxelLayerConfig c;
  c.obstacle = ObstacleLayerConfig::read(p);
  c.z_voxels = p.getInRange("z_voxels", c.z_voxels, 1, static_cast<int>(VoxelGrid::kMaxSizeZ));
  c.origin_z = p.get("origin_z", c.origin_z);
  c.z_resolution = getPositive(p, "z_resolution", c.z_resolution);
  c.unknown_threshold = p.getInRange("unknown_threshold", c.unknown_threshold, 0, 16);
  c.mark_threshold = p.getInRange("mark_threshold", c.mark_threshold, 0, 16);
  checkCostmapKeys(p, {"publish_voxel_map"});
  return c;
}

void VoxelLayerConfig::validate() const {
  obstacle.validate();
  auto fail = [](const std::string& field, const std::string& expected, double got) {
    throw ob::UserError("VoxelLayerConfig." + field + ": expected " + expected + ", got " +
                        std::to_string(got));
  };
  if (z_voxels < 1 || z_voxels > static_cast<int>(VoxelGrid::kMaxSizeZ)) fail("z_voxels", "1..16", z_voxels);
  if (!(z_resolution > 0.0)) fail("z_resolution", "> 0", z_resolution);
  if (unknown_threshold < 0 || unknown_threshold > 16) fail("unknown_threshold", "0..16", unknown_threshold);
  if (mark_threshold < 0 || mark_threshold > 16) fail("mark_threshold", "0..16", mark_threshold);
}

VoxelLayer::VoxelLayer(VoxelLayerConfig config)
    : ObstacleLayer(config.obstacle), voxel_config_(std::move(config)) {
  voxel_config_.validate();
}

void VoxelLayer::onInitialize() {
  ObstacleLayer::onInitialize();
  unknown_threshold_ = static_cast<unsigned>(voxel_config_.unknown_threshold) +
                       (VoxelGrid::kMaxSizeZ - voxel_config_.z_voxels);
  matchSize();
}

void VoxelLayer::matchSize() {
  ObstacleLayer::matchSize();
  voxel_grid_.resize(getSizeInCellsX(), getSizeInCellsY(), static_cast<unsigned>(voxel_config_.z_voxels));
}

void VoxelLayer::reset() {
  ObstacleLayer::reset();
  voxel_grid_.reset();
}

bool VoxelLayer::worldToMap3DFloat(double wx, double wy, double wz, double& mx, double& my,
                                   double& mz) const {
  if (!(wx >= getOriginX() && wy >= getOriginY() && wz >= voxel_config_.origin_z)) return false;
  mx = (wx - getOriginX()) / getResolution();
  my = (wy - getOriginY()) / getResolution();
  mz = (wz - voxel_config_.origin_z) / voxel_config_.z_resolution;
  return mx < getSizeInCellsX() && my < getSizeInCellsY() && mz < voxel_config_.z_voxels;
}

bool VoxelLayer::worldToMap3D(double wx, double wy, double wz, unsigned int& mx, unsigned int& my,
                              unsigned int& mz) const {
  double fx = 0, fy = 0, fz = 0;
  if (!worldToMap3DFloat(wx, wy, wz, fx, fy, fz)) return false;
  mx = static_cast<unsigned int>(fx);
  my = static_cast<unsigned int>(fy);
  mz = static_cast<unsigned int>(fz);
  return true;
}

void VoxelLayer::updateLayerOrigin(double new_origin_x, double new_origin_y) {
  // The voxel columns move exactly as the cost cells do; new columns are unknown.
  const GridShift shift =
      computeGridShift(getOriginX(), getOriginY(), getResolution(), new_origin_x, new_origin_y);
  shiftCells(voxel_grid_.columns(), getSizeInCellsX(), getSizeInCellsY(), shift, VoxelGrid::kUnknownColumn);
  updateOrigin(new_origin_x, new_origin_y);
}

void VoxelLayer::updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                              double* max_x, double* max_y) {
  std::vector<Observation> observations;
  if (!prepareUpdate(robot_x, robot_y, min_x, min_y, max_x, max_y, observations)) return;

  const double origin_z = voxel_config_.origin_z;
  const double max_height = voxel_config_.obstacle.max_obstacle_height;
  const auto mark_threshold = static_cast<unsigned>(voxel_config_.mark_threshold);
  for (const auto& obs : observations) {
    const double sq_max_range = obs.obstacle_max_range * obs.obstacle_max_range;
    const double sq_min_range = obs.obstacle_min_range * obs.obstacle_min_range;
    for (const auto& p : *obs.cloud) {
      if (p.z > max_height) continue;
      const double ddx = p.x - obs.origin.x, ddy = p.y - obs.origin.y, ddz = p.z - obs.origin.z;
      const double sq_dist = ddx * ddx + ddy * ddy + ddz * ddz;
      if (sq_dist >= sq_max_range || sq_dist < sq_min_range) continue;
      unsigned int mx = 0, my = 0, mz = 0;
      // Points below the grid mark its bottom voxel.
      if (!worldToMap3D(p.x, p.y, std::max(static_cast<double>(p.z), origin_z), mx, my, mz)) continue;
      if (voxel_grid_.markVoxelInMap(mx, my, mz, mark_threshold)) {
        setCost(mx, my, LETHAL_OBSTACLE);
        touch(p.x, p.y, min_x, min_y, max_x, max_y);
      }
    }
  }
  updateFootprint(robot_x, robot_y, robot_yaw, min_x, min_y, max_x, max_y);
}

void VoxelLayer::raytraceFreespace(const Observation& clearing_observation, double* min_x, double* min_y,
                                   double* max_x, double* max_y) {
  if (clearing_observation.cloud->empty()) return;
  const double ox = clearing_observation.origin.x;
  const double oy = clearing_observation.origin.y;
  const double oz = clearing_observation.origin.z;
  double sensor_x = 0, sensor_y = 0, sensor_z = 0;
  if (!worldToMap3DFloat(ox, oy, oz, sensor_x, sensor_y, sensor_z)) {
    spdlog::warn(
        "{}sensor origin at ({:.2f}, {:.2f}, {:.2f}) is out of the voxel grid's bounds; the costmap cannot "
        "raytrace for it",
        logPrefix(), ox, oy, oz);
    return;
  }
  const double origin_x = getOriginX(), origin_y = getOriginY(), origin_z = voxel_config_.origin_z;
  const double map_end_x = origin_x + getSizeInMetersX();
  const double map_end_y = origin_y + getSizeInMetersY();
  const double map_end_z = origin_z + getSizeInMetersZ();
  const double resolution = getResolution();
  const unsigned int cell_raytrace_max_range = cellDistance(clearing_observation.raytrace_max_range);
  const unsigned int cell_raytrace_min_range = cellDistance(clearing_observation.raytrace_min_range);

  for (const auto& p : *clearing_observation.cloud) {
    double wpx = p.x, wpy = p.y, wpz = p.z;
    // Stop two cells short of the hit, so that the voxel that was hit is not cleared.
    const double distance =
        std::sqrt((wpx - ox) * (wpx - ox) + (wpy - oy) * (wpy - oy) + (wpz - oz) * (wpz - oz));
    const double scaling = std::max(std::min(1.0, (distance - 2 * resolution) / distance), 0.0);
    wpx = scaling * (wpx - ox) + ox;
    wpy = scaling * (wpy - oy) + oy;
    wpz = scaling * (wpz - oz) + oz;

    const double a = wpx - ox, b = wpy - oy, c = wpz - oz;
    double t = 1.0;
    if (wpz > map_end_z) {
      t = std::max(0.0, std::min(t, (map_end_z - 0.01 - oz) / c));  // up to the top of the grid
    } else if (wpz < origin_z) {
      t = std::min(t, (origin_z - oz) / c);  // down to the floor
    }
    if (wpx < origin_x) t = std::min(t, (origin_x - ox) / a);
    if (wpy < origin_y) t = std::min(t, (origin_y - oy) / b);
    if (wpx > map_end_x) t = std::min(t, (map_end_x - ox) / a);
    if (wpy > map_end_y) t = std::min(t, (map_end_y - oy) / b);
    wpx = ox + a * t;
    wpy = oy + b * t;
    wpz = oz + c * t;

    double point_x = 0, point_y = 0, point_z = 0;
    if (!worldToMap3DFloat(wpx, wpy, wpz, point_x, point_y, point_z)) continue;
    voxel_grid_.clearVoxelLineInMap(sensor_x, sensor_y, sensor_z, point_x, point_y, point_z, getCharMap(),
                                    unknown_threshold_, static_cast<unsigned>(voxel_config_.mark_threshold),
                                    FREE_SPACE, NO_INFORMATION, cell_raytrace_max_range,
                                    cell_raytrace_min_range);
    updateRaytraceBounds(ox, oy, wpx, wpy, clearing_observation.raytrace_max_range,
                         clearing_observation.raytrace_min_range, min_x, min_y, max_x, max_y);
  }
}

}  // namespace ob::costmap
