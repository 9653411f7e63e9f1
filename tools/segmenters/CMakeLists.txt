# Reference clients of the external segmenter protocol (docs/segmenter-protocol.md). The Python
# ones need no build; the C++ peer shows the protocol without Python and is the protocol tests'
# misbehaving child. It uses nothing of the project on purpose.
add_executable(segmenter_peer cpp_peer/segmenter_peer.cpp)
ob_set_warnings(segmenter_peer)

# onnx_yolo_seg (Node.js + ONNX Runtime) needs no build; its tests (tests/tools/segmenters/) skip
# without node or its node_modules unless OB_REQUIRE_ONNX_CLIENT is ON, as in CI (.ci/run), where
# scripts/setup installs it first (tools/segmenters/onnx_yolo_seg/install) and a missing install
# stops the configure here.
option(OB_REQUIRE_ONNX_CLIENT "Fail (not skip) the onnx_yolo_seg tests when the client cannot run" OFF)
if(OB_REQUIRE_ONNX_CLIENT)
  find_program(OB_NODE node)
  if(NOT OB_NODE OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/onnx_yolo_seg/node_modules/onnxruntime-node/package.json)
    message(FATAL_ERROR "OB_REQUIRE_ONNX_CLIENT: expected node on PATH and "
                        "${CMAKE_CURRENT_SOURCE_DIR}/onnx_yolo_seg/node_modules (run tools/segmenters/onnx_yolo_seg/install), "
                        "got node '${OB_NODE}'")
  endif()
endif()
