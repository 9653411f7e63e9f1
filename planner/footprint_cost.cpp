#include "planner/footprint_cost.hpp"

#include <algorithm>

namespace ob::planner {

double footprintCost(const costmap::Costmap2D& costmap, const costmap::Footprint& oriented) {
  if (oriented.empty()) return 0.0;
  // Vertices to cells first: one off the map makes the whole footprint lethal.
  constexpr std::size_t kMaxInline = 32;
  costmap::MapLocation inline_cells[kMaxInline];
  std::vector<costmap::MapLocation> heap_cells;
  costmap::MapLocation* cells = inline_cells;
  if (oriented.size() > kMaxInline) {
    heap_cells.resize(oriented.size());
    cells = heap_cells.data();
  }
  for (std::size_t i = 0; i < oriented.size(); ++i) {
    if (!costmap.worldToMap(oriented[i].x, oriented[i].y, cells[i].x, cells[i].y))
      return costmap::LETHAL_OBSTACLE;
  }
  // Max cost along each edge (FootprintCollisionChecker::lineCost), without collecting cells.
  std::uint8_t cost = 0;
  const std::uint8_t* data = costmap.getCharMap();
  auto visit = [&](unsigned int index) { cost = std::max(cost, data[index]); };
  for (std::size_t i = 0; i < oriented.size(); ++i) {
    const auto& a = cells[i];
    const auto& b = cells[(i + 1) % oriented.size()];
    costmap.raytraceLine(visit, a.x, a.y, b.x, b.y);
    if (cost == costmap::LETHAL_OBSTACLE) break;
  }
  return cost;
}

double footprintCostAtPose(const costmap::Costmap2D& costmap, double x, double y, double theta,
                           const costmap::Footprint& footprint) {
  return footprintCost(costmap, costmap::transformFootprint(x, y, theta, footprint));
}

}  // namespace ob::planner
