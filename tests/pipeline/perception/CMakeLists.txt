if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  # Procedural labelled frames shared by the tests and the benchmarks.
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(ob_test_synthetic_scene STATIC synthetic_scene.cpp ground_frame.cpp)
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
            perception_costmap_test.cpp perception_pipeline_test.cpp yolo_segmenter_test.cpp
    LIBS ob_test_synthetic_scene nlohmann_json::nlohmann_json)
endif()

if(OB_BUILD_TESTS)
  add_executable(make_synthetic_dataset make_synthetic_dataset.cpp)
  target_link_libraries(make_synthetic_dataset PRIVATE ob_test_synthetic_scene)
  ob_set_warnings(make_synthetic_dataset)
endif()

# The segment and train-segmenter commands, end to end on a small procedural dataset.
if(OB_BUILD_TESTS)
  set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set(ob $<TARGET_FILE:orchard-bench>)
  add_test(NAME perception_cli.make_dataset COMMAND make_synthetic_dataset ${cli_dir}/data 12 4)
  set_tests_properties(perception_cli.make_dataset PROPERTIES FIXTURES_SETUP perception_cli_data LABELS "unit;cli")
  add_test(NAME perception_cli.train_segmenter
           COMMAND ${ob} train-segmenter --data ${cli_dir}/data --out ${cli_dir}/forest.yml
                   --metrics-json ${cli_dir}/train_metrics.json)
  set_tests_properties(perception_cli.train_segmenter PROPERTIES
    FIXTURES_REQUIRED perception_cli_data FIXTURES_SETUP perception_cli_model LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "held-out \\(val\\):.*traversable +[0-9.]+ +[0-9.]+ +[0-9.]+")
  add_test(NAME perception_cli.segment_forest
           COMMAND ${ob} segment --backend forest --model ${cli_dir}/forest.yml
                   --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_forest)
  set_tests_properties(perception_cli.segment_forest PROPERTIES
    FIXTURES_REQUIRED "perception_cli_data;perception_cli_model" LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "4 images with 'forest'.*metrics: .*metrics.json")
  add_test(NAME perception_cli.segment_oracle
           COMMAND ${ob} segment --backend oracle --seed 3 --images ${cli_dir}/data/images/val
                   --out ${cli_dir}/segment_oracle)
  set_tests_properties(perception_cli.segment_oracle PROPERTIES
    FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "traversable +1.000 +1.000 +1.000")
  add_test(NAME perception_cli.segment_yolo
           COMMAND ${ob} segment --backend yolov8-onnx --model tests/fixtures/perception/yolov8_seg_fixture.onnx
                   --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_yolo
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(perception_cli.segment_yolo PROPERTIES
    FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli" PASS_REGULAR_EXPRESSION "4 images with 'yolov8-onnx'")
  # Bad input: one line on stderr, exit code 2, nothing written.
  add_test(NAME perception_cli.segment_bad_model
           COMMAND sh -c "out=$(\"$0\" segment --backend forest --model tests/fixtures/perception/dynamic_input.onnx --images \"$1\" --out \"$2\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && [ ! -e \"$2\" ] && [ $(echo \"$out\" | wc -l) -eq 1 ]"
                   ${ob} ${cli_dir}/data/images/val ${cli_dir}/segment_bad_model
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(perception_cli.segment_bad_model PROPERTIES FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli")
  add_test(NAME perception_cli.segment_opencv46_message
           COMMAND sh -c "out=$(\"$0\" segment --backend yolov8-onnx --model tests/fixtures/perception/opencv46_yolov8_head.onnx --images \"$1\" --out \"$2\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && [ $(echo \"$out\" | wc -l) -eq 1 ]"
                   ${ob} ${cli_dir}/data/images/val ${cli_dir}/segment_opencv46
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(perception_cli.segment_opencv46_message PROPERTIES FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli")
endif()

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_pipeline
    SOURCES bench_pipeline.cpp
    LIBS ob_test_synthetic_scene)
endif()
