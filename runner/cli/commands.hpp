#pragma once

#include <string>

#include "runner/cli/command_registry.hpp"

namespace ob::cli {

// Each subcommand's registration function, defined in runner/cli/cmd_<name>.cpp.
void addSuiteCommand(CommandRegistry& registry);
void addMergeCommand(CommandRegistry& registry);
void addSegmentCommand(CommandRegistry& registry);
void addTrainSegmenterCommand(CommandRegistry& registry);

//! The command line as parsed (subcommand and its options), recorded in result manifests.
std::string commandLine(const CLI::App& app);

}  // namespace ob::cli
