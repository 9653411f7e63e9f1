#include "pipeline/costmap/inflation_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "common/error.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

InflationLayerConfig InflationLayerConfig::fromParams(const ob::YamlParams& p) {
  InflationLayerConfig c;
  c.enabled = p.get("enabled", c.enabled);
  c.inflation_radius = getNonNegative(p, "inflation_radius", c.inflation_radius);
  c.cost_scaling_factor = getNonNegative(p, "cost_scaling_factor", c.cost_scaling_factor);
  c.inflate_unknown = p.get("inflate_unknown", c.inflate_unknown);
  c.inflate_around_unknown = p.get("inflate_around_unknown", c.inflate_around_unknown);
  c.custom_inscribed_radius = p.get("custom_inscribed_radius", c.custom_inscribed_radius);
  p.markUsed("plugin");
  checkCostmapKeys(p);
  return c;
}

void InflationLayerConfig::validate() const {
  if (!(inflation_radius >= 0.0)) {
    throw ob::UserError("InflationLayerConfig.inflation_radius: expected >= 0, got " +
                        std::to_string(inflation_radius));
  }
  if (!(cost_scaling_factor >= 0.0)) {
    throw ob::UserError("InflationLayerConfig.cost_scaling_factor: expected >= 0, got " +
                        std::to_string(cost_scaling_factor));
  }
}

InflationLayer::InflationLayer(InflationLayerConfig config)
    : config_(config),
      last_min_x_(std::numeric_limits<double>::lowest()),
      last_min_y_(std::numeric_limits<double>::lowest()),
      last_max_x_(std::numeric_limits<double>::max()),
      last_max_y_(std::numeric_limits<double>::max()) {
  config_.validate();
}

void InflationLayer::onInitialize() {
  enabled_ = config_.enabled;
  current_ = true;
  need_reinflation_ = false;
  updateInscribedRadius();
  matchSize();
}

void InflationLayer::reset() {
  matchSize();
  current_ = false;
}

void InflationLayer::setEnabled(bool enabled) {
  if (enabled != enabled_) need_reinflation_ = true;
  Layer::setEnabled(enabled);
}

void InflationLayer::updateInscribedRadius() {
  if (config_.custom_inscribed_radius >= 0.0) {
    spdlog::warn(
        "{}custom_inscribed_radius {:.3f} m replaces the footprint's inscribed radius {:.3f} m: planners "
        "that "
        "rely on the footprint no longer see a safe inscribed zone",
        logPrefix(), config_.custom_inscribed_radius, layered_costmap_->getInscribedRadius());
    inscribed_radius_ = config_.custom_inscribed_radius;
  } else {
    inscribed_radius_ = layered_costmap_->getInscribedRadius();
  }
}

void InflationLayer::matchSize() {
  const Costmap2D* costmap = layered_costmap_->getCostmap();
  resolution_ = costmap->getResolution();
  cell_inflation_radius_ = resolution_ > 0.0 ? costmap->cellDistance(config_.inflation_radius) : 0;
  computeCaches();
  state_.assign(static_cast<std::size_t>(costmap->getSizeInCellsX()) * costmap->getSizeInCellsY(), 0);
}

void InflationLayer::onFootprintChanged() {
  updateInscribedRadius();
  computeCaches();
  need_reinflation_ = true;
  if (config_.inflation_radius < inscribed_radius_) {
    spdlog::error(
        "{}the inflation radius ({:.3f} m) is smaller than the inscribed radius ({:.3f} m) of the footprint; "
        "set it at least as big to avoid collisions",
        logPrefix(), config_.inflation_radius, inscribed_radius_);
  }
}

void InflationLayer::updateBounds(double, double, double, double* min_x, double* min_y, double* max_x,
                                  double* max_y) {
  if (need_reinflation_) {
    last_min_x_ = *min_x;
    last_min_y_ = *min_y;
    last_max_x_ = *max_x;
    last_max_y_ = *max_y;
    // Everything: the footprint or a parameter changed.
    *min_x = std::numeric_limits<double>::lowest();
    *min_y = std::numeric_limits<double>::lowest();
    *max_x = std::numeric_limits<double>::max();
    *max_y = std::numeric_limits<double>::max();
    need_reinflation_ = false;
  } else {
    // The previous bounds too: cells inflated last time around now-cleared obstacles must be redone.
    const double tmp_min_x = last_min_x_, tmp_min_y = last_min_y_;
    const double tmp_max_x = last_max_x_, tmp_max_y = last_max_y_;
    last_min_x_ = *min_x;
    last_min_y_ = *min_y;
    last_max_x_ = *max_x;
    last_max_y_ = *max_y;
    *min_x = std::min(tmp_min_x, *min_x) - config_.inflation_radius;
    *min_y = std::min(tmp_min_y, *min_y) - config_.inflation_radius;
    *max_x = std::max(tmp_max_x, *max_x) + config_.inflation_radius;
    *max_y = std::max(tmp_max_y, *max_y) + config_.inflation_radius;
  }
}

std::uint8_t InflationLayer::computeCost(double distance) const {
  if (distance == 0) return LETHAL_OBSTACLE;
  if (distance * resolution_ <= inscribed_radius_) return INSCRIBED_INFLATED_OBSTACLE;
  // Cost falls off with the Euclidean distance past the inscribed radius.
  const double factor =
      std::exp(-1.0 * config_.cost_scaling_factor * (distance * resolution_ - inscribed_radius_));
  return static_cast<std::uint8_t>((INSCRIBED_INFLATED_OBSTACLE - 1) * factor);
}

void InflationLayer::computeCaches() {
  if (cell_inflation_radius_ == 0) return;
  cache_length_ = cell_inflation_radius_ + 2;
  std::vector<unsigned int> levels;
  const unsigned int level_count = generateIntegerDistances(levels);
  // Humble's kernels are one quadrant, indexed by |dx|, |dy|; these cover every sign so that the
  // wave steps through them, with the same values: the distance test of Humble's enqueue
  // (distance > cell_inflation_radius_: not queued) folded into the level.
  const int c = static_cast<int>(cache_length_) - 1;
  kernel_width_ = 2 * cache_length_ - 1;
  const std::size_t n = static_cast<std::size_t>(kernel_width_) * kernel_width_;
  kernel_costs_.assign(n, 0);
  kernel_levels_.assign(n, kOutside);
  for (int ox = -c; ox <= c; ++ox) {
    for (int oy = -c; oy <= c; ++oy) {
      const auto dx = static_cast<unsigned int>(std::abs(ox)), dy = static_cast<unsigned int>(std::abs(oy));
      const double distance = std::hypot(dx, dy);
      const std::size_t k =
          static_cast<std::size_t>(ox + c) * kernel_width_ + static_cast<std::size_t>(oy + c);
      kernel_costs_[k] = computeCost(distance);
      if (!(distance > cell_inflation_radius_)) kernel_levels_[k] = levels[dx * cache_length_ + dy];
    }
  }
  inflation_cells_.clear();
  inflation_cells_.resize(level_count + 1);
  for (auto& bin : inflation_cells_) bin.reserve(200);
}

unsigned int InflationLayer::generateIntegerDistances(std::vector<unsigned int>& levels) const {
  // Rank the offsets of the cache by squared distance: equal squared distances share a level, so
  // the wave handles all cells at one distance before any farther one.
  std::vector<std::pair<unsigned int, unsigned int>> offsets;
  offsets.reserve(static_cast<std::size_t>(cache_length_) * cache_length_);
  for (unsigned int i = 0; i < cache_length_; ++i) {
    for (unsigned int j = 0; j < cache_length_; ++j) offsets.emplace_back(i, j);
  }
  auto sq = [](const std::pair<unsigned int, unsigned int>& p) {
    return p.first * p.first + p.second * p.second;
  };
  std::sort(offsets.begin(), offsets.end(), [&](const auto& a, const auto& b) { return sq(a) < sq(b); });
  levels.assign(offsets.size(), 0);
  unsigned int level = 0;
  unsigned int last_sq = 0;
  for (const auto& p : offsets) {
    if (sq(p) != last_sq) ++level;
    levels[p.first * cache_length_ + p.second] = level;
    last_sq = sq(p);
  }
  return level;
}

void InflationLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_ || cell_inflation_radius_ == 0) return;

  std::uint8_t* master_array = master_grid.getCharMap();
  const unsigned int size_x = master_grid.getSizeInCellsX(), size_y = master_grid.getSizeInCellsY();
  if (state_.size() != static_cast<std::size_t>(size_x) * size_y) {
    spdlog::warn("{}state vector size is wrong", logPrefix());
    state_.assign(static_cast<std::size_t>(size_x) * size_y, 0);
  }
  std::fill(state_.begin(), state_.end(), 0);

  // Sources up to the inflation radius outside the window still raise costs inside it.
  const int base_min_i = min_i, base_min_j = min_j, base_max_i = max_i, base_max_j = max_j;
  const int r = static_cast<int>(cell_inflation_radius_);
  min_i = std::max(0, min_i - r);
  min_j = std::max(0, min_j - r);
  max_i = std::min(static_cast<int>(size_x), max_i + r);
  max_j = std::min(static_cast<int>(size_y), max_j + r);

  // The source's own offset (0, 0) and the kernel steps of a move by -x, -y, +x, +y.
  const unsigned int centre = (cache_length_ - 1) * kernel_width_ + (cache_length_ - 1);
  const unsigned int step_x = kernel_width_, step_y = 1;
  auto& obs_bin = inflation_cells_[0];
  for (int j = min_j; j < max_j; ++j) {
    for (int i = min_i; i < max_i; ++i) {
      const unsigned int index = master_grid.getIndex(static_cast<unsigned>(i), static_cast<unsigned>(j));
      const std::uint8_t cost = master_array[index];
      if (cost == LETHAL_OBSTACLE || (config_.inflate_around_unknown && cost == NO_INFORMATION)) {
        obs_bin.push_back({static_cast<unsigned>(i), static_cast<unsigned>(j), centre});
        state_[index] = 1;
      }
    }
  }

  std::uint16_t* const state = state_.data();
  const std::uint8_t* const kernel_costs = kernel_costs_.data();
  const unsigned int* const kernel_levels = kernel_levels_.data();
  const bool inflate_unknown = config_.inflate_unknown;
  const std::size_t total = static_cast<std::size_t>(size_x) * size_y;
  constexpr std::size_t kPrefetchAhead = 16;
  // Bins in increasing distance; a bin may grow while it is walked (new cells at the same
  // distance), so index it instead of iterating.
  for (unsigned int level = 0; level < inflation_cells_.size(); ++level) {
    auto& bin = inflation_cells_[level];
    // Humble's enqueue: a neighbour that has its cost, lies past the radius of the source, or
    // falls in a bin already walked (Humble would never pop it) is not queued; nor is a copy that
    // would pop after one already queued (same or lower level: same cost, same source first).
    auto enqueue = [&](unsigned int index, unsigned int mx, unsigned int my, unsigned int kernel) {
      const unsigned int to = kernel_levels[kernel];
      if (to == kOutside || to < level) return;
      std::uint16_t& s = state[index];
      if (s == kSeen) return;
      if (to + 1 < kSeen) {
        if (s != 0 && s <= to + 1) return;
        s = static_cast<std::uint16_t>(to + 1);
      }  // else (radii of more than ~250 cells): queue every copy, as Humble does
      inflation_cells_[to].push_back({mx, my, kernel});
    };
    for (std::size_t k = 0; k < bin.size(); ++k) {
      const CellData cell = bin[k];
      const unsigned int index = cell.y * size_x + cell.x;
      if (k + kPrefetchAhead < bin.size()) {
        // The bin's cells are scattered over the map: fetch a later cell's row and the rows
        // above and below it (its neighbours) while this one is handled.
        const CellData& ahead = bin[k + kPrefetchAhead];
        const std::size_t a = static_cast<std::size_t>(ahead.y) * size_x + ahead.x;
        __builtin_prefetch(state + a, 1);
        __builtin_prefetch(master_array + a, 1);
        if (a >= size_x) __builtin_prefetch(state + a - size_x, 1);
        if (a + size_x < total) __builtin_prefetch(state + a + size_x, 1);
      }
      if (state[index] == kSeen) continue;
      state[index] = kSeen;

      const std::uint8_t cost = kernel_costs[cell.kernel];
      const std::uint8_t old_cost = master_array[index];
      const int mx = static_cast<int>(cell.x), my = static_cast<int>(cell.y);
      if (mx >= base_min_i && my >= base_min_j && mx < base_max_i && my < base_max_j) {
        if (old_cost == NO_INFORMATION &&
            (inflate_unknown ? (cost > FREE_SPACE) : (cost >= INSCRIBED_INFLATED_OBSTACLE))) {
          master_array[index] = cost;
        } else {
          master_array[index] = std::max(old_cost, cost);
        }
      }
      if (cell.x > 0) enqueue(index - 1, cell.x - 1, cell.y, cell.kernel - step_x);
      if (cell.y > 0) enqueue(index - size_x, cell.x, cell.y - 1, cell.kernel - step_y);
      if (cell.x < size_x - 1) enqueue(index + 1, cell.x + 1, cell.y, cell.kernel + step_x);
      if (cell.y < size_y - 1) enqueue(index + size_x, cell.x, cell.y + 1, cell.kernel + step_y);
    }
  }
  for (auto& bin : inflation_cells_) bin.clear();
  current_ = true;
}

}  // namespace ob::costmap
