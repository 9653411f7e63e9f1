# tools/segmenters/onnx_yolo_seg (Node.js + ONNX Runtime) against the C++ yolov8-onnx back-end,
# and its round-trip benchmark. Skipped (GTEST_SKIP, with the reason) without node or the
# client's node_modules, unless OB_REQUIRE_ONNX_CLIENT is ON (CI), where that is a failure.
set(_ob_onnx_client_dir ${PROJECT_SOURCE_DIR}/tools/segmenters/onnx_yolo_seg)
if(OB_REQUIRE_ONNX_CLIENT)
  set(_ob_onnx_required 1)
else()
  set(_ob_onnx_required 0)
endif()

if(OB_BUILD_TESTS)
  ob_add_gtest(onnx_yolo_seg_test
    SOURCES onnx_yolo_seg_test.cpp
    LIBS ob_perception ob_test_synthetic_scene nlohmann_json::nlohmann_json)
  target_compile_definitions(onnx_yolo_seg_test PRIVATE
    OB_ONNX_CLIENT_DIR="${_ob_onnx_client_dir}" OB_REQUIRE_ONNX_CLIENT=${_ob_onnx_required}
    OB_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_onnx_yolo_seg
    SOURCES bench_onnx_yolo_seg.cpp
    LIBS ob_perception ob_test_synthetic_scene)
  target_compile_definitions(bench_onnx_yolo_seg PRIVATE
    OB_ONNX_CLIENT_DIR="${_ob_onnx_client_dir}" OB_TOOLS_SEGMENTERS="${PROJECT_SOURCE_DIR}/tools/segmenters")
endif()
