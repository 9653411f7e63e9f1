#pragma once
// One run of a scenario: the simulator, the production pipeline, both costmaps, the planner and
// the navigator on one sim clock (closed loop), or the robot standing still while the costmaps
// fill and the planner runs once (static, the paper's Fig. 8). Writes the run's artefacts and
// returns one records::GoalRecord per goal.

#include <cstdint>
#include <string>
#include <vector>

#include "records/results.hpp"
#include "runner/run_config.hpp"
#include "runner/scenario.hpp"

namespace ob::runner {

struct RunRequest {
  const Scenario* scenario = nullptr;
  std::uint64_t seed = 0;
  const Variant* variant = nullptr;
  std::string out_dir;  //!< the run's folder (created); every file in it is written atomically
  std::string run_id;   //!< defaults to "<scenario>/seed_<seed>/<variant>"
  //! Render every camera frame and cast every LiDAR scan the simulator schedules, instead of only
  //! the frames the pipeline segments and the scans the costmaps read
  //! (SimulatorOptions::lazy_camera, lazy_lidar). Same numbers, slower; tests compare the two.
  bool eager_sensors = false;
  //! > 0: every this many seconds of sim time, write both costmaps (PNG + geometry JSON) and the
  //! path being followed (CSV) to OUT/snapshots/ — for looking at what the robot saw [s].
  double snapshot_period = 0.0;
};

//! Runs one scenario × seed × variant. The folder gets (docs/runner.md): scenario.yaml,
//! nav2_params.yaml, events.jsonl, trajectory.csv, plan.csv, topdown.png/.json,
//! costmap_local.png/.json, costmap_global.png/.json, perception.json, and records.jsonl last,
//! so a folder without records.jsonl is a run that did not finish. Bad input throws UserError
//! before anything is written.
std::vector<records::GoalRecord> executeRun(const RunRequest& request);

}  // namespace ob::runner
