# ob_perception: sync (message_filters semantics), pose buffer, segmenters (oracle, forest,
# YOLOv8-seg ONNX, external process), masked depth -> cloud (depth_image_proc semantics), segmentation metrics, and
# the PerceptionPipeline that feeds a costmap through CostmapSink. OpenCV (with dnn and ml) stays
# PRIVATE: no public header includes it (adapters are named *_cv.hpp and only .cpp files include
# them).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml dnn)
# liblzf (Debian liblzf-dev): PCD DATA binary_compressed, the LZF that PCL's own filters write.
find_path(OB_LZF_INCLUDE_DIR lzf.h PATH_SUFFIXES liblzf)  # Debian: /usr/include/liblzf/lzf.h
find_library(OB_LZF_LIBRARY lzf)
if(NOT OB_LZF_INCLUDE_DIR OR NOT OB_LZF_LIBRARY)
  message(FATAL_ERROR "liblzf not found (lzf.h: ${OB_LZF_INCLUDE_DIR}, liblzf: ${OB_LZF_LIBRARY}); "
                      "install Debian's liblzf-dev (scripts/setup does)")
endif()

ob_add_library(ob_perception
  SOURCES
    annotation.cpp
    approximate_time.cpp
    frame_sync.cpp
    depth_cloud.cpp
    exact_time.cpp
    external_segmenter.cpp
    forest_features.cpp
    forest_model.cpp
    forest_segmenter.cpp
    image_cv.cpp
    image_io.cpp
    instance_metrics.cpp
    masked_depth.cpp
    onnx_model_info.cpp
    oracle_segmenter.cpp
    overlay.cpp
    pcd_io.cpp
    perception_pipeline.cpp
    pose_buffer.cpp
    segmentation.cpp
    segmentation_dataset.cpp
    segmentation_metrics.cpp
    segmenter_factory.cpp
    segmenter_protocol.cpp
    yolo_decode.cpp
    yolo_segmenter.cpp
  PUBLIC_LIBS ob_msgs ob_common
  PRIVATE_LIBS ${OpenCV_LIBS} ${OB_LZF_LIBRARY} spdlog::spdlog nlohmann_json::nlohmann_json)
target_include_directories(ob_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${OB_LZF_INCLUDE_DIR})
