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
    nav_interfaces.cpp
    regulated_pure_pursuit.cpp
    nav_checkers.cpp
    behaviors.cpp
    nav_events.cpp
    navigator.cpp
    planner_benchmark.cpp
  PUBLIC_LIBS ob_costmap ob_msgs ob_common
  PRIVATE_LIBS ${OMPL_LIBRARIES} spdlog::spdlog nlohmann_json::nlohmann_json)
target_include_directories(ob_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
