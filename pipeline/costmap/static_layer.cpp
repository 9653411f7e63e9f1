#include "pipeline/costmap/static_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

StaticLayerConfig StaticLayerConfig::fromParams(const ob::YamlParams& layer, const ob::YamlParams& costmap) {
  StaticLayerConfig c;
  c.enabled = layer.get("enabled", c.enabled);
  c.map_topic = normalizeTopic(layer.get<std::string>("map_topic", c.map_topic));
  c.footprint_clearing_enabled = layer.get("footprint_clearing_enabled", c.footprint_clearing_enabled);
  layer.markUsed("plugin");
  // Without ROS there is no subscription to configure and no tf lookup to wait for.
  checkCostmapKeys(layer, {"subscribe_to_updates", "map_subscribe_transient_local", "transform_tolerance"});

  c.costmap_map_topic = normalizeTopic(costmap.get<std::string>("map_topic", c.costmap_map_topic));
  const int lethal = costmap.get("lethal_cost_threshold", c.lethal_cost_threshold);
  // Nav2 enforces the bounds by clamping.
  c.lethal_cost_threshold = std::clamp(lethal, 0, 100);
  if (c.lethal_cost_threshold != lethal) {
    spdlog::warn("{}:{}: {}: {} clamped to {}", costmap.file(), costmap.line("lethal_cost_threshold"),
                 costmap.keyPath("lethal_cost_threshold"), lethal, c.lethal_cost_threshold);
  }
  c.unknown_cost_value = costmap.getInRange("unknown_cost_value", c.unknown_cost_value, 0, 255);
  c.trinary_costmap = costmap.get("trinary_costmap", c.trinary_costmap);
  c.use_maximum = costmap.get("use_maximum", c.use_maximum);
  return c;
}

void StaticLayerConfig::validate() const {
  if (lethal_cost_threshold < 0 || lethal_cost_threshold > 100) {
    throw ob::UserError("StaticLayerConfig.lethal_cost_threshold: expected 0..100, got " +
                        std::to_string(lethal_cost_threshold));
  }
  if (unknown_cost_value < 0 || unknown_cost_value > 255) {
    throw ob::UserError("StaticLayerConfig.unknown_cost_value: expected 0..255, got " +
                        std::to_string(unknown_cost_value));
  }
}

StaticLayer::StaticLayer(StaticLayerConfig config) : config_(std::move(config)) { config_.validate(); }

void StaticLayer::onInitialize() {
  enabled_ = config_.enabled;
  map_topic_ = config_.map_topic.empty() ? config_.costmap_map_topic : config_.map_topic;
  track_unknown_space_ = layered_costmap_->isTrackingUnknown();
  lethal_threshold_ = static_cast<unsigned char>(config_.lethal_cost_threshold);
  map_received_ = false;
  map_received_in_update_bounds_ = false;
  current_ = false;
  StaticLayer::matchSize();
}

void StaticLayer::reset() {
  has_updated_data_ = true;
  current_ = false;
}

void StaticLayer::matchSize() {
  // In a rolling costmap the static map's size is unrelated to the master's.
  if (!layered_costmap_->isRolling()) CostmapLayer::matchSize();
}

std::uint8_t StaticLayer::interpretValue(std::uint8_t value) const {
  if (value == config_.unknown_cost_value) return track_unknown_space_ ? NO_INFORMATION : FREE_SPACE;
  if (value >= lethal_threshold_) return LETHAL_OBSTACLE;
  if (config_.trinary_costmap) return FREE_SPACE;
  const double scale = static_cast<double>(value) / lethal_threshold_;
  return static_cast<std::uint8_t>(scale * LETHAL_OBSTACLE);
}

void StaticLayer::onMap(const std::string& topic, const OccupancyGrid& map) {
  if (topic != map_topic_) return;
  if (map.width == 0 || map.height == 0 ||
      map.data.size() != static_cast<std::size_t>(map.width) * map.height || !(map.resolution > 0.0F)) {
    spdlog::error("{}received map is malformed ({} x {} cells, {} values, resolution {}); rejected",
                  logPrefix(), map.width, map.height, map.data.size(), map.resolution);
    return;
  }
  if (!map_received_) {
    processMap(map);
    map_received_ = true;
    return;
  }
  map_buffer_ = map;
}

void StaticLayer::processMap(const OccupancyGrid& new_map) {
  const unsigned int size_x = new_map.width, size_y = new_map.height;
  const double resolution = new_map.resolution;
  const double origin_x = new_map.origin.position.x, origin_y = new_map.origin.position.y;
  if (std::abs(new_map.origin.orientation.yaw()) > 1e-9) {
    spdlog::warn("{}the map origin's yaw ({:.3f} rad) is ignored, as Nav2's static layer does", logPrefix(),
                 new_map.origin.orientation.yaw());
  }
  const Costmap2D* master = layered_costmap_->getCostmap();
  if (!layered_costmap_->isRolling() &&
      (master->getSizeInCellsX() != size_x || master->getSizeInCellsY() != size_y ||
       master->getResolution() != resolution || master->getOriginX() != origin_x ||
       master->getOriginY() != origin_y || !layered_costmap_->isSizeLocked())) {
    // The whole costmap (every layer) takes the map's geometry.
    spdlog::debug("{}resizing costmap to {} x {} at {:g} m/cell", logPrefix(), size_x, size_y, resolution);
    layered_costmap_->resizeMap(size_x, size_y, resolution, origin_x, origin_y, true);
  } else if (getSizeInCellsX() != size_x || getSizeInCellsY() != size_y || getResolution() != resolution ||
             getOriginX() != origin_x || getOriginY() != origin_y) {
    resizeMap(size_x, size_y, resolution, origin_x, origin_y);
  }
  std::uint8_t* grid = getCharMap();
  for (std::size_t i = 0; i < new_map.data.size(); ++i) {
    grid[i] = interpretValue(static_cast<std::uint8_t>(new_map.data[i]));
  }
  map_frame_ = new_map.header.frame_id;
  x_ = y_ = 0;
  width_ = getSizeInCellsX();
  height_ = getSizeInCellsY();
  has_updated_data_ = true;
  current_ = true;
}

void StaticLayer::updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                               double* max_x, double* max_y) {
  if (!map_received_) {
    map_received_in_update_bounds_ = false;
    return;
  }
  map_received_in_update_bounds_ = true;
  if (map_buffer_) {
    processMap(*map_buffer_);
    map_buffer_.reset();
  }
  if (!layered_costmap_->isRolling() && !(has_updated_data_ || has_extra_bounds_)) return;

  useExtraBounds(min_x, min_y, max_x, max_y);
  double wx = 0, wy = 0;
  mapToWorld(x_, y_, wx, wy);
  *min_x = std::min(wx, *min_x);
  *min_y = std::min(wy, *min_y);
  mapToWorld(x_ + width_, y_ + height_, wx, wy);
  *max_x = std::max(wx, *max_x);
  *max_y = std::max(wy, *max_y);
  has_updated_data_ = false;

  if (!config_.footprint_clearing_enabled) return;
  transformed_footprint_ = transformFootprint(robot_x, robot_y, robot_yaw, getFootprint());
  for (const auto& p : transformed_footprint_) touch(p.x, p.y, min_x, min_y, max_x, max_y);
}

void StaticLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  if (!map_received_in_update_bounds_) {
    if (++updates_without_map_ == 10) {  // one warning every 10 updates
      spdlog::warn("{}can't update static costmap layer, no map received on topic {}", logPrefix(),
                   map_topic_);
      updates_without_map_ = 0;
    }
    return;
  }
  if (config_.footprint_clearing_enabled) setConvexPolygonCost(transformed_footprint_, FREE_SPACE);

  if (!layered_costmap_->isRolling()) {
    // Same geometry as the master.
    if (config_.use_maximum) {
      updateWithMax(master_grid, min_i, min_j, max_i, max_j);
    } else {
      updateWithTrueOverwrite(master_grid, min_i, min_j, max_i, max_j);
    }
  } else {
    if (map_frame_ != layered_costmap_->getGlobalFrameID() && !warned_frame_) {
      spdlog::warn("{}map frame '{}' is used as the costmap's global frame '{}' (no tf here)", logPrefix(),
                   map_frame_, layered_costmap_->getGlobalFrameID());
      warned_frame_ = true;
    }
    // Each master cell takes the map cell under its centre.
    for (int i = min_i; i < max_i; ++i) {
      for (int j = min_j; j < max_j; ++j) {
        double wx = 0, wy = 0;
        master_grid.mapToWorld(static_cast<unsigned>(i), static_cast<unsigned>(j), wx, wy);
        unsigned int mx = 0, my = 0;
        if (!worldToMap(wx, wy, mx, my)) continue;
        const auto ui = static_cast<unsigned>(i), uj = static_cast<unsigned>(j);
        const std::uint8_t cost = getCost(mx, my);
        master_grid.setCost(ui, uj, config_.use_maximum ? std::max(cost, master_grid.getCost(ui, uj)) : cost);
      }
    }
  }
  current_ = true;
}

}  // namespace ob::costmap
