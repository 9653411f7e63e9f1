#include "report/result_set.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "records/run_folder.hpp"

namespace ob::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

SuiteManifest parseManifest(const std::string& path) {
  SuiteManifest m;
  try {
    const json j = json::parse(readFile(path));
    m.suite = j.value("suite", "");
    m.command = j.value("command", "");
    m.git_revision = j.value("git_revision", "");
    m.version = j.value("version", "");
    m.machine = j.value("machine", "");
    m.shard = j.value("shard", "0/1");
    m.note = j.value("note", "");
    for (const auto& s : j.at("scenarios")) {
      ScenarioInfo info;
      info.name = s.at("name").get<std::string>();
      info.path = s.value("path", "");
      info.hash = s.value("hash", "");
      info.seeds = s.value("seeds", std::vector<std::uint64_t>{});
      info.variants = s.value("variants", std::vector<std::string>{});
      m.scenarios.push_back(std::move(info));
    }
    m.merged_from = j.value("merged_from", std::vector<std::string>{});
  } catch (const json::exception& e) {
    throw UserError(path + ": malformed suite manifest: " + e.what());
  }
  return m;
}

//! Position of `name` in `order`, or order.size() when absent (unlisted names sort last).
std::size_t rankOf(const std::vector<std::string>& order, const std::string& name) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin());
}

}  // namespace

std::string ResultSet::runDir(const std::string& scenario, std::uint64_t seed,
                              const std::string& variant) const {
  return (fs::path(dir) / records::result_file::kRunsDir / records::runId(scenario, seed, variant)).string();
}

const ScenarioInfo* ResultSet::scenario(const std::string& name) const {
  for (const auto& s : manifest.scenarios) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> ResultSet::scenarioNames() const {
  std::vector<std::string> out;
  for (const auto& s : manifest.scenarios) out.push_back(s.name);
  std::vector<std::string> extra;
  for (const auto& r : records) {
    if (rankOf(out, r.scenario) == out.size() && rankOf(extra, r.scenario) == extra.size())
      extra.push_back(r.scenario);
  }
  std::sort(extra.begin(), extra.end());
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

std::vector<std::string> ResultSet::variantNames(const std::string& scenario_name) const {
  std::vector<std::string> out;
  if (const auto* s = scenario(scenario_name)) out = s->variants;
  std::vector<std::string> extra;
  for (const auto& r : records) {
    if (r.scenario == scenario_name && rankOf(out, r.variant) == out.size() &&
        rankOf(extra, r.variant) == extra.size())
      extra.push_back(r.variant);
  }
  std::sort(extra.begin(), extra.end());
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

ResultSet loadResultSet(const std::string& dir) {
  ResultSet rs;
  rs.dir = dir;
  const std::string manifest = (fs::path(dir) / records::result_file::kManifest).string();
  const std::string jsonl = (fs::path(dir) / records::result_file::kRuns).string();
  if (!fs::is_directory(dir)) throw UserError(dir + ": no such result folder");
  if (!fs::exists(manifest))
    throw UserError(manifest + ": missing (expected a result folder written by `suite` or `merge`)");
  if (!fs::exists(jsonl)) throw UserError(jsonl + ": missing (the suite has recorded no run yet)");
  rs.manifest = parseManifest(manifest);
  rs.records = records::readRunsJsonl(jsonl, &rs.partial_tail);

  std::map<std::pair<std::string, int>, std::size_t> seen;  // (run id, goal) -> record number
  for (std::size_t i = 0; i < rs.records.size(); ++i) {
    const auto& r = rs.records[i];
    const auto [it, inserted] = seen.emplace(std::make_pair(r.run_id, r.goal_index), i + 1);
    if (!inserted) {
      throw UserError(jsonl + ": record " + std::to_string(i + 1) + ": run " + r.run_id + " goal " +
                      std::to_string(r.goal_index) + " is recorded twice (first as record " +
                      std::to_string(it->second) + ")");
    }
  }

  const auto scenarios = rs.scenarioNames();
  std::map<std::string, std::vector<std::string>> variants;
  for (const auto& s : scenarios) variants[s] = rs.variantNames(s);
  std::stable_sort(rs.records.begin(), rs.records.end(),
                   [&](const records::GoalRecord& a, const records::GoalRecord& b) {
                     const auto ka = std::make_tuple(rankOf(scenarios, a.scenario), a.seed, a.goal_index,
                                                     rankOf(variants[a.scenario], a.variant));
                     const auto kb = std::make_tuple(rankOf(scenarios, b.scenario), b.seed, b.goal_index,
                                                     rankOf(variants[b.scenario], b.variant));
                     return ka < kb;
                   });
  return rs;
}

}  // namespace ob::report
