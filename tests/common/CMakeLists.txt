ob_add_gtest(common_test
  SOURCES yaml_params_test.cpp did_you_mean_test.cpp atomic_file_test.cpp detection_metrics_test.cpp random_test.cpp child_process_test.cpp
  LIBS ob_common spdlog::spdlog)
# Output folders and YAML paths that cannot be used, through the CLI: exit 2 and one line.
add_test(NAME common.cli_user_paths
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:orchard-bench> -DSRC=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_user_paths -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_user_paths.cmake)
set_tests_properties(common.cli_user_paths PROPERTIES LABELS "unit;common" TIMEOUT 60)
