# ob_runner: ties sim, perception, costmap, planner and navigation together — scenario files, run
# configs, the closed-loop / static engine and suites. Writes results (ob_records); the report
# (ob_report) and the subcommands (apps/cli) are not its job.
ob_add_library(ob_runner
  SOURCES
    scenario.cpp suite.cpp run_pool.cpp nav2_params.cpp run_config.cpp run_assembly.cpp run_metrics.cpp
    sim_bridge.cpp run_artefacts.cpp engine.cpp
  PUBLIC_LIBS ob_records ob_navigation ob_planner ob_costmap ob_perception ob_sim ob_msgs ob_common
  PRIVATE_LIBS spdlog::spdlog nlohmann_json::nlohmann_json)
