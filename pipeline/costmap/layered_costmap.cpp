#include "pipeline/costmap/layered_costmap.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>

namespace ob::costmap {

LayeredCostmap::LayeredCostmap(std::string global_frame, bool rolling_window, bool track_unknown)
    : global_frame_(std::move(global_frame)), rolling_window_(rolling_window) {
  combined_costmap_.setDefaultValue(track_unknown ? NO_INFORMATION : FREE_SPACE);
}

void LayeredCostmap::resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                               double origin_y, bool size_locked) {
  size_locked_ = size_locked;
  combined_costmap_.resizeMap(size_x, size_y, resolution, origin_x, origin_y);
  for (auto& plugin : plugins_) plugin->matchSize();
}

bool LayeredCostmap::isOutofBounds(double robot_x, double robot_y) const {
  unsigned int mx = 0, my = 0;
  return !combined_costmap_.worldToMap(robot_x, robot_y, mx, my);
}

void LayeredCostmap::updateMap(double robot_x, double robot_y, double robot_yaw, msgs::Time now) {
  now_ = now;
  if (rolling_window_) {
    const double new_origin_x = robot_x - combined_costmap_.getSizeInMetersX() / 2;
    const double new_origin_y = robot_y - combined_costmap_.getSizeInMetersY() / 2;
    combined_costmap_.updateOrigin(new_origin_x, new_origin_y);
  }
  if (isOutofBounds(robot_x, robot_y)) {
    spdlog::warn("costmap ({}): robot at ({:.2f}, {:.2f}) is out of bounds of the costmap", global_frame_,
                 robot_x, robot_y);
  }
  if (plugins_.empty()) return;

  minx_ = miny_ = std::numeric_limits<double>::max();
  maxx_ = maxy_ = std::numeric_limits<double>::lowest();
  for (auto& plugin : plugins_) {
    const double prev_minx = minx_, prev_miny = miny_, prev_maxx = maxx_, prev_maxy = maxy_;
    plugin->updateBounds(robot_x, robot_y, robot_yaw, &minx_, &miny_, &maxx_, &maxy_);
    if (minx_ > prev_minx || miny_ > prev_miny || maxx_ < prev_maxx || maxy_ < prev_maxy) {
      spdlog::warn(
          "costmap: illegal bounds change, was [({}, {}), ({}, {})], is now [({}, {}), ({}, {})]; the "
          "offending layer is {}",
          prev_minx, prev_miny, prev_maxx, prev_maxy, minx_, miny_, maxx_, maxy_, plugin->getName());
    }
  }

  int x0 = 0, xn = 0, y0 = 0, yn = 0;
  combined_costmap_.worldToMapEnforceBounds(minx_, miny_, x0, y0);
  combined_costmap_.worldToMapEnforceBounds(maxx_, maxy_, xn, yn);
  x0 = std::max(0, x0);
  xn = std::min(static_cast<int>(combined_costmap_.getSizeInCellsX()), xn + 1);
  y0 = std::max(0, y0);
  yn = std::min(static_cast<int>(combined_costmap_.getSizeInCellsY()), yn + 1);
  if (xn < x0 || yn < y0) return;

  combined_costmap_.resetMap(static_cast<unsigned>(x0), static_cast<unsigned>(y0), static_cast<unsigned>(xn),
                             static_cast<unsigned>(yn));
  for (auto& plugin : plugins_) plugin->updateCosts(combined_costmap_, x0, y0, xn, yn);

  bx0_ = static_cast<unsigned>(x0);
  bxn_ = static_cast<unsigned>(xn);
  by0_ = static_cast<unsigned>(y0);
  byn_ = static_cast<unsigned>(yn);
  initialized_ = true;
}

bool LayeredCostmap::isCurrent() {
  current_ = true;
  for (const auto& plugin : plugins_) current_ = current_ && (plugin->isCurrent() || !plugin->isEnabled());
  return current_;
}

Layer& LayeredCostmap::addPlugin(std::unique_ptr<Layer> plugin) {
  plugins_.push_back(std::move(plugin));
  return *plugins_.back();
}

void LayeredCostmap::setFootprint(const Footprint& footprint_spec) {
  footprint_ = footprint_spec;
  calculateMinAndMaxDistances(footprint_spec, inscribed_radius_, circumscribed_radius_);
  for (auto& plugin : plugins_) plugin->onFootprintChanged();
}

}  // namespace ob::costmap
