#include "pipeline/costmap/denoise_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

DenoiseLayerConfig DenoiseLayerConfig::fromParams(const ob::YamlParams& p) {
  DenoiseLayerConfig c;
  c.enabled = p.get("enabled", c.enabled);
  c.minimal_group_size = p.get("minimal_group_size", c.minimal_group_size);
  if (c.minimal_group_size <= 1) {
    spdlog::warn("{}:{}: {}: {}: a value of 1 or less leaves every cell as it is",
                 p.fileOf(p.keyPath("minimal_group_size")), p.line("minimal_group_size"),
                 p.keyPath("minimal_group_size"), c.minimal_group_size);
    c.minimal_group_size = 1;
  }
  c.group_connectivity_type = p.get("group_connectivity_type", c.group_connectivity_type);
  if (c.group_connectivity_type != 4 && c.group_connectivity_type != 8) {
    spdlog::warn("{}:{}: {}: {}: expected 4 or 8; using 8", p.fileOf(p.keyPath("group_connectivity_type")),
                 p.line("group_connectivity_type"), p.keyPath("group_connectivity_type"),
                 c.group_connectivity_type);
    c.group_connectivity_type = 8;
  }
  p.markUsed("plugin");
  checkCostmapKeys(p);
  return c;
}

void DenoiseLayer::onInitialize() {
  enabled_ = config_.enabled;
  current_ = true;
}

void DenoiseLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  current_ = true;
  const int sx = static_cast<int>(master_grid.getSizeInCellsX());
  const int sy = static_cast<int>(master_grid.getSizeInCellsY());
  min_i = std::max(min_i, 0);
  min_j = std::max(min_j, 0);
  max_i = std::min(max_i, sx);
  max_j = std::min(max_j, sy);
  if (config_.minimal_group_size <= 1 || min_i >= max_i || min_j >= max_j) return;

  std::uint8_t* grid = master_grid.getCharMap();
  const int w = max_i - min_i, h = max_j - min_j;
  seen_.assign(static_cast<std::size_t>(w) * h, 0);
  const bool eight = config_.group_connectivity_type == 8;
  const auto minimal = static_cast<std::size_t>(config_.minimal_group_size);
  auto local = [&](int i, int j) { return static_cast<std::size_t>(j - min_j) * w + (i - min_i); };

  for (int j = min_j; j < max_j; ++j) {
    for (int i = min_i; i < max_i; ++i) {
      const unsigned int start = static_cast<unsigned int>(j * sx + i);
      if (grid[start] != LETHAL_OBSTACLE || seen_[local(i, j)]) continue;
      // Flood fill one group inside the window (a group cut by the window's edge counts only
      // its part inside, as Nav2 labels the window as an image of its own).
      group_.clear();
      stack_.clear();
      stack_.push_back(start);
      seen_[local(i, j)] = 1;
      while (!stack_.empty()) {
        const unsigned int c = stack_.back();
        stack_.pop_back();
        group_.push_back(c);
        const int ci = static_cast<int>(c % static_cast<unsigned int>(sx));
        const int cj = static_cast<int>(c / static_cast<unsigned int>(sx));
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            if ((di == 0 && dj == 0) || (!eight && di != 0 && dj != 0)) continue;
            const int ni = ci + di, nj = cj + dj;
            if (ni < min_i || nj < min_j || ni >= max_i || nj >= max_j) continue;
            const unsigned int n = static_cast<unsigned int>(nj * sx + ni);
            if (grid[n] != LETHAL_OBSTACLE || seen_[local(ni, nj)]) continue;
            seen_[local(ni, nj)] = 1;
            stack_.push_back(n);
          }
        }
      }
      if (group_.size() < minimal) {
        for (const unsigned int c : group_) grid[c] = FREE_SPACE;
      }
    }
  }
}

}  // namespace ob::costmap
