#include "pipeline/costmap/traversability_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "pipeline/costmap/grid_shift.hpp"
#include "pipeline/costmap/laser_projection.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

const char* toString(ClearingPolicy policy) {
  switch (policy) {
    case ClearingPolicy::Clear:
      return "clear";
    case ClearingPolicy::Reduce:
      return "reduce";
    case ClearingPolicy::RespectObstacles:
      return "respect_obstacles";
    case ClearingPolicy::Decay:
      return "decay";
  }
  return "?";
}

ObservationSourceConfig TraversabilityLayerConfig::defaultTraversableSource() {
  ObservationSourceConfig s;
  s.data_type = SourceDataType::PointCloud2;
  s.min_obstacle_height = -0.5;  // [m] ground points a little below z = 0 (depth noise, slopes)
  s.max_obstacle_height = 2.0;   // [m]
  s.obstacle_max_range = 5.0;    // [m] stereo depth degrades beyond a few metres
  return s;
}

ObservationSourceConfig TraversabilityLayerConfig::defaultObstacleSource() {
  ObservationSourceConfig s = defaultTraversableSource();
  s.data_type = SourceDataType::PointCloud2;
  return s;
}

TraversabilityLayerConfig TraversabilityLayerConfig::fromParams(const ob::YamlParams& p) {
  TraversabilityLayerConfig c;
  c.enabled = p.get("enabled", c.enabled);
  c.observation_sources = readObservationSources(p, "observation_sources", defaultTraversableSource());
  c.obstacle_sources = readObservationSources(p, "obstacle_sources", defaultObstacleSource());
  std::vector<std::string> names;
  for (const ClearingPolicy candidate : kClearingPolicies) names.emplace_back(toString(candidate));
  const std::string policy = p.getChoice("clearing_policy", toString(c.clearing_policy), names);
  for (const ClearingPolicy candidate : kClearingPolicies) {
    if (policy == toString(candidate)) c.clearing_policy = candidate;
  }
  c.reduced_cost = p.getInRange("reduced_cost", c.reduced_cost, 0, static_cast<int>(MAX_NON_OBSTACLE));
  c.max_clear_height = p.get("max_clear_height", c.max_clear_height);
  c.expiry_time = getPositive(p, "expiry_time", c.expiry_time);
  c.min_points_per_cell = p.getInRange("min_points_per_cell", c.min_points_per_cell, 1, 65535);
  c.clear_radius = p.getInRange("clear_radius", c.clear_radius, 0.0, 2.0);
  p.markUsed("plugin");
  checkCostmapKeys(p);
  if (c.observation_sources.empty()) {
    spdlog::warn("{}:{}: {}: no observation_sources: the layer never clears anything", p.file(), p.line(),
                 p.path());
  }
  if (c.clearing_policy == ClearingPolicy::RespectObstacles && c.obstacle_sources.empty()) {
    spdlog::warn("{}:{}: {}: clearing_policy respect_obstacles without obstacle_sources behaves like clear",
                 p.file(), p.line("clearing_policy"), p.keyPath("clearing_policy"));
  }
  return c;
}

void TraversabilityLayerConfig::validate() const {
  if (reduced_cost < 0 || reduced_cost > MAX_NON_OBSTACLE) {
    throw ob::UserError("TraversabilityLayerConfig.reduced_cost: expected 0..252, got " +
                        std::to_string(reduced_cost));
  }
  if (!(expiry_time > 0.0)) {
    throw ob::UserError("TraversabilityLayerConfig.expiry_time: expected > 0, got " +
                        std::to_string(expiry_time));
  }
  if (min_points_per_cell < 1 || min_points_per_cell > 65535) {
    throw ob::UserError("TraversabilityLayerConfig.min_points_per_cell: expected 1..65535, got " +
                        std::to_string(min_points_per_cell));
  }
  for (const auto& s : observation_sources) s.validate();
  for (const auto& s : obstacle_sources) s.validate();
}

TraversabilityLayer::TraversabilityLayer(TraversabilityLayerConfig config) : config_(std::move(config)) {
  config_.validate();
}

void TraversabilityLayer::onInitialize() {
  enabled_ = config_.enabled;
  current_ = true;
  rolling_window_ = layered_costmap_->isRolling();
  clear_cost_ = config_.clearing_policy == ClearingPolicy::Reduce
                    ? static_cast<std::uint8_t>(config_.reduced_cost)
                    : FREE_SPACE;
  // The own grid holds, per cell, the cost a cleared cell gets; NO_INFORMATION = not cleared.
  setDefaultValue(NO_INFORMATION);
  matchSize();
  traversable_buffers_.clear();
  obstacle_buffers_.clear();
  for (const auto& s : config_.observation_sources) {
    traversable_buffers_.push_back(std::make_unique<ObservationBuffer>(s));
  }
  for (const auto& s : config_.obstacle_sources)
    obstacle_buffers_.push_back(std::make_unique<ObservationBuffer>(s));
}

void TraversabilityLayer::matchSize() {
  CostmapLayer::matchSize();
  const std::size_t n = static_cast<std::size_t>(getSizeInCellsX()) * getSizeInCellsY();
  last_seen_ns_.assign(n, std::numeric_limits<std::int64_t>::min());
  newest_stamp_ns_.assign(n, 0);
  point_counts_.assign(n, 0);
  evidence_.assign(n, 0);
  // Offsets of the cells within clear_radius (cell-centre distance), at this resolution.
  clear_offsets_.clear();
  if (config_.clear_radius > 0.0 && getResolution() > 0.0) {
    const double r = config_.clear_radius / getResolution();
    const int reach = static_cast<int>(std::floor(r));
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        if (di * di + dj * dj <= r * r + 1e-9) clear_offsets_.emplace_back(di, dj);
      }
    }
  }
}

void TraversabilityLayer::reset() {
  resetMap();
  std::fill(last_seen_ns_.begin(), last_seen_ns_.end(), std::numeric_limits<std::int64_t>::min());
  for (auto& b : traversable_buffers_) b->resetLastUpdated(now());
  for (auto& b : obstacle_buffers_) b->resetLastUpdated(now());
  last_modified_.clear();
  current_ = false;  // until the next update, as Nav2's layers after a reset
}

std::vector<ObservationSourceConfig> TraversabilityLayer::observationSources() const {
  std::vector<ObservationSourceConfig> all = config_.observation_sources;
  all.insert(all.end(), config_.obstacle_sources.begin(), config_.obstacle_sources.end());
  return all;
}

std::vector<std::string> TraversabilityLayer::subscribedTopics() const {
  std::vector<std::string> topics;
  for (const auto& s : config_.observation_sources) topics.push_back(s.topic);
  for (const auto& s : config_.obstacle_sources) topics.push_back(s.topic);
  return topics;
}

void TraversabilityLayer::onLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                                      const msgs::TransformStamped& laser_in_global) {
  for (auto* buffers : {&traversable_buffers_, &obstacle_buffers_}) {
    for (ObservationBuffer* b : buffersFor(*buffers, topic, SourceDataType::LaserScan, logPrefix()))
      b->bufferScan(scan, laser_in_global);
  }
}

void TraversabilityLayer::onPointCloud(const std::string& topic,
                                       const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                                       const msgs::Point& sensor_origin) {
  for (auto* buffers : {&traversable_buffers_, &obstacle_buffers_}) {
    for (ObservationBuffer* b : buffersFor(*buffers, topic, SourceDataType::PointCloud2, logPrefix())) {
      b->bufferCloud(cloud_in_global, sensor_origin);
    }
  }
}

std::vector<TraversabilityLayer::SeenCell> TraversabilityLayer::cellsWithPoints(
    const std::vector<Observation>& observations, unsigned int min_points, bool lidar_evidence) {
  std::vector<SeenCell> cells;
  std::vector<unsigned int> counted;  // cells whose counter is non-zero, to reset it afterwards
  // With one observation every cell has its stamp; only several need the per-cell newest one.
  const bool track_stamps = observations.size() > 1;
  const double origin_x = getOriginX(), origin_y = getOriginY(), resolution = getResolution();
  const double size_x = getSizeInCellsX(), size_y = getSizeInCellsY();
  for (const auto& obs : observations) {
    const double sq_max = obs.obstacle_max_range * obs.obstacle_max_range;
    const double sq_min = obs.obstacle_min_range * obs.obstacle_min_range;
    for (const auto& p : *obs.cloud) {
      if (lidar_evidence && !(p.z > config_.max_clear_height)) continue;
      const double dx = p.x - obs.origin.x, dy = p.y - obs.origin.y, dz = p.z - obs.origin.z;
      const double sq = dx * dx + dy * dy + dz * dz;
      if (sq > sq_max || sq < sq_min) continue;
      // Costmap2D::worldToMap, inlined: this loop sees every point of every cloud.
      const double fx = (p.x - origin_x) / resolution, fy = (p.y - origin_y) / resolution;
      if (!(fx >= 0.0 && fy >= 0.0 && fx < size_x && fy < size_y)) continue;
      const unsigned int index = getIndex(static_cast<unsigned>(fx), static_cast<unsigned>(fy));
      std::uint16_t& count = point_counts_[index];
      if (count == 0) {
        counted.push_back(index);
        if (track_stamps) newest_stamp_ns_[index] = obs.stamp.ns;
      } else if (track_stamps && obs.stamp.ns > newest_stamp_ns_[index]) {
        newest_stamp_ns_[index] = obs.stamp.ns;
      }
      if (count < std::numeric_limits<std::uint16_t>::max()) ++count;
    }
  }
  for (unsigned int index : counted) {
    if (point_counts_[index] >= min_points) {
      cells.push_back({index, track_stamps ? newest_stamp_ns_[index] : observations.front().stamp.ns});
    }
    point_counts_[index] = 0;
  }
  return cells;
}

void TraversabilityLayer::touchCell(unsigned int index, double* min_x, double* min_y, double* max_x,
                                    double* max_y) const {
  unsigned int mx = 0, my = 0;
  indexToCells(index, mx, my);
  double wx = 0, wy = 0;
  mapToWorld(mx, my, wx, wy);
  touch(wx, wy, min_x, min_y, max_x, max_y);
}

void TraversabilityLayer::revoke(unsigned int index, double* min_x, double* min_y, double* max_x,
                                 double* max_y) {
  getCharMap()[index] = NO_INFORMATION;
  // The master cell must be rebuilt from the layers below.
  touchCell(index, min_x, min_y, max_x, max_y);
}

void TraversabilityLayer::updateBounds(double robot_x, double robot_y, double, double* min_x, double* min_y,
                                       double* max_x, double* max_y) {
  if (rolling_window_) {
    const double new_origin_x = robot_x - getSizeInMetersX() / 2,
                 new_origin_y = robot_y - getSizeInMetersY() / 2;
    const GridShift shift =
        computeGridShift(getOriginX(), getOriginY(), getResolution(), new_origin_x, new_origin_y);
    shiftCells(last_seen_ns_, getSizeInCellsX(), getSizeInCellsY(), shift,
               std::numeric_limits<std::int64_t>::min());
    updateOrigin(new_origin_x, new_origin_y);
  }
  useExtraBounds(min_x, min_y, max_x, max_y);
  if (!enabled_) return;

  std::vector<Observation> traversable;
  bool current = true;
  for (auto& b : traversable_buffers_) {
    b->getObservations(now(), traversable);
    current = b->isCurrent(now()) && current;
  }

  std::uint8_t* grid = getCharMap();
  // Obstacle evidence first: it vetoes clearing and revokes earlier clears.
  std::vector<unsigned int> evidence_cells;
  if (config_.clearing_policy == ClearingPolicy::RespectObstacles) {
    for (auto& b : obstacle_buffers_) {
      std::vector<Observation> of_source;
      b->getObservations(now(), of_source);
      current = b->isCurrent(now()) && current;
      const bool lidar = b->config().data_type == SourceDataType::LaserScan;
      for (const SeenCell& cell : cellsWithPoints(of_source, 1, lidar)) {
        // With clear_radius, evidence protects the same margin that clearing reaches: an obstacle
        // point is as uncertain as a traversable one, and a cell next to a rock the camera saw may
        // hold the rest of it.
        unsigned int mx = 0, my = 0;
        indexToCells(cell.index, mx, my);
        const std::size_t n = clear_offsets_.empty() ? 1 : clear_offsets_.size();
        for (std::size_t k = 0; k < n; ++k) {
          const int i = static_cast<int>(mx) + (clear_offsets_.empty() ? 0 : clear_offsets_[k].first);
          const int j = static_cast<int>(my) + (clear_offsets_.empty() ? 0 : clear_offsets_[k].second);
          if (i < 0 || j < 0 || i >= static_cast<int>(getSizeInCellsX()) ||
              j >= static_cast<int>(getSizeInCellsY()))
            continue;
          const unsigned int index = getIndex(static_cast<unsigned>(i), static_cast<unsigned>(j));
          if (evidence_[index]) continue;
          evidence_[index] = 1;
          evidence_cells.push_back(index);
          if (grid[index] != NO_INFORMATION) revoke(index, min_x, min_y, max_x, max_y);
        }
      }
    }
  }
  current_ = current;

  const auto min_points = static_cast<unsigned int>(config_.min_points_per_cell);
  const bool decay = config_.clearing_policy == ClearingPolicy::Decay;
  const std::int64_t now_ns = now().ns;
  const std::int64_t expiry_ns = msgs::Duration::fromSeconds(config_.expiry_time).ns;
  auto clearCell = [&](unsigned int index, std::int64_t stamp_ns) {
    if (evidence_[index]) return;
    // Seen when the message was taken, not now: a buffer hands its latest cloud out again and
    // again until a new one arrives.
    last_seen_ns_[index] = std::max(last_seen_ns_[index], stamp_ns);
    if (grid[index] == clear_cost_) return;
    grid[index] = clear_cost_;
    touchCell(index, min_x, min_y, max_x, max_y);
  };
  const int size_x = static_cast<int>(getSizeInCellsX()), size_y = static_cast<int>(getSizeInCellsY());
  for (const SeenCell& cell : cellsWithPoints(traversable, min_points, false)) {
    if (decay && cell.stamp_ns < now_ns - expiry_ns) continue;  // a stale message clears nothing
    if (clear_offsets_.empty()) {
      clearCell(cell.index, cell.stamp_ns);
      continue;
    }
    unsigned int mx = 0, my = 0;
    indexToCells(cell.index, mx, my);
    for (const auto& [di, dj] : clear_offsets_) {
      const int i = static_cast<int>(mx) + di, j = static_cast<int>(my) + dj;
      if (i < 0 || j < 0 || i >= size_x || j >= size_y) continue;
      clearCell(getIndex(static_cast<unsigned>(i), static_cast<unsigned>(j)), cell.stamp_ns);
    }
  }
  for (unsigned int index : evidence_cells) evidence_[index] = 0;

  if (decay) {
    const std::size_t n = last_seen_ns_.size();
    for (std::size_t index = 0; index < n; ++index) {
      if (grid[index] != NO_INFORMATION && last_seen_ns_[index] < now_ns - expiry_ns) {
        revoke(static_cast<unsigned>(index), min_x, min_y, max_x, max_y);
      }
    }
  }
}

void TraversabilityLayer::setEnabled(bool enabled) {
  if (enabled != enabled_) {
    addExtraBounds(getOriginX(), getOriginY(), getOriginX() + getSizeInMetersX(),
                   getOriginY() + getSizeInMetersY());
  }
  CostmapLayer::setEnabled(enabled);
}

void TraversabilityLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  last_modified_.clear();
  if (!enabled_) return;
  std::uint8_t* master = master_grid.getCharMap();
  const std::uint8_t* own = getCharMap();
  const unsigned int span = master_grid.getSizeInCellsX();
  for (int j = min_j; j < max_j; ++j) {
    unsigned int it = static_cast<unsigned>(j) * span + static_cast<unsigned>(min_i);
    for (int i = min_i; i < max_i; ++i, ++it) {
      if (own[it] == NO_INFORMATION) continue;
      // A cleared cell never gets a higher cost than it had (reduce on a FREE cell stays FREE).
      const std::uint8_t target = master[it] == NO_INFORMATION ? own[it] : std::min(master[it], own[it]);
      if (target != master[it]) {
        master[it] = target;
        last_modified_.push_back(it);
      }
    }
  }
}

std::vector<WorldPoint> TraversabilityLayer::lastModifiedCellCenters() const {
  std::vector<WorldPoint> centers;
  centers.reserve(last_modified_.size());
  const Costmap2D* master = layered_costmap_->getCostmap();
  for (unsigned int index : last_modified_) {
    unsigned int mx = 0, my = 0;
    master->indexToCells(index, mx, my);
    centers.push_back(master->mapToWorld(mx, my));
  }
  return centers;
}

std::size_t TraversabilityLayer::clearedCellCount() const {
  return static_cast<std::size_t>(
      std::count_if(data().begin(), data().end(), [](std::uint8_t c) { return c != NO_INFORMATION; }));
}

}  // namespace ob::costmap
