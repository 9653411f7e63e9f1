if(OB_BUILD_TESTS)
  ob_add_gtest(perception_test
    SOURCES approximate_time_test.cpp depth_cloud_test.cpp exact_time_test.cpp pcd_io_test.cpp
            pose_buffer_test.cpp
    LIBS ob_pipeline)
endif()
