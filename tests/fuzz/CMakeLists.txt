# libFuzzer targets (OB_FUZZ=ON, clang only: the `fuzz` preset, an asan preset with clang 14 and
# -fsanitize=fuzzer-no-link on every library). tests/fuzz/README.md says how to run them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OB_FUZZ: libFuzzer needs clang (cmake --preset fuzz), got ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core)

# The scenario loader lives in ob_runner, whose other parts (engine, suites) would pull every
# library in: its one source file is compiled into the target instead.
add_executable(fuzz_scenario_loader scenario_loader_fuzzer.cpp ${PROJECT_SOURCE_DIR}/runner/scenario.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE ob_sim ob_records ob_common)
add_executable(fuzz_nav2_params nav2_params_fuzzer.cpp)
target_link_libraries(fuzz_nav2_params PRIVATE ob_costmap ob_common)
foreach(t fuzz_scenario_loader fuzz_nav2_params)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE OB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
