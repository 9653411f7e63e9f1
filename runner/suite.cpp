#include "runner/suite.hpp"

#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/version.hpp"
#include "records/results.hpp"
#include "records/run_folder.hpp"
#include "runner/run_pool.hpp"

namespace ob::runner {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string machineDescription() {
  struct utsname u {};
  ::uname(&u);
  return std::string(u.sysname) + " " + u.release + " " + u.machine + ", " +
         std::to_string(::sysconf(_SC_NPROCESSORS_ONLN)) + " cores";
}

ordered_json manifestOf(const std::vector<Scenario>& suite, const std::vector<RunSpec>& runs,
                        const SuiteOptions& o) {
  ordered_json m;
  m["suite"] = o.suite_name;
  m["command"] = o.command_line;
  m["git_revision"] = gitRevision();
  m["version"] = versionString();
  m["machine"] = machineDescription();
  m["shard"] = o.shard.str();
  m["runs_in_shard"] = runs.size();
  ordered_json scen = ordered_json::array();
  for (const auto& s : suite) {
    ordered_json v = ordered_json::array();
    for (const auto& var : s.variants()) v.push_back(var.name);
    ordered_json segmenters = ordered_json::array();
    const auto it = o.segmenters.find(s.name());
    for (std::size_t k = 0; k < s.variants().size(); ++k)
      segmenters.push_back(it != o.segmenters.end() && k < it->second.size() ? it->second[k] : "oracle");
    scen.push_back({{"name", s.name()},
                    {"path", s.path()},
                    {"hash", s.hash()},
                    {"seeds", s.seeds()},
                    {"variants", v},
                    {"segmenters", segmenters}});
  }
  m["scenarios"] = scen;
  return m;
}

//! The identity of a suite in a manifest: what must agree for results to be combined.
std::string suiteIdentity(const ordered_json& m) {
  ordered_json id = ordered_json::array();
  for (const auto& s : m.at("scenarios")) {
    ordered_json entry = {s.at("name"), s.at("hash"), s.at("seeds"), s.at("variants")};
    // The segmenters count when one has files or a command to tell apart (not only the oracle),
    // so manifests written before they were recorded still match suites of the oracle.
    const ordered_json segmenters = s.value("segmenters", ordered_json::array());
    for (const auto& seg : segmenters) {
      if (seg != "oracle") {
        entry.push_back(segmenters);
        break;
      }
    }
    id.push_back(entry);
  }
  return dumpJson(id);
}

ordered_json readManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / records::result_file::kManifest).string();
  try {
    return ordered_json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw UserError(path + ": malformed suite manifest: " + e.what());
  }
}

std::string recordSortKey(const records::GoalRecord& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%020llu/%08d", static_cast<unsigned long long>(r.seed), r.goal_index);
  return r.scenario + "/" + buf + "/" + r.variant;
}

//! Truncates a runs.jsonl whose last line was cut short by a kill, so appends start clean.
//! The non-empty lines of a runs.jsonl that end in '\n', as records::readRunsJsonl reads them: a last
//! line without one was cut short by a kill.
std::vector<std::string> completeLines(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    if (end > start) out.push_back(text.substr(start, end - start));
  }
  return out;
}

void dropPartialTail(const std::string& path) {
  bool partial = false;
  records::readRunsJsonl(path, &partial);
  if (!partial) return;
  const std::string text = readFile(path);
  const auto last_nl = text.rfind('\n');
  fs::resize_file(path, last_nl == std::string::npos ? 0 : last_nl + 1);
}

//! The fields of a record that the suite knows without the run: which run, and which layer.
records::GoalRecord specRecord(const RunSpec& spec) {
  records::GoalRecord r;
  r.run_id = spec.id();
  r.scenario = spec.scenario_name;
  r.scenario_hash = spec.scenario_hash;
  r.seed = spec.seed;
  r.variant = spec.variant;
  r.layer = spec.layer;
  if (spec.layer) r.clearing_policy = spec.clearing_policy;  // no policy acts with the layer off
  return r;
}

records::GoalRecord errorRecord(const RunSpec& spec, const std::string& message) {
  records::GoalRecord r = specRecord(spec);
  r.outcome = records::Outcome::kError;
  r.error = message;
  return r;
}

//! The runs of OUT that are finished (every goal recorded), after --resume's checks: OUT holds
//! the same suite and shard, a line cut short is dropped, and runs that ended in an error are
//! removed so that they run again. Without --resume, OUT must hold no results.
std::set<std::string> finishedRuns(const SuiteOptions& o, const ordered_json& manifest) {
  const fs::path out(o.out_dir);
  const std::string jsonl = (out / records::result_file::kRuns).string();
  std::set<std::string> finished;
  if (!fs::exists(out / records::result_file::kManifest)) {
    if (fs::exists(jsonl))
      throw UserError(o.out_dir + ": holds a runs.jsonl without suite.json; choose another --out");
    return finished;
  }
  if (!o.resume) {
    throw UserError(
        o.out_dir +
        ": holds results already (suite.json); pass --resume to continue them or choose another --out");
  }
  const ordered_json old = readManifest(o.out_dir);
  if (suiteIdentity(old) != suiteIdentity(manifest) || old.value("shard", "0/1") != o.shard.str()) {
    throw UserError(
        o.out_dir +
        "/suite.json: these results belong to a different suite or shard (scenario files, "
        "seeds, variants, segmenter model files or --shard changed); resume needs the same suite, or use "
        "another --out");
  }
  if (!fs::exists(jsonl)) return finished;
  dropPartialTail(jsonl);
  // A run that ended in an error (the child crashed or was killed from outside) is run again:
  // its line goes, atomically, before anything is appended.
  std::set<std::string> failed;
  for (const auto& r : records::readRunsJsonl(jsonl)) {
    if (r.outcome == records::Outcome::kError) failed.insert(r.run_id);
  }
  if (!failed.empty()) {
    std::string kept;
    for (const auto& line : completeLines(readFile(jsonl))) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      const bool drop = !j.is_discarded() && j.is_object() && failed.count(j.value("run_id", ""));
      if (!drop) kept += line + "\n";
    }
    writeFileAtomic(jsonl, kept);
    if (!o.quiet)
      std::fprintf(stderr, "resume: %zu run(s) that ended in an error are run again\n", failed.size());
  }
  std::map<std::string, std::pair<int, int>> goals;  // run id -> (records seen, goal_count)
  for (const auto& r : records::readRunsJsonl(jsonl)) {
    auto& g = goals[r.run_id];
    g.first += 1;
    g.second = r.goal_count;
  }
  for (const auto& [id, g] : goals) {
    if (g.first >= g.second) finished.insert(id);
  }
  return finished;
}

//! The suite's progress on stderr: a bar with elapsed time and ETA on a terminal, one line per
//! finished run on stdout otherwise (a CI log).
class Progress {
 public:
  Progress(const SuiteOutcome& outcome, std::size_t pending, bool quiet)
      : outcome_(outcome), pending_(pending), quiet_(quiet), tty_(!quiet && ::isatty(STDERR_FILENO)) {}

  //! After `spec` finished (nullptr: at the start).
  void update(const RunSpec* spec, const std::string& what, double secs) {
    if (quiet_) return;
    if (spec) ++done_now_;
    const int done = outcome_.done_before + done_now_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double eta = done_now_ > 0 ? elapsed / done_now_ *
                                           static_cast<double>(pending_ - static_cast<std::size_t>(done_now_))
                                     : -1.0;
    if (tty_) {
      const int width = 30;
      const int filled = outcome_.total ? width * done / outcome_.total : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d runs  elapsed %s  ETA %s   ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done, outcome_.total,
                   formatDuration(elapsed).c_str(), formatDuration(eta).c_str());
      std::fflush(stderr);
    } else if (spec) {
      std::printf("[%d/%d] %s: %s (%.1f s)\n", done, outcome_.total, spec->id().c_str(), what.c_str(), secs);
      std::fflush(stdout);
    }
  }
  void finish() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  const SuiteOutcome& outcome_;
  std::size_t pending_;
  bool quiet_, tty_;
  int done_now_ = 0;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

//! What a child that ended leaves for runs.jsonl.
struct ChildRecords {
  std::string lines;    //!< its records.jsonl, or one error record
  std::string what;     //!< for the progress line
  bool failed = false;  //!< the error record
};

//! The records of a child that ended: its records.jsonl, or one error record naming the exit
//! code or signal and the last line of its log.
ChildRecords recordsOf(const FinishedRun& f, const fs::path& run_dir) {
  const fs::path records_file = run_dir / records::run_file::kRecords;
  const int status = f.wait_status;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(records_file)) {
    const auto recs = records::readRunsJsonl(records_file.string());
    int ok = 0;
    for (const auto& r : recs) ok += r.outcome == records::Outcome::kSucceeded;
    return {readFile(records_file.string()),
            std::to_string(ok) + "/" + std::to_string(recs.size()) + " goals reached", false};
  }
  std::string why = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                        : "exit code " + std::to_string(WEXITSTATUS(status));
  // The child's own last line says why (its UserError, for instance).
  std::string last;
  try {
    std::istringstream log(readFile((run_dir / records::run_file::kLog).string()));
    for (std::string l; std::getline(log, l);) {
      if (!l.empty()) last = l;
    }
  } catch (const UserError&) {
  }
  const std::string message = why + (last.empty() ? "" : ": " + last);
  return {records::toJsonLine(errorRecord(*f.spec, message)) + "\n", "error (" + message + ")", true};
}

}  // namespace

std::string formatDuration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const int total = static_cast<int>(s + 0.5);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ds", total);
  }
  return buf;
}

Shard parseShard(const std::string& text, const std::string& flag) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t p1 = 0, p2 = 0;
    s.index = std::stoi(text.substr(0, slash), &p1);
    s.count = std::stoi(text.substr(slash + 1), &p2);
    if (p1 != slash || p2 != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw UserError(flag + ": expected i/N with 0 <= i < N (e.g. 0/4), got \"" + text + "\"");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw UserError(flag + ": expected i/N with 0 <= i < N (e.g. 0/4), got \"" + text + "\"");
  }
  return s;
}

std::string RunSpec::id() const { return records::runId(scenario_name, seed, variant); }

std::vector<Scenario> loadSuite(const std::string& name_or_dir, const std::string& scenarios_root) {
  fs::path dir(name_or_dir);
  if (!fs::is_directory(dir)) dir = fs::path(scenarios_root) / name_or_dir;
  if (!fs::is_directory(dir)) {
    throw UserError(name_or_dir +
                    ": no such suite (expected a folder of scenario files, or the name of one under " +
                    scenarios_root + "/)");
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".yaml" && name.front() != '_')
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UserError(dir.string() + ": no scenario files (*.yaml) in the suite folder");
  std::vector<Scenario> out;
  std::set<std::string> names;
  for (const auto& f : files) {
    out.push_back(Scenario::load(f));
    if (!names.insert(out.back().name()).second) {
      throw UserError(f + ": name: scenario name \"" + out.back().name() +
                      "\" is used by another file of the suite");
    }
  }
  return out;
}

std::vector<RunSpec> enumerateRuns(const std::vector<Scenario>& suite, Shard shard) {
  std::vector<RunSpec> out;
  std::size_t index = 0, pair = 0;
  for (const auto& s : suite) {
    const std::string hash = s.hash();
    for (const auto seed : s.seeds()) {
      const bool mine = static_cast<int>(pair % static_cast<std::size_t>(shard.count)) == shard.index;
      ++pair;
      for (const auto& v : s.variants()) {
        RunSpec r;
        r.index = index++;
        r.scenario_path = s.path();
        r.scenario_name = s.name();
        r.scenario_hash = hash;
        r.seed = seed;
        r.variant = v.name;
        r.layer = v.layer;
        r.clearing_policy = v.clearing_policy;
        if (mine) out.push_back(std::move(r));
      }
    }
  }
  return out;
}

void writeSummaryCsv(const std::string& out_dir, const std::vector<RunSpec>& not_run) {
  const std::string jsonl = (fs::path(out_dir) / records::result_file::kRuns).string();
  std::vector<records::GoalRecord> records =
      fs::exists(jsonl) ? records::readRunsJsonl(jsonl) : std::vector<records::GoalRecord>{};
  for (const auto& spec : not_run) {
    records::GoalRecord r = specRecord(spec);
    r.scenario_hash.clear();  // as before: a run that did not run is not tied to the file's hash
    r.outcome = records::Outcome::kNotRun;
    records.push_back(r);
  }
  std::stable_sort(records.begin(), records.end(),
                   [](const records::GoalRecord& a, const records::GoalRecord& b) {
                     return recordSortKey(a) < recordSortKey(b);
                   });
  std::string csv = records::summaryCsvHeader();
  for (const auto& r : records) csv += records::summaryCsvRow(r);
  writeFileAtomic((fs::path(out_dir) / records::result_file::kSummary).string(), csv);
}

SuiteOutcome runSuite(const std::vector<Scenario>& suite, const std::vector<RunSpec>& runs,
                      const SuiteOptions& o) {
  SuiteOutcome outcome;
  outcome.total = static_cast<int>(runs.size());
  const fs::path out(o.out_dir);
  const std::string jsonl = (out / records::result_file::kRuns).string();
  const ordered_json manifest = manifestOf(suite, runs, o);
  // Never mix results of two suites, and never silently redo or overwrite results.
  const std::set<std::string> finished = finishedRuns(o, manifest);
  const StopOnSignals stop;  // from here on a signal stops the suite cleanly
  createOutputFolder((out / records::result_file::kRunsDir).string());
  writeFileAtomic((out / records::result_file::kManifest).string(), dumpJson(manifest, 2) + "\n");

  std::vector<RunSpec> pending;
  for (const auto& r : runs) {
    if (finished.count(r.id())) {
      ++outcome.done_before;
    } else {
      pending.push_back(r);
    }
  }

  Progress progress(outcome, pending.size(), o.quiet);
  progress.update(nullptr, "", 0);
  outcome.interrupted = runPool(pending, o, stop, [&](const FinishedRun& f) {
    ChildRecords child = recordsOf(f, out / records::result_file::kRunsDir / f.spec->id());
    if (child.failed) ++outcome.failed;
    if (!child.lines.empty() && child.lines.back() == '\n') child.lines.pop_back();
    appendLineAtomic(jsonl, child.lines);  // all goals of the run in one write
    ++outcome.ran;
    progress.update(f.spec, child.what, f.seconds);
  });
  progress.finish();

  std::vector<RunSpec> not_run;
  if (outcome.interrupted) {
    std::set<std::string> recorded;  // none when the first run had not finished
    if (fs::exists(jsonl)) {
      for (const auto& r : records::readRunsJsonl(jsonl)) recorded.insert(r.run_id);
    }
    for (const auto& r : runs) {
      if (!recorded.count(r.id())) not_run.push_back(r);
    }
    outcome.not_run = static_cast<int>(not_run.size());
  }
  writeSummaryCsv(o.out_dir, not_run);
  return outcome;
}

void mergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 const std::string& command_line) {
  if (shard_dirs.empty()) throw UserError("merge: expected at least one shard result folder");
  std::map<int, std::string> by_index;
  std::string identity, first;
  int count = 0;
  ordered_json base;
  std::map<std::string, std::string> owner;  // run id -> shard folder
  std::vector<std::string> lines;
  for (const auto& dir : shard_dirs) {
    const ordered_json m = readManifest(dir);
    const Shard shard = parseShard(m.value("shard", "0/1"), dir + "/suite.json: shard");
    if (identity.empty()) {
      identity = suiteIdentity(m);
      first = dir;
      count = shard.count;
      base = m;
    } else if (suiteIdentity(m) != identity || shard.count != count) {
      throw UserError("merge: " + dir + " and " + first +
                      " are shards of different suites (scenarios, seeds, "
                      "variants, segmenter model files or shard count differ)");
    }
    if (!by_index.emplace(shard.index, dir).second) {
      throw UserError("merge: " + dir + " and " + by_index[shard.index] + " are both shard " + shard.str());
    }
    const std::string jsonl = (fs::path(dir) / records::result_file::kRuns).string();
    if (!fs::exists(jsonl)) continue;
    std::set<std::string> ids_here;
    bool cut = false;
    for (const auto& r : records::readRunsJsonl(jsonl, &cut)) ids_here.insert(r.run_id);
    if (cut) {
      std::fprintf(stderr, "merge: warning: %s ends in a line cut short (a killed run); it is left out\n",
                   jsonl.c_str());
    }
    const std::size_t expected = m.value("runs_in_shard", std::size_t{0});
    if (ids_here.size() < expected) {
      std::fprintf(stderr,
                   "merge: warning: %s holds %zu of its %zu runs (interrupted? `suite --resume` it first)\n",
                   dir.c_str(), ids_here.size(), expected);
    }
    for (const auto& id : ids_here) {
      auto [it, inserted] = owner.emplace(id, dir);
      if (!inserted)
        throw UserError("merge: run " + id + " is in both " + it->second + " and " + dir +
                        " (overlapping shards)");
    }
    for (auto& l : completeLines(readFile(jsonl))) lines.push_back(std::move(l));
  }
  if (static_cast<int>(by_index.size()) != count) {
    std::string missing;
    for (int i = 0; i < count; ++i) {
      if (!by_index.count(i))
        missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
    }
    std::fprintf(stderr, "merge: warning: shards %s are missing; the merged results are incomplete\n",
                 missing.c_str());
  }
  const fs::path out(out_dir);
  if (fs::exists(out / records::result_file::kManifest) || fs::exists(out / records::result_file::kRuns)) {
    throw UserError("merge: " + out_dir + " holds results already; choose an empty --out");
  }
  createOutputFolder((out / records::result_file::kRunsDir).string());
  for (const auto& [id, dir] : owner) {
    const fs::path src = fs::path(dir) / records::result_file::kRunsDir / id;
    if (fs::exists(src)) {
      fs::create_directories((out / records::result_file::kRunsDir / id).parent_path());
      fs::copy(src, out / records::result_file::kRunsDir / id,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  writeFileAtomic((out / records::result_file::kRuns).string(), all);
  base["command"] = command_line;
  base["shard"] = "0/1";
  ordered_json from = ordered_json::array();
  for (const auto& [i, dir] : by_index) from.push_back(dir);
  base["merged_from"] = from;
  base["runs_in_shard"] = owner.size();
  writeFileAtomic((out / records::result_file::kManifest).string(), dumpJson(base, 2) + "\n");
  writeSummaryCsv(out_dir);
}

}  // namespace ob::runner
