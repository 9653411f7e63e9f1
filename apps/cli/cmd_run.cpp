// orchard-bench run: one scenario, one seed — one variant into a run folder, or every variant
// of the seed into a result folder that `report` reads.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "apps/cli/commands.hpp"
#include "common/error.hpp"
#include "runner/engine.hpp"
#include "runner/run_assembly.hpp"
#include "runner/suite.hpp"

namespace ob::cli {

void addRunCommand(CommandRegistry& registry) {
  struct Options {
    std::string scenario;
    std::optional<unsigned long long> seed;
    std::string variant;
    std::string out;
    std::string run_id;
    double snapshots = 0.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = registry.add(
      "run", "Run one scenario: one variant (--variant) or every variant of one seed", [o, &registry] {
        runner::Scenario scenario = runner::Scenario::load(o->scenario);
        const std::uint64_t seed = o->seed ? *o->seed : scenario.seeds().front();
        if (!o->variant.empty()) {
          const runner::Variant& variant = scenario.variant(o->variant);
          runner::RunRequest req;
          req.scenario = &scenario;
          req.seed = seed;
          req.variant = &variant;
          req.out_dir = o->out;
          req.run_id = o->run_id;
          req.snapshot_period = o->snapshots;
          const auto records = runner::executeRun(req);
          int ok = 0;
          for (const auto& r : records) ok += r.outcome == records::Outcome::kSucceeded;
          std::printf("%s seed %llu %s: %d/%zu goals reached; results in %s\n", scenario.name().c_str(),
                      static_cast<unsigned long long>(seed), variant.name.c_str(), ok, records.size(),
                      o->out.c_str());
          return 0;
        }
        // Every variant of the seed, as a one-scenario suite (same layout as `suite`).
        scenario.setSeeds({seed});
        runner::SuiteOptions opts;
        opts.segmenters[scenario.name()] = runner::validateScenario(scenario);
        opts.out_dir = o->out;
        opts.suite_name = o->scenario;
        opts.command_line = commandLine(registry.app());
        opts.self_exe = selfExe();
        const std::vector<runner::Scenario> suite = {scenario};
        const auto res = runner::runSuite(suite, runner::enumerateRuns(suite), opts);
        std::printf("%d runs in %s (%d errors); report with: orchard-bench report %s\n",
                    res.ran + res.done_before, o->out.c_str(), res.failed, o->out.c_str());
        return res.interrupted ? 130 : (res.failed > 0 ? 1 : 0);
      });
  app->add_option("scenario", o->scenario, "Scenario file (scenarios/*.yaml)")->required();
  app->add_option("--seed", o->seed, "Seed (default: the scenario's first)")->check(unsignedInteger());
  app->add_option("--variant", o->variant, "One variant: write a single run folder to --out");
  app->add_option("--out", o->out, "Output folder")->required();
  app->add_option("--run-id", o->run_id, "Run id recorded in the results (the suite sets it)");
  app->add_option("--snapshots", o->snapshots,
                  "With --variant: write both costmaps and the followed path every S seconds of sim time to "
                  "OUT/snapshots/")
      ->check(CLI::PositiveNumber);
}

}  // namespace ob::cli
