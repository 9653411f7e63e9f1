add_subdirectory(costmap)
add_subdirectory(perception)
