# ob_sim: the orchard world (Bullet), its rendering (OSMesa) and synthetic sensors. Uses
# msgs/ only (the value types), so it links neither ob_costmap nor ob_perception.
#
# Bullet: Debian ships a float build (libLinearMath.so, BulletConfig.cmake) and a float64 build
# (libLinearMath-float64.so, BulletConfig-float64.cmake, which needs -DBT_USE_DOUBLE_PRECISION).
# find_package(Bullet) uses CMake's FindBullet module, which selects the float libraries, so
# BT_USE_DOUBLE_PRECISION must stay undefined. Float is enough here: at 100 m from the origin a
# float resolves 8 µm, far below the 1 cm the render/collision agreement asks for.
find_package(Bullet REQUIRED)
if(BULLET_LIBRARIES MATCHES "float64")
  message(FATAL_ERROR "ob_sim expects Bullet's float build (got ${BULLET_LIBRARIES})")
endif()
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

ob_add_library(ob_sim
  SOURCES
    camera.cpp
    camera_model.cpp
    collision_world.cpp
    config_read.cpp
    ground.cpp
    ground_truth.cpp
    lidar.cpp
    localisation.cpp
    mesh.cpp
    polygon.cpp
    renderer.cpp
    robot.cpp
    scenario_sections.cpp
    scene.cpp
    scheduler.cpp
    sensor_config.cpp
    sensor_io.cpp
    simulator.cpp
    top_down_map.cpp
    vegetation_model.cpp
    world_budget.cpp
    world_config.cpp
  PUBLIC_LIBS ob_msgs ob_common Eigen3::Eigen
  PRIVATE_LIBS ${BULLET_LIBRARIES} PkgConfig::OSMESA ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(ob_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
