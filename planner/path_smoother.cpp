#include "planner/path_smoother.hpp"

#include <cmath>
#include <cstddef>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ob::planner {
namespace {

[[maybe_unused]] double& field(msgs::Pose2D& p, int dim) { return dim == 0 ? p.x : p.y; }

//! Whether the points of a path may be moved to: off the map or on a cell of cost >
//! MAX_NON_OBSTACLE (unknown excepted) a point may not. The cell is Costmap2D::worldToMap's,
//! with the map's fields copied here so that the sweep's per-point check is inlined. Each point
//! remembers the cell it was last found in as an interval of (x - origin) and (y - origin) a
//! millionth of a cell inside the cell's edges, where worldToMap's rounded quotient cannot reach
//! another cell: a point that stays inside it (most do, the steps of a converging smoother are
//! tiny) gets its last answer without the two divisions.
class Admissible {
 public:
  Admissible(const costmap::Costmap2D* costmap, std::size_t points) : costmap_(costmap) {
    if (costmap == nullptr) return;
    origin_x_ = costmap->getOriginX();
    origin_y_ = costmap->getOriginY();
    resolution_ = costmap->getResolution();
    size_x_ = costmap->getSizeInCellsX();
    size_y_ = costmap->getSizeInCellsY();
    cells_ = costmap->getCharMap();
    last_.assign(points, Cell{});
  }
  bool operator()(std::size_t i, const msgs::Pose2D& p) {
    if (costmap_ == nullptr) return true;
    const double a = p.x - origin_x_, b = p.y - origin_y_;
    const Cell& last = last_[i];
    if (a >= last.a0 && a <= last.a1 && b >= last.b0 && b <= last.b1) return last.admissible;
    return lookUp(i, p);
  }
#if defined(__SSE2__)
  //! The same for point i at `xy` = (p.x, p.y), the last cell's test on both coordinates at once.
  bool operator()(std::size_t i, __m128d xy, const msgs::Pose2D& p) {
    if (costmap_ == nullptr) return true;
    const __m128d ab = _mm_sub_pd(xy, _mm_set_pd(origin_y_, origin_x_));
    const Cell& last = last_[i];
    const __m128d inside =
        _mm_and_pd(_mm_cmpge_pd(ab, _mm_loadu_pd(&last.a0)), _mm_cmple_pd(ab, _mm_loadu_pd(&last.a1)));
    if (_mm_movemask_pd(inside) == 3) return last.admissible;
    return lookUp(i, p);
  }
#endif

 private:
  //! Costmap2D::worldToMap and the cell's cost; remembers the cell.
  bool lookUp(std::size_t i, const msgs::Pose2D& p) {
    const double a = p.x - origin_x_, b = p.y - origin_y_;
    Cell& last = last_[i];
    if (!(p.x >= origin_x_ && p.y >= origin_y_)) return false;
    const double fx = a / resolution_, fy = b / resolution_;
    if (!(fx < size_x_ && fy < size_y_)) return false;
    const auto mx = static_cast<unsigned int>(fx), my = static_cast<unsigned int>(fy);
    if (!(mx < size_x_ && my < size_y_)) return false;
    const std::uint8_t c = cells_[my * size_x_ + mx];
    constexpr double kInset = 1e-6;  // [cells]; the quotient's rounding is ~1e-16 relative
    last = {(mx + kInset) * resolution_, (my + kInset) * resolution_, (mx + 1 - kInset) * resolution_,
            (my + 1 - kInset) * resolution_,
            !(c > costmap::MAX_NON_OBSTACLE && c != costmap::NO_INFORMATION)};
    return last.admissible;
  }

  struct Cell {
    double a0 = 1.0, b0 = 1.0, a1 = 0.0, b1 = 0.0;  // (x, y) - origin in [a0, a1] x [b0, b1]; empty at first
    bool admissible = false;
  };
  const costmap::Costmap2D* costmap_;
  double origin_x_ = 0.0, origin_y_ = 0.0, resolution_ = 0.0;
  unsigned int size_x_ = 0, size_y_ = 0;
  const std::uint8_t* cells_ = nullptr;
  std::vector<Cell> last_;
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
  // Smac's pass is a Gauss-Seidel loop: sweep after sweep over the interior points, each point
  // moved from its neighbours' newest values, until a sweep's summed change is below the
  // tolerance; a sweep that moves a point onto an obstacle, or the sweep limit, ends the pass with
  // the path of the sweep before. One sweep is a chain of dependent additions (~14 cycles a
  // point), so kInFlight sweeps run together here, sweep k + j one point behind sweep k + j - 1
  // (it needs that sweep's value of its right-hand neighbour). Every point gets the very
  // arithmetic, in the same order, that the one-sweep-at-a-time loop gives it, and every sweep's
  // change is summed in point order; the ends (converged, inadmissible, limit) are decided after
  // the round in sweep order, and a sweep that should not have run is undone from the values it
  // overwrote. GridSearch.PipelinedSmootherIsTheOneSweepAtATimeLoop checks it bit for bit.
  constexpr int kInFlight = 4;
  const std::size_t n = path.size();
  std::vector<msgs::Pose2D> new_path = path;
  Admissible admissible(costmap, n);
  const double w_data = params_.w_data, w_smooth = params_.w_smooth;
#if defined(__SSE2__)
  static_assert(offsetof(msgs::Pose2D, y) == offsetof(msgs::Pose2D, x) + sizeof(double));
  const __m128d w_data_2 = _mm_set1_pd(w_data), w_smooth_2 = _mm_set1_pd(w_smooth), two_2 = _mm_set1_pd(2.0);
  const __m128d sign_2 = _mm_set1_pd(-0.0);
#endif
  // overwritten[(j * n + p) * 2 + d]: coordinate d of point p before sweep k + j moved it, i.e.
  // after sweep k + j - 1.
  std::vector<double> overwritten(static_cast<std::size_t>(kInFlight) * n * 2);
  std::size_t reached[kInFlight] = {};  // points 1..reached[j] moved by sweep k + j
  int depth = 0;
  // Puts back the path after sweep k + m of this round (m = -1: after the round's previous sweep).
  auto restoreAfter = [&](int m) {
    const int j = m + 1;
    if (j >= depth) return;
    for (std::size_t p = 1; p <= reached[j]; ++p) {
      const double* o = &overwritten[(static_cast<std::size_t>(j) * n + p) * 2];
      new_path[p].x = o[0];
      new_path[p].y = o[1];
    }
  };
  int k = 1;  // the round's first sweep, counted from 1 as Smac counts its iterations
  for (;;) {
    depth = 0;  // sweeps of this round: those the sweep limit lets start
    while (depth < kInFlight && k + depth < params_.max_iterations) ++depth;
    double change[kInFlight] = {};
    int active = depth;  // sweeps k .. k + active - 1 still moving points
    int failed = -1;     // the sweep that moved a point onto an obstacle
    for (int j = 0; j < kInFlight; ++j) reached[j] = 0;
    // Sweep j moves point i = t - j at step t, after sweep j - 1 has moved point i + 1. False
    // when the point may not go there: that sweep and the later ones (they read its values) stop.
    auto move = [&](int j, std::size_t i, double& sweep_change) {
      double* o = &overwritten[(static_cast<std::size_t>(j) * n + i) * 2];
#if defined(__SSE2__)
      // x and y side by side (Pose2D's first two fields): the same IEEE operations on each lane
      // as the scalar lines below, and the change added x first, then y.
      const __m128d x_i = _mm_loadu_pd(&path[i].x);
      const __m128d before = _mm_loadu_pd(&new_path[i].x);
      const __m128d y_prev = _mm_loadu_pd(&new_path[i - 1].x);
      const __m128d y_next = _mm_loadu_pd(&new_path[i + 1].x);
      const __m128d pull = _mm_mul_pd(w_data_2, _mm_sub_pd(x_i, before));
      const __m128d bend =
          _mm_mul_pd(w_smooth_2, _mm_sub_pd(_mm_add_pd(y_next, y_prev), _mm_mul_pd(two_2, before)));
      const __m128d moved = _mm_add_pd(before, _mm_add_pd(pull, bend));
      _mm_storeu_pd(o, before);
      _mm_storeu_pd(&new_path[i].x, moved);
      const __m128d step = _mm_andnot_pd(sign_2, _mm_sub_pd(moved, before));
      sweep_change += _mm_cvtsd_f64(step);
      sweep_change += _mm_cvtsd_f64(_mm_unpackhi_pd(step, step));
#else
      for (int d = 0; d < 2; ++d) {
        const double x_i = field(path[i], d);
        double& y_i = field(new_path[i], d);
        const double y_prev = field(new_path[i - 1], d);
        const double y_next = field(new_path[i + 1], d);
        const double before = y_i;
        o[d] = before;
        y_i += w_data * (x_i - y_i) + w_smooth * (y_next + y_prev - 2.0 * y_i);
        sweep_change += std::abs(y_i - before);
      }
#endif
      reached[j] = i;
#if defined(__SSE2__)
      if (admissible(i, moved, new_path[i])) return true;
#else
      if (admissible(i, new_path[i])) return true;
#endif
      failed = j;
      active = j;
      return false;
    };
    // Any step: the sweeps that have a point to move at step t.
    auto anyStep = [&](std::size_t t) {
      for (int j = 0; j < active; ++j) {
        if (t < static_cast<std::size_t>(j) + 1) break;  // this sweep and the later ones: not started
        const std::size_t i = t - static_cast<std::size_t>(j);
        if (i + 1 >= n) continue;  // this sweep is done
        if (!move(j, i, change[j])) break;
      }
    };
    std::size_t t = 1;
    for (; t < static_cast<std::size_t>(kInFlight) && t + 1 < n + static_cast<std::size_t>(active); ++t)
      anyStep(t);
    if (active == kInFlight) {
      // The steady part: every sweep has a point to move, the changes summed in registers.
      double sums[kInFlight];
      for (int j = 0; j < kInFlight; ++j) sums[j] = change[j];
      bool stopped = false;
      for (; !stopped && t + 1 < n; ++t) {
#pragma GCC unroll 8
        for (int j = 0; j < kInFlight; ++j) {
          if (!move(j, t - static_cast<std::size_t>(j), sums[j])) {
            stopped = true;
            break;
          }
        }
      }
      for (int j = 0; j < kInFlight; ++j) change[j] = sums[j];
    }
    for (; t + 1 < n + static_cast<std::size_t>(active); ++t) anyStep(t);
    // The ends, in sweep order, as the loop meets them.
    for (int j = 0; j <= depth; ++j) {
      if (j == depth) {
        if (depth < kInFlight) {  // the next sweep would pass the limit
          restoreAfter(j - 1);
          path = new_path;
          return false;
        }
        break;  // every sweep of the round went on: the next round
      }
      if (j == failed) {
        restoreAfter(j - 1);
        path = new_path;
        return false;
      }
      if (change[j] < params_.tolerance) {
        restoreAfter(j);
        bool ok = true;
        if (params_.do_refinement && refinement < 4) ok = smoothPass(new_path, costmap, refinement + 1);
        path = new_path;
        return ok;
      }
    }
    k += depth;
  }
}

}  // namespace ob::planner
