#include "navigation/nav_interfaces.hpp"

namespace ob::navigation {

double CostmapInterface::inscribedRadius() const {
  double inscribed = 0.0, circumscribed = 0.0;
  costmap::calculateMinAndMaxDistances(footprint(), inscribed, circumscribed);
  return inscribed;
}

double CostmapInterface::circumscribedRadius() const {
  double inscribed = 0.0, circumscribed = 0.0;
  costmap::calculateMinAndMaxDistances(footprint(), inscribed, circumscribed);
  return circumscribed;
}

}  // namespace ob::navigation
