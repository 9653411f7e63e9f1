#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_layer.hpp"
#include "pipeline/costmap/observation_buffer.hpp"

namespace ob::costmap {

//! What the TraversabilityLayer does with a cell a traversable point fell in.
enum class ClearingPolicy {
  Clear,             // the paper's: set it to FREE_SPACE and keep it so
  Reduce,            // set it to reduced_cost (never raise a lower cost) and keep it so
  RespectObstacles,  // clear, except while the cell holds obstacle evidence (revokes a clear)
  Decay,             // clear, but the cell returns to the underlying cost expiry_time after the
                     // stamp of the last message that saw it traversable
};

//! Every policy, in declaration order.
inline constexpr ClearingPolicy kClearingPolicies[] = {
    ClearingPolicy::Clear, ClearingPolicy::Reduce, ClearingPolicy::RespectObstacles, ClearingPolicy::Decay};
//! "clear", "reduce", "respect_obstacles", "decay": the parameter's values.
const char* toString(ClearingPolicy policy);

//! Parameters of orchard_bench::TraversabilityLayer (`<layer>.*`).
struct TraversabilityLayerConfig {
  bool enabled = true;
  //! Traversable clouds (the segmenter's traversable points). Per source: topic, data_type
  //! (PointCloud2 by default), min/max_obstacle_height (the height band of points that count,
  //! default [-0.5, 2.0] m), obstacle_min/max_range (3-D distance from the sensor, default
  //! [0, 5] m), observation_persistence, expected_update_rate, inf_is_valid.
  std::vector<ObservationSourceConfig> observation_sources;
  //! Obstacle evidence for respect_obstacles: obstacle-class clouds (PointCloud2: every point in
  //! the height band counts) and LiDAR scans (LaserScan: returns above max_clear_height count).
  std::vector<ObservationSourceConfig> obstacle_sources;
  ClearingPolicy clearing_policy = ClearingPolicy::Clear;
  int reduced_cost = 100;         // [cost 0..252] what `reduce` sets
  double max_clear_height = 0.6;  // [m], global frame: a LiDAR return above it is obstacle evidence
  double expiry_time = 5.0;       // [s] how long `decay` keeps a cell cleared after it was seen
  int min_points_per_cell = 1;    // traversable points a cell needs in one update (noise guard)
  //! [m] also clear the cells whose centre lies within this distance of a cell seen traversable
  //! (never a cell with obstacle evidence). 0 is the paper's layer: only the cells points fall in.
  //! Stereo depth puts a point up to σz = z²·σd/(f·B) (≈ 3 cm at 3 m for an OAK-D) off the blade
  //! it sees, and a blade the LiDAR hits may be hidden from the camera behind the one in front, so
  //! a cell-exact clear leaves LiDAR marks scattered through the grass; one or two cells of radius
  //! close them. The price is clearing up to that far into whatever stands next to the grass;
  //! with respect_obstacles, obstacle evidence protects the same radius around itself.
  double clear_radius = 0.0;

  //! Reads the layer's section; wrong types and out-of-range values are UserErrors naming file,
  //! line and key.
  static TraversabilityLayerConfig fromParams(const ob::YamlParams& params);
  void validate() const;
  //! The defaults of a traversable source (observation_sources).
  static ObservationSourceConfig defaultTraversableSource();
  //! The defaults of an obstacle-evidence source (obstacle_sources).
  static ObservationSourceConfig defaultObstacleSource();
};

//! The paper's layer: clears the master cells a camera segmenter calls traversable —
//! orchard_bench::TraversabilityLayer. Place it after the voxel/obstacle layer and before the
//! inflation layer.
//!
//! Each update it bins the points of its traversable observations (Nav2 observation buffers:
//! height band on arrival, latest message or observation_persistence) into master cells; a cell
//! with at least min_points_per_cell points within range is "seen traversable". The layer keeps,
//! in its own grid (rolling with the window), the cells it has cleared and the cost it gives
//! them; a cleared cell stays cleared (as marks stay in any CostmapLayer's grid) until the policy
//! revokes it, the window rolls past it, reset() or the clear-except-region service. updateCosts
//! then overwrites the master in place: master = min(master, layer cost) for every cleared cell
//! in the window — including cells a lower layer marked LETHAL_OBSTACLE in this very update.
//!
//! lastModifiedCells() lists the master cells whose cost this layer lowered in the last update:
//! what a "false clears" metric compares with the ground truth.
class TraversabilityLayer : public CostmapLayer {
 public:
  explicit TraversabilityLayer(TraversabilityLayerConfig config = {});

  void reset() override;
  bool isClearable() const override { return true; }
  void matchSize() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;
  //! Switching the layer on or off rebuilds the whole window at the next update, so the cells it
  //! cleared get their underlying cost back (or lose it again) everywhere, not only where other
  //! layers happen to change.
  void setEnabled(bool enabled) override;

  std::vector<std::string> subscribedTopics() const override;
  std::vector<ObservationSourceConfig> observationSources() const override;
  void onLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                   const msgs::TransformStamped& laser_in_global) override;
  void onPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                    const msgs::Point& sensor_origin) override;

  //! Master-grid indices whose cost this layer lowered in the last updateCosts (to FREE_SPACE or
  //! reduced_cost). Valid until the next update: a rolling window re-indexes the grid.
  const std::vector<unsigned int>& lastModifiedCells() const { return last_modified_; }
  //! Centres [m, global frame] of the same cells.
  std::vector<WorldPoint> lastModifiedCellCenters() const;
  //! Cells currently held cleared (inside or outside the last update window).
  std::size_t clearedCellCount() const;
  //! True when cell (mx, my) of the master geometry is held cleared.
  bool isCleared(unsigned int mx, unsigned int my) const { return getCost(mx, my) != NO_INFORMATION; }

  const TraversabilityLayerConfig& config() const { return config_; }

 protected:
  void onInitialize() override;

 private:
  struct SeenCell {
    unsigned int index;     // own (= master) cell
    std::int64_t stamp_ns;  // newest stamp of the observations that hit it
  };
  //! Bins the points of `observations` (within their range; LiDAR evidence: above
  //! max_clear_height only) into cells; returns the cells with at least `min_points`.
  std::vector<SeenCell> cellsWithPoints(const std::vector<Observation>& observations, unsigned int min_points,
                                        bool lidar_evidence);
  void revoke(unsigned int index, double* min_x, double* min_y, double* max_x, double* max_y);
  void touchCell(unsigned int index, double* min_x, double* min_y, double* max_x, double* max_y) const;

  TraversabilityLayerConfig config_;
  std::uint8_t clear_cost_ = FREE_SPACE;  // what a cleared cell gets: FREE_SPACE or reduced_cost
  std::vector<std::unique_ptr<ObservationBuffer>> traversable_buffers_;
  std::vector<std::unique_ptr<ObservationBuffer>> obstacle_buffers_;
  std::vector<std::int64_t> last_seen_ns_;     // per own cell: stamp it was last seen traversable [ns]
  std::vector<std::int64_t> newest_stamp_ns_;  // scratch: newest stamp per cell in this update
  std::vector<std::uint16_t> point_counts_;    // scratch: points per cell in this update
  std::vector<std::uint8_t> evidence_;         // scratch: obstacle evidence per cell in this update
  std::vector<unsigned int> last_modified_;
  std::vector<std::pair<int, int>> clear_offsets_;  // (di, dj) of the cells within clear_radius
  bool rolling_window_ = false;
};

}  // namespace ob::costmap
