add_subdirectory(costmap)
