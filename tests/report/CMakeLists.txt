# Tests of report/ on synthetic result folders (ob_test_synthetic, tests/runner/support) and its
# benchmark; the CLI cases run orchard-bench report / compare / check.
if(OB_BUILD_TESTS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  ob_add_gtest(report_test
    SOURCES stats_test.cpp report_analysis_test.cpp report_test.cpp report_chromium_test.cpp compare_test.cpp
            check_test.cpp
    LIBS ob_report ob_test_synthetic ${OpenCV_LIBS})
  target_include_directories(report_test PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(report_test PRIVATE OB_CLI="$<TARGET_FILE:orchard-bench>")
  add_dependencies(report_test orchard-bench)
endif()

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_report SOURCES report_bench.cpp LIBS ob_test_synthetic ob_report)
endif()
