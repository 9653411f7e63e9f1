// orchard-bench suite / merge: paired runs of a folder of scenarios, and merging of shards.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "apps/cli/commands.hpp"
#include "common/error.hpp"
#include "report/check.hpp"
#include "runner/engine.hpp"
#include "runner/run_assembly.hpp"
#include "runner/suite.hpp"

namespace ob::cli {

std::string selfExe() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find the orchard-bench binary (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string commandLine(const CLI::App& app) {
  // CLI11 keeps no copy of argv; commands record the parsed form, which reproduces the run.
  std::string out = "orchard-bench";
  for (const CLI::App* sub : app.get_subcommands()) {
    out += " " + sub->get_name();
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->count() == 0 || opt->get_name() == "--help") continue;
      const auto results = opt->results();
      const std::string name = opt->get_lnames().empty() ? "" : "--" + opt->get_lnames().front();
      if (opt->get_items_expected_max() == 0) {  // a flag (-q): its results read "true"
        out += " " + name;
        continue;
      }
      for (const auto& r : results) out += (name.empty() ? " " : " " + name + " ") + r;
    }
  }
  return out;
}

void addSuiteCommand(CommandRegistry& registry) {
  struct Options {
    std::string suite;
    runner::SuiteOptions run;
    int seeds = 0;
    std::string shard = "0/1";
    std::string check;  // thresholds file, checked on the results once the suite finished
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = nullptr;
  app = registry.add("suite", "Run a suite (a folder of scenarios): every scenario x seed x variant, paired",
                     [o, &registry] {
                       runner::SuiteOptions opts = o->run;
                       opts.shard = runner::parseShard(o->shard);
                       opts.suite_name = o->suite;
                       opts.self_exe = selfExe();
                       opts.command_line = commandLine(registry.app());
                       // Read the thresholds first: a bad file must not cost a whole suite.
                       std::optional<report::Thresholds> thresholds;
                       if (!o->check.empty()) thresholds = report::loadThresholds(o->check);
                       auto suite = runner::loadSuite(o->suite);
                       if (o->seeds > 0) {
                         for (auto& s : suite) s.setSeedCount(o->seeds);
                       }
                       // Every scenario's every section, before the first run writes anything.
                       for (const auto& s : suite) opts.segmenters[s.name()] = runner::validateScenario(s);
                       const auto runs = runner::enumerateRuns(suite, opts.shard);
                       const auto res = runner::runSuite(suite, runs, opts);
                       std::printf("%d runs in %s: %d done earlier, %d ran now (%d errors)%s\n", res.total,
                                   opts.out_dir.c_str(), res.done_before, res.ran, res.failed,
                                   res.interrupted ? ", interrupted" : "");
                       if (res.interrupted) {
                         std::printf("%d runs not run; continue with: %s%s\n", res.not_run,
                                     opts.command_line.c_str(), opts.resume ? "" : " --resume");
                         return 130;
                       }
                       std::printf("results: %s/runs.jsonl, %s/summary.csv\n", opts.out_dir.c_str(),
                                   opts.out_dir.c_str());
                       std::printf("report:  orchard-bench report %s\n", opts.out_dir.c_str());
                       std::fflush(stdout);
                       const int checked = thresholds ? checkAndPrint(opts.out_dir, *thresholds) : 0;
                       return res.failed > 0 || checked != 0 ? 1 : 0;
                     });
  app->add_option("suite", o->suite, "Suite name (a folder under scenarios/) or a folder of scenario files")
      ->required();
  app->add_option("--out", o->run.out_dir, "Result folder")->required();
  app->add_option("--seeds", o->seeds, "Run seeds 0..K-1 instead of each scenario's own seeds")
      ->check(CLI::Range(1, 100000));
  app->add_option("--jobs,-j", o->run.jobs,
                  "Runs in parallel (separate processes; numbers do not depend on it)")
      ->check(CLI::Range(1, 256));
  app->add_flag("--resume", o->run.resume, "Continue the suite in --out: finished runs are kept");
  app->add_option("--shard", o->shard, "Run shard i of N (0-based), e.g. ${SLURM_ARRAY_TASK_ID}/8");
  app->add_flag("--quiet,-q", o->run.quiet, "No progress output");
  app->add_option("--check", o->check,
                  "After the suite, check its results against this thresholds file (as `check`); exit 1 on a "
                  "violation");
}

void addMergeCommand(CommandRegistry& registry) {
  struct Options {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app =
      registry.add("merge", "Merge the result folders of a suite's shards into one", [o, &registry] {
        runner::mergeShards(o->dirs, o->out, commandLine(registry.app()));
        std::printf("merged %zu shard folders into %s\n", o->dirs.size(), o->out.c_str());
        return 0;
      });
  app->add_option("dirs", o->dirs, "Shard result folders (written by suite --shard i/N)")->required();
  app->add_option("--out", o->out, "Merged result folder (must not hold results)")->required();
}

}  // namespace ob::cli
