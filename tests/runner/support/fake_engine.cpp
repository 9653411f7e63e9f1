// ob_fake_engine: stands in for `orchard-bench run` (fast, with known numbers), so that the suite
// executor, shards, merge, report and check are tested end to end on real processes. It writes
// the run folder the engine will write, with numbers from the made-up model of
// synthetic_results.cpp (not measurements).
//
//   ob_fake_engine run SCENARIO --seed S --variant V --out DIR --run-id ID   (what runSuite calls)
//   ob_fake_engine suite SUITE_DIR --out OUT [--jobs N] [--shard i/N] [--resume] [--note TEXT]
// The second form takes `orchard-bench suite`'s options, so that the scale-out examples in
// docs/examples run unchanged in tests with this binary standing in for `orchard-bench suite`.
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "runner/scenario.hpp"
#include "runner/suite.hpp"
#include "tests/runner/support/synthetic_results.hpp"

namespace {

namespace fs = std::filesystem;

//! --name value pairs; a flag followed by another flag (or nothing) gets the value "".
std::map<std::string, std::string> flags(int argc, char** argv, int first) {
  std::map<std::string, std::string> out;
  for (int i = first; i < argc; ++i) {
    const std::string name = argv[i];
    const bool has_value = i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0;
    out[name] = has_value ? argv[++i] : "";
  }
  return out;
}

int runOne(const std::string& scenario_path, std::map<std::string, std::string> f) {
  const auto s = ob::runner::Scenario::load(scenario_path);
  ob::runner::Variant v = s.variant(f["--variant"]);
  // Scenario::resolve drops the whole document for a variant without `set:` (it merges a null
  // node over it); an empty mapping merges as intended. Reported to the lead, see the report.
  if (!v.set.IsMap()) v.set = YAML::Node(YAML::NodeType::Map);
  const std::uint64_t seed = std::stoull(f["--seed"]);
  const YAML::Node resolved = s.resolve(seed, v);
  ob::test::SyntheticArm arm;
  arm.name = v.name;
  arm.layer = v.layer;
  arm.clearing_policy = v.clearing_policy ? ob::records::toString(*v.clearing_policy) : "clear";
  if (resolved["pipeline"] && resolved["pipeline"]["segmenter"] &&
      resolved["pipeline"]["segmenter"]["confidence"])
    arm.confidence = resolved["pipeline"]["segmenter"]["confidence"].as<double>();
  const int goals =
      resolved["goals"] && resolved["goals"].IsSequence() ? static_cast<int>(resolved["goals"].size()) : 1;
  const bool rock =
      resolved["world"] && resolved["world"]["hidden_rock"] && resolved["world"]["hidden_rock"].as<bool>();
  auto records =
      ob::test::syntheticRun(s.name(), s.hash(), seed, arm, ob::records::toString(s.mode()), goals, rock);
  for (auto& r : records) r.run_id = f["--run-id"];
  ob::test::writeRunFolder(f["--out"], records, ob::test::syntheticWorld(seed, rock),
                           s.resolvedYaml(seed, v));
  return 0;
}

int runSuite(const std::string& suite_dir, std::map<std::string, std::string> f) {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return 3;
  ob::runner::SuiteOptions o;
  o.out_dir = f["--out"];
  o.jobs = f.count("--jobs") ? std::stoi(f["--jobs"]) : 1;
  o.shard = ob::runner::parseShard(f.count("--shard") ? f["--shard"] : "0/1");
  o.suite_name = suite_dir;
  o.command_line = "ob_fake_engine suite " + suite_dir + " --out " + o.out_dir;
  o.self_exe = std::string(self, static_cast<std::size_t>(n));
  o.quiet = true;
  o.resume = f.count("--resume") > 0;
  const auto suite = ob::runner::loadSuite(suite_dir);
  const auto res = ob::runner::runSuite(suite, ob::runner::enumerateRuns(suite, o.shard), o);
  if (f.count("--note")) {
    const std::string path = (fs::path(o.out_dir) / "suite.json").string();
    auto m = nlohmann::ordered_json::parse(ob::readFile(path));
    m["note"] = f["--note"];
    ob::writeFileAtomic(path, m.dump(2) + "\n");
  }
  std::printf("%d runs, %d failed\n", res.total, res.failed);
  return res.failed > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 2 ? argv[1] : "";
    if (cmd == "run") return runOne(argv[2], flags(argc, argv, 3));
    if (cmd == "suite") return runSuite(argv[2], flags(argc, argv, 3));
    std::fprintf(stderr,
                 "usage: ob_fake_engine run SCENARIO --seed S --variant V --out DIR --run-id ID\n"
                 "       ob_fake_engine suite SUITE_DIR --out OUT [--jobs N] [--shard i/N] [--resume] "
                 "[--note TEXT]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ob_fake_engine: %s\n", e.what());
    return 2;
  }
}
