#include "planner/path_smoother.hpp"

#include <cmath>

namespace ob::planner {
namespace {

double& field(msgs::Pose2D& p, int dim) { return dim == 0 ? p.x : p.y; }

bool admissible(const costmap::Costmap2D* costmap, const msgs::Pose2D& p) {
  if (costmap == nullptr) return true;
  unsigned int mx = 0, my = 0;
  if (!costmap->worldToMap(p.x, p.y, mx, my)) return false;
  const std::uint8_t c = costmap->getCost(mx, my);
  return !(c > costmap::MAX_NON_OBSTACLE && c != costmap::NO_INFORMATION);
}

}  // namespace

bool PathSmoother::smooth(std::vector<msgs::Pose2D>& poses, const costmap::Costmap2D* costmap) const {
  if (params_.max_iterations <= 0) return false;
  // A grid path has no cusps: one segment, smoothed when it has more than 11 poses (smoother.cpp).
  if (poses.size() <= 11) return true;
  return smoothPass(poses, costmap, 0);
}

bool PathSmoother::smoothPass(std::vector<msgs::Pose2D>& path, const costmap::Costmap2D* costmap,
                              int refinement) const {
  std::vector<msgs::Pose2D> new_path = path;
  std::vector<msgs::Pose2D> last_path = path;
  const std::size_t n = path.size();
  int iterations = 0;
  double change = params_.tolerance;
  while (change >= params_.tolerance) {
    ++iterations;
    change = 0.0;
    if (iterations >= params_.max_iterations) {
      path = last_path;
      return false;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      for (int d = 0; d < 2; ++d) {
        const double x_i = field(path[i], d);
        double& y_i = field(new_path[i], d);
        const double y_prev = field(new_path[i - 1], d);
        const double y_next = field(new_path[i + 1], d);
        const double before = y_i;
        y_i += params_.w_data * (x_i - y_i) + params_.w_smooth * (y_next + y_prev - 2.0 * y_i);
        change += std::abs(y_i - before);
      }
      if (!admissible(costmap, new_path[i])) {
        path = last_path;
        return false;
      }
    }
    last_path = new_path;
  }
  bool ok = true;
  if (params_.do_refinement && refinement < 4) ok = smoothPass(new_path, costmap, refinement + 1);
  path = new_path;
  return ok;
}

}  // namespace ob::planner
