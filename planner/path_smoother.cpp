#include "planner/path_smoother.hpp"

#include <cmath>

namespace ob::planner {
namespace {

double& field(msgs::Pose2D& p, int dim) { return dim == 0 ? p.x : p.y; }

//! Whether a pose may be moved to: off the map or on a cell of cost > MAX_NON_OBSTACLE (unknown
//! excepted) it may not. Costmap2D::worldToMap's arithmetic with the map's fields copied here,
//! so the sweep's per-point check is inlined (the same cells, bit for bit).
class Admissible {
 public:
  explicit Admissible(const costmap::Costmap2D* costmap) : costmap_(costmap) {
    if (costmap == nullptr) return;
    origin_x_ = costmap->getOriginX();
    origin_y_ = costmap->getOriginY();
    resolution_ = costmap->getResolution();
    size_x_ = costmap->getSizeInCellsX();
    size_y_ = costmap->getSizeInCellsY();
    cells_ = costmap->getCharMap();
  }
  bool operator()(const msgs::Pose2D& p) const {
    if (costmap_ == nullptr) return true;
    if (!(p.x >= origin_x_ && p.y >= origin_y_)) return false;
    const double fx = (p.x - origin_x_) / resolution_;
    const double fy = (p.y - origin_y_) / resolution_;
    if (!(fx < size_x_ && fy < size_y_)) return false;
    const auto mx = static_cast<unsigned int>(fx), my = static_cast<unsigned int>(fy);
    if (!(mx < size_x_ && my < size_y_)) return false;
    const std::uint8_t c = cells_[my * size_x_ + mx];
    return !(c > costmap::MAX_NON_OBSTACLE && c != costmap::NO_INFORMATION);
  }

 private:
  const costmap::Costmap2D* costmap_;
  double origin_x_ = 0.0, origin_y_ = 0.0, resolution_ = 0.0;
  unsigned int size_x_ = 0, size_y_ = 0;
  const std::uint8_t* cells_ = nullptr;
};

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
  const Admissible admissible(costmap);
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
      if (!admissible(new_path[i])) {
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
