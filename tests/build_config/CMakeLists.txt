# The build's own options, configured for real in scratch folders (each takes a few seconds).
add_test(NAME build_config.opencv_dir
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/opencv_dir
                 -DSYSTEM_OPENCV_DIR=${OpenCV_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_opencv_dir.cmake)
set_tests_properties(build_config.opencv_dir PROPERTIES PASS_REGULAR_EXPRESSION "OB_OPENCV_DIR ok")
