# ob_msgs: sensor_msgs-like value types, the sensor mount, the one PNG codec of msgs::Image
# (image_png.cpp) and the image files of the OpenCV code (image_codecs.cpp: PNG written with
# libpng, the rest through OpenCV's imgcodecs, opened on first use, never linked). OpenCV stays
# PRIVATE (only image_codecs_cv.hpp includes it, for .cpp files that use OpenCV). Uses common/.
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(PNG REQUIRED)

ob_add_library(ob_msgs
  SOURCES image_codecs.cpp image_png.cpp sensor_mount.cpp
  PUBLIC_LIBS ob_common
  PRIVATE_LIBS ${OpenCV_LIBS} PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(ob_msgs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(ob_msgs PRIVATE OB_OPENCV_IMGCODECS_SONAME="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
