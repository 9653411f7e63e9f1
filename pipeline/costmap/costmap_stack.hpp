#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/lazy.hpp"
#include "msgs/point_cloud.hpp"
#include "msgs/time.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/footprint.hpp"
#include "pipeline/costmap/layer.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/occupancy_grid.hpp"

namespace ob::costmap {

//! The parameters of nav2_costmap_2d::Costmap2DROS that shape the costmap, with Nav2's defaults.
struct CostmapStackConfig {
  std::string global_frame = "map";  // frame of the grid ("odom" for a local costmap)
  std::string robot_base_frame = "base_link";
  int width = 5;                     // [m] (an integer, as in Nav2)
  int height = 5;                    // [m]
  double resolution = 0.1;           // [m/cell]
  double origin_x = 0.0;             // [m] lower-left corner (non-rolling costmaps)
  double origin_y = 0.0;             // [m]
  bool rolling_window = false;       // the grid follows the robot
  bool track_unknown_space = false;  // default cell NO_INFORMATION instead of FREE_SPACE
  double update_frequency = 5.0;     // [Hz] how often the owner should call updateMap
  std::string footprint = "[]";      // "[[x, y], ...]" [m], robot frame; "[]" = use robot_radius
  double robot_radius = 0.1;         // [m]
  double footprint_padding = 0.01;   // [m] added on every side of the footprint
  std::vector<std::string> plugins = {"static_layer", "obstacle_layer", "inflation_layer"};

  //! Reads a costmap's `ros__parameters` mapping. Wrong types and out-of-range values are
  //! UserErrors `FILE:LINE: KEY: expected ...`; plugin sections are left to the layers.
  static CostmapStackConfig fromParams(const ob::YamlParams& ros_parameters);
  //! Throws UserError naming the field when a value is out of range or the footprint malformed.
  void validate() const;
  //! The footprint from `footprint`, or the 16-gon of `robot_radius`, before padding [m].
  Footprint unpaddedFootprint() const;
};

//! Options for building a stack from a params file.
struct CostmapStackOptions {
  //! Prepend a StaticLayer named "static_layer" when the plugins have none (the `costmap` CLI
  //! command, which always has a map).
  bool ensure_static_layer = false;
};

//! A costmap built from a Nav2 params file — the ROS-free counterpart of
//! nav2_costmap_2d::Costmap2DROS: a LayeredCostmap, its plugins in order and the robot's
//! footprint, fed by messages routed by topic the way ROS subscriptions route them.
//!
//! Time is the simulation's: updateMap() gets the current time, and every message carries its
//! stamp (it counts as received then). Nothing reads a wall clock. A stack is movable, not
//! copyable; it is not thread-safe (one owner calls everything).
//!
//!   auto params = ob::YamlParams::loadFile("assets/params/nav2_params.yaml");
//!   auto local = CostmapStack::fromParams(params, "local_costmap");
//!   local.addLaserScan("/scan", scan, laser_in_odom);
//!   local.addPointCloud("/traversable_cloud", cloud_in_odom, camera_origin_in_odom);
//!   local.updateMap(robot_in_odom, now);
//!   const Costmap2D& grid = local.getCostmap();
class CostmapStack {
 public:
  //! Reads `<node_name>: <node_name>: ros__parameters:` (e.g. "local_costmap") from a Nav2 params
  //! file and builds the costmap with its plugins. Unknown keys warn; wrong types, out-of-range
  //! values, unknown plugin types are UserErrors naming file, line and key.
  static CostmapStack fromParams(const ob::YamlParams& root, const std::string& node_name,
                                 const CostmapStackOptions& options = {});

  //! A stack without layers, from code; add them with addLayer() in plugin order.
  explicit CostmapStack(const CostmapStackConfig& config, std::string name = "costmap");

  CostmapStack(CostmapStack&&) noexcept;
  CostmapStack& operator=(CostmapStack&&) noexcept;
  ~CostmapStack();

  //! Appends and initializes a layer named `name` (its plugin name; names must be unique).
  Layer& addLayer(const std::string& name, std::unique_ptr<Layer> layer);

  // --- sensor input, routed by topic ---------------------------------------------------------
  //! A scan on `topic`; `laser_in_global` is the laser frame's pose in the global frame at the
  //! scan's stamp. Each layer with a LaserScan source on that topic projects it itself
  //! (laser_geometry semantics, that source's inf_is_valid). A lazy scan is made, and projected,
  //! only when an update reads it (ObservationBuffer).
  void addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                    const msgs::TransformStamped& laser_in_global);
  //! A cloud on `topic`, already in the global frame, seen from `sensor_origin_in_global` [m];
  //! a lazy one is made when an update reads it.
  void addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                     const msgs::Point& sensor_origin_in_global);
  //! A map on `topic` (map_server's latched "map"), for StaticLayers listening there.
  void addMap(const std::string& topic, const OccupancyGrid& map);
  //! The map for every StaticLayer, each on its own map topic (what a running map_server gives
  //! them); returns how many StaticLayers got it.
  int setMap(const OccupancyGrid& map);
  //! Every topic some layer listens to, normalised (no leading '/').
  std::vector<std::string> topics() const;

  // --- update and results ------------------------------------------------------------------
  //! One update cycle (LayeredCostmap::updateMap) with the robot at `robot_in_global` at `now`.
  void updateMap(const msgs::Pose2D& robot_in_global, msgs::Time now);
  const Costmap2D& getCostmap() const { return *layered_->getCostmap(); }
  LayeredCostmap& layered() { return *layered_; }
  const LayeredCostmap& layered() const { return *layered_; }
  //! True when every enabled layer's data is current (sensors within expected_update_rate).
  bool isCurrent() { return layered_->isCurrent(); }
  //! 1 / update_frequency; Duration::max() when update_frequency is 0.
  msgs::Duration updatePeriod() const;

  // --- recoveries (nav2_costmap_2d ClearCostmapService) -------------------------------------
  //! clear_entirely: the master grid back to its default and every layer reset().
  void resetLayers();
  //! clear_except_region: clearable layers forget everything outside a square of side
  //! `reset_distance` [m] around the robot's last pose; applied at the next update.
  void clearExceptRegion(double reset_distance);
  //! clear_around_robot: clearable layers forget everything inside that square.
  void clearAroundRobot(double reset_distance);

  // --- robot footprint -----------------------------------------------------------------------
  //! Sets the unpadded footprint [m, robot frame]; the layers get it padded.
  void setRobotFootprint(const Footprint& points);
  //! The padded footprint [m, robot frame] (what the layers use).
  const Footprint& getRobotFootprint() const { return padded_footprint_; }
  const Footprint& getUnpaddedRobotFootprint() const { return unpadded_footprint_; }
  //! The padded footprint at the last robot pose [m, global frame].
  Footprint getOrientedFootprint() const;
  //! The last pose given to updateMap [m, m, rad], global frame.
  const msgs::Pose2D& robotPose() const { return robot_pose_; }

  // --- layers --------------------------------------------------------------------------------
  //! The layer named `name` if it is a T, else nullptr.
  template <class T = Layer>
  T* findLayer(const std::string& name) const {
    for (const auto& plugin : layered_->getPlugins()) {
      if (plugin->getName() == name) return dynamic_cast<T*>(plugin.get());
    }
    return nullptr;
  }
  //! The first layer that is a T (e.g. the TraversabilityLayer), else nullptr.
  template <class T>
  T* findLayerOfType() const {
    for (const auto& plugin : layered_->getPlugins()) {
      if (auto* t = dynamic_cast<T*>(plugin.get())) return t;
    }
    return nullptr;
  }
  //! Enables or disables a layer by name (the `enabled` parameter); false when there is none.
  bool setLayerEnabled(const std::string& name, bool enabled);

  const std::string& getName() const { return name_; }
  const std::string& getGlobalFrameID() const { return config_.global_frame; }
  const std::string& getBaseFrameID() const { return config_.robot_base_frame; }
  const CostmapStackConfig& config() const { return config_; }

 private:
  void clearRegion(double reset_distance, bool invert);
  //! Calls deliver(layer, normalised topic) on every layer listening on `topic`.
  template <class Deliver>
  void route(const std::string& topic, Deliver deliver);
  void checkFrame(const std::string& frame_id, const char* what);

  std::string name_;
  CostmapStackConfig config_;
  std::unique_ptr<LayeredCostmap> layered_;  // on the heap: layers point at it, the stack moves
  Footprint unpadded_footprint_;
  Footprint padded_footprint_;
  msgs::Pose2D robot_pose_;
  std::set<std::string> warned_topics_;
  std::set<std::string> warned_frames_;
};

}  // namespace ob::costmap
