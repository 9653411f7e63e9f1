#pragma once

#include <cstdint>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::costmap {

//! Parameters of nav2_costmap_2d::InflationLayer, with Nav2's defaults.
struct InflationLayerConfig {
  bool enabled = true;
  double inflation_radius = 0.55;         // [m] how far cost spreads from a lethal cell
  double cost_scaling_factor = 10.0;      // [1/m] decay rate of the cost outside the inscribed radius
  bool inflate_unknown = false;           // write inflation costs into NO_INFORMATION cells
  bool inflate_around_unknown = false;    // NO_INFORMATION cells are inflation sources too
  double custom_inscribed_radius = -1.0;  // [m] newer Nav2: use instead of the footprint's; < 0: off

  static InflationLayerConfig fromParams(const ob::YamlParams& params);
  void validate() const;
};

//! Spreads cost around lethal cells — nav2_costmap_2d::InflationLayer (Humble) —
//! ("nav2_costmap_2d::InflationLayer").
//!
//! A cell at distance d [cells] (between cell centres) from the nearest lethal source gets
//!   254 if d = 0; 253 if d · resolution <= inscribed radius;
//!   else (uint8) 252 · exp(−cost_scaling_factor · (d · resolution − inscribed radius)),
//! for d <= ceil(inflation_radius / resolution), and keeps max(old, cost) — except on a
//! NO_INFORMATION cell, which takes the cost only when it is >= 253 (with inflate_unknown: > 0).
//! Only cells inside the update window are written; sources up to the inflation radius outside
//! it are taken into account.
//!
//! The propagation is Humble's: a breadth-first wave from every source, in bins of increasing
//! distance, each cell inheriting the source of the neighbour that reached it first, with cached
//! distance and cost kernels. That is Nav2's cost (not always the exact Euclidean distance
//! transform: in rare cells the wave arrives from a source slightly farther than the nearest one,
//! exactly as in Nav2).
class InflationLayer : public Layer {
 public:
  explicit InflationLayer(InflationLayerConfig config = {});

  void reset() override;
  bool isClearable() const override { return false; }
  void matchSize() override;
  void onFootprintChanged() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;
  void setEnabled(bool enabled) override;

  //! Cost at `distance` [cells] from an obstacle (computeCost).
  std::uint8_t computeCost(double distance) const;
  //! The inscribed radius in use [m]: custom_inscribed_radius or the footprint's.
  double inscribedRadius() const { return inscribed_radius_; }
  //! ceil(inflation_radius / resolution) [cells].
  unsigned int cellInflationRadius() const { return cell_inflation_radius_; }
  const InflationLayerConfig& config() const { return config_; }

 protected:
  void onInitialize() override;

 private:
  //! One pending cell of the wave: its cell and the offset to the source it inherited, as an
  //! index into the signed kernels (12 bytes: the bins are the loop's memory traffic).
  struct CellData {
    unsigned int x, y, kernel;
  };

  void updateInscribedRadius();
  void computeCaches();
  //! Level (rank of the squared distance) for every offset of the cache, and the number of levels.
  unsigned int generateIntegerDistances(std::vector<unsigned int>& levels) const;

  InflationLayerConfig config_;
  double resolution_ = 0.0;        // [m/cell] of the master grid
  double inscribed_radius_ = 0.0;  // [m]
  unsigned int cell_inflation_radius_ = 0;
  unsigned int cache_length_ = 0;  // cell_inflation_radius_ + 2
  //! The cost and distance kernels over signed offsets (ox, oy) = cell - source, |ox|, |oy| <
  //! cache_length_, at (ox + cache_length_ - 1) * kernel_width_ + (oy + cache_length_ - 1): a move
  //! of the cell by one column or row is a fixed step of the index, so the wave carries the index
  //! instead of the source.
  unsigned int kernel_width_ = 0;            // 2 * cache_length_ - 1
  std::vector<std::uint8_t> kernel_costs_;   // cost at that offset
  std::vector<unsigned int> kernel_levels_;  // distance bin of that offset, kOutside past the radius
  static constexpr unsigned int kOutside = 0xFFFFFFFFu;
  std::vector<std::vector<CellData>> inflation_cells_;  // one bin per distance level
  //! Per master cell: kSeen once it got its cost, else 1 + the lowest level it is queued at in a
  //! bin not yet walked, 0 when not queued (levels past 0xFFFE are not recorded). Humble queues a cell once
  //! per neighbour and skips the later copies when it pops them; not queueing a copy that would pop after an
  //! existing one (same or higher level), nor one into a bin already walked (never popped), gives the same
  //! costs in fewer pushes.
  std::vector<std::uint16_t> state_;
  static constexpr std::uint16_t kSeen = 0xFFFF;
  bool need_reinflation_ = false;
  double last_min_x_, last_min_y_, last_max_x_, last_max_y_;  // [m] bounds of the previous update
};

}  // namespace ob::costmap
