if(OB_BUILD_TESTS)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  ob_add_gtest(costmap_test
    SOURCES costmap_2d_test.cpp footprint_test.cpp
            costmap_layer_test.cpp layered_costmap_test.cpp obstacle_layer_test.cpp laser_projection_test.cpp
            voxel_layer_test.cpp inflation_layer_test.cpp static_layer_test.cpp map_io_test.cpp
            traversability_layer_test.cpp costmap_stack_test.cpp costmap_export_test.cpp scan_file_test.cpp
            grid_shift_test.cpp denoise_layer_test.cpp
    LIBS ob_costmap ${OpenCV_LIBS} spdlog::spdlog)
  target_include_directories(costmap_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(costmap_test PRIVATE OB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The `costmap` subcommand end to end (exit codes, messages, files).
add_test(NAME cli.costmap
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:orchard-bench> -DSRC=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_costmap -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_costmap_test.cmake)
set_tests_properties(cli.costmap PROPERTIES LABELS "cli" TIMEOUT 120)

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_costmap SOURCES bench_costmap.cpp LIBS ob_costmap)
  target_compile_definitions(bench_costmap PRIVATE OB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
