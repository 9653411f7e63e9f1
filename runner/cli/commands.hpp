#pragma once

#include "runner/cli/command_registry.hpp"

namespace ob::cli {

// Each subcommand's registration function, defined in runner/cli/cmd_<name>.cpp.
void addRenderCommand(CommandRegistry& registry);
void addDatasetCommand(CommandRegistry& registry);

}  // namespace ob::cli
