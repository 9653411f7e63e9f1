ob_add_library(ob_common
  SOURCES atomic_file.cpp child_process.cpp detection_metrics.cpp process_clock.cpp sha256.cpp version.cpp
          yaml_params.cpp
  PUBLIC_LIBS yaml-cpp)
add_dependencies(ob_common ob_version_info)
