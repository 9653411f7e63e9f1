#include "runner/cli/commands.hpp"

namespace ob::cli {

// One line per subcommand; each lives in its own runner/cli/cmd_<name>.cpp and is declared in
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

}  // namespace ob::cli
