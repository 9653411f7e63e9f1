if(OB_BUILD_TESTS)
  ob_add_gtest(runner_test
    SOURCES stats_test.cpp scenario_test.cpp run_config_test.cpp
    LIBS ob_runner)
endif()

# Synthetic result folders and ob_fake_engine, a stand-in for `orchard-bench run` with made-up
# numbers: the report, compare, check and scale-out tests run on folders with known content.
if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(ob_test_synthetic STATIC support/synthetic_results.cpp)
  target_include_directories(ob_test_synthetic PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(ob_test_synthetic PUBLIC ob_runner PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  ob_set_warnings(ob_test_synthetic)
  add_executable(ob_fake_engine support/fake_engine.cpp)
  target_link_libraries(ob_fake_engine PRIVATE ob_test_synthetic nlohmann_json::nlohmann_json)
  ob_set_warnings(ob_fake_engine)
endif()

if(OB_BUILD_TESTS)
  ob_add_gtest(runner_report_test
    SOURCES report_analysis_test.cpp report_test.cpp report_chromium_test.cpp compare_test.cpp check_test.cpp
            scale_out_test.cpp
    LIBS ob_test_synthetic ob_runner ${OpenCV_LIBS})
  target_include_directories(runner_report_test PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(runner_report_test PRIVATE
    OB_FAKE_ENGINE="$<TARGET_FILE:ob_fake_engine>" OB_CLI="$<TARGET_FILE:orchard-bench>")
  add_dependencies(runner_report_test ob_fake_engine orchard-bench)
endif()

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_report SOURCES report_bench.cpp LIBS ob_test_synthetic ob_runner)
endif()

# The closed loop end to end on small scenarios (minutes of sim time in seconds).
if(OB_BUILD_TESTS)
  ob_add_gtest(runner_engine_test
    SOURCES engine_test.cpp
    LIBS ob_runner nlohmann_json::nlohmann_json
    LABELS integration
    TIMEOUT 600)
  target_compile_definitions(runner_engine_test PRIVATE OB_CLI="$<TARGET_FILE:orchard-bench>")
  add_dependencies(runner_engine_test orchard-bench)
endif()
