if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  # Procedural labelled frames shared by the tests and the benchmarks.
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(ob_test_synthetic_scene STATIC synthetic_scene.cpp ground_frame.cpp)
  target_include_directories(ob_test_synthetic_scene PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(ob_test_synthetic_scene SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(ob_test_synthetic_scene PUBLIC ob_perception PRIVATE ${OpenCV_LIBS})
  ob_set_warnings(ob_test_synthetic_scene)
endif()

if(OB_BUILD_TESTS)
  ob_add_gtest(perception_test
    SOURCES approximate_time_test.cpp depth_cloud_test.cpp exact_time_test.cpp instance_metrics_test.cpp pcd_io_test.cpp
            pose_buffer_test.cpp
    LIBS ob_perception ${OB_LZF_LIBRARY})
  # pcd_io_test unpacks our binary_compressed data with liblzf itself.
  target_include_directories(perception_test SYSTEM PRIVATE ${OB_LZF_INCLUDE_DIR})
  # The segmenters train and run models: their own binary, so the fast tests stay fast.
  ob_add_gtest(perception_segmenter_test
    SOURCES annotation_test.cpp forest_test.cpp oracle_segmenter_test.cpp segmentation_dataset_test.cpp segmentation_test.cpp
            perception_costmap_test.cpp perception_pipeline_test.cpp yolo_segmenter_test.cpp
    # ob_runner: the pipeline into costmap stacks through the runner's CostmapFanOut.
    LIBS ob_test_synthetic_scene ob_runner nlohmann_json::nlohmann_json ${OpenCV_LIBS})
  # segmentation_test calls connectedComponents8 (image_cv.hpp) with cv::Mat masks.
  target_include_directories(perception_segmenter_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()

if(OB_BUILD_TESTS)
  # The external segmenter: protocol, failure modes, config, and the reference clients in
  # tools/segmenters/ (the C++ peer; the Python ones skip without python3-numpy).
  ob_add_gtest(external_segmenter_test
    SOURCES external_segmenter_test.cpp
    LIBS ob_test_synthetic_scene)
  add_dependencies(external_segmenter_test segmenter_peer)
  target_compile_definitions(external_segmenter_test PRIVATE
    OB_SEGMENTER_PEER="$<TARGET_FILE:segmenter_peer>"
    OB_TOOLS_SEGMENTERS="${PROJECT_SOURCE_DIR}/tools/segmenters"
    OB_FAKE_ULTRALYTICS="${CMAKE_CURRENT_SOURCE_DIR}/fake_ultralytics")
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
  ob_add_cli_test(perception_cli.train_segmenter RC 0
    REGEX "held-out \\(val\\):.instance level.*all +[0-9]+ +[0-9]+ +[0-9.]+ +[0-9.]+ +[0-9.]+.*paper \\(all\\) +0.832 +0.783 +0.810.*traversable +[0-9.]+ +[0-9.]+ +[0-9.]+"
    COMMAND ${ob} train-segmenter --data ${cli_dir}/data --out ${cli_dir}/forest.yml
            --metrics-json ${cli_dir}/train_metrics.json
    FIXTURES_REQUIRED perception_cli_data FIXTURES_SETUP perception_cli_model)
  ob_add_cli_test(perception_cli.segment_forest RC 0
    REGEX "4 images with 'forest'.*metrics: .*metrics.json"
    COMMAND ${ob} segment --backend forest --model ${cli_dir}/forest.yml
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_forest
    FIXTURES_REQUIRED perception_cli_data perception_cli_model)
  ob_add_cli_test(perception_cli.segment_oracle RC 0
    REGEX "traversable +1.000 +1.000 +1.000"
    COMMAND ${ob} segment --backend oracle --seed 3 --images ${cli_dir}/data/images/val
            --out ${cli_dir}/segment_oracle
    FIXTURES_REQUIRED perception_cli_data)
  # With the project's params the truth is region-level (region_closing_px 4), as the runner
  # scores it; the undegraded oracle must match it exactly (the pixel-exact truth gave 0.966).
  ob_add_cli_test(perception_cli.segment_oracle_region_truth RC 0
    REGEX "traversable +1.000 +1.000 +1.000.*obstacle +1.000 +1.000 +1.000.*pixel accuracy 1.000"
    COMMAND ${ob} segment --backend oracle --params scenarios/params/orchard_nav2_params.yaml
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_oracle_region
    FIXTURES_REQUIRED perception_cli_data)
  # Outside a dataset the instance truth is the annotation of the label images: the oracle with
  # the project's params gives the annotation's classes, so its traversable components are the
  # truth's regions one for one (AP 0.995, Ultralytics' perfect score with one confidence).
  add_test(NAME perception_cli.make_plain_frames
           COMMAND sh -c [=[set -e; rm -rf "$1"; mkdir -p "$1"; cp -r "$2/images/val" "$1/images"; cp -r "$2/masks/val" "$1/labels"]=]
                   sh ${cli_dir}/plain ${cli_dir}/data)
  set_tests_properties(perception_cli.make_plain_frames PROPERTIES
    FIXTURES_REQUIRED perception_cli_data FIXTURES_SETUP perception_cli_plain LABELS "unit;cli")
  ob_add_cli_test(perception_cli.segment_oracle_instances RC 0
    REGEX "one confidence for all.*traversable +[0-9]+ +[0-9]+ +1.000 +1.000 +0.995.*scores constant"
    COMMAND ${ob} segment --backend oracle --params scenarios/params/orchard_nav2_params.yaml
            --images ${cli_dir}/plain/images --labels ${cli_dir}/plain/labels --out ${cli_dir}/plain/out
    FIXTURES_REQUIRED perception_cli_data perception_cli_plain)
  ob_add_cli_test(perception_cli.segment_yolo RC 0
    REGEX "4 images with 'yolov8-onnx'"
    COMMAND ${ob} segment --backend yolov8-onnx --model tests/fixtures/perception/yolov8_seg_fixture.onnx
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_yolo
    FIXTURES_REQUIRED perception_cli_data)
  # The external back-end through the CLI, with the C++ peer (no Python needed): the params
  # name the peer by absolute path; a command that does not exist is exit 2 before any frame.
  file(GENERATE OUTPUT ${cli_dir}/external_peer.yaml CONTENT
"perception:\n  ros__parameters:\n    segmenter: external\n    external:\n      command: [\"$<TARGET_FILE:segmenter_peer>\", --mode, ok-instances]\n      timeout: 5.0\n")
  file(GENERATE OUTPUT ${cli_dir}/external_missing.yaml CONTENT
"perception:\n  ros__parameters:\n    segmenter: external\n    external:\n      command: [./no_such_segmenter.py]\n")
  ob_add_cli_test(perception_cli.segment_external RC 0
    REGEX "4 images with 'external'.*metrics: .*metrics.json"
    COMMAND ${ob} segment --backend external --params ${cli_dir}/external_peer.yaml
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_external
    FIXTURES_REQUIRED perception_cli_data)
  ob_add_cli_test(perception_cli.segment_external_missing_command RC 2 ABSENT ${cli_dir}/segment_external_missing
    REGEX "external_missing.yaml:5: perception.ros__parameters.external.command: expected an executable file at"
    COMMAND ${ob} segment --backend external --params ${cli_dir}/external_missing.yaml
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_external_missing
    FIXTURES_REQUIRED perception_cli_data)
  # Bad input: one line on stderr, exit code 2, nothing written.
  ob_add_cli_test(perception_cli.segment_bad_model RC 2 ABSENT ${cli_dir}/segment_bad_model
    REGEX "dynamic_input.onnx"
    COMMAND ${ob} segment --backend forest --model tests/fixtures/perception/dynamic_input.onnx
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_bad_model
    FIXTURES_REQUIRED perception_cli_data)
  ob_add_cli_test(perception_cli.segment_opencv46_message RC 2
    REGEX "4\\.7\\.0"
    COMMAND ${ob} segment --backend yolov8-onnx --model tests/fixtures/perception/opencv46_yolov8_head.onnx
            --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_opencv46
    FIXTURES_REQUIRED perception_cli_data)
  # A frame that fails half-way (the second label is 80x50): exit 2 and nothing in --out, which
  # is not even created, and no staging folder left beside it.
  add_test(NAME perception_cli.make_midrun_frames
           COMMAND sh -c [=[
set -e; d=$1; data=$2; rm -rf "$d"; mkdir -p "$d/images" "$d/labels" "$d/out_parent"
"$3" "$d/small" 1 1 80 50 >/dev/null
cp "$data/images/val/frame_5000.png" "$data/images/val/frame_5001.png" "$d/images/"
cp "$data/masks/val/frame_5000.png" "$d/labels/"
cp "$d/small/masks/val/frame_5000.png" "$d/labels/frame_5001.png"
]=] sh ${cli_dir}/midrun ${cli_dir}/data $<TARGET_FILE:make_synthetic_dataset>)
  set_tests_properties(perception_cli.make_midrun_frames PROPERTIES
    FIXTURES_REQUIRED perception_cli_data FIXTURES_SETUP perception_cli_midrun LABELS "unit;cli")
  ob_add_cli_test(perception_cli.segment_fails_mid_run RC 2 EMPTY ${cli_dir}/midrun/out_parent
    REGEX "labels/frame_5001.png: expected the image's size 160x100, got 80x50"
    COMMAND ${ob} segment --backend oracle --images ${cli_dir}/midrun/images --labels ${cli_dir}/midrun/labels
            --out ${cli_dir}/midrun/out_parent/out
    FIXTURES_REQUIRED perception_cli_data perception_cli_midrun)
endif()

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_pipeline
    SOURCES bench_pipeline.cpp
    LIBS ob_test_synthetic_scene)
  add_dependencies(bench_pipeline segmenter_peer)
  target_compile_definitions(bench_pipeline PRIVATE
    OB_SEGMENTER_PEER="$<TARGET_FILE:segmenter_peer>"
    OB_TOOLS_SEGMENTERS="${PROJECT_SOURCE_DIR}/tools/segmenters")
endif()

# Our PCDs with the real PCL tools (Debian pcl-tools): render -> pcl_voxel_grid ->
# pcl_passthrough_filter -> our reader -> costmap --cloud, and our binary_compressed read by
# pcl_convert_pcd_ascii_binary. Skipped (GTEST_SKIP, with the reason) without pcl-tools, unless
# OB_REQUIRE_PCL_TOOLS is ON (CI: .ci/run exports OB_REQUIRE_PCL_TOOLS=1, scripts/setup passes it).
option(OB_REQUIRE_PCL_TOOLS "Fail (not skip) the PCL round-trip test when pcl-tools is missing" OFF)
find_program(OB_PCL_VOXEL_GRID pcl_voxel_grid)
find_program(OB_PCL_PASSTHROUGH pcl_passthrough_filter)
find_program(OB_PCL_CONVERT pcl_convert_pcd_ascii_binary)
if(OB_REQUIRE_PCL_TOOLS)
  set(_ob_pcl_required 1)
  foreach(tool OB_PCL_VOXEL_GRID OB_PCL_PASSTHROUGH OB_PCL_CONVERT)
    if(NOT ${tool})
      message(FATAL_ERROR "OB_REQUIRE_PCL_TOOLS: expected pcl_voxel_grid, pcl_passthrough_filter and "
                          "pcl_convert_pcd_ascii_binary on PATH (Debian pcl-tools), got ${tool}=${${tool}}")
    endif()
  endforeach()
else()
  set(_ob_pcl_required 0)
endif()
if(OB_BUILD_TESTS AND TARGET orchard-bench)
  ob_add_gtest(pcl_tools_test
    SOURCES pcl_tools_test.cpp
    LIBS ob_perception ob_costmap)
  foreach(tool OB_PCL_VOXEL_GRID OB_PCL_PASSTHROUGH OB_PCL_CONVERT)
    if(${tool})
      set(_ob_${tool} "${${tool}}")
    else()
      set(_ob_${tool} "")
    endif()
  endforeach()
  target_compile_definitions(pcl_tools_test PRIVATE
    OB_PCL_VOXEL_GRID="${_ob_OB_PCL_VOXEL_GRID}" OB_PCL_PASSTHROUGH="${_ob_OB_PCL_PASSTHROUGH}"
    OB_PCL_CONVERT="${_ob_OB_PCL_CONVERT}" OB_REQUIRE_PCL_TOOLS=${_ob_pcl_required}
    OB_CLI="$<TARGET_FILE:orchard-bench>" OB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OB_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/pcl_tools")
  add_dependencies(pcl_tools_test orchard-bench)
endif()

# segment --pcd: two masked clouds per image (make_synthetic_dataset's 160 x 100 frames), with
# the intrinsics as render writes them; without --camera-info it is bad input, nothing written.
if(OB_BUILD_TESTS)
  file(WRITE ${cli_dir}/camera_info.json
       "{\"header\": {\"frame_id\": \"camera_color_optical_frame\"}, \"width\": 160, \"height\": 100,\n"
       " \"k\": [120, 0, 79.5, 0, 120, 49.5, 0, 0, 1], \"p\": [120, 0, 79.5, 0, 0, 120, 49.5, 0, 0, 0, 1, 0]}\n")
  add_test(NAME perception_cli.segment_pcd
           COMMAND sh -c [=[
set -e; ob=$1; d=$2; rm -rf "$d/segment_pcd" "$d/segment_pcd_out"
"$ob" segment --backend oracle --images "$d/data/images/val" --out "$d/segment_pcd_out" --pcd "$d/segment_pcd" \
  --camera-info "$d/camera_info.json"
ls "$d/segment_pcd" | tr '\n' ' '; echo
head -c 400 "$d/segment_pcd/$(ls "$d/segment_pcd" | head -1)" | sed -n '1,11p'
]=] sh ${ob} ${cli_dir})
  set_tests_properties(perception_cli.segment_pcd PROPERTIES
    FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "segment: 8 clouds \\([1-9][0-9]* points, DATA binary_compressed\\).*_obstacle.pcd [^ ]*_traversable.pcd .*FIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH [0-9]+\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n")
  # In a dataset with poses.jsonl (as `orchard-bench dataset` writes it) the clouds are in the
  # world frame, the camera pose their VIEWPOINT.
  add_test(NAME perception_cli.segment_pcd_world_frame
           COMMAND sh -c [=[
set -e; ob=$1; d=$2; w="$d/posed"; rm -rf "$w" "$d/segment_pcd_world" "$d/segment_pcd_world_out"; cp -r "$d/data" "$w"
for f in frame_5000 frame_5001 frame_5002 frame_5003; do
  printf '{"file": "%s.png", "split": "val", "camera": {"x": 1000, "y": 2000, "z": 0.5, "qx": 0, "qy": 0, "qz": 0, "qw": 1}}\n' "$f"
done > "$w/poses.jsonl"
"$ob" segment --backend oracle --images "$w/images/val" --out "$d/segment_pcd_world_out" --pcd "$d/segment_pcd_world"   --camera-info "$d/camera_info.json" --pcd-format ascii
sed -n '8,13p' "$d/segment_pcd_world/frame_5000_traversable.pcd"
]=] sh ${ob} ${cli_dir})
  set_tests_properties(perception_cli.segment_pcd_world_frame PROPERTIES
    FIXTURES_REQUIRED perception_cli_data LABELS "unit;cli"
    PASS_REGULAR_EXPRESSION "DATA ascii\\).*\nHEIGHT 1\nVIEWPOINT 1000 2000 0.5 1 0 0 0\nPOINTS [1-9][0-9]*\nDATA ascii\n(99[0-9]|10[01][0-9])(\\.[0-9]+)? (19[0-9][0-9]|20[0-9][0-9])(\\.[0-9]+)? [0-9.]+ 1\n")
  ob_add_cli_test(perception_cli.segment_pcd_needs_camera_info RC 2 ABSENT ${cli_dir}/segment_pcd_bad
    REGEX "segment: --pcd: expected --camera-info FILE"
    COMMAND ${ob} segment --backend oracle --images ${cli_dir}/data/images/val --out ${cli_dir}/segment_pcd_bad_out
            --pcd ${cli_dir}/segment_pcd_bad
    FIXTURES_REQUIRED perception_cli_data)
endif()
