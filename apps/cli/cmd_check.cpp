// orchard-bench check: a result folder against a thresholds file (CI gate).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "apps/cli/commands.hpp"
#include "report/check.hpp"

namespace ob::cli {

int checkAndPrint(const std::string& results_dir, const report::Thresholds& thresholds) {
  const auto outcome = report::checkResults(results_dir, thresholds);
  for (const auto& v : outcome.violations) std::printf("%s\n", v.c_str());
  std::printf("check: %s (%zu rules in %s)\n", outcome.summaryLine().c_str(), thresholds.rules.size(),
              thresholds.path.c_str());
  std::fflush(stdout);
  return outcome.passed() ? 0 : 1;
}

void addCheckCommand(CommandRegistry& registry) {
  struct Options {
    std::string dir, thresholds;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = registry.add(
      "check", "Check a result folder against a thresholds file: one line per violation, exit 1 if any",
      [o] { return checkAndPrint(o->dir, report::loadThresholds(o->thresholds)); });
  app->add_option("dir", o->dir, "Result folder (written by suite or merge)")->required();
  app->add_option("thresholds", o->thresholds, "Thresholds file (YAML, see docs/report.md)")->required();
}

}  // namespace ob::cli
