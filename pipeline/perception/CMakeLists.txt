# ob_perception: sync (message_filters semantics), pose buffer, segmenters (oracle, forest,
# YOLOv8-seg ONNX, external process), masked depth -> cloud (depth_image_proc semantics), segmentation metrics, and
# the PerceptionPipeline that feeds a costmap through CostmapSink. OpenCV (with dnn and ml) stays
# PRIVATE: no public header includes it (adapters are named *_cv.hpp and only .cpp files include
# them).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml dnn)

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
  PRIVATE_LIBS ${OpenCV_LIBS} spdlog::spdlog nlohmann_json::nlohmann_json)
target_include_directories(ob_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
