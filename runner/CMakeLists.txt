# ob_runner: ties sim, pipeline and planner together — scenario runner, suites, reports, and the
# orchard-bench subcommands (runner/cli).
ob_add_library(ob_runner
  SOURCES cli/command_registry.cpp cli/commands.cpp cli/cmd_render.cpp cli/cmd_dataset.cpp
  PUBLIC_LIBS ob_pipeline ob_sim ob_common spdlog::spdlog)
if(TARGET CLI11::CLI11)
  target_link_libraries(ob_runner PUBLIC CLI11::CLI11)
endif()
