# The orchard-bench binary must not need OpenCV's imgcodecs at start-up (msgs/image_codecs_cv.hpp
# opens it on first use): its NEEDED entries, and what they pull in, are what every run loads.
execute_process(COMMAND ldd ${BIN} OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${BIN} failed (${rc})")
endif()
if(libs MATCHES "libopencv_imgcodecs")
  message(FATAL_ERROR "${BIN} loads OpenCV's imgcodecs at start-up:\n${libs}")
endif()
string(REGEX MATCHALL "\n" lines "${libs}")
list(LENGTH lines count)
message(STATUS "${BIN}: ${count} shared libraries, imgcodecs not among them")
