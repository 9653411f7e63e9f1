#pragma once

#include <string>

#include "apps/cli/command_registry.hpp"

namespace CLI {
class Validator;
}

namespace ob::report {
struct Thresholds;
}

namespace ob::cli {

// Each subcommand's registration function, defined in apps/cli/cmd_<name>.cpp.
void addCostmapCommand(CommandRegistry& registry);
void addRenderCommand(CommandRegistry& registry);
void addDatasetCommand(CommandRegistry& registry);
void addSuiteCommand(CommandRegistry& registry);
void addMergeCommand(CommandRegistry& registry);
void addReportCommand(CommandRegistry& registry);
void addCompareCommand(CommandRegistry& registry);
void addCheckCommand(CommandRegistry& registry);
void addPlanCommand(CommandRegistry& registry);
void addPlanBenchCommand(CommandRegistry& registry);

void addRunCommand(CommandRegistry& registry);

//! Path of the running orchard-bench binary (/proc/self/exe), for child processes.
std::string selfExe();
void addSegmentCommand(CommandRegistry& registry);
void addTrainSegmenterCommand(CommandRegistry& registry);

//! A CLI11 check that a number flag is finite: CLI11 reads "nan" and "inf" as numbers, and
//! CLI::Range lets NaN through (every comparison with it is false).
const CLI::Validator& finiteNumber();
//! A CLI11 check that an unsigned flag (a seed) is written as digits only: CLI11 reads "-1" into
//! an unsigned integer as 18446744073709551615.
const CLI::Validator& unsignedInteger();

//! The command line as parsed (subcommand and its options), recorded in result manifests.
std::string commandLine(const CLI::App& app);

//! Checks a result folder against thresholds, prints each violation and a summary line on
//! stdout; returns the exit code (0 passed, 1 a check failed). Used by `check` and `suite --check`.
int checkAndPrint(const std::string& results_dir, const report::Thresholds& thresholds);

}  // namespace ob::cli
