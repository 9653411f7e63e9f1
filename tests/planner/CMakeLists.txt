if(OB_BUILD_TESTS)
  ob_add_gtest(planner_test
    SOURCES grid_search_test.cpp ompl_planner_test.cpp planner_factory_test.cpp regulated_pure_pursuit_test.cpp navigator_test.cpp planner_benchmark_test.cpp
    LIBS ob_planner)
endif()
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_planner
    SOURCES bench_planner.cpp
    LIBS ob_planner)
endif()
