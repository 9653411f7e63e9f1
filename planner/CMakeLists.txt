# ob_planner: global planners (grid A* / Dijkstra, OMPL) and the planner benchmark, on a
# pipeline/costmap Costmap2D. OMPL's headers are used by ompl_planner.cpp only (PRIVATE).
find_package(ompl REQUIRED)

ob_add_library(ob_planner
  SOURCES
    path.cpp
    grid_search.cpp
    path_smoother.cpp
    grid_planners.cpp
    footprint_cost.cpp
    ompl_planner.cpp
    planner_factory.cpp
    planner_benchmark.cpp
  PUBLIC_LIBS ob_costmap ob_msgs ob_common
  PRIVATE_LIBS ${OMPL_LIBRARIES} spdlog::spdlog)
target_include_directories(ob_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
