#include "sim/ground_truth.hpp"

#include <algorithm>
#include <cmath>

namespace ob::sim {
GroundTruth::GroundTruth(const Scene& scene) {
  const Ground& g = scene.ground();
  bounds_.min = g.min;
  bounds_.max = g.max;
  bounds_.z_min = g.minHeight();
  bounds_.z_max = g.rough() ? g.maxHeight() : bounds_.z_min;
  for (const SceneObject& o : scene.objects()) {
    objects_.push_back(o.info);
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
    for (const Vec2& p : o.info.footprint) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const Vec2 c{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
    centre_.push_back(c);
    double r = 0.0;
    for (const Vec2& p : o.info.footprint) r = std::max(r, std::hypot(p.x - c.x, p.y - c.y));
    radius_.push_back(r);
    if (o.info.group == kGroupSolid && o.info.footprint.size() >= 3) solid_.push_back(objects_.size() - 1);
    bounds_.z_max = std::max(bounds_.z_max, o.info.pose.position.z + o.info.height);
  }
}

const ObjectInfo* GroundTruth::object(std::uint32_t id) const {
  if (id == 0 || id > objects_.size()) return nullptr;
  return &objects_[id - 1];
}

SolidRaster GroundTruth::rasterizeSolids(double origin_x, double origin_y, unsigned size_x, unsigned size_y,
                                         double resolution, bool include_hidden) const {
  SolidRaster r;
  r.origin_x = origin_x;
  r.origin_y = origin_y;
  r.resolution = resolution;
  r.size_x = size_x;
  r.size_y = size_y;
  r.cells.assign(static_cast<std::size_t>(size_x) * size_y, 0);
  for (std::size_t k : solid_) {
    const ObjectInfo& o = objects_[k];
    if (!include_hidden && o.hidden) continue;
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
    for (const Vec2& p : o.footprint) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const long i0 = std::max(0L, static_cast<long>(std::floor((lo.x - origin_x) / resolution)));
    const long j0 = std::max(0L, static_cast<long>(std::floor((lo.y - origin_y) / resolution)));
    const long i1 = std::min(static_cast<long>(size_x) - 1,
                             static_cast<long>(std::floor((hi.x - origin_x) / resolution)));
    const long j1 = std::min(static_cast<long>(size_y) - 1,
                             static_cast<long>(std::floor((hi.y - origin_y) / resolution)));
    for (long j = j0; j <= j1; ++j) {
      for (long i = i0; i <= i1; ++i) {
        std::uint32_t& cell = r.cells[static_cast<std::size_t>(j) * size_x + static_cast<std::size_t>(i)];
        if (cell != 0) continue;  // objects come in id order: the lowest id keeps the cell
        const double x0 = origin_x + i * resolution, y0 = origin_y + j * resolution;
        const std::vector<Vec2> square{
            {x0, y0}, {x0 + resolution, y0}, {x0 + resolution, y0 + resolution}, {x0, y0 + resolution}};
        if (convexOverlap(o.footprint, square)) cell = o.id;
      }
    }
  }
  return r;
}

double GroundTruth::minClearance(const msgs::Pose2D& pose, const std::vector<Vec2>& footprint,
                                 std::uint32_t* nearest) const {
  std::vector<Vec2> fp;
  fp.reserve(footprint.size());
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double fr = 0.0;
  for (const Vec2& p : footprint) {
    fp.push_back({pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y});
    fr = std::max(fr, std::hypot(p.x, p.y));
  }
  double best = INFINITY;
  std::uint32_t best_id = 0;
  for (std::size_t k : solid_) {
    // Bounding circles give a lower bound on the distance: skip what cannot beat the best.
    const double lower = std::hypot(centre_[k].x - pose.x, centre_[k].y - pose.y) - radius_[k] - fr;
    if (lower >= best) continue;
    const double d = convexDistance(fp, objects_[k].footprint);
    if (d < best) {
      best = d;
      best_id = objects_[k].id;
    }
  }
  if (nearest) *nearest = best_id;
  return best;
}

}  // namespace ob::sim
