#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "records/results.hpp"

namespace ob::report {

//! One scenario as the suite manifest (suite.json) lists it.
struct ScenarioInfo {
  std::string name;
  std::string path;  //!< the scenario file, as given to the suite
  std::string hash;  //!< 16 hex digits of the merged document (Scenario::hash)
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> variants;  //!< in the scenario file's order
};

//! OUT/suite.json: what ran, from which command and revision, on which machine.
struct SuiteManifest {
  std::string suite;
  std::string command;
  std::string git_revision;
  std::string version;
  std::string machine;
  std::string shard = "0/1";
  std::string note;  //!< optional free text (e.g. "synthetic data"), shown in the report header
  std::vector<ScenarioInfo> scenarios;
  std::vector<std::string> merged_from;  //!< shard folders, when written by `merge`
};

//! A suite's result folder, read: the manifest and every goal record, sorted.
struct ResultSet {
  std::string dir;
  SuiteManifest manifest;
  //! Sorted by scenario (manifest order), seed, goal index, variant (manifest order). Scenarios
  //! and variants the manifest does not list come after the listed ones, in name order.
  std::vector<records::GoalRecord> records;
  bool partial_tail = false;  //!< runs.jsonl ended in a cut line (a suite still running or killed)

  //! OUT/runs/<scenario>/seed_<seed>/<variant>: the run's artefact folder (may not exist).
  std::string runDir(const std::string& scenario, std::uint64_t seed, const std::string& variant) const;
  //! Scenario names in report order: the manifest's, then any other that has records.
  std::vector<std::string> scenarioNames() const;
  //! Variant names of a scenario in report order (manifest order, then others by name).
  std::vector<std::string> variantNames(const std::string& scenario) const;
  //! The manifest entry of a scenario; nullptr when the manifest does not list it.
  const ScenarioInfo* scenario(const std::string& name) const;
};

//! Reads DIR/suite.json and DIR/runs.jsonl. Throws UserError naming the file when either is
//! missing or malformed, or when runs.jsonl holds the same (run, goal) twice.
ResultSet loadResultSet(const std::string& dir);

}  // namespace ob::report
