# ob_runner: ties sim, pipeline and planner together — scenario runner, suites, reports, and the
# orchard-bench subcommands (runner/cli).
ob_add_library(ob_runner
  SOURCES
    cli/command_registry.cpp cli/commands.cpp cli/cmd_suite.cpp
    cli/cmd_segment.cpp cli/cmd_train_segmenter.cpp cli/segmentation_report.cpp
    report/stats.cpp
    results.cpp scenario.cpp suite.cpp
  PUBLIC_LIBS ob_pipeline ob_common spdlog::spdlog
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(ob_runner PUBLIC CLI11::CLI11)
endif()
