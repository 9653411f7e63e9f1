if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  # Procedural labelled frames shared by the tests and the benchmarks.
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(ob_test_synthetic_scene STATIC synthetic_scene.cpp)
  target_include_directories(ob_test_synthetic_scene PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(ob_test_synthetic_scene SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(ob_test_synthetic_scene PUBLIC ob_pipeline PRIVATE ${OpenCV_LIBS})
  ob_set_warnings(ob_test_synthetic_scene)
endif()

if(OB_BUILD_TESTS)
  ob_add_gtest(perception_test
    SOURCES approximate_time_test.cpp depth_cloud_test.cpp exact_time_test.cpp pcd_io_test.cpp
            pose_buffer_test.cpp
    LIBS ob_pipeline)
  # The segmenters train and run models: their own binary, so the fast tests stay fast.
  ob_add_gtest(perception_segmenter_test
    SOURCES forest_test.cpp oracle_segmenter_test.cpp segmentation_dataset_test.cpp segmentation_test.cpp
            perception_pipeline_test.cpp yolo_segmenter_test.cpp
    LIBS ob_test_synthetic_scene nlohmann_json::nlohmann_json)
endif()
