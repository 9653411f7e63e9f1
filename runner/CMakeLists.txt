# ob_runner: ties sim, perception, costmap, planner and navigation together — scenario files, run
# configs, the closed-loop / static engine and suites. Writes results (ob_records); the report
# (ob_report) and the subcommands (apps/cli) are not its job.
# OpenCV: contour tracing for the dataset writer's polygons, in dataset_writer.cpp only.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
ob_add_library(ob_runner
  SOURCES
    scenario.cpp suite.cpp run_pool.cpp nav2_params.cpp run_config.cpp run_assembly.cpp run_metrics.cpp
    sim_bridge.cpp robot_frames.cpp run_artefacts.cpp engine.cpp dataset_writer.cpp sensor_wiring.cpp
  PUBLIC_LIBS ob_records ob_navigation ob_planner ob_costmap ob_perception ob_sim ob_msgs ob_common
  PRIVATE_LIBS spdlog::spdlog nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(ob_runner SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
