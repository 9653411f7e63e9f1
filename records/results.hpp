#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/detection_metrics.hpp"

namespace ob::records {

//! How a goal ended: reached, aborted by the navigator (or, in static mode, no plan), or the run
//! failed (crashed, bad input); not_run marks a summary.csv row of a run an interrupt left out.
enum class Outcome { kSucceeded, kAborted, kError, kNotRun };
//! How a scenario is run: the robot drives its goals, or stands at its start while the costmaps
//! fill and the global planner runs once (the paper's Fig. 8).
enum class RunMode { kClosedLoop, kStatic };
//! The TraversabilityLayer's `clearing_policy` (the same names as costmap::ClearingPolicy; a test
//! in tests/runner checks that the two lists agree).
enum class ClearingPolicy { kClear, kReduce, kRespectObstacles, kDecay };

// Text forms, as runs.jsonl, summary.csv, scenario and thresholds files write them.
const char* toString(Outcome o);         //!< succeeded | aborted | error | not_run
const char* toString(RunMode m);         //!< closed_loop | static
const char* toString(ClearingPolicy p);  //!< clear | reduce | respect_obstacles | decay
std::optional<Outcome> parseOutcome(const std::string& text);
std::optional<RunMode> parseRunMode(const std::string& text);
std::optional<ClearingPolicy> parseClearingPolicy(const std::string& text);
//! Every clearing policy's name, in declaration order (for "expected one of" checks).
const std::vector<std::string>& clearingPolicyNames();

//! A contact of the robot with a SOLID object.
struct CollisionEvent {
  int object_id = 0;
  std::string kind;     // "trunk", "rock", ...
  double t = 0.0;       // [s] sim time since the goal was sent
  bool hidden = false;  // a rock lower than the grass around it
};

//! How well the robot knew where it was during one goal: the estimate (map → base_link) against
//! the ground truth, sampled every control period, and what went wrong while the translation error
//! exceeded `lost_threshold` (the global costmap's inflation_radius: beyond it the costmap's
//! safety margin no longer covers the error). All zero with perfect localisation.
struct LocalisationError {
  std::string mode = "perfect";          // perfect | odometry | corrected (sim::LocalisationMode)
  double mean_xy = 0.0, max_xy = 0.0;    // [m]
  double mean_yaw = 0.0, max_yaw = 0.0;  // [rad]
  double lost_threshold = 0.0;           // [m]
  int collisions_while_lost = 0;
  int false_clears_while_lost = 0;  // distinct false-clear cells first counted while lost
};

//! Segmentation counts of one goal, accumulated over the frames the segmenter saw: per class of
//! the paper's two (0 obstacle, 1 traversable), true positives, false positives, false negatives
//! in pixels; and the instance-level counts (ground-truth instances, predictions by confidence
//! bin and match) that the report pools over goals and seeds into Table I's P, R and mAP@0.5.
struct SegmentationCounts {
  std::uint64_t tp[2] = {0, 0};
  std::uint64_t fp[2] = {0, 0};
  std::uint64_t fn[2] = {0, 0};
  std::uint64_t frames = 0;
  DetectionCounts instances;  //!< by class id as above; empty when no frame was scored

  //! Adds another goal's counts (pixels and instances).
  SegmentationCounts& operator+=(const SegmentationCounts& other);
};

//! One line of runs.jsonl: one goal of one run. Deterministic fields first; `wall_time_s` and
//! `rtf` depend on the machine and are the only fields allowed to differ between two runs of the
//! same scenario, seed and variant.
struct GoalRecord {
  // Identity
  std::string run_id;  // "<scenario>/seed_<seed>/<variant>"
  std::string scenario;
  std::string scenario_hash;
  std::uint64_t seed = 0;
  std::string variant;
  bool layer = true;
  std::optional<ClearingPolicy> clearing_policy;  // none with the layer off ("" in the files)
  std::optional<RunMode> mode;                    // none in the error record of a run that never started
  int goal_index = 0;
  int goal_count = 1;
  double start_x = 0, start_y = 0, start_yaw = 0;  // [m], [rad], world frame
  double goal_x = 0, goal_y = 0, goal_yaw = 0;

  // Outcome
  Outcome outcome = Outcome::kError;
  //! "" on success; else navigation::abortReasonName(), with the planner's status after a colon
  //! when the planner failed: "planner_failed:NoValidPath", "no_progress", "collision_ahead",
  //! "controller_failed", "recoveries_failed", "timeout".
  std::string abort_reason;
  std::string error;  // message when outcome is kError

  // Path metrics [m], [s]
  std::optional<double> planned_length;  // first successful plan
  std::optional<double> optimal_length;  // A* on the ground-truth SOLID map
  double driven_length = 0;
  double straight_line = 0;
  double time_to_goal = 0;  // sim time until success or abort
  int recoveries = 0;
  int replans = 0;

  // Safety
  std::vector<CollisionEvent> collisions;
  int false_clears = 0;                 // distinct cells the layer cleared that hold a SOLID object
  int hidden_rock_contacts = 0;         // collisions with rocks hidden in grass
  std::optional<double> min_clearance;  // [m] footprint to the nearest SOLID object
  LocalisationError localisation;

  SegmentationCounts segmentation;

  // Machine-dependent
  double sim_time = 0;   // [s] simulated for this goal
  double wall_time = 0;  // [s]
  double rtf = 0;        // sim_time / wall_time

  //! driven / straight-line (NaN when straight_line is 0).
  double pathRatio() const;
};

//! One JSON object per line, keys in a fixed order; the enums as their text ("" when unset).
std::string toJsonLine(const GoalRecord& r);
//! Parses a line of runs.jsonl; throws UserError naming `where` (file:line) on a malformed line.
GoalRecord fromJsonLine(const std::string& line, const std::string& where);
//! Reads every complete line of a runs.jsonl. A last line without its '\n' (a write cut short) is
//! ignored and reported through `partial_tail` when given.
std::vector<GoalRecord> readRunsJsonl(const std::string& path, bool* partial_tail = nullptr);

//! The header row and one row per record of summary.csv.
std::string summaryCsvHeader();
std::string summaryCsvRow(const GoalRecord& r);

}  // namespace ob::records
