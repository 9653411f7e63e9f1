#include "pipeline/costmap/obstacle_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "pipeline/costmap/laser_projection.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

CombinationMethod readCombinationMethod(const ob::YamlParams& params, CombinationMethod fallback) {
  return static_cast<CombinationMethod>(
      params.getInRange("combination_method", static_cast<int>(fallback), 0, 2));
}

ObstacleLayerConfig ObstacleLayerConfig::fromParams(const ob::YamlParams& p) {
  ObstacleLayerConfig c = read(p);
  checkCostmapKeys(p);
  return c;
}

ObstacleLayerConfig ObstacleLayerConfig::read(const ob::YamlParams& p) {
  ObstacleLayerConfig c;
  c.enabled = p.get("enabled", c.enabled);
  c.footprint_clearing_enabled = p.get("footprint_clearing_enabled", c.footprint_clearing_enabled);
  c.min_obstacle_height = p.get("min_obstacle_height", c.min_obstacle_height);
  c.max_obstacle_height = p.get("max_obstacle_height", c.max_obstacle_height);
  c.combination_method = readCombinationMethod(p, c.combination_method);
  c.observation_sources = readObservationSources(p);
  p.markUsed("plugin");
  return c;
}

void ObstacleLayerConfig::validate() const {
  const int method = static_cast<int>(combination_method);
  if (method < 0 || method > 2) {
    throw ob::UserError("ObstacleLayerConfig.combination_method: expected 0, 1 or 2, got " +
                        std::to_string(method));
  }
  for (const auto& s : observation_sources) s.validate();
}

ObstacleLayer::ObstacleLayer(ObstacleLayerConfig config) : config_(std::move(config)) { config_.validate(); }

void ObstacleLayer::onInitialize() {
  enabled_ = config_.enabled;
  rolling_window_ = layered_costmap_->isRolling();
  setDefaultValue(layered_costmap_->isTrackingUnknown() ? NO_INFORMATION : FREE_SPACE);
  ObstacleLayer::matchSize();
  current_ = true;
  was_reset_ = false;

  observation_buffers_.clear();
  marking_buffers_.clear();
  clearing_buffers_.clear();
  for (const auto& source : config_.observation_sources) {
    observation_buffers_.push_back(std::make_unique<ObservationBuffer>(source));
    if (source.marking) marking_buffers_.push_back(observation_buffers_.back().get());
    if (source.clearing) clearing_buffers_.push_back(observation_buffers_.back().get());
  }
}

std::vector<ObservationSourceConfig> ObstacleLayer::observationSources() const {
  return config_.observation_sources;
}

std::vector<std::string> ObstacleLayer::subscribedTopics() const {
  std::vector<std::string> topics;
  for (const auto& source : config_.observation_sources) topics.push_back(source.topic);
  return topics;
}

void ObstacleLayer::onLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                                const msgs::TransformStamped& laser_in_global) {
  for (ObservationBuffer* b : buffersFor(observation_buffers_, topic, SourceDataType::LaserScan, logPrefix()))
    b->bufferScan(scan, laser_in_global);
}

void ObstacleLayer::onPointCloud(const std::string& topic,
                                 const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                                 const msgs::Point& sensor_origin) {
  for (ObservationBuffer* b :
       buffersFor(observation_buffers_, topic, SourceDataType::PointCloud2, logPrefix())) {
    b->bufferCloud(cloud_in_global, sensor_origin);
  }
}

void ObstacleLayer::updateLayerOrigin(double new_origin_x, double new_origin_y) {
  updateOrigin(new_origin_x, new_origin_y);
}

bool ObstacleLayer::prepareUpdate(double robot_x, double robot_y, double* min_x, double* min_y, double* max_x,
                                  double* max_y, std::vector<Observation>& marking_observations) {
  if (rolling_window_) updateLayerOrigin(robot_x - getSizeInMetersX() / 2, robot_y - getSizeInMetersY() / 2);
  if (!enabled_) return false;
  useExtraBounds(min_x, min_y, max_x, max_y);
  std::vector<Observation> clearing_observations;
  bool current = getMarkingObservations(marking_observations);
  current = getClearingObservations(clearing_observations) && current;
  current_ = current;
  // Clearing first, so that this update's marks win over this update's rays.
  for (const auto& obs : clearing_observations) raytraceFreespace(obs, min_x, min_y, max_x, max_y);
  return true;
}

void ObstacleLayer::updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x,
                                 double* min_y, double* max_x, double* max_y) {
  std::vector<Observation> observations;
  if (!prepareUpdate(robot_x, robot_y, min_x, min_y, max_x, max_y, observations)) return;

  for (const auto& obs : observations) {
    const unsigned int max_range_cells = cellDistance(obs.obstacle_max_range);
    const unsigned int min_range_cells = cellDistance(obs.obstacle_min_range);
    unsigned int x0 = 0, y0 = 0;
    if (!worldToMap(obs.origin.x, obs.origin.y, x0, y0)) {
      spdlog::debug("{}sensor origin is out of map bounds", logPrefix());
      continue;
    }
    for (const auto& p : *obs.cloud) {
      const double px = p.x, py = p.y, pz = p.z;
      if (pz < config_.min_obstacle_height || pz > config_.max_obstacle_height) continue;
      unsigned int mx = 0, my = 0;
      if (!worldToMap(px, py, mx, my)) continue;
      // Distance in cells, as the raytrace that clears measures it (Costmap2D::raytraceLine).
      const int dx = static_cast<int>(mx) - static_cast<int>(x0);
      const int dy = static_cast<int>(my) - static_cast<int>(y0);
      const auto dist =
          static_cast<unsigned int>(std::hypot(static_cast<double>(dx), static_cast<double>(dy)));
      if (dist > max_range_cells || dist < min_range_cells) continue;
      setCost(mx, my, LETHAL_OBSTACLE);
      touch(px, py, min_x, min_y, max_x, max_y);
    }
  }
  updateFootprint(robot_x, robot_y, robot_yaw, min_x, min_y, max_x, max_y);
}

void ObstacleLayer::updateFootprint(double robot_x, double robot_y, double robot_yaw, double* min_x,
                                    double* min_y, double* max_x, double* max_y) {
  if (!config_.footprint_clearing_enabled) return;
  transformed_footprint_ = transformFootprint(robot_x, robot_y, robot_yaw, getFootprint());
  for (const auto& p : transformed_footprint_) touch(p.x, p.y, min_x, min_y, max_x, max_y);
}

void ObstacleLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  // Not current only because of a reset: the reset is done now.
  if (!current_ && was_reset_) {
    was_reset_ = false;
    current_ = true;
  }
  if (config_.footprint_clearing_enabled) setConvexPolygonCost(transformed_footprint_, FREE_SPACE);
  updateWithMethod(config_.combination_method, master_grid, min_i, min_j, max_i, max_j);
}

void ObstacleLayer::addStaticObservation(const Observation& obs, bool marking, bool clearing) {
  if (marking) static_marking_observations_.push_back(obs);
  if (clearing) static_clearing_observations_.push_back(obs);
}

void ObstacleLayer::clearStaticObservations(bool marking, bool clearing) {
  if (marking) static_marking_observations_.clear();
  if (clearing) static_clearing_observations_.clear();
}

namespace {

//! Appends the observations of `buffers` and the static ones; false when a buffer is not current.
bool collectObservations(const std::vector<ObservationBuffer*>& buffers,
                         const std::vector<Observation>& statics, msgs::Time now,
                         std::vector<Observation>& out) {
  bool current = true;
  for (auto* buffer : buffers) {
    buffer->getObservations(now, out);
    current = buffer->isCurrent(now) && current;
  }
  out.insert(out.end(), statics.begin(), statics.end());
  return current;
}

}  // namespace

bool ObstacleLayer::getMarkingObservations(std::vector<Observation>& marking_observations) {
  return collectObservations(marking_buffers_, static_marking_observations_, now(), marking_observations);
}

bool ObstacleLayer::getClearingObservations(std::vector<Observation>& clearing_observations) {
  return collectObservations(clearing_buffers_, static_clearing_observations_, now(), clearing_observations);
}

void ObstacleLayer::raytraceFreespace(const Observation& clearing_observation, double* min_x, double* min_y,
                                      double* max_x, double* max_y) {
  const double ox = clearing_observation.origin.x;
  const double oy = clearing_observation.origin.y;
  unsigned int x0 = 0, y0 = 0;
  if (!worldToMap(ox, oy, x0, y0)) {
    spdlog::warn(
        "{}sensor origin at ({:.2f}, {:.2f}) is out of map bounds; the costmap cannot raytrace for it",
        logPrefix(), ox, oy);
    return;
  }
  // The end points are clipped to the map, so that rays leaving it still clear up to its edge.
  const double origin_x = getOriginX(), origin_y = getOriginY();
  const double map_end_x = origin_x + getSizeInCellsX() * getResolution();
  const double map_end_y = origin_y + getSizeInCellsY() * getResolution();
  touch(ox, oy, min_x, min_y, max_x, max_y);

  const unsigned int cell_raytrace_max_range = cellDistance(clearing_observation.raytrace_max_range);
  const unsigned int cell_raytrace_min_range = cellDistance(clearing_observation.raytrace_min_range);
  std::uint8_t* grid = getCharMap();
  auto mark_free = [grid](unsigned int offset) { grid[offset] = FREE_SPACE; };

  for (const auto& p : *clearing_observation.cloud) {
    double wx = p.x, wy = p.y;
    const double a = wx - ox, b = wy - oy;
    if (wx < origin_x) {
      const double t = (origin_x - ox) / a;
      wx = origin_x;
      wy = oy + b * t;
    }
    if (wy < origin_y) {
      const double t = (origin_y - oy) / b;
      wx = ox + a * t;
      wy = origin_y;
    }
    if (wx > map_end_x) {
      const double t = (map_end_x - ox) / a;
      wx = map_end_x - .001;
      wy = oy + b * t;
    }
    if (wy > map_end_y) {
      const double t = (map_end_y - oy) / b;
      wx = ox + a * t;
      wy = map_end_y - .001;
    }
    unsigned int x1 = 0, y1 = 0;
    if (!worldToMap(wx, wy, x1, y1)) continue;
    raytraceLine(mark_free, x0, y0, x1, y1, cell_raytrace_max_range, cell_raytrace_min_range);
    updateRaytraceBounds(ox, oy, wx, wy, clearing_observation.raytrace_max_range,
                         clearing_observation.raytrace_min_range, min_x, min_y, max_x, max_y);
  }
}

void ObstacleLayer::updateRaytraceBounds(double ox, double oy, double wx, double wy, double max_range,
                                         double min_range, double* min_x, double* min_y, double* max_x,
                                         double* max_y) {
  const double dx = wx - ox, dy = wy - oy;
  const double full_distance = std::hypot(dx, dy);
  if (full_distance < min_range) return;
  const double scale = std::min(1.0, max_range / full_distance);
  touch(ox + dx * scale, oy + dy * scale, min_x, min_y, max_x, max_y);
}

void ObstacleLayer::reset() {
  resetMap();
  resetBuffersLastUpdated();
  current_ = false;
  was_reset_ = true;
}

void ObstacleLayer::resetBuffersLastUpdated() {
  for (auto& buffer : observation_buffers_) buffer->resetLastUpdated(now());
}

}  // namespace ob::costmap
