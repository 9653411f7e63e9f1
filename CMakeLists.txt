cmake_minimum_required(VERSION 3.22)
project(orchard-bench VERSION 0.1.0 LANGUAGES C CXX)

# orchard-bench: a simulation-backed benchmark for Nav2-style costmaps in orchards.
# Folders are the architecture, one library each (README.md, "Architecture"), added below in
# dependency order: common <- msgs <- pipeline/costmap, pipeline/perception, sim;
# pipeline/costmap <- planner <- navigation; common <- records <- report; runner ties everything
# but the report together and apps/ (the subcommands, the binary) joins runner and report.
# tests/arch checks the include direction and the link direction.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OB_BUILD_TESTS "Build the unit tests" ON)
option(OB_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(OB_USE_CCACHE "Use ccache when it is installed" ON)
option(OB_USE_PCH "Precompile the heavy third-party headers" ON)
option(OB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)

if(OB_USE_CCACHE)
  find_program(OB_CCACHE ccache)
  if(OB_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${OB_CCACHE})
    set(CMAKE_C_COMPILER_LAUNCHER ${OB_CCACHE})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ObHelpers)

# Third-party dependencies, all from Debian 12 packages (scripts/setup installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# OpenCV: Debian 12's 4.6 by default. OB_OPENCV_DIR points the build at another install (the
# folder holding OpenCVConfig.cmake, e.g. /opt/opencv-4.10/lib/cmake/opencv4): with OpenCV >= 4.7
# the yolov8-onnx segmenter loads real Ultralytics YOLOv8/11-seg exports (docs/perception.md).
# Found once here with every component a library uses; the libraries' own find_package(OpenCV)
# calls then load the same install (OpenCV_DIR is cached), so all of them link one OpenCV.
set(OB_OPENCV_DIR "" CACHE PATH "Folder with OpenCVConfig.cmake of the OpenCV to build against (empty: the system's)")
if(OB_OPENCV_DIR)
  if(NOT EXISTS "${OB_OPENCV_DIR}/OpenCVConfig.cmake" AND NOT EXISTS "${OB_OPENCV_DIR}/opencv-config.cmake")
    message(FATAL_ERROR "OB_OPENCV_DIR: expected a folder with OpenCVConfig.cmake, got \"${OB_OPENCV_DIR}\"")
  endif()
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml dnn PATHS "${OB_OPENCV_DIR}" NO_DEFAULT_PATH)
else()
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml dnn)
endif()
if(OpenCV_VERSION VERSION_GREATER_EQUAL 4.7)
  set(_ob_yolo "loads Ultralytics YOLOv8/11-seg exports")
else()
  set(_ob_yolo "cannot load Ultralytics YOLOv8/11-seg exports (needs >= 4.7; see OB_OPENCV_DIR)")
endif()
message(STATUS "OpenCV ${OpenCV_VERSION} from ${OpenCV_DIR}: yolov8-onnx ${_ob_yolo}")

ob_version_header()

add_subdirectory(common)
add_subdirectory(msgs)
add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(navigation)
add_subdirectory(records)
add_subdirectory(report)
add_subdirectory(runner)
add_subdirectory(apps)
add_subdirectory(tools/segmenters)

# Tests and Google Benchmarks live side by side under tests/, mirroring the source tree; every
# benchmark also runs once as a ctest smoke test (ob_add_benchmark).
if(OB_BUILD_TESTS OR OB_BUILD_BENCHMARKS)
  enable_testing()
  if(OB_BUILD_TESTS)
    find_package(GTest REQUIRED)
  endif()
  if(OB_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
  endif()
  add_subdirectory(tests)
endif()

if(OB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The link direction of the ob_* libraries, for tests/arch (arch.link_direction).
ob_write_link_graph(${PROJECT_BINARY_DIR}/ob_link_graph.txt)
