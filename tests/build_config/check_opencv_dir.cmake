# Configures the project in scratch build folders with OB_OPENCV_DIR (CMakeLists.txt) and checks
# that the option picks the OpenCV it names: a folder without OpenCVConfig.cmake is one
# FATAL_ERROR line; a folder with one is the OpenCV the build uses. The second "install" is a
# wrapper of the system's config that reports version 4.10.0 (no second OpenCV is installed
# here), so the check also sees the version gate of the yolov8-onnx back-end flip.
#   cmake -DSOURCE=<repo> -DWORK=<scratch dir> -DSYSTEM_OPENCV_DIR=<dir> -P check_opencv_dir.cmake
foreach(v SOURCE WORK SYSTEM_OPENCV_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_opencv_dir.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
set(fake "${WORK}/opencv-4.10/lib/cmake/opencv4")
file(MAKE_DIRECTORY "${fake}")
file(WRITE "${fake}/OpenCVConfig.cmake"
     "include(\"${SYSTEM_OPENCV_DIR}/OpenCVConfig.cmake\")\nset(OpenCV_VERSION 4.10.0)\n")
file(WRITE "${fake}/OpenCVConfig-version.cmake"
     "set(PACKAGE_VERSION 4.10.0)\nset(PACKAGE_VERSION_COMPATIBLE TRUE)\n"
     "if(PACKAGE_FIND_VERSION VERSION_EQUAL PACKAGE_VERSION)\n  set(PACKAGE_VERSION_EXACT TRUE)\nendif()\n")

function(configure name dir out_var rc_var)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/${name}" -DOB_OPENCV_DIR=${dir}
            -DOB_BUILD_TESTS=OFF -DOB_BUILD_BENCHMARKS=OFF -DOB_USE_CCACHE=OFF
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_var} "${out}${err}" PARENT_SCOPE)
  set(${rc_var} ${rc} PARENT_SCOPE)
endfunction()

configure(bad "${WORK}/no-such-opencv" out rc)
if(rc EQUAL 0 OR NOT out MATCHES "OB_OPENCV_DIR: expected a folder with[ \n]+OpenCVConfig.cmake, got[ \n]+\"[^\"]*no-such-opencv\"")
  message(FATAL_ERROR "a folder without OpenCVConfig.cmake was not refused as expected (rc ${rc}):\n${out}")
endif()

configure(other "${fake}" out rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring with OB_OPENCV_DIR=${fake} failed (rc ${rc}):\n${out}")
endif()
if(NOT out MATCHES "OpenCV 4\\.10\\.0 from ${fake}: yolov8-onnx loads Ultralytics")
  message(FATAL_ERROR "OB_OPENCV_DIR=${fake} was not the OpenCV the build found:\n${out}")
endif()
file(STRINGS "${WORK}/other/CMakeCache.txt" cached REGEX "^OpenCV_DIR:")
if(NOT cached STREQUAL "OpenCV_DIR:PATH=${fake}")
  message(FATAL_ERROR "the libraries' OpenCV is not the one named: ${cached}")
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "OB_OPENCV_DIR ok (a bad folder refused, another install used)")
