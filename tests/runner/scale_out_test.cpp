// Scale-out (docs/scale-out.md): `suite --shard i/N` + `merge`, and the Slurm and Kubernetes
// examples in docs/examples run as a batch engine would run them. ob_fake_engine stands in for
// `orchard-bench suite`/`run` (known numbers, seconds); merge, report and check are the real CLI.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/error.hpp"
#include "report/check.hpp"
#include "report/result_set.hpp"
#include "runner/suite.hpp"
#include "tests/runner/support/synthetic_results.hpp"
#include "tests/support/helpers.hpp"

namespace ob::runner {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using test::slurp;

const std::string kSuite = "tests/runner/fixtures/suite_a";  // 5 (scenario, seed) pairs, 12 runs

using test::errorOf;

//! runs.jsonl as sorted lines: shards finish in any order, the set of records is what counts.
std::vector<std::string> sortedLines(const std::string& path) {
  std::istringstream in(slurp(path));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void runFakeSuite(const std::string& out, const std::string& shard, int jobs = 1) {
  const auto r = runCommand(std::string(OB_FAKE_ENGINE) + " suite " + kSuite + " --out " + out + " --shard " +
                            shard + " --jobs " + std::to_string(jobs));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
}

//! A folder whose `orchard-bench` runs ob_fake_engine for `suite` and the real CLI otherwise.
std::string shimPath(const std::string& dir) {
  fs::create_directories(dir + "/bin");
  const std::string shim = dir + "/bin/orchard-bench";
  std::ofstream(shim) << "#!/bin/sh\nif [ \"$1\" = suite ]; then exec " << OB_FAKE_ENGINE
                      << " \"$@\"; fi\nexec " << OB_CLI << " \"$@\"\n";
  fs::permissions(shim, fs::perms::owner_all);
  return dir + "/bin:" + std::getenv("PATH");
}

//! The unsharded suite, run once for every comparison below.
const std::string& unsharded() {
  static const std::string dir = [] {
    const std::string d = test::freshDir("scale_unsharded");
    runFakeSuite(d + "/all", "0/1", 2);
    return d + "/all";
  }();
  return dir;
}

void expectSameResults(const std::string& merged, const std::string& whole) {
  EXPECT_EQ(sortedLines(merged + "/runs.jsonl"), sortedLines(whole + "/runs.jsonl"));
  EXPECT_EQ(slurp(merged + "/summary.csv"), slurp(whole + "/summary.csv"));
  const auto rs = report::loadResultSet(merged);
  std::set<std::string> ids;
  for (const auto& r : rs.records) {
    ids.insert(r.run_id);
    EXPECT_EQ(slurp(merged + "/runs/" + r.run_id + "/records.jsonl"),
              slurp(whole + "/runs/" + r.run_id + "/records.jsonl"))
        << r.run_id;
  }
  std::set<std::string> expected;
  for (const auto& spec : enumerateRuns(loadSuite(kSuite))) expected.insert(spec.id());
  EXPECT_EQ(ids, expected);
}

TEST(ScaleOut, ShardsAreDeterministic) {
  const auto suite = loadSuite(kSuite);
  for (int i = 0; i < 3; ++i) {
    const auto a = enumerateRuns(suite, Shard{i, 3}), b = enumerateRuns(suite, Shard{i, 3});
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].id(), b[k].id());
  }
  // The same shard run twice, by separate processes: the same records, byte for byte.
  const std::string d = test::freshDir("scale_determinism");
  runFakeSuite(d + "/x", "1/3");
  runFakeSuite(d + "/y", "1/3", 2);
  EXPECT_EQ(sortedLines(d + "/x/runs.jsonl"), sortedLines(d + "/y/runs.jsonl"));
  EXPECT_FALSE(sortedLines(d + "/x/runs.jsonl").empty());
}

TEST(ScaleOut, MergeOfAllShardsEqualsTheUnshardedSuite) {
  const std::string d = test::freshDir("scale_merge");
  for (int i = 0; i < 3; ++i) runFakeSuite(d + "/s" + std::to_string(i), std::to_string(i) + "/3");
  const auto r =
      runCommand(std::string(OB_CLI) + " merge " + d + "/s2 " + d + "/s0 " + d + "/s1 --out " + d + "/m");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "merged 3 shard folders into " + d + "/m\n");
  EXPECT_EQ(r.err, "");
  expectSameResults(d + "/m", unsharded());
  const auto m = report::loadResultSet(d + "/m");
  EXPECT_EQ(m.manifest.shard, "0/1");
  EXPECT_EQ(m.manifest.merged_from, (std::vector<std::string>{d + "/s0", d + "/s1", d + "/s2"}));
  // The merged folder is a result folder like any other: report and check read it.
  const auto rep = runCommand(std::string(OB_CLI) + " report " + d + "/m");
  EXPECT_EQ(rep.exit_code, 0) << rep.err;
  std::ofstream(d + "/t.yaml") << "checks:\n  - {metric: errors, max: 0}\n  - {metric: goals, min: 2}\n";
  const auto chk = report::checkResults(d + "/m", report::loadThresholds(d + "/t.yaml"));
  EXPECT_TRUE(chk.passed()) << chk.violations.front();
  EXPECT_EQ(chk.checks, 10);  // 2 rules x 5 (scenario, variant)
}

TEST(ScaleOut, MergeLeavesOutALineCutShortAndWarns) {
  const std::string d = test::freshDir("scale_cut");
  for (int i = 0; i < 2; ++i) runFakeSuite(d + "/s" + std::to_string(i), std::to_string(i) + "/2");
  // Shard 1 was killed while appending: its last record is cut short (no '\n').
  const std::string jsonl = d + "/s1/runs.jsonl";
  const std::string text = slurp(jsonl);
  const std::size_t last = text.rfind('\n', text.size() - 2);
  std::ofstream(jsonl, std::ios::trunc) << text.substr(0, last + 1) << text.substr(last + 1, 20);
  const auto r = runCommand(std::string(OB_CLI) + " merge " + d + "/s0 " + d + "/s1 --out " + d + "/m");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.err.find("merge: warning: " + jsonl + " ends in a line cut short (a killed run); it is left out"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(interrupted? `suite --resume` it first)"), std::string::npos) << r.err;
  const auto merged = sortedLines(d + "/m/runs.jsonl");
  for (const auto& l : merged) EXPECT_EQ(l.back(), '}') << "a cut line was copied: " << l;
  EXPECT_EQ(merged.size(), sortedLines(unsharded() + "/runs.jsonl").size() - 1);
  EXPECT_EQ(runCommand(std::string(OB_CLI) + " report " + d + "/m").exit_code, 0);
}

TEST(ScaleOut, MergeRefusesOverlappingAndMismatchedShards) {
  const std::string d = test::freshDir("scale_refuse");
  runFakeSuite(d + "/s0", "0/2");
  runFakeSuite(d + "/s1", "1/2");
  // The same shard twice.
  fs::copy(d + "/s0", d + "/s0copy", fs::copy_options::recursive);
  EXPECT_EQ(errorOf([&] {
              mergeShards({d + "/s0", d + "/s0copy"}, d + "/m1", "t");
            }),
            "merge: " + d + "/s0copy and " + d + "/s0 are both shard 0/2");
  // A shard of another split of the same suite.
  runFakeSuite(d + "/t0", "0/3");
  EXPECT_EQ(errorOf([&] {
              mergeShards({d + "/s0", d + "/t0"}, d + "/m2", "t");
            }),
            "merge: " + d + "/t0 and " + d +
                "/s0 are shards of different suites (scenarios, seeds, variants, segmenter model files or "
                "shard count differ)");
  // A shard of another suite.
  const auto other = runCommand(std::string(OB_FAKE_ENGINE) +
                                " suite tests/runner/fixtures/report_suite --out " + d + "/o1 --shard 1/2");
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(errorOf([&] {
              mergeShards({d + "/s0", d + "/o1"}, d + "/m3", "t");
            }),
            "merge: " + d + "/o1 and " + d +
                "/s0 are shards of different suites (scenarios, seeds, variants, segmenter model files or "
                "shard count differ)");
  // Overlapping runs: shard 1's folder holding a run of shard 0 as well.
  fs::copy(d + "/s1", d + "/s1bad", fs::copy_options::recursive);
  const std::string first_of_s0 = sortedLines(d + "/s0/runs.jsonl").front();
  std::ofstream(d + "/s1bad/runs.jsonl", std::ios::app) << first_of_s0 << "\n";
  const auto rec = records::fromJsonLine(first_of_s0, "t");
  EXPECT_EQ(errorOf([&] {
              mergeShards({d + "/s0", d + "/s1bad"}, d + "/m4", "t");
            }),
            "merge: run " + rec.run_id + " is in both " + d + "/s0 and " + d + "/s1bad (overlapping shards)");
  for (const char* m : {"/m1", "/m2", "/m3", "/m4"}) EXPECT_FALSE(fs::exists(d + m)) << m;
  // Through the CLI: one line, exit 2.
  const auto r = runCommand(std::string(OB_CLI) + " merge " + d + "/s0 " + d + "/s0copy --out " + d + "/m5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: merge: " + d + "/s0copy and " + d + "/s0 are both shard 0/2\n");
  // A missing shard merges with a warning.
  const auto w = runCommand(std::string(OB_CLI) + " merge " + d + "/s0 --out " + d + "/m6");
  EXPECT_EQ(w.exit_code, 0);
  EXPECT_EQ(w.err, "merge: warning: shards 1/2 are missing; the merged results are incomplete\n");
}

TEST(ScaleOut, SlurmArrayExampleRunsAsSlurmWouldRunIt) {
  const std::string d = test::freshDir("scale_slurm");
  const std::string env = "PATH=" + shimPath(d) + " SUITE=" + kSuite + " RESULTS=" + d + "/results";
  const int n = 3;
  // sbatch --array=0-2: Slurm sets these for every task.
  for (int i = 0; i < n; ++i) {
    const auto r =
        runCommand("env " + env + " SLURM_ARRAY_TASK_ID=" + std::to_string(i) +
                   " SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 SLURM_ARRAY_TASK_STEP=1"
                   " SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 bash docs/examples/slurm_suite.sbatch");
    ASSERT_EQ(r.exit_code, 0) << "task " << i << ":\n" << r.out << r.err;
  }
  // A resubmitted task resumes its shard instead of refusing the folder.
  const auto again = runCommand(
      "env " + env + " SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 bash docs/examples/slurm_suite.sbatch");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  // An array that does not start at 0 is refused before anything runs.
  const auto bad = runCommand("env " + env +
                              " SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 bash "
                              "docs/examples/slurm_suite.sbatch");
  EXPECT_EQ(bad.exit_code, 2);
  const auto merge = runCommand("env " + env + " bash docs/examples/slurm_merge.sbatch");
  ASSERT_EQ(merge.exit_code, 0) << merge.out << merge.err;
  expectSameResults(d + "/results/merged", unsharded());
  EXPECT_TRUE(fs::exists(d + "/results/merged/report.html"));
}

TEST(ScaleOut, KubernetesIndexedJobExampleRunsAsTheJobControllerWouldRunIt) {
  const auto docs = YAML::LoadAllFromFile("docs/examples/k8s_indexed_job.yaml");
  YAML::Node job;
  for (const auto& doc : docs) {
    if (doc["kind"].as<std::string>() == "Job") job = doc;
  }
  ASSERT_TRUE(job) << "no Job in the manifest";
  const auto spec = job["spec"];
  EXPECT_EQ(spec["completionMode"].as<std::string>(), "Indexed");
  const int completions = spec["completions"].as<int>();
  const auto container = spec["template"]["spec"]["containers"][0];
  std::map<std::string, std::string> env;
  for (const auto& e : container["env"]) env[e["name"].as<std::string>()] = e["value"].as<std::string>();
  ASSERT_EQ(std::stoi(env.at("SHARDS")), completions) << "SHARDS must equal spec.completions";
  EXPECT_EQ(container["command"][0].as<std::string>(), "/bin/sh");
  const std::string script = container["args"][0].as<std::string>();
  EXPECT_NE(script.find("$JOB_COMPLETION_INDEX/$SHARDS"), std::string::npos);

  // One pod per index, with the manifest's environment (results and suite pointed at the test's).
  const std::string d = test::freshDir("scale_k8s");
  std::ofstream(d + "/shard.sh") << script;
  const std::string base = "env PATH=" + shimPath(d) + " SUITE=" + kSuite + " RESULTS=" + d +
                           "/results SHARDS=" + env.at("SHARDS") + " JOBS=" + env.at("JOBS");
  for (int i = 0; i < completions; ++i) {
    const auto r =
        runCommand(base + " JOB_COMPLETION_INDEX=" + std::to_string(i) + " /bin/sh " + d + "/shard.sh");
    ASSERT_EQ(r.exit_code, 0) << "index " << i << ":\n" << r.out << r.err;
  }
  // A replacement pod for a failed index resumes.
  EXPECT_EQ(runCommand(base + " JOB_COMPLETION_INDEX=3 /bin/sh " + d + "/shard.sh").exit_code, 0);

  const auto merge_job = YAML::LoadFile("docs/examples/k8s_merge_job.yaml");
  const auto mc = merge_job["spec"]["template"]["spec"]["containers"][0];
  std::ofstream(d + "/merge.sh") << mc["args"][0].as<std::string>();
  const auto r = runCommand("env PATH=" + shimPath(d) + " RESULTS=" + d + "/results THRESHOLDS= /bin/sh " +
                            d + "/merge.sh");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expectSameResults(d + "/results/merged", unsharded());
}

}  // namespace
}  // namespace ob::runner
