# ob_msgs: sensor_msgs-like value types (header-only). Every library that uses them links it.
add_library(ob_msgs INTERFACE)
target_include_directories(ob_msgs INTERFACE ${PROJECT_SOURCE_DIR})
