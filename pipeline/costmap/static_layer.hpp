#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_layer.hpp"
#include "pipeline/costmap/occupancy_grid.hpp"

namespace ob::costmap {

//! Parameters of nav2_costmap_2d::StaticLayer. The last four are, as in Nav2 Humble, parameters
//! of the costmap node (next to `plugins:`), not of the layer.
struct StaticLayerConfig {
  bool enabled = true;
  std::string map_topic;                    // the layer's own map_topic; "" = the costmap's
  bool footprint_clearing_enabled = false;  // cells under the footprint become FREE_SPACE
  std::string costmap_map_topic = "map";    // the costmap's `map_topic`
  int lethal_cost_threshold = 100;          // occupancy [%] from which a cell is LETHAL_OBSTACLE
  int unknown_cost_value = 255;             // occupancy value read as unknown (-1 as uint8 = 255)
  bool trinary_costmap = true;              // occupancy below the threshold is FREE_SPACE, not scaled
  bool use_maximum = false;                 // combine with max instead of overwriting the master

  //! `layer`: the layer's section; `costmap`: the costmap's ros__parameters.
  static StaticLayerConfig fromParams(const ob::YamlParams& layer, const ob::YamlParams& costmap);
  void validate() const;
};

//! The static map as costs — nav2_costmap_2d::StaticLayer ("nav2_costmap_2d::StaticLayer").
//!
//! The map arrives like map_server's latched topic: the CostmapStack hands every OccupancyGrid
//! published on map_topic to onMap(); the first is applied at once, later ones at the next
//! update. Values: unknown_cost_value -> NO_INFORMATION (FREE_SPACE when not tracking unknown
//! space), >= lethal_cost_threshold -> LETHAL_OBSTACLE, others FREE_SPACE (trinary) or scaled to
//! value / lethal_cost_threshold · 254. A non-rolling costmap takes the map's size, resolution
//! and origin (size locked). In a rolling costmap each master cell takes the map cell under its
//! centre; without tf the map frame must be the costmap's global frame.
class StaticLayer : public CostmapLayer {
 public:
  explicit StaticLayer(StaticLayerConfig config = {});

  void reset() override;
  bool isClearable() const override { return false; }
  void matchSize() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;

  std::vector<std::string> subscribedTopics() const override { return {map_topic_}; }
  void onMap(const std::string& topic, const OccupancyGrid& map) override;

  //! The cost of an occupancy value (interpretValue).
  std::uint8_t interpretValue(std::uint8_t value) const;
  bool mapReceived() const { return map_received_; }
  const std::string& mapTopic() const { return map_topic_; }

 protected:
  void onInitialize() override;

 private:
  void processMap(const OccupancyGrid& new_map);

  StaticLayerConfig config_;
  std::string map_topic_;
  std::string map_frame_;
  bool track_unknown_space_ = false;
  unsigned char lethal_threshold_ = 100;
  bool map_received_ = false;
  bool map_received_in_update_bounds_ = false;
  bool has_updated_data_ = false;
  bool warned_frame_ = false;
  int updates_without_map_ = 0;
  std::optional<OccupancyGrid> map_buffer_;
  unsigned int x_ = 0, y_ = 0, width_ = 0, height_ = 0;  // [cells] the part of the map that changed
  Footprint transformed_footprint_;
};

}  // namespace ob::costmap
