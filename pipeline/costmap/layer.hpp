#pragma once

#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/lazy.hpp"
#include "msgs/point_cloud.hpp"
#include "msgs/time.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/footprint.hpp"
#include "pipeline/costmap/observation_buffer.hpp"
#include "pipeline/costmap/occupancy_grid.hpp"

namespace ob::costmap {

class LayeredCostmap;

//! One plugin of a layered costmap — nav2_costmap_2d::Layer without ROS.
//!
//! The LayeredCostmap calls, on every update, updateBounds() on every layer in plugin order (a
//! layer may only grow the bounds it is handed, in the global frame [m]), then updateCosts() on
//! every layer in the same order with the master grid and the cell window [min_i, max_i) ×
//! [min_j, max_j) the bounds cover. A layer writes the master grid in place inside that window.
//!
//! Where Nav2 layers subscribe to ROS topics, these layers declare the topics they listen to
//! (subscribedTopics()) and the CostmapStack hands them each message published on one of those
//! topics (onLaserScan / onPointCloud / onMap). Where Nav2 layers read the ROS clock, these read
//! the simulation time the LayeredCostmap was last updated with (now()).
class Layer {
 public:
  Layer() = default;
  virtual ~Layer() = default;
  Layer(const Layer&) = delete;
  Layer& operator=(const Layer&) = delete;

  //! Attaches the layer to its costmap under its plugin name (e.g. "voxel_layer"), then runs
  //! onInitialize(). The parent must outlive the layer.
  void initialize(LayeredCostmap* parent, const std::string& name);

  //! Forgets everything the layer has seen (the clear-costmap recovery).
  virtual void reset() = 0;
  //! Whether the clear-costmap-except-region recovery may clear this layer.
  virtual bool isClearable() const = 0;

  //! Grows [min_x, max_x] × [min_y, max_y] [m, global frame] to cover what this layer will change.
  virtual void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                            double* max_x, double* max_y) = 0;
  //! Writes this layer's contribution into `master_grid` inside [min_i, max_i) × [min_j, max_j).
  virtual void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) = 0;

  //! Called when the master grid was resized (size, resolution or origin).
  virtual void matchSize() {}
  //! Called when the footprint changed (LayeredCostmap::setFootprint).
  virtual void onFootprintChanged() {}

  const std::string& getName() const { return name_; }
  //! False when the layer's data is stale (e.g. a sensor missed its expected_update_rate).
  bool isCurrent() const { return current_; }
  bool isEnabled() const { return enabled_; }
  //! The `enabled` parameter at run time (Nav2's dynamic parameter): a disabled layer neither
  //! grows the bounds nor writes the master grid.
  virtual void setEnabled(bool enabled);

  //! The footprint the costmap uses (padded), in the robot frame [m].
  const Footprint& getFootprint() const;

  // --- ROS-free subscriptions -----------------------------------------------------------------
  //! Topics this layer listens to, normalised (no leading '/').
  virtual std::vector<std::string> subscribedTopics() const { return {}; }
  //! The observation sources behind those topics (name, topic, data_type...), every list the
  //! layer reads them from, for wiring checks; a layer without sources (static, inflation) has none.
  virtual std::vector<ObservationSourceConfig> observationSources() const { return {}; }
  //! A scan published on `topic`; `laser_in_global` is the pose of the scan's frame in the global
  //! frame at the scan's stamp. A layer reads a lazy scan's body only when it uses it (its
  //! header is what arrived); the ObservationBuffer defers that to the update that reads it.
  virtual void onLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                           const msgs::TransformStamped& laser_in_global) {}
  //! A cloud published on `topic`, already in the global frame, seen from `sensor_origin` [m].
  virtual void onPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                            const msgs::Point& sensor_origin) {}
  //! A map published on `topic` (map_server's OccupancyGrid).
  virtual void onMap(const std::string& topic, const OccupancyGrid& map) {}

 protected:
  //! Runs at the end of initialize(); layered_costmap_ and name_ are set.
  virtual void onInitialize() {}
  //! Simulation time of the update in progress (or of the last one).
  msgs::Time now() const;
  //! "layer 'name': " for log lines.
  std::string logPrefix() const { return "layer '" + name_ + "': "; }

  LayeredCostmap* layered_costmap_ = nullptr;
  std::string name_;
  bool current_ = false;
  bool enabled_ = false;
};

//! A topic name without its leading '/': the stack resolves every topic as if in the root
//! namespace, so "/scan" and "scan" are the same topic.
std::string normalizeTopic(const std::string& topic);

}  // namespace ob::costmap
