ob_add_library(ob_common
  SOURCES atomic_file.cpp child_process.cpp detection_metrics.cpp image_header.cpp sha256.cpp text.cpp version.cpp yaml_document.cpp
          yaml_params.cpp
  PUBLIC_LIBS yaml-cpp)
add_dependencies(ob_common ob_version_info)
