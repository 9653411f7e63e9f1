#pragma once

#include "common/yaml_params.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::costmap {

inline constexpr const char* kDenoiseLayerType = "nav2_costmap_2d::DenoiseLayer";

//! Parameters of nav2_costmap_2d::DenoiseLayer, with Nav2's names and defaults.
struct DenoiseLayerConfig {
  bool enabled = true;
  //! Groups of LETHAL cells smaller than this are removed [cells]; <= 1 removes nothing (Nav2
  //! warns and keeps every cell).
  int minimal_group_size = 2;
  //! 4 (edge neighbours) or 8 (edge and corner neighbours); Nav2 falls back to 8 with a warning.
  int group_connectivity_type = 8;

  static DenoiseLayerConfig fromParams(const ob::YamlParams& p);
};

//! Removes salt-and-pepper noise from the master grid — nav2_costmap_2d::DenoiseLayer: inside the
//! update window, every 4- or 8-connected group of LETHAL_OBSTACLE cells with fewer than
//! minimal_group_size cells becomes FREE_SPACE. Placed after the layers that mark (and, here,
//! after the TraversabilityLayer) and before inflation, it keeps isolated sensor hits from being
//! inflated into walls. It keeps no grid of its own and works on the master grid in place.
//!
//! One deliberate difference from Nav2 (Humble and later): only LETHAL_OBSTACLE (254) is an
//! obstacle. Nav2's isBackground() also counts INSCRIBED_INFLATED_OBSTACLE (253), and
//! NO_INFORMATION (255) when the master's default value is not NO_INFORMATION, so there an
//! isolated 253 or unknown cell is set free and a lethal cell next to one is not alone. (The
//! comment in Humble's header that calls 255 the obstacle value is stale; its code is as above.)
//! The window is Nav2's: an image of its own, starting at (min_i, min_j).
class DenoiseLayer : public Layer {
 public:
  explicit DenoiseLayer(DenoiseLayerConfig config = {}) : config_(config) {}

  void reset() override { current_ = false; }
  bool isClearable() const override { return false; }
  void updateBounds(double, double, double, double*, double*, double*, double*) override {}
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;

  const DenoiseLayerConfig& config() const { return config_; }

 protected:
  void onInitialize() override;

 private:
  DenoiseLayerConfig config_;
  std::vector<unsigned int> stack_;  // scratch: flood fill
  std::vector<unsigned int> group_;  // scratch: cells of the group being measured
  std::vector<std::uint8_t> seen_;   // scratch: per window cell
};

}  // namespace ob::costmap
