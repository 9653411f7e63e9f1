# ob_navigation: Regulated Pure Pursuit, the behaviours, progress / goal checkers and the
# navigator reproducing Nav2's navigate_to_pose tree with typed aborts. Plans with an ob_planner
# GlobalPlanner on ob_costmap costmaps, reached through nav_interfaces.hpp.
ob_add_library(ob_navigation
  SOURCES
    nav_interfaces.cpp
    regulated_pure_pursuit.cpp
    nav_checkers.cpp
    behaviors.cpp
    nav_events.cpp
    navigator.cpp
  PUBLIC_LIBS ob_planner ob_costmap ob_msgs ob_common
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
