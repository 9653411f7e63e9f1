if(OB_BUILD_TESTS)
  ob_add_gtest(runner_test
    SOURCES scenario_test.cpp run_config_test.cpp sensor_wiring_test.cpp robot_frames_test.cpp
    LIBS ob_runner)
endif()

# The dataset writer (runner/dataset_writer.hpp): rows from the annotation, the folder layout,
# and polygons against masks/ on rendered orchard frames (OSMesa, headless).
if(OB_BUILD_TESTS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  ob_add_gtest(runner_dataset_test
    SOURCES dataset_writer_test.cpp ../sim/lsan_suppressions.cpp
    LIBS ob_runner ${OpenCV_LIBS}
    LABELS sim)
  target_include_directories(runner_dataset_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()

# Synthetic result folders and ob_fake_engine, a stand-in for `orchard-bench run` with made-up
# numbers: the report, compare and check tests (tests/report) and the scale-out test run on
# folders with known content. Both run suites, hence ob_runner.
if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(ob_test_synthetic STATIC support/synthetic_results.cpp)
  target_include_directories(ob_test_synthetic PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(ob_test_synthetic PUBLIC ob_runner ob_records PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  ob_set_warnings(ob_test_synthetic)
  add_executable(ob_fake_engine support/fake_engine.cpp)
  target_link_libraries(ob_fake_engine PRIVATE ob_test_synthetic nlohmann_json::nlohmann_json)
  ob_set_warnings(ob_fake_engine)
endif()

# Sharded suites on ob_fake_engine, merged and reported by orchard-bench (docs/scale-out.md).
if(OB_BUILD_TESTS)
  ob_add_gtest(runner_scale_out_test
    SOURCES scale_out_test.cpp
    LIBS ob_test_synthetic ob_report ob_runner)
  target_compile_definitions(runner_scale_out_test PRIVATE
    OB_FAKE_ENGINE="$<TARGET_FILE:ob_fake_engine>" OB_CLI="$<TARGET_FILE:orchard-bench>")
  add_dependencies(runner_scale_out_test ob_fake_engine orchard-bench)
endif()

# The closed loop end to end on small scenarios (minutes of sim time in seconds).
if(OB_BUILD_TESTS)
  ob_add_gtest(runner_engine_test
    SOURCES engine_test.cpp
    LIBS ob_runner nlohmann_json::nlohmann_json
    LABELS integration
    TIMEOUT 600)
  target_compile_definitions(runner_engine_test PRIVATE OB_CLI="$<TARGET_FILE:orchard-bench>"
                             OB_SEGMENTER_PEER="$<TARGET_FILE:segmenter_peer>")
  add_dependencies(runner_engine_test orchard-bench segmenter_peer)
endif()

# What the estimated frames (RobotFrames, CostmapFanOut's map ← odom) cost per simulated second.
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_runner
    SOURCES bench_runner.cpp
    LIBS ob_runner)
endif()

# The 3-D LiDAR path per sweep: a VLP-16 scan in orchard_grass, placed by the pipeline, and the
# local costmap's update with it (issue 13: <= 15 ms per 0.1 s sweep, one core).
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_lidar3d SOURCES bench_lidar3d.cpp LIBS ob_sim ob_perception ob_costmap)
endif()
