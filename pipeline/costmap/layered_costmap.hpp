#pragma once

#include <memory>
#include <string>
#include <vector>

#include "msgs/time.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/footprint.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::costmap {

//! The master grid and the ordered plugins that build it — nav2_costmap_2d::LayeredCostmap.
//!
//! updateMap() runs Nav2's cycle:
//!  1. rolling window: the master origin moves to robot − size/2 (whole cells; overlap kept);
//!  2. updateBounds() on every plugin in order, starting from empty bounds;
//!  3. the master cells inside the bounds are reset to the default value (NO_INFORMATION when
//!     tracking unknown space, FREE_SPACE otherwise);
//!  4. updateCosts() on every plugin in order on that window.
class LayeredCostmap {
 public:
  //! `global_frame`: frame of the master grid ("map" or "odom"). `track_unknown`: default cell
  //! value NO_INFORMATION instead of FREE_SPACE.
  LayeredCostmap(std::string global_frame, bool rolling_window, bool track_unknown);

  //! One update cycle with the robot at (robot_x, robot_y, robot_yaw) [m, m, rad] in the global
  //! frame at simulation time `now` (what layers see through Layer::now()).
  void updateMap(double robot_x, double robot_y, double robot_yaw, msgs::Time now);
  //! The same at the time of the previous update (a stopped clock).
  void updateMap(double robot_x, double robot_y, double robot_yaw) {
    updateMap(robot_x, robot_y, robot_yaw, now_);
  }

  const std::string& getGlobalFrameID() const { return global_frame_; }

  //! Resizes the master grid and tells every plugin (matchSize). `size_locked`: a static map set
  //! the size; Nav2 then keeps it.
  void resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                 double origin_y, bool size_locked = false);

  //! Bounds [m] of the last update as the plugins left them.
  void getUpdatedBounds(double& minx, double& miny, double& maxx, double& maxy) const {
    minx = minx_;
    miny = miny_;
    maxx = maxx_;
    maxy = maxy_;
  }
  //! Cell window [x0, xn) × [y0, yn) the last update rewrote.
  void getBounds(unsigned int* x0, unsigned int* xn, unsigned int* y0, unsigned int* yn) const {
    *x0 = bx0_;
    *xn = bxn_;
    *y0 = by0_;
    *yn = byn_;
  }

  //! True when every enabled plugin is current (LayeredCostmap::isCurrent).
  bool isCurrent();

  Costmap2D* getCostmap() { return &combined_costmap_; }
  const Costmap2D* getCostmap() const { return &combined_costmap_; }

  bool isRolling() const { return rolling_window_; }
  bool isTrackingUnknown() const { return combined_costmap_.getDefaultValue() == NO_INFORMATION; }
  bool isSizeLocked() const { return size_locked_; }
  //! True once an update has run.
  bool isInitialized() const { return initialized_; }
  bool isOutofBounds(double robot_x, double robot_y) const;

  //! Appends a plugin; it runs after those added before. Call Layer::initialize() on it afterwards.
  Layer& addPlugin(std::unique_ptr<Layer> plugin);
  const std::vector<std::unique_ptr<Layer>>& getPlugins() const { return plugins_; }

  //! Sets the (already padded) footprint in the robot frame [m], recomputes the inscribed and
  //! circumscribed radii and tells every plugin (onFootprintChanged).
  void setFootprint(const Footprint& footprint_spec);
  const Footprint& getFootprint() const { return footprint_; }
  double getCircumscribedRadius() const { return circumscribed_radius_; }  // [m]
  double getInscribedRadius() const { return inscribed_radius_; }          // [m]

  //! Simulation time of the update in progress, or of the last one.
  msgs::Time now() const { return now_; }

 private:
  Costmap2D combined_costmap_;
  std::vector<std::unique_ptr<Layer>> plugins_;
  std::string global_frame_;
  bool rolling_window_;
  bool current_ = false;
  double minx_ = 0.0, miny_ = 0.0, maxx_ = 0.0, maxy_ = 0.0;  // [m]
  unsigned int bx0_ = 0, bxn_ = 0, by0_ = 0, byn_ = 0;        // [cells]
  bool initialized_ = false;
  bool size_locked_ = false;
  double circumscribed_radius_ = 1.0;  // [m], Nav2's values before a footprint is set
  double inscribed_radius_ = 0.1;      // [m]
  Footprint footprint_;
  msgs::Time now_;
};

}  // namespace ob::costmap
