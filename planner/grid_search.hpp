#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/costmap/costmap_2d.hpp"

namespace ob::planner {

//! Collision test of one cell for a circular robot on an inflated costmap, as Smac 2D's
//! GridCollisionChecker with a radius footprint: a cell collides when its cost is INSCRIBED or
//! LETHAL, or when it is NO_INFORMATION and unknown space may not be traversed.
class GridCollisionChecker {
 public:
  GridCollisionChecker(const costmap::Costmap2D& costmap, bool allow_unknown)
      : costmap_(costmap), allow_unknown_(allow_unknown) {}

  bool inCollision(unsigned int index) const {
    const std::uint8_t c = costmap_.getCost(index);
    if (c == costmap::NO_INFORMATION) return !allow_unknown_;
    return c >= costmap::INSCRIBED_INFLATED_OBSTACLE;
  }
  bool inCollision(unsigned int mx, unsigned int my) const { return inCollision(costmap_.getIndex(mx, my)); }
  const costmap::Costmap2D& costmap() const { return costmap_; }
  bool allowUnknown() const { return allow_unknown_; }

 private:
  const costmap::Costmap2D& costmap_;
  bool allow_unknown_;
};

//! How a move into a cell is priced.
enum class TravelCostModel {
  //! Smac 2D (node_2d.cpp): (1 + cost_travel_multiplier * cost / 252), times sqrt(2) on diagonals.
  kSmac,
  //! NavFn (navfn.cpp setCostmap): COST_NEUTRAL + COST_FACTOR * cost = 50 + 0.8 * cost per cell
  //! (unknown -> 253 when allowed), times sqrt(2) on diagonals.
  kNavFn,
};

//! What to do when the goal itself cannot be reached.
enum class ToleranceMode {
  //! Smac: the queued cell closest to the goal (Euclidean, [cells]) if closer than `tolerance`;
  //! once such a cell exists the search goes on for max_on_approach_iterations more expansions.
  kBestHeuristic,
  //! NavFn: after the search space is exhausted, the reached cell nearest to the goal inside the
  //! square goal ± tolerance.
  kNearestReached,
};

struct GridSearchParams {
  TravelCostModel cost_model = TravelCostModel::kSmac;
  bool use_heuristic = true;            // A* with the octile heuristic; false: Dijkstra
  double cost_travel_multiplier = 1.0;  // Smac's cost penalty, >= 0
  long max_iterations = 1000000;        // expansions; <= 0: no limit
  //! [s] wall clock, checked as Smac's AStarAlgorithm::createPath checks it: before the first
  //! expansion and then every `timing_interval` expansions, the search ends once the time spent is
  //! >= this, so a value <= 0 ends every search before its first expansion. Infinity: no limit.
  double max_planning_time = 2.0;
  long timing_interval = 5000;  // expansions between clock reads (Smac's _timing_interval), >= 1
  double tolerance = 0.0;       // [cells]
  ToleranceMode tolerance_mode = ToleranceMode::kBestHeuristic;
  long max_on_approach_iterations = 1000;  // kBestHeuristic only; <= 0: no limit
  bool treat_start_as_free = false;        // NavFn clears the robot's cell before planning
};

enum class GridSearchStatus {
  kReachedGoal,
  kWithinTolerance,  //!< ended at a cell near the goal (tolerance)
  kStartInCollision,
  kGoalInCollision,  //!< goal collides and no cell within tolerance was reached
  kExhausted,        //!< every reachable cell expanded, goal not among them
  kIterationLimit,
  kTimeLimit,
};

struct GridSearchResult {
  GridSearchStatus status = GridSearchStatus::kExhausted;
  std::vector<costmap::MapLocation> cells;  // start first; empty unless a path was found
  long expansions = 0;                      // cells taken off the open list and expanded
  double cost = 0.0;                        // accumulated travel cost of `cells` (model units)
};

//! The search core: 8-connected A* / Dijkstra over the cells of a costmap, given a collision
//! checker (nav2_smac_planner's AStarAlgorithm<Node2D> apart from its ROS wrapper). It knows
//! nothing of parameters files or world coordinates; the wrappers (SmacPlanner2D, NavfnPlanner)
//! do. Buffers are kept between calls, so one object should plan on maps of one size.
class GridSearch {
 public:
  GridSearchResult search(const GridCollisionChecker& checker, costmap::MapLocation start,
                          costmap::MapLocation goal, const GridSearchParams& params);

  //! Cost of one move into a cell of cost `cell_cost` (diagonal or not) under `model`.
  static double stepCost(TravelCostModel model, double cost_travel_multiplier, std::uint8_t cell_cost,
                         bool diagonal);
  //! Smallest cost of a straight move of one cell under `model` (the heuristic's scale).
  static double minStepCost(TravelCostModel model);
  //! Octile distance between two cells [cells]: the shortest 8-connected path in free space.
  static double octileDistance(int dx, int dy);

 private:
  //! An open-list entry. The order (smallest f first; among equal f the larger g; then the
  //! smaller index) is one unsigned 64-bit comparison, the index deciding only equal keys: f and
  //! g are float keys (as Smac's nodes; the accumulated costs themselves stay double in cells_),
  //! non-negative, so their bit patterns order as the values do; key = f's bits above the
  //! complement of g's. The heap's sift-down picks a child with mask selects on it (grid_search.cpp
  //! firstOf), where the float three-way comparison compiled to unpredictable branches.
  struct QueueEntry {
    std::uint64_t key;
    unsigned int index;
  };
  static QueueEntry makeEntry(float f, float g, unsigned int index);
  //! a pops before b.
  static bool before(const QueueEntry& a, const QueueEntry& b) {
    return (a.key < b.key) | ((a.key == b.key) & (a.index < b.index));
  }
  //! Search state of one cell, together so that a neighbour costs one cache line.
  struct CellState {
    double g;             // accumulated cost from the start
    int parent;           // cell index, -1 at the start
    std::uint32_t stamp;  // == generation_: the fields are valid for this search
  };
  void prepare(std::size_t cells);
  bool seen(unsigned int i) const { return cells_[i].stamp == generation_; }
  //! The open list: an indexed 4-ary min-heap with decrease-key, so a cell is queued at most
  //! once (a lazy queue holds every improvement, several times the open set on costly maps).
  void heapPushOrDecrease(const QueueEntry& e);
  QueueEntry heapPop();
  void heapSiftDown(std::size_t i, const QueueEntry& e);
  void heapPlace(std::size_t i, const QueueEntry& e) {
    heap_[i] = e;
    heap_pos_[e.index] = static_cast<int>(i);
  }

  std::vector<CellState> cells_;
  //! Per cell, valid where the stamp is current: position in heap_, kNotQueued (never reached in
  //! this search), or kClosed (expanded). Apart from cells_ because the heap updates it on every
  //! move: a small array stays in cache.
  std::vector<int> heap_pos_;
  static constexpr int kNotQueued = -1;
  static constexpr int kClosed = -2;
  std::vector<QueueEntry> heap_;
  std::uint32_t generation_ = 0;
};

}  // namespace ob::planner
