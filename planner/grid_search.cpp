#include "planner/grid_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace ob::planner {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

std::uint32_t floatBits(float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

double navfnCellCost(std::uint8_t c) {
  // navfn.cpp setCostmap: c < 253 -> 50 + 0.8 c (capped at 253); unknown, when allowed, -> 253.
  if (c == costmap::NO_INFORMATION) return 253.0;
  const double v = 50.0 + 0.8 * c;
  return std::min(v, 253.0);
}

}  // namespace

double GridSearch::octileDistance(int dx, int dy) {
  const double ax = std::abs(dx), ay = std::abs(dy);
  return std::max(ax, ay) + (kSqrt2 - 1.0) * std::min(ax, ay);
}

double GridSearch::stepCost(TravelCostModel model, double cost_travel_multiplier, std::uint8_t cell_cost,
                            bool diagonal) {
  const double length = diagonal ? kSqrt2 : 1.0;
  if (model == TravelCostModel::kNavFn) return length * navfnCellCost(cell_cost);
  return length * (1.0 + cost_travel_multiplier * static_cast<double>(cell_cost) / 252.0);
}

GridSearch::QueueEntry GridSearch::makeEntry(float f, float g, unsigned int index) {
  // f, g >= 0 (+0.0 at the start), so the bits order as the floats: a larger g gives a smaller
  // complement.
  return {(static_cast<std::uint64_t>(floatBits(f)) << 32) | ~floatBits(g), index};
}

double GridSearch::minStepCost(TravelCostModel model) {
  return model == TravelCostModel::kNavFn ? 50.0 : 1.0;
}

void GridSearch::prepare(std::size_t cells) {
  if (cells_.size() != cells) {
    cells_.assign(cells, CellState{0.0, -1, 0});
    heap_pos_.assign(cells, kNotQueued);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: every stamp could look current
    for (auto& c : cells_) c.stamp = 0;
    generation_ = 1;
  }
  heap_.clear();
}

// The open list's order: smallest f first; among equal f the larger g (the cell further along),
// which keeps A* from fanning out over the many equal-f cells of open space; fully ordered by
// index last, so the result never depends on the heap's internals (before()).
void GridSearch::heapPushOrDecrease(const QueueEntry& e) {
  const int pos = heap_pos_[e.index];
  std::size_t i = 0;
  if (pos < 0) {
    i = heap_.size();
    heap_.push_back(e);
  } else {
    i = static_cast<std::size_t>(pos);  // a cheaper way to a queued cell
  }
  const std::size_t from = i;
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(e, heap_[parent])) break;
    heapPlace(i, heap_[parent]);
    i = parent;
  }
  if (i == from && pos >= 0) {
    // Its f did not drop below its parent's; with float keys an equal f and a smaller g can
    // even rank it lower than before: restore the order below it too.
    heapSiftDown(i, e);
    return;
  }
  heapPlace(i, e);
}

namespace {

//! Of heap entries a and b, the one that pops first, as a mask select: which child is smallest
//! is data, unpredictable, and a branch here costs more than the comparison. Equal keys are rare
//! (then the index decides).
template <class E>
std::size_t firstOf(const E* h, std::size_t a, std::size_t b) {
  bool b_first = h[b].key < h[a].key;
  if (__builtin_expect(h[b].key == h[a].key, 0)) b_first = h[b].index < h[a].index;
  const std::size_t mask = std::size_t{0} - static_cast<std::size_t>(b_first);
  return a ^ ((a ^ b) & mask);
}

}  // namespace

void GridSearch::heapSiftDown(std::size_t i, const QueueEntry& e) {
  const std::size_t n = heap_.size();
  const QueueEntry* const h = heap_.data();
  while (true) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    if (first + 4 <= n) {
      best = firstOf(h, firstOf(h, first, first + 1), firstOf(h, first + 2, first + 3));
    } else {
      for (std::size_t c = first + 1; c < n; ++c) best = firstOf(h, best, c);
    }
    if (!before(h[best], e)) break;
    heapPlace(i, h[best]);
    i = best;
  }
  heapPlace(i, e);
}

GridSearch::QueueEntry GridSearch::heapPop() {
  const QueueEntry top = heap_.front();
  heap_pos_[top.index] = kClosed;
  const QueueEntry last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) heapSiftDown(0, last);
  return top;
}

// One function on purpose (~170 lines): like Smac's AStarAlgorithm::createPath it is the search
// loop with its start/goal checks, tolerance bookkeeping and back-tracking in one place, and the
// loop is the planner's hot path, where the locals stay in registers.
GridSearchResult GridSearch::search(const GridCollisionChecker& checker, costmap::MapLocation start,
                                    costmap::MapLocation goal, const GridSearchParams& params) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const costmap::Costmap2D& map = checker.costmap();
  const int nx = static_cast<int>(map.getSizeInCellsX());
  const int ny = static_cast<int>(map.getSizeInCellsY());
  GridSearchResult result;
  prepare(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));

  const unsigned int start_i = map.getIndex(start.x, start.y);
  const unsigned int goal_i = map.getIndex(goal.x, goal.y);
  const bool goal_blocked = checker.inCollision(goal_i);
  if (!params.treat_start_as_free && checker.inCollision(start_i)) {
    result.status = GridSearchStatus::kStartInCollision;
    return result;
  }
  if (goal_blocked && params.tolerance < 1e-3) {
    result.status = GridSearchStatus::kGoalInCollision;
    return result;
  }

  const double h_scale = params.use_heuristic ? minStepCost(params.cost_model) : 0.0;
  auto heuristic = [&](int x, int y) {
    return h_scale * octileDistance(static_cast<int>(goal.x) - x, static_cast<int>(goal.y) - y);
  };
  // Smac's "best heuristic" node: the queued cell nearest the goal (Euclidean, cells). Squared
  // distances in integer cells: same order, no square root in the loop.
  long best_distance2 = std::numeric_limits<long>::max();
  int best_index = -1;
  auto note_distance = [&](unsigned int index, int x, int y) {
    const long dx = static_cast<long>(goal.x) - x, dy = static_cast<long>(goal.y) - y;
    const long d2 = dx * dx + dy * dy;
    if (d2 < best_distance2) {
      best_distance2 = d2;
      best_index = static_cast<int>(index);
    }
  };
  const double tolerance2 = params.tolerance * params.tolerance;
  auto within_tolerance = [&] { return static_cast<double>(best_distance2) < tolerance2; };

  // Step costs by cell cost, straight and diagonal, infinite where the checker says collision:
  // the model and the checker are fixed for the search, so one look-up per neighbour does both.
  const double inf = std::numeric_limits<double>::infinity();
  double step_cost[2][256];
  for (int c = 0; c < 256; ++c) {
    const auto cost = static_cast<std::uint8_t>(c);
    const bool blocked = cost == costmap::NO_INFORMATION ? !checker.allowUnknown()
                                                         : cost >= costmap::INSCRIBED_INFLATED_OBSTACLE;
    step_cost[0][c] = blocked ? inf : stepCost(params.cost_model, params.cost_travel_multiplier, cost, false);
    step_cost[1][c] = blocked ? inf : stepCost(params.cost_model, params.cost_travel_multiplier, cost, true);
  }
  const std::uint8_t* cost_of = map.getCharMap();

  auto push = [&](unsigned int index, double g, int x, int y) {
    heapPushOrDecrease(makeEntry(static_cast<float>(g + heuristic(x, y)), static_cast<float>(g), index));
  };
  cells_[start_i] = CellState{0.0, -1, generation_};
  heap_pos_[start_i] = kNotQueued;
  push(start_i, 0.0, static_cast<int>(start.x), static_cast<int>(start.y));
  note_distance(start_i, static_cast<int>(start.x), static_cast<int>(start.y));

  // Neighbour order as node_2d.cpp: the cardinal moves, then the diagonals.
  static constexpr int kDx[8] = {-1, 1, 0, 0, -1, 1, -1, 1};
  static constexpr int kDy[8] = {0, 0, -1, 1, -1, -1, 1, 1};

  int offset[8];  // index step of each neighbour move
  for (int k = 0; k < 8; ++k) offset[k] = kDy[k] * nx + kDx[k];
  CellState* const cells = cells_.data();  // sized by prepare(), fixed during the search
  int* const heap_pos = heap_pos_.data();
  const std::uint32_t generation = generation_;

  const long max_iterations =
      params.max_iterations > 0 ? params.max_iterations : std::numeric_limits<long>::max();
  const long max_approach = params.max_on_approach_iterations > 0 ? params.max_on_approach_iterations
                                                                  : std::numeric_limits<long>::max();
  const bool smac_tolerance =
      params.tolerance_mode == ToleranceMode::kBestHeuristic && params.tolerance > 0.0;
  const long timing_interval = std::max(1L, params.timing_interval);
  long approach_iterations = 0;
  int end_index = -1;
  GridSearchStatus end_status = GridSearchStatus::kExhausted;

  while (!heap_.empty()) {
    if (result.expansions >= max_iterations) {
      end_status = GridSearchStatus::kIterationLimit;
      break;
    }
    if (params.max_planning_time < std::numeric_limits<double>::infinity() &&
        result.expansions % timing_interval == 0 &&
        std::chrono::duration<double>(Clock::now() - t0).count() >= params.max_planning_time) {
      end_status = GridSearchStatus::kTimeLimit;
      break;
    }
    const QueueEntry top = heapPop();
    const CellState& current = cells_[top.index];  // heapPop() marked it closed
    ++result.expansions;
    if (!heap_.empty()) {
      // Most often the next cell to expand: fetch its neighbourhood (the rows above, at and
      // below it) while this one's neighbours are handled.
      const std::size_t next = heap_.front().index;
      const std::size_t row = static_cast<std::size_t>(nx);
      for (const std::size_t i : {next - row - 1, next - 1, next + row - 1}) {
        if (i + 2 < cells_.size()) {
          __builtin_prefetch(&cells_[i], 1);
          __builtin_prefetch(&cells_[i + 2], 1);
          __builtin_prefetch(&heap_pos_[i], 1);
        }
      }
    }

    if (top.index == goal_i) {
      end_index = static_cast<int>(goal_i);
      end_status = GridSearchStatus::kReachedGoal;
      break;
    }
    if (smac_tolerance && within_tolerance()) {
      if (++approach_iterations >= max_approach) {
        end_index = best_index;
        end_status = GridSearchStatus::kWithinTolerance;
        break;
      }
    }

    const int x = static_cast<int>(top.index % static_cast<unsigned int>(nx));
    const int y = static_cast<int>(top.index / static_cast<unsigned int>(nx));
    // Locals, not members: the heap's stores could alias them, and they would be reloaded.
    const double g_here = current.g;
    const bool interior = x > 0 && y > 0 && x < nx - 1 && y < ny - 1;  // all 8 neighbours on the map
    for (int k = 0; k < 8; ++k) {
      const int cx = x + kDx[k], cy = y + kDy[k];
      if (!interior && (cx < 0 || cy < 0 || cx >= nx || cy >= ny)) continue;
      const unsigned int ci = top.index + static_cast<unsigned int>(offset[k]);
      const double step = step_cost[k >= 4][cost_of[ci]];
      if (step == inf) continue;  // GridCollisionChecker::inCollision
      CellState& next = cells[ci];
      const bool fresh = next.stamp != generation;
      if (!fresh && heap_pos[ci] == kClosed) continue;
      const double g = g_here + step;
      if (fresh || g < next.g) {
        next.g = g;
        next.parent = static_cast<int>(top.index);
        if (fresh) {
          next.stamp = generation;
          heap_pos[ci] = kNotQueued;
        }
        push(ci, g, cx, cy);
        note_distance(ci, cx, cy);
      }
    }
  }

  if (end_index < 0) {
    if (params.tolerance > 0.0 && params.tolerance_mode == ToleranceMode::kBestHeuristic &&
        within_tolerance() && best_index >= 0) {
      // Smac: out of options (or budget), return the queued cell nearest the goal.
      end_index = best_index;
      end_status = GridSearchStatus::kWithinTolerance;
    } else if (params.tolerance > 0.0 && params.tolerance_mode == ToleranceMode::kNearestReached &&
               end_status == GridSearchStatus::kExhausted) {
      // NavFn: nearest reached cell inside the square goal +- tolerance.
      const int r = static_cast<int>(std::floor(params.tolerance));
      double best = std::numeric_limits<double>::max();
      for (int cy = std::max(0, static_cast<int>(goal.y) - r);
           cy <= std::min(ny - 1, static_cast<int>(goal.y) + r); ++cy) {
        for (int cx = std::max(0, static_cast<int>(goal.x) - r);
             cx <= std::min(nx - 1, static_cast<int>(goal.x) + r); ++cx) {
          const unsigned int ci = static_cast<unsigned int>(cy * nx + cx);
          if (!seen(ci) || heap_pos_[ci] != kClosed) continue;
          const double d2 =
              std::pow(cx - static_cast<int>(goal.x), 2) + std::pow(cy - static_cast<int>(goal.y), 2);
          if (d2 < best) {
            best = d2;
            end_index = static_cast<int>(ci);
          }
        }
      }
      if (end_index >= 0) end_status = GridSearchStatus::kWithinTolerance;
    }
  }

  if (end_index < 0) {
    result.status = (goal_blocked && end_status == GridSearchStatus::kExhausted)
                        ? GridSearchStatus::kGoalInCollision
                        : end_status;
    return result;
  }
  result.status = end_status;
  result.cost = cells_[static_cast<unsigned int>(end_index)].g;
  for (int i = end_index; i >= 0; i = cells_[static_cast<unsigned int>(i)].parent) {
    costmap::MapLocation cell;
    map.indexToCells(static_cast<unsigned int>(i), cell.x, cell.y);
    result.cells.push_back(cell);
  }
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

}  // namespace ob::planner
