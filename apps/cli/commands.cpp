#include "apps/cli/commands.hpp"

#include <CLI/CLI.hpp>
#include <cmath>

namespace ob::cli {

// One line per subcommand; each lives in its own apps/cli/cmd_<name>.cpp and is declared in
// commands.hpp.
void registerAllCommands(CommandRegistry& registry) {
  addCostmapCommand(registry);
  addRenderCommand(registry);
  addDatasetCommand(registry);
  addRunCommand(registry);
  addSuiteCommand(registry);
  addMergeCommand(registry);
  addReportCommand(registry);
  addCompareCommand(registry);
  addCheckCommand(registry);
  addPlanCommand(registry);
  addPlanBenchCommand(registry);
  addSegmentCommand(registry);
  addTrainSegmenterCommand(registry);
}

const CLI::Validator& finiteNumber() {
  static const CLI::Validator validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        if (CLI::detail::lexical_cast(s, v) && !std::isfinite(v)) return "expected a finite number, got " + s;
        return {};
      },
      "FINITE");
  return validator;
}

const CLI::Validator& unsignedInteger() {
  static const CLI::Validator validator(
      [](std::string& s) -> std::string {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected an unsigned integer (digits only), got " + s;
        return {};
      },
      "UINT");
  return validator;
}

}  // namespace ob::cli
