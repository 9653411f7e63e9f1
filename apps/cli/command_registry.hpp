#pragma once

#include <functional>
#include <map>
#include <string>

namespace CLI {
class App;
}

namespace ob::cli {

//! The orchard-bench subcommands. Each command file adds its subcommand with add(), binding its
//! options to variables it owns; after parsing, run() calls the chosen command's action.
//! Actions return the process exit code (0 ok, 1 a check failed); bad input is reported by
//! throwing ob::UserError, which main() turns into one line and exit code 2.
class CommandRegistry {
 public:
  explicit CommandRegistry(CLI::App& app) : app_(app) {}

  //! Adds subcommand `name`; `action` runs when it was chosen on the command line.
  CLI::App* add(const std::string& name, const std::string& description, std::function<int()> action);
  //! Runs the chosen subcommand's action; prints help and returns 2 when none was chosen.
  int run() const;

  CLI::App& app() { return app_; }

 private:
  CLI::App& app_;
  std::map<const CLI::App*, std::function<int()>> actions_;
};

//! Adds every subcommand of orchard-bench (apps/cli/commands.cpp).
void registerAllCommands(CommandRegistry& registry);

}  // namespace ob::cli
