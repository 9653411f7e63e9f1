ob_add_library(ob_common
  SOURCES atomic_file.cpp child_process.cpp detection_metrics.cpp did_you_mean.cpp image_header.cpp
          nav2_plugins.cpp process_clock.cpp sha256.cpp text.cpp version.cpp yaml_document.cpp
          yaml_params.cpp
  PUBLIC_LIBS yaml-cpp
  PRIVATE_LIBS spdlog::spdlog)
add_dependencies(ob_common ob_version_info)
