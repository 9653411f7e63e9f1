if(OB_BUILD_TESTS)
  ob_add_gtest(perception_test
    SOURCES approximate_time_test.cpp exact_time_test.cpp
    LIBS ob_pipeline)
endif()
