if(OB_BUILD_TESTS)
  ob_add_gtest(runner_test
    SOURCES stats_test.cpp scenario_test.cpp results_test.cpp
    LIBS ob_runner)
endif()
