if(OB_BUILD_TESTS)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  ob_add_gtest(costmap_test
    SOURCES costmap_2d_test.cpp footprint_test.cpp
            costmap_layer_test.cpp layered_costmap_test.cpp obstacle_layer_test.cpp laser_projection_test.cpp
            voxel_layer_test.cpp inflation_layer_test.cpp static_layer_test.cpp map_io_test.cpp
            traversability_layer_test.cpp costmap_stack_test.cpp costmap_export_test.cpp scan_file_test.cpp
    LIBS ob_pipeline ${OpenCV_LIBS} spdlog::spdlog)
  target_include_directories(costmap_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
