# ob_msgs: sensor_msgs-like value types, the sensor mount, and the one PNG codec of msgs::Image
# (image_png.cpp; OpenCV stays PRIVATE, no header includes it). Uses common/ (atomic files).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

ob_add_library(ob_msgs
  SOURCES image_png.cpp sensor_mount.cpp
  PUBLIC_LIBS ob_common
  PRIVATE_LIBS ${OpenCV_LIBS})
target_include_directories(ob_msgs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
