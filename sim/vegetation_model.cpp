#include "sim/vegetation_model.hpp"

#include <algorithm>
#include <cmath>

namespace ob::sim {
namespace {

constexpr double kStep = 0.05;  // [m] steps over which a sloping beam takes the stems' survival as constant
constexpr double kSumMargin = 1e-6;  // relative: a bound on a sum of steps' masses, against its rounding

//! Upper tail of the standard normal, 1 − Φ(x).
double upperTail(double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }

//! Parameter range [t0, t1] ∩ [lo, hi] where the 2-D ray o + t·u stays in the box; false if empty.
bool clipToBox(const Eigen::Vector3d& o, const Eigen::Vector3d& u, Vec2 bmin, Vec2 bmax, double& t0,
               double& t1) {
  for (int axis = 0; axis < 2; ++axis) {
    const double oa = o[axis], ua = u[axis];
    const double lo = axis == 0 ? bmin.x : bmin.y, hi = axis == 0 ? bmax.x : bmax.y;
    if (std::abs(ua) < 1e-12) {
      if (oa < lo || oa > hi) return false;
      continue;
    }
    double a = (lo - oa) / ua, b = (hi - oa) / ua;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

VegetationModel::VegetationModel(const Scene& scene) : scene_(scene) {
  for (std::size_t i = 0; i < scene.vegetation().size(); ++i) {
    all_.push_back(i);
    const VegetationVolume& v = scene.vegetation()[i];
    SurvivalTable t;
    if (v.shape == VegetationVolume::Shape::kPrism && v.height_std > 0) {
      t.z0 = v.height_min;
      t.z1 = v.height_mean + 6.0 * v.height_std;
      const int n = 1024;
      t.dz = (t.z1 - t.z0) / (n - 1);
      for (int k = 0; k < n; ++k) t.p.push_back(stemSurvival(v, t.z0 + k * t.dz));
    }
    survival_.push_back(std::move(t));
    double top = 0.0;
    if (v.shape == VegetationVolume::Shape::kEllipsoid) {
      top = v.centre.z() + v.radii.z();
    } else {
      // Stem heights are measured from the plane (the slopes), as in intervals() below.
      const Ground& g = scene.ground();
      const double ground =
          std::max({g.planeHeight(v.bbox_min.x, v.bbox_min.y), g.planeHeight(v.bbox_min.x, v.bbox_max.y),
                    g.planeHeight(v.bbox_max.x, v.bbox_min.y), g.planeHeight(v.bbox_max.x, v.bbox_max.y)});
      top = ground + (v.height_std > 0 ? v.height_mean + 6.0 * v.height_std : v.height_mean);
    }
    top_z_ = std::max(top_z_, top);
  }
}

double VegetationModel::survival(std::size_t index, double z) const {
  const VegetationVolume& v = scene_.vegetation()[index];
  if (z < v.height_min) return 1.0;
  if (v.height_std <= 0) return z < v.height_mean ? 1.0 : 0.0;
  const SurvivalTable& t = survival_[index];
  if (z >= t.z1) return 0.0;
  const double f = (z - t.z0) / t.dz;
  const auto k = static_cast<std::size_t>(f);
  const double r = f - static_cast<double>(k);
  return t.p[k] * (1 - r) + t.p[std::min(k + 1, t.p.size() - 1)] * r;
}

void VegetationModel::heightAlong(const Ray& ray, double& z0, double& dz) const {
  // Heights above the ground's plane part: a rough ground's bumps are left out (see intervals()).
  const Ground& g = scene_.ground();
  z0 = ray.origin.z() - g.planeHeight(ray.origin.x(), ray.origin.y());
  dz = ray.direction.z() - (g.slope_x * ray.direction.x() + g.slope_y * ray.direction.y());
}

double VegetationModel::LinearPiece::reach(double a, double b, double mass) const {
  // Solve A·(c·(t − a) + div/2·(t² − a²)) = mass for t: a quadratic in t.
  if (A <= 0) return b;
  const double rhs = mass / A + c * a + 0.5 * div * a * a;
  double t;
  if (std::abs(div) < 1e-15) {
    t = rhs / c;
  } else {
    t = (-c + std::sqrt(std::max(0.0, c * c + 2.0 * div * rhs))) / div;
  }
  return std::clamp(t, a, b);
}

std::vector<std::size_t> VegetationModel::near(Vec2 c, double radius) const {
  std::vector<std::size_t> out;
  const auto& vols = scene_.vegetation();
  for (std::size_t i = 0; i < vols.size(); ++i) {
    const VegetationVolume& v = vols[i];
    const double dx = std::max({v.bbox_min.x - c.x, 0.0, c.x - v.bbox_max.x});
    const double dy = std::max({v.bbox_min.y - c.y, 0.0, c.y - v.bbox_max.y});
    if (dx * dx + dy * dy <= radius * radius) out.push_back(i);
  }
  return out;
}

void VegetationModel::candidatesByAzimuth(Vec2 origin, const std::vector<std::size_t>& candidates, int bins,
                                          std::vector<std::vector<std::size_t>>& out) const {
  out.resize(static_cast<std::size_t>(bins));
  for (auto& b : out) b.clear();
  const double width = 2 * M_PI / bins;
  constexpr double kPad = 1e-6;  // [m] and [rad]: rounding in clipToBox never reaches this far
  for (std::size_t idx : candidates) {
    const VegetationVolume& v = scene_.vegetation()[idx];
    const double x0 = v.bbox_min.x - kPad, y0 = v.bbox_min.y - kPad;
    const double x1 = v.bbox_max.x + kPad, y1 = v.bbox_max.y + kPad;
    if (origin.x >= x0 && origin.x <= x1 && origin.y >= y0 && origin.y <= y1) {
      for (auto& b : out) b.push_back(idx);
      continue;
    }
    // Outside the box it subtends less than π: the corners' azimuths relative to the centre's
    // give the wedge, without a wrap.
    const double ac = std::atan2(0.5 * (y0 + y1) - origin.y, 0.5 * (x0 + x1) - origin.x);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [cx, cy] :
         {std::pair{x0, y0}, std::pair{x0, y1}, std::pair{x1, y0}, std::pair{x1, y1}}) {
      double d = std::atan2(cy - origin.y, cx - origin.x) - ac;
      d = std::remainder(d, 2 * M_PI);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    lo += ac - kPad;
    hi += ac + kPad;
    const auto k0 = static_cast<long>(std::floor((lo + M_PI) / width));
    const auto k1 = static_cast<long>(std::floor((hi + M_PI) / width));
    for (long k = k0; k <= k1; ++k) {
      const long b = ((k % bins) + bins) % bins;
      auto& list = out[static_cast<std::size_t>(b)];
      if (list.empty() || list.back() != idx) list.push_back(idx);
    }
  }
}

int VegetationModel::azimuthBin(const Eigen::Vector3d& direction, int bins) {
  const double a = std::atan2(direction.y(), direction.x());  // [−π, π]
  const int k = static_cast<int>(std::floor((a + M_PI) / (2 * M_PI / bins)));
  return std::clamp(k, 0, bins - 1);
}

double VegetationModel::stemSurvival(const VegetationVolume& v, double z) {
  if (z < v.height_min) return 1.0;
  if (v.height_std <= 0) return z < v.height_mean ? 1.0 : 0.0;
  return upperTail((z - v.height_mean) / v.height_std) /
         upperTail((v.height_min - v.height_mean) / v.height_std);
}

double VegetationModel::stemExtinction(const VegetationVolume& v, double z, double w) {
  return v.k * v.stem_density * (v.stem_width + w) * stemSurvival(v, z);
}

void VegetationModel::intervals(const Ray& ray, double limit, const std::vector<std::size_t>& candidates,
                                std::vector<Interval>& out) const {
  out.clear();
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& u = ray.direction;
  const Ground& g = scene_.ground();
  // A rising ray is above every volume beyond top_z_: cut it there (with a metre to spare, so
  // that every interval below ends where it ended without the cut, to the last bit) and the
  // boxes of far volumes fall away at the first test. Half a VLP-16's beams rise.
  if (u.z() > 1e-9) limit = std::min(limit, std::max(0.0, (top_z_ - o.z()) / u.z()) + 1.0);
  for (std::size_t idx : candidates) {
    const VegetationVolume& v = scene_.vegetation()[idx];
    double t0 = 0.0, t1 = limit;
    if (!clipToBox(o, u, v.bbox_min, v.bbox_max, t0, t1)) continue;
    if (v.shape == VegetationVolume::Shape::kEllipsoid) {
      const Eigen::Vector3d oc = (o - v.centre).cwiseQuotient(v.radii), uc = u.cwiseQuotient(v.radii);
      const double a = uc.squaredNorm(), b = 2.0 * oc.dot(uc), c = oc.squaredNorm() - 1.0;
      const double disc = b * b - 4 * a * c;
      if (disc <= 0) continue;
      const double sq = std::sqrt(disc);
      const double e0 = std::max(t0, (-b - sq) / (2 * a)), e1 = std::min(t1, (-b + sq) / (2 * a));
      if (e0 < e1) out.push_back({idx, e0, e1});
      continue;
    }
    // Stems: only where the beam is below the tallest stems. Height above the ground is linear
    // in t because it is taken above the ground's plane part: on a rough ground the stems'
    // heights are measured from the plane, not from the bumps their blades stand on (an error
    // of the order of roughness.std).
    const double top = v.height_std > 0 ? v.height_mean + 6.0 * v.height_std : v.height_mean;
    const double z0 = o.z() - g.planeHeight(o.x(), o.y());
    const double dz = u.z() - (g.slope_x * u.x() + g.slope_y * u.y());
    if (std::abs(dz) < 1e-12) {
      if (z0 >= top) continue;
    } else {
      const double t_top = (top - z0) / dz;
      if (dz > 0) {
        t1 = std::min(t1, t_top);
      } else {
        t0 = std::max(t0, t_top);
      }
      if (t0 >= t1) continue;
    }
    // Split [t0, t1] at the polygon's edge crossings and keep the pieces inside it.
    std::vector<double> cuts{t0, t1};
    const auto& poly = v.polygon;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const double ex = poly[i].x - poly[j].x, ey = poly[i].y - poly[j].y;
      const double den = u.x() * ey - u.y() * ex;
      if (std::abs(den) < 1e-15) continue;
      const double wx = poly[j].x - o.x(), wy = poly[j].y - o.y();
      const double t = (wx * ey - wy * ex) / den;
      const double s = (wx * u.y() - wy * u.x()) / den;
      if (s >= 0.0 && s <= 1.0 && t > t0 && t < t1) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double a = cuts[k], b = cuts[k + 1];
      if (b - a < 1e-9) continue;
      const double m = 0.5 * (a + b);
      if (pointInPolygon(poly, {o.x() + u.x() * m, o.y() + u.y() * m})) {
        if (!out.empty() && out.back().volume == idx && std::abs(out.back().t1 - a) < 1e-9) {
          out.back().t1 = b;
        } else {
          out.push_back({idx, a, b});
        }
      }
    }
  }
}

VegetationModel::Return VegetationModel::sampleReturn(const Ray& ray, double limit, const BeamModel& beam,
                                                      const std::vector<std::size_t>& candidates,
                                                      Rng& rng) const {
  return sampleReturn(ray, limit, beam, candidates, rng, true);
}

VegetationModel::Return VegetationModel::sampleReturnEveryStep(const Ray& ray, double limit,
                                                               const BeamModel& beam,
                                                               const std::vector<std::size_t>& candidates,
                                                               Rng& rng) const {
  return sampleReturn(ray, limit, beam, candidates, rng, false);
}

VegetationModel::Return VegetationModel::sampleReturn(const Ray& ray, double limit, const BeamModel& beam,
                                                      const std::vector<std::size_t>& candidates, Rng& rng,
                                                      bool cut_thinning) const {
  thread_local std::vector<Interval> ivs;
  intervals(ray, limit, candidates, ivs);
  Return best;
  std::exponential_distribution<double> exp1(1.0);
  double z0 = 0, dz = 0;
  heightAlong(ray, z0, dz);
  // The first return of several independent volumes is the earliest of each one's first return,
  // so every interval gets its own exponential draw.
  for (const Interval& iv : ivs) {
    if (iv.t0 >= best.distance) continue;
    double remaining = exp1(rng);
    const VegetationVolume& v = scene_.vegetation()[iv.volume];
    const double end = std::min(iv.t1, best.distance);
    // λ(t) = A(t)·(c + div·t) with c = d + w0 (stems) or λ constant (foliage). A is constant
    // for foliage and for a beam parallel to the ground; otherwise it varies with the stems'
    // height distribution and is taken constant over short steps.
    const bool stems = v.shape == VegetationVolume::Shape::kPrism;
    const double c = stems ? v.stem_width + beam.exit_diameter : 1.0;
    const double div = stems ? beam.divergence : 0.0;
    const double step = (!stems || std::abs(dz) < 1e-9) ? INFINITY : kStep;
    // A rising beam meets ever fewer stems: the survival falls with height, so no later step is
    // denser than the current one. Once the rest of the interval at the current step's density
    // could not hold the remaining mass, no later step can return and the interval is done. The
    // margin is far beyond the rounding of the steps' sum: the same returns, to the bit.
    const bool thinning = cut_thinning && step < INFINITY && dz > 0;
    for (double a = iv.t0; a < end;) {
      const double b = std::min(end, a + step);
      const double A =
          stems ? v.k * v.stem_density * survival(iv.volume, z0 + dz * 0.5 * (a + b)) : v.extinction;
      const LinearPiece piece{A, c, div};
      if (thinning && piece.integral(a, end) * (1.0 + kSumMargin) < remaining) break;
      const double mass = piece.integral(a, b);
      if (mass >= remaining) {
        best = {piece.reach(a, b, remaining), v.object_id};
        break;
      }
      remaining -= mass;
      a = b;
    }
  }
  return best;
}

double VegetationModel::opticalDepth(const Ray& ray, double limit, const BeamModel& beam) const {
  std::vector<Interval> ivs;
  intervals(ray, limit, all_, ivs);
  double z0 = 0, dz = 0;
  heightAlong(ray, z0, dz);
  double tau = 0.0;
  for (const Interval& iv : ivs) {
    const VegetationVolume& v = scene_.vegetation()[iv.volume];
    const bool stems = v.shape == VegetationVolume::Shape::kPrism;
    const double c = stems ? v.stem_width + beam.exit_diameter : 1.0;
    const double div = stems ? beam.divergence : 0.0;
    const double step = (!stems || std::abs(dz) < 1e-9) ? INFINITY : kStep;
    for (double a = iv.t0; a < iv.t1;) {
      const double b = std::min(iv.t1, a + step);
      const double A =
          stems ? v.k * v.stem_density * survival(iv.volume, z0 + dz * 0.5 * (a + b)) : v.extinction;
      tau += LinearPiece{A, c, div}.integral(a, b);
      a = b;
    }
  }
  return tau;
}

}  // namespace ob::sim
