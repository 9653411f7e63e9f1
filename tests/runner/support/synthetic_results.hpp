#pragma once

// Fakes what `orchard-bench suite` writes, for the report, compare, check and scale-out tests: a
// result folder (docs/report.md, "Result folder") whose run folders have the engine's format
// (records/run_folder.hpp: file names, image geometry, CSV headers; navigator event names), with
// records the tests choose or from a small made-up model whose numbers are known in direction (the
// layer shortens paths, a hidden rock is hit with `clear`). Nothing here is a measurement.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "records/results.hpp"

namespace ob::test {

//! The synthetic orchard of one seed: two tree rows along x, a grass patch across the straight
//! line between them, optionally a rock hidden in the grass. [m], world frame, lower-left (0, 0).
struct SyntheticWorld {
  double width = 24.0, height = 12.0;                            // [m]
  double resolution = 0.05;                                      // [m/px] of topdown.png
  std::vector<std::array<double, 3>> trees;                      // x, y, trunk radius [m]
  std::array<double, 4> grass{9.0, 2.2, 14.5, 9.5};              // x0, y0, x1, y1 [m]
  std::optional<std::array<double, 3>> rock;                     // x, y, radius [m]
  double gap() const { return height - 1.0 - 0.35 - grass[3]; }  // [m] free corridor above the grass
};
SyntheticWorld syntheticWorld(std::uint64_t seed, bool with_rock);

//! One arm of the made-up model.
struct SyntheticArm {
  std::string name;
  bool layer = true;
  std::string clearing_policy = "clear";
  double confidence = 0.25;  //!< segmenter confidence threshold: higher, fewer pixels called traversable
};

//! The goal records of one run of the model; deterministic in (scenario, seed, arm, mode, goals).
//! Both arms of a seed share the world and the "luck" draws, as paired runs do.
std::vector<records::GoalRecord> syntheticRun(const std::string& scenario, const std::string& hash,
                                              std::uint64_t seed, const SyntheticArm& arm,
                                              const std::string& mode, int goals, bool with_rock);

//! Writes one run's folder: records.jsonl, events.jsonl, trajectory.csv, plan.csv,
//! topdown.png/.json, costmap_local.png/.json, costmap_global.png/.json and scenario.yaml.
void writeRunFolder(const std::string& dir, const std::vector<records::GoalRecord>& records,
                    const SyntheticWorld& world, const std::string& scenario_yaml);

struct FolderOptions {
  std::string suite = "synthetic";
  std::string note;
  std::string shard = "0/1";
  bool artefacts = true;
  std::set<std::string> rock_scenarios;  //!< scenarios whose images show the hidden rock
  //! `pipeline:` section (YAML text) of each variant's scenario.yaml; default {segmenter: oracle}.
  std::map<std::string, std::string> pipeline_by_variant;
};

//! A whole result folder from explicit records: suite.json (scenarios, seeds and variants in
//! first-seen order), runs.jsonl, summary.csv and, with `artefacts`, every run's folder.
void writeResultFolder(const std::string& dir, const std::vector<records::GoalRecord>& records,
                       const FolderOptions& options = {});

//! An example suite written in-process, as ob_fake_engine would write the fixture suite
//! tests/runner/fixtures/report_suite: grass_crossing (`seeds` seeds), hidden_rock (three arms),
//! segmenter_sweep (confidence 0.25 / 0.45 / 0.65) and static_fig8 (the paper's Fig. 8).
void writeExampleSuite(const std::string& dir, int seeds = 8);
//! freshDir(name) with writeExampleSuite in it.
std::string exampleFolder(const std::string& name, int seeds = 8);

//! A goal record with its identity filled in: straight line 10 m, driven `driven` when it
//! succeeded (4 m when aborted, reason "planner:NoValidPath"), optimum 10 m, RTF 40.
records::GoalRecord goal(const std::string& scenario, std::uint64_t seed, const std::string& variant,
                         bool layer, bool succeeded, double driven = 10.0, int goal_index = 0);

//! RGBA of a Nav2 cost in RViz's costmap palette (Nav2's cost -> occupancy translation, then
//! rviz_default_plugins' makeCostmapPalette); free space is transparent.
std::array<unsigned char, 4> rvizCostmapColour(unsigned char cost);

//! A fresh, empty folder under the system temp dir.
std::string freshDir(const std::string& name);

}  // namespace ob::test
