// orchard-bench: the command-line entry point. Subcommands live in apps/cli/.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "apps/cli/command_registry.hpp"
#include "common/error.hpp"
#include "common/text.hpp"
#include "common/version.hpp"
#include "pipeline/perception/external_segmenter.hpp"

namespace {

//! Log to stderr, so that stdout carries only a command's own output.
void setUpLogging(const std::string& level) {
  auto logger = spdlog::stderr_color_mt("orchard-bench");
  logger->set_pattern("[%l] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(level));
}

}  // namespace

int main(int argc, char** argv) {
  // Named: otherwise CLI11 takes argv[0], and every usage line shows the absolute build path.
  CLI::App app{"orchard-bench: measures a Nav2 traversability costmap layer in simulated orchards",
               "orchard-bench"};
  app.require_subcommand(0, 1);
  // Options of the program (--log-level) are accepted after the subcommand too: subcommands
  // created from here on pass what they do not know to the program.
  app.fallthrough();
  const std::string version = "orchard-bench " + ob::versionString() + " (" + ob::gitRevision() + ")";
  app.set_version_flag("--version", version);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  ob::cli::CommandRegistry registry(app);
  ob::cli::registerAllCommands(registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << version << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    // One line, exit 2 — CLI11's own exit codes are not ours.
    std::cerr << "orchard-bench: error: " << ob::escapeForMessage(e.what()) << " (see --help)\n";
    return ob::kExitBadInput;
  } catch (const ob::UserError& e) {
    std::cerr << "orchard-bench: error: " << ob::escapeForMessage(e.what()) << "\n";
    return ob::kExitBadInput;
  }

  setUpLogging(log_level);
  try {
    return registry.run();
  } catch (const ob::UserError& e) {
    std::cerr << "orchard-bench: error: " << ob::escapeForMessage(e.what()) << "\n";
    return ob::kExitBadInput;
  } catch (const ob::perception::SegmenterProcessError& e) {
    // Not our bug and not the user's input: the run failed; the suite records it as an error.
    std::cerr << "orchard-bench: error: " << ob::escapeForMessage(e.what()) << "\n";
    return ob::kExitRunFailed;
  } catch (const std::exception& e) {
    std::cerr << "orchard-bench: internal error: " << ob::escapeForMessage(e.what()) << "\n";
    return 3;
  }
}
