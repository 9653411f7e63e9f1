#include "apps/cli/command_registry.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

namespace ob::cli {

CLI::App* CommandRegistry::add(const std::string& name, const std::string& description,
                               std::function<int()> action) {
  CLI::App* sub = app_.add_subcommand(name, description);
  actions_[sub] = std::move(action);
  return sub;
}

int CommandRegistry::run() const {
  for (const CLI::App* sub : app_.get_subcommands()) {
    auto it = actions_.find(sub);
    if (it != actions_.end()) return it->second();
  }
  std::cerr << app_.help();
  return 2;
}

}  // namespace ob::cli
