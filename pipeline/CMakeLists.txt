# ob_pipeline: the production code a robot would run — costmap (Nav2
# semantics), perception (sync, segmentation, depth -> cloud). Never includes sim/, planner/ or
# runner/ (tests/arch checks it). Each subfolder adds its sources with target_sources.
ob_add_library(ob_pipeline
  SOURCES costmap/costmap_2d.cpp costmap/footprint.cpp
  PUBLIC_LIBS ob_msgs ob_common)
add_subdirectory(costmap)
add_subdirectory(perception)
