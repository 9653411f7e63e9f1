#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/scenario.hpp"

namespace ob::runner {

//! A deterministic slice of a suite for batch engines (Slurm array task, Kubernetes indexed
//! job): shard `index` of `count`, 0-based.
struct Shard {
  int index = 0;
  int count = 1;
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};
//! Parses "i/N" (0 <= i < N); throws UserError naming `flag`.
Shard parseShard(const std::string& text, const std::string& flag = "--shard");

//! A duration for progress lines: "42s", "3m05s", "1h02m"; "?" when negative or absurd.
std::string formatDuration(double seconds);

//! One run of a suite: a scenario, a seed and a variant.
struct RunSpec {
  std::size_t index = 0;  //!< position in the whole suite's enumeration (shard-independent)
  std::string scenario_path;
  std::string scenario_name;
  std::string scenario_hash;
  std::uint64_t seed = 0;
  std::string variant;
  //! The variant's layer switch and policy override, so that a record the suite writes itself
  //! (a run killed or not run) says which layer it was.
  bool layer = true;
  std::optional<records::ClearingPolicy> clearing_policy;
  //! "<scenario>/seed_<seed>/<variant>": the run's folder under runs/ and its id in runs.jsonl.
  std::string id() const;
};

//! The scenarios of a suite: `name_or_dir` is a folder, or the name of a folder under
//! `scenarios_root`. Every *.yaml directly in it is a scenario, sorted by file name, except files
//! whose name starts with '_' (bases for `include:`). Throws UserError when there is none.
std::vector<Scenario> loadSuite(const std::string& name_or_dir,
                                const std::string& scenarios_root = "scenarios");

//! Every run of the suite in a fixed order (scenario, seed, variant). With a shard, the
//! (scenario, seed) pairs are dealt round-robin, so the variants of one seed — a pair — always
//! run in the same shard.
std::vector<RunSpec> enumerateRuns(const std::vector<Scenario>& suite, Shard shard = {});

struct SuiteOptions {
  std::string out_dir;
  int jobs = 1;
  bool resume = false;
  Shard shard;
  std::string suite_name;    //!< as given on the command line
  std::string command_line;  //!< recorded in suite.json
  std::string self_exe;      //!< the orchard-bench binary that runs one run per child process
  bool quiet = false;        //!< no progress output
  //! Per scenario name, each variant's segmenter identity (validateScenario()); part of the
  //! suite identity, so results made with another model or segmenter command are not resumed
  //! or merged into these. Missing names: "oracle".
  std::map<std::string, std::vector<std::string>> segmenters;
};

struct SuiteOutcome {
  int total = 0;        //!< runs in this shard
  int done_before = 0;  //!< finished in an earlier invocation (--resume)
  int ran = 0;          //!< finished now
  int failed = 0;       //!< finished with outcome "error" (a crash or a run that threw)
  int not_run = 0;      //!< left when interrupted
  bool interrupted = false;
};

//! Runs the suite's runs, `jobs` child processes at a time (`self_exe run ... --out
//! OUT/runs/<id>`): each run is a separate process, so numbers cannot depend on --jobs. Appends
//! each finished run's goal records to OUT/runs.jsonl in one write, writes OUT/suite.json (the
//! manifest) and OUT/summary.csv (sorted by run order; not-run rows marked) atomically.
//! SIGINT/SIGTERM stop it cleanly: finished runs are kept, running ones are stopped and not
//! recorded, and `resume` picks up the rest. Throws UserError when OUT holds results of another
//! suite or, without `resume`, any results.
SuiteOutcome runSuite(const std::vector<Scenario>& suite, const std::vector<RunSpec>& runs,
                      const SuiteOptions& options);

//! Merges shard result folders into `out_dir`: refuses shards of different suites, duplicated
//! shard indices or overlapping runs (UserError naming both folders); warns about missing shards.
void mergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 const std::string& command_line);

//! Rewrites OUT/summary.csv from OUT/runs.jsonl (records sorted by run order).
void writeSummaryCsv(const std::string& out_dir, const std::vector<RunSpec>& not_run = {});

}  // namespace ob::runner
