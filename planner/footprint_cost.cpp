#include "planner/footprint_cost.hpp"

#include <algorithm>

namespace ob::planner {

double footprintCost(const costmap::Costmap2D& costmap, const costmap::Footprint& oriented) {
  std::vector<costmap::MapLocation> vertices;
  vertices.reserve(oriented.size());
  for (const auto& p : oriented) {
    costmap::MapLocation m;
    if (!costmap.worldToMap(p.x, p.y, m.x, m.y)) return costmap::LETHAL_OBSTACLE;
    vertices.push_back(m);
  }
  if (vertices.empty()) return 0.0;
  if (vertices.size() == 1) return costmap.getCost(vertices[0].x, vertices[0].y);
  std::vector<costmap::MapLocation> outline;
  costmap.polygonOutlineCells(vertices, outline);
  double cost = 0.0;
  for (const auto& c : outline) {
    cost = std::max(cost, static_cast<double>(costmap.getCost(c.x, c.y)));
    if (cost == costmap::LETHAL_OBSTACLE) break;  // nothing can be worse (FootprintCollisionChecker)
  }
  return cost;
}

double footprintCostAtPose(const costmap::Costmap2D& costmap, double x, double y, double theta,
                           const costmap::Footprint& footprint) {
  return footprintCost(costmap, costmap::transformFootprint(x, y, theta, footprint));
}

}  // namespace ob::planner
