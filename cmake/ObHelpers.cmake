# Small helpers shared by every folder's CMakeLists.txt.

# Project-wide warnings, applied per target so third-party code is not affected.
function(ob_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# ob_add_library(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A static library whose include root is the repository root, so that every include reads
# "folder/sub/file.hpp" and tests/arch can check the dependency direction.
function(ob_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  ob_set_warnings(${name})
endfunction()

# ob_precompile(TARGET header...) — precompiled headers for the heavy third-party includes of one
# target (OpenCV, Bullet, OMPL stay out of shared headers; their TUs get a PCH instead).
function(ob_precompile target)
  if(OB_USE_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# ob_add_gtest(NAME SOURCES ... LIBS ...) — one gtest binary, registered with ctest via
# gtest_discover_tests so each TEST shows up on its own. WORKING_DIRECTORY is the source root, so
# fixtures are found as "tests/fixtures/...".
function(ob_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  ob_set_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # One label per test binary (PROPERTIES is a flat key/value list, so a ';'-list would break
  # it): the folder's label when given, else "unit".
  set(labels unit)
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 labels)
  endif()
  include(GoogleTest)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${labels}")
endfunction()

# ob_add_benchmark(NAME SOURCES ... LIBS ...) — a Google Benchmark binary plus a ctest smoke test
# that runs every benchmark once (min_time 0), so a benchmark that breaks turns the suite red.
# Timings are read from the benchmark's own output, never asserted.
function(ob_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  ob_set_warnings(${name})
  add_test(NAME ${name}.smoke COMMAND ${name} --benchmark_min_time=0
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name}.smoke PROPERTIES TIMEOUT 300 LABELS "benchmark-smoke")
endfunction()

# ob_version_header() — writes generated/common/version_info.hpp at build time (not only at
# configure time), so the git revision in reports follows the commit that was built.
function(ob_version_header)
  add_custom_target(ob_version_info
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/common/version_info.hpp
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GenerateVersion.cmake
    BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/common/version_info.hpp
    COMMENT "Git revision for --version and report headers")
endfunction()
