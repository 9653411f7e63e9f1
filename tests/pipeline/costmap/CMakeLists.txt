if(OB_BUILD_TESTS)
  ob_add_gtest(costmap_test
    SOURCES costmap_2d_test.cpp footprint_test.cpp
    LIBS ob_pipeline)
endif()
