#pragma once
// A synthetic orchard costmap for planner tests and benchmarks: rows of tree trunks along x,
// inflated with Nav2's inflation formula, as a static map + inflation layer would give.

#include <algorithm>
#include <cmath>

#include "pipeline/costmap/costmap_2d.hpp"

namespace ob::test {

struct OrchardMapSpec {
  double size_x = 20.0;            // [m]
  double size_y = 12.0;            // [m]
  double resolution = 0.05;        // [m/cell]
  double row_spacing = 3.0;        // [m] between tree rows (rows run along x)
  double tree_spacing = 1.5;       // [m] between trunks in a row
  double first_row_y = 1.5;        // [m] from the map's lower edge
  double margin_x = 2.0;           // [m] free headland at both ends of the rows
  double trunk_radius = 0.15;      // [m]
  double inscribed_radius = 0.35;  // [m] robot's (padded) inscribed radius
  double inflation_radius = 0.7;   // [m]
  double cost_scaling_factor = 3.0;
};

//! Cost of a cell `d` metres from the nearest lethal cell (InflationLayer::computeCost).
inline std::uint8_t inflatedCost(double d, const OrchardMapSpec& s) {
  if (d <= 0.0) return costmap::LETHAL_OBSTACLE;
  if (d <= s.inscribed_radius) return costmap::INSCRIBED_INFLATED_OBSTACLE;
  if (d > s.inflation_radius) return costmap::FREE_SPACE;
  const double f = std::exp(-s.cost_scaling_factor * (d - s.inscribed_radius));
  return static_cast<std::uint8_t>((costmap::INSCRIBED_INFLATED_OBSTACLE - 1) * f);
}

//! 10 x 6 m with two tree rows and 2.5 m headlands: the small map of the planner tests.
inline OrchardMapSpec smallOrchardSpec() {
  OrchardMapSpec spec;
  spec.size_x = 10.0;
  spec.size_y = 6.0;
  spec.margin_x = 2.5;
  return spec;
}

inline costmap::Costmap2D makeOrchardMap(const OrchardMapSpec& s = {}) {
  const auto nx = static_cast<unsigned>(std::lround(s.size_x / s.resolution));
  const auto ny = static_cast<unsigned>(std::lround(s.size_y / s.resolution));
  costmap::Costmap2D map(nx, ny, s.resolution, 0.0, 0.0);
  for (double ty = s.first_row_y; ty < s.size_y - 0.5; ty += s.row_spacing) {
    for (double tx = s.margin_x; tx <= s.size_x - s.margin_x + 1e-9; tx += s.tree_spacing) {
      const int r = static_cast<int>(std::ceil((s.trunk_radius + s.inflation_radius) / s.resolution)) + 1;
      int cx = 0, cy = 0;
      map.worldToMapNoBounds(tx, ty, cx, cy);
      for (int y = std::max(0, cy - r); y <= std::min<int>(ny - 1, cy + r); ++y) {
        for (int x = std::max(0, cx - r); x <= std::min<int>(nx - 1, cx + r); ++x) {
          const auto w = map.mapToWorld(x, y);
          const double d = std::hypot(w.x - tx, w.y - ty) - s.trunk_radius;
          const std::uint8_t c = inflatedCost(std::max(0.0, d), s);
          if (c > map.getCost(x, y)) map.setCost(x, y, c);
        }
      }
    }
  }
  return map;
}

}  // namespace ob::test
