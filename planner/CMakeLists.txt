# ob_planner: global planners (grid A*, OMPL), Regulated Pure Pursuit and the navigator, on a
# pipeline/costmap Costmap2D. OMPL's headers are used by ompl_planner.cpp only.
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
  PUBLIC_LIBS ob_pipeline ob_common
  PRIVATE_LIBS ${OMPL_LIBRARIES} spdlog::spdlog)
target_include_directories(ob_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
