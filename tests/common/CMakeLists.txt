ob_add_gtest(common_test
  SOURCES yaml_params_test.cpp did_you_mean_test.cpp yaml_document_test.cpp text_test.cpp image_header_test.cpp
          atomic_file_test.cpp detection_metrics_test.cpp random_test.cpp child_process_test.cpp
  LIBS ob_common spdlog::spdlog nlohmann_json::nlohmann_json)
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_yaml_document SOURCES bench_yaml_document.cpp LIBS ob_common)
endif()
# Output folders and YAML paths that cannot be used, through the CLI: exit 2 and one line.
add_test(NAME common.cli_user_paths
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:orchard-bench> -DSRC=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_user_paths -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_user_paths.cmake)
set_tests_properties(common.cli_user_paths PROPERTIES LABELS "unit;common" TIMEOUT 60)
# The bad-input catalogue (issue 15): bad_inputs/cases.txt, each case exit 2, one line, no output.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME common.bad_inputs_catalogue
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_catalogue.py $<TARGET_FILE:orchard-bench>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(common.bad_inputs_catalogue PROPERTIES LABELS "unit;cli" TIMEOUT 600)
