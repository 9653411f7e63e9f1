#pragma once
// The run folder (OUT/runs/<scenario>/seed_<seed>/<variant>/, docs/runner.md): its file names,
// the run id that names it, and the text formats of the files that are not images. The engine
// writes a folder with these, the report reads it with them, and the tests' synthetic results
// fake it with them, so the format exists once.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ob::records {

//! File names inside a run folder. records.jsonl is written last: a folder without it is a run
//! that did not finish.
namespace run_file {
inline constexpr const char* kScenario = "scenario.yaml";          //!< the resolved scenario (runs as it is)
inline constexpr const char* kNav2Params = "nav2_params.yaml";     //!< the Nav2 params document the run used
inline constexpr const char* kEvents = "events.jsonl";             //!< navigator events and collisions
inline constexpr const char* kTrajectory = "trajectory.csv";       //!< t,x,y,yaw,goal_index,est_*,loc_error
inline constexpr const char* kPlan = "plan.csv";                   //!< goal_index,x,y (first plan per goal)
inline constexpr const char* kTopDown = "topdown.png";             //!< the world from above (+ .json)
inline constexpr const char* kTopDownPath = "topdown_path.png";    //!< the same with the driven path
inline constexpr const char* kLocalCostmap = "costmap_local.png";  //!< final local costmap (+ .json)
inline constexpr const char* kGlobalCostmap = "costmap_global.png";  //!< final global costmap (+ .json)
inline constexpr const char* kPerception = "perception.json";        //!< the pipeline's counters
inline constexpr const char* kRecords = "records.jsonl";             //!< one GoalRecord per goal
inline constexpr const char* kSnapshots = "snapshots";               //!< folder of --snapshots
inline constexpr const char* kMoments = "moments";  //!< costmaps at fixed sim times (moments.json)
inline constexpr const char* kLog = "log.txt";      //!< the run's stdout and stderr (suite runs)
}  // namespace run_file

//! File names of a suite's result folder OUT (docs/runner.md, "Outputs").
namespace result_file {
inline constexpr const char* kManifest = "suite.json";  //!< command, revision, machine, scenarios
inline constexpr const char* kRuns = "runs.jsonl";      //!< every goal record, appended per run
inline constexpr const char* kSummary = "summary.csv";  //!< the records sorted, one row per goal
inline constexpr const char* kRunsDir = "runs";         //!< OUT/runs/<run id>/: the run folders
}  // namespace result_file

//! "<scenario>/seed_<seed>/<variant>": a run's folder under OUT/runs/ and its id in runs.jsonl.
std::string runId(const std::string& scenario, std::uint64_t seed, const std::string& variant);

//! Where an image of a run folder sits in the world: the .json written beside every PNG.
//! Pixel (u, v) covers x ∈ origin_x + [u, u + 1)·resolution; for costmaps v counts up from the
//! origin (Costmap2D cells), for the top-down map down from the top (an image).
struct GridGeometry {
  double origin_x = 0.0;    //!< [m]
  double origin_y = 0.0;    //!< [m]
  double resolution = 0.0;  //!< [m/px]
  unsigned width = 0;       //!< [px]
  unsigned height = 0;      //!< [px]
  std::string frame_id;     //!< the frame origin_x/y are in ("map", "odom")
};

//! The .json beside `png_path` (same stem).
std::string geometryPathOf(const std::string& png_path);
//! GridGeometry as the JSON text written beside a PNG (fixed key order, 2-space indent).
std::string geometryJson(const GridGeometry& g);
//! Parses that JSON; throws UserError naming `where` when a key is missing or resolution ≤ 0.
//! width, height and frame_id are optional (older folders).
GridGeometry parseGeometryJson(const std::string& text, const std::string& where);

//! The costmap moments of a run (moments/ in its folder): both costmaps at every multiple of
//! kMomentPeriod of sim time the run reached, t = 0 included, and the first time the robot touched
//! vegetation that slows it (grass, weeds). The rule needs nothing from other runs, so the report
//! can show every variant of a seed at one common moment: the same sim time, the last before the
//! first of them reached the grass. Artefacts only: taking them changes no number of the run.
inline constexpr double kMomentPeriod = 5.0;  //!< [s] sim time
struct MomentIndex {
  double period = kMomentPeriod;           //!< [s]
  std::vector<double> times;               //!< [s] nominal (k · period), ascending
  std::optional<double> first_vegetation;  //!< [s] sim time of the first vegetation contact
};
//! moments/<which>_tNNNN.png for `which` "local" or "global" at nominal time `t` [s] (whole seconds).
std::string momentPngPath(const std::string& which, double t);
inline constexpr const char* kMomentIndex = "moments/moments.json";
std::string momentsJson(const MomentIndex& m);
//! Parses moments.json; throws UserError naming `where` when malformed.
MomentIndex parseMomentsJson(const std::string& text, const std::string& where);

//! CSV headers of trajectory.csv and plan.csv (with their '\n').
inline constexpr const char* kTrajectoryHeader = "t,x,y,yaw,goal_index,est_x,est_y,est_yaw,loc_error\n";
inline constexpr const char* kPlanHeader = "goal_index,x,y\n";
//! One CSV row of numbers (9 significant digits) with its '\n'.
std::string csvRow(std::initializer_list<double> values);

using Points = std::vector<std::pair<double, double>>;  //!< [m] world frame
//! trajectory.csv: the ground-truth positions [m] per goal index, in time order.
std::map<int, Points> readTrajectory(const std::string& csv_path);
//! trajectory.csv: (t [s], localisation error [m]) in time order; empty for folders written before
//! the estimate was logged (no loc_error column).
Points readLocalisationError(const std::string& csv_path);
//! plan.csv: the first global plan [m] of each goal index.
std::map<int, Points> readPlans(const std::string& csv_path);

}  // namespace ob::records
