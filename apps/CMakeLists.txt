# ob_cli: the orchard-bench subcommands (apps/cli), one file each; orchard-bench: the binary
# (main.cpp). apps/ is the only place that joins the runner and the report.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

ob_add_library(ob_cli
  SOURCES
    cli/command_registry.cpp cli/commands.cpp cli/cmd_suite.cpp cli/cmd_run.cpp cli/cmd_costmap.cpp
    cli/cmd_render.cpp cli/cmd_dataset.cpp cli/cmd_report.cpp cli/cmd_compare.cpp cli/cmd_check.cpp
    cli/cmd_plan.cpp cli/cmd_plan_bench.cpp cli/plan_support.cpp
    cli/cmd_segment.cpp cli/cmd_train_segmenter.cpp cli/segmentation_report.cpp cli/progress.cpp
  PUBLIC_LIBS ob_runner ob_report ob_records ob_planner ob_costmap ob_perception ob_sim ob_msgs ob_common
              spdlog::spdlog
  PRIVATE_LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# OpenCV's headers: cmd_plan.cpp only (the path drawn over the costmap PNG).
set_source_files_properties(cli/cmd_plan.cpp PROPERTIES INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIRS}")
if(TARGET CLI11::CLI11)
  target_link_libraries(ob_cli PUBLIC CLI11::CLI11)
endif()

add_executable(orchard-bench main.cpp)
target_link_libraries(orchard-bench PRIVATE ob_cli)
ob_set_warnings(orchard-bench)
