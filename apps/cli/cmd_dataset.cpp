// orchard-bench dataset SCENARIO --frames N --out DIR: an Ultralytics YOLO-seg dataset of the
// scenario's world from random robot poses, annotated with the one ground truth (layout in
// runner/dataset_writer.hpp and docs/sim.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <optional>

#include "apps/cli/commands.hpp"
#include "apps/cli/progress.hpp"
#include "common/error.hpp"
#include "runner/dataset_writer.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/simulator.hpp"

namespace ob::cli {
namespace {

struct DatasetArgs {
  std::string scenario;
  std::string out;
  std::optional<unsigned long long> seed;
  runner::DatasetOptions options;
  int threads = 0;
  bool quiet = false;
};

int runDataset(const DatasetArgs& a) {
  if (a.options.frames < 1)
    throw UserError("dataset: --frames: expected at least 1, got " + std::to_string(a.options.frames));
  if (a.options.val_fraction < 0 || a.options.test_fraction < 0 ||
      a.options.val_fraction + a.options.test_fraction > 1)
    throw UserError("dataset: --val, --test: expected fractions in [0, 1] that sum to at most 1");
  sim::SimScenario sc = sim::loadSimScenario(a.scenario);
  if (!sc.sensors.camera.enabled)
    throw UserError(a.scenario + ": sensors.camera.enabled: expected true for a dataset");
  const std::uint64_t seed = a.seed.value_or(sc.seed);
  sim::Simulator sim(sc.world, sc.sensors, seed, {a.threads});
  Progress progress("dataset", "images", a.options.frames, a.quiet);
  runner::DatasetOptions options = a.options;
  options.on_frame = [&progress] { progress.advance(); };
  const runner::DatasetSummary s = runner::writeYoloDataset(sim, a.out, options, seed);
  progress.finish();
  std::printf("dataset: %d train, %d val, %d test images, %zu polygon rows in %s\n", s.train, s.val, s.test,
              s.rows, a.out.c_str());
  return 0;
}

}  // namespace

void addDatasetCommand(CommandRegistry& registry) {
  auto args = std::make_shared<DatasetArgs>();
  CLI::App* cmd =
      registry.add("dataset", "Write an Ultralytics YOLO-seg dataset (obstacle / traversable) of a world",
                   [args] { return runDataset(*args); });
  cmd->add_option("scenario", args->scenario, "Scenario YAML (its world: and sensors: sections)")->required();
  cmd->add_option("--frames", args->options.frames, "Number of images")->required();
  cmd->add_option("--out", args->out, "Output folder (new or empty)")->required();
  cmd->add_option("--seed", args->seed, "Seed (default: the scenario's seed:)")->check(unsignedInteger());
  cmd->add_option("--val", args->options.val_fraction, "Share of images in val/ (default 0.2)")
      ->check(finiteNumber());
  cmd->add_option("--test", args->options.test_fraction, "Share of images in test/ (default 0)")
      ->check(finiteNumber());
  cmd->add_option("--threads", args->threads,
                  "llvmpipe threads (LP_NUM_THREADS) when the environment sets none");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
}

}  // namespace ob::cli
