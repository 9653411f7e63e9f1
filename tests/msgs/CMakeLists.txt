# Tests of msgs/: the image codecs against OpenCV's own (so this binary links imgcodecs), and the
# orchard-bench binary's shared libraries (imgcodecs is not among them).
if(OB_BUILD_TESTS)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  ob_add_gtest(msgs_test
    SOURCES image_codecs_test.cpp
    LIBS ob_msgs ${OpenCV_LIBS})
  target_include_directories(msgs_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  add_test(NAME msgs.orchard_bench_does_not_link_imgcodecs
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:orchard-bench> -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_no_imgcodecs.cmake)
  set_tests_properties(msgs.orchard_bench_does_not_link_imgcodecs PROPERTIES LABELS unit TIMEOUT 60)
endif()
