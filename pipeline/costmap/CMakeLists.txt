# ob_costmap (Nav2 semantics): Costmap2D, the layered costmap and its layers, the map_server
# loader/saver and the costmap exports. OpenCV (image codecs only) stays PRIVATE, in map_io.cpp
# and costmap_export.cpp.
find_package(OpenCV REQUIRED COMPONENTS core)

ob_add_library(ob_costmap
  SOURCES
    costmap_2d.cpp
    costmap_layer.cpp
    costmap_export.cpp
    costmap_stack.cpp
    denoise_layer.cpp
    footprint.cpp
    inflation_layer.cpp
    laser_projection.cpp
    layer.cpp
    layer_factory.cpp
    layered_costmap.cpp
    map_io.cpp
    observation_buffer.cpp
    obstacle_layer.cpp
    params_util.cpp
    static_layer.cpp
    traversability_layer.cpp
    scan_file.cpp
    voxel_grid.cpp
    voxel_layer.cpp
  PUBLIC_LIBS ob_msgs ob_common
  PRIVATE_LIBS ${OpenCV_LIBS} spdlog::spdlog)
target_include_directories(ob_costmap SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
