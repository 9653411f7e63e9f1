#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_layer.hpp"
#include "pipeline/costmap/observation_buffer.hpp"

namespace ob::costmap {

//! Parameters of nav2_costmap_2d::ObstacleLayer (`<layer>.*`), with Nav2's defaults.
struct ObstacleLayerConfig {
  bool enabled = true;
  bool footprint_clearing_enabled = true;  // cells under the robot's footprint become FREE_SPACE
  double min_obstacle_height = 0.0;        // [m], global frame: lower points do not mark
  double max_obstacle_height = 2.0;        // [m], global frame: higher points do not mark
  CombinationMethod combination_method = CombinationMethod::Max;
  std::vector<ObservationSourceConfig> observation_sources;

  //! Reads the layer's section (enabled, footprint_clearing_enabled, min/max_obstacle_height,
  //! combination_method 0..2, observation_sources and each source's section) and warns about
  //! keys it does not know.
  static ObstacleLayerConfig fromParams(const ob::YamlParams& params);
  //! The same without the warning, for layers that read more keys (the voxel layer).
  static ObstacleLayerConfig read(const ob::YamlParams& params);
  //! Throws UserError naming the field when a value is out of range.
  void validate() const;
};

//! Reads `combination_method` (0 Overwrite, 1 Max, 2 MaxWithoutUnknownOverwrite).
CombinationMethod readCombinationMethod(const ob::YamlParams& params, CombinationMethod fallback);

//! Marks obstacles seen by laser scans and point clouds and clears the free space along the rays
//! to them — nav2_costmap_2d::ObstacleLayer ("nav2_costmap_2d::ObstacleLayer").
//!
//! updateBounds: first every clearing observation traces a Bresenham ray from the sensor to each
//! point (clipped to the map) and sets the cells to FREE_SPACE, from raytrace_min_range up to
//! raytrace_max_range; then every marking point inside [min_obstacle_height,
//! max_obstacle_height] and [obstacle_min_range, obstacle_max_range] (cell distance from the
//! sensor) becomes LETHAL_OBSTACLE. updateCosts: the footprint is set FREE_SPACE (when
//! footprint_clearing_enabled), then the grid is combined into the master with
//! combination_method.
class ObstacleLayer : public CostmapLayer {
 public:
  explicit ObstacleLayer(ObstacleLayerConfig config = {});

  void reset() override;
  bool isClearable() const override { return true; }
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;

  std::vector<std::string> subscribedTopics() const override;
  std::vector<ObservationSourceConfig> observationSources() const override;
  //! Projects the scan for every LaserScan source on `topic` (with that source's inf_is_valid)
  //! and buffers it, seen from the laser frame's origin.
  void onLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                   const msgs::TransformStamped& laser_in_global) override;
  //! Buffers the cloud for every PointCloud2 source on `topic`.
  void onPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                    const msgs::Point& sensor_origin) override;

  //! Observations used on every update until cleared (Nav2's addStaticObservation).
  void addStaticObservation(const Observation& obs, bool marking, bool clearing);
  void clearStaticObservations(bool marking, bool clearing);

  const ObstacleLayerConfig& config() const { return config_; }

 protected:
  void onInitialize() override;

  //! The start of updateBounds both obstacle layers share: follow the rolling window; when enabled,
  //! add pending extra bounds, gather the observations (setting current_) and raytrace the clearing
  //! ones. False when the layer is disabled.
  bool prepareUpdate(double robot_x, double robot_y, double* min_x, double* min_y, double* max_x,
                     double* max_y, std::vector<Observation>& marking_observations);
  bool getMarkingObservations(std::vector<Observation>& marking_observations);
  bool getClearingObservations(std::vector<Observation>& clearing_observations);
  //! Clears the cells along the rays of one observation and grows the bounds over them.
  virtual void raytraceFreespace(const Observation& clearing_observation, double* min_x, double* min_y,
                                 double* max_x, double* max_y);
  //! Grows the bounds to the end of a ray from (ox, oy) towards (wx, wy), capped at max_range.
  void updateRaytraceBounds(double ox, double oy, double wx, double wy, double max_range, double min_range,
                            double* min_x, double* min_y, double* max_x, double* max_y);
  //! Places the footprint at the robot pose and grows the bounds over it.
  void updateFootprint(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                       double* max_x, double* max_y);
  //! Follows the rolling window (the voxel layer also moves its voxel columns).
  virtual void updateLayerOrigin(double new_origin_x, double new_origin_y);
  void resetBuffersLastUpdated();

  ObstacleLayerConfig config_;
  std::vector<std::unique_ptr<ObservationBuffer>> observation_buffers_;
  std::vector<ObservationBuffer*> marking_buffers_;
  std::vector<ObservationBuffer*> clearing_buffers_;
  std::vector<Observation> static_marking_observations_;
  std::vector<Observation> static_clearing_observations_;
  Footprint transformed_footprint_;  // [m], global frame, at the last updateBounds
  bool rolling_window_ = false;
  bool was_reset_ = false;
};

}  // namespace ob::costmap
