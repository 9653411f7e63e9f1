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

# ob_add_cli_test(NAME RC REGEX [ABSENT PATH] [EMPTY DIR] COMMAND ... [FIXTURES_REQUIRED ...]
# [FIXTURES_SETUP ...]): a ctest of an orchard-bench command line, run from the source root. The
# output must match REGEX and the exit code be RC (PASS_REGULAR_EXPRESSION alone would ignore it);
# RC 2 (bad input) also requires a single line of output. ABSENT: PATH must not exist afterwards;
# EMPTY: DIR must exist and be empty afterwards (nothing written, nothing staged left behind).
function(ob_add_cli_test name)
  cmake_parse_arguments(arg "" "RC;REGEX;ABSENT;EMPTY" "COMMAND;FIXTURES_REQUIRED;FIXTURES_SETUP" ${ARGN})
  foreach(v ABSENT EMPTY)
    if(NOT arg_${v})
      set(arg_${v} "-")
    endif()
  endforeach()
  add_test(NAME ${name}
           COMMAND sh -c [=[
want=$1; absent=$2; empty=$3; shift 3
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$want" ]; then echo "cli check failed: exit code $rc, expected $want"; exit 1; fi
if [ "$want" -eq 2 ] && [ "$(printf '%s\n' "$out" | wc -l)" -ne 1 ]; then
  echo "cli check failed: bad input must give one line"; exit 1
fi
if [ "$absent" != "-" ] && [ -e "$absent" ]; then echo "cli check failed: $absent was written"; exit 1; fi
if [ "$empty" != "-" ] && { [ ! -d "$empty" ] || [ -n "$(ls -A "$empty")" ]; }; then
  echo "cli check failed: $empty is not an empty folder:" $(ls -A "$empty"); exit 1
fi
]=] sh ${arg_RC} ${arg_ABSENT} ${arg_EMPTY} ${arg_COMMAND}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${arg_REGEX}"
                                          FAIL_REGULAR_EXPRESSION "cli check failed" LABELS "unit;cli"
                                          FIXTURES_REQUIRED "${arg_FIXTURES_REQUIRED}"
                                          FIXTURES_SETUP "${arg_FIXTURES_SETUP}")
endfunction()

# ob_write_link_graph(FILE) — writes one line "ob_name: ob_dep ..." per ob_* library target outside
# tests/, listing the ob_* libraries it links directly (LINK_LIBRARIES and
# INTERFACE_LINK_LIBRARIES, PRIVATE ones included). tests/arch/check_links.cmake checks the file
# against tests/arch/link_rules.txt (ctest arch.link_direction). Call it after every
# add_subdirectory.
function(_ob_library_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  set(found "")
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(t MATCHES "^ob_" AND type MATCHES "^(STATIC|SHARED|OBJECT|INTERFACE)_LIBRARY$")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    if(NOT sub MATCHES "^${PROJECT_SOURCE_DIR}/tests(/|$)")
      _ob_library_targets(${sub} sub_found)
      list(APPEND found ${sub_found})
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

function(ob_write_link_graph file)
  _ob_library_targets(${PROJECT_SOURCE_DIR} libs)
  list(SORT libs)
  set(text "# Written by configuring (cmake/ObHelpers.cmake, ob_write_link_graph); checked by tests/arch.\n")
  foreach(lib ${libs})
    get_target_property(direct ${lib} LINK_LIBRARIES)
    get_target_property(interface ${lib} INTERFACE_LINK_LIBRARIES)
    set(deps "")
    foreach(item ${direct} ${interface})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
      if(item MATCHES "^ob_[a-z0-9_]+$" AND TARGET ${item})
        list(APPEND deps ${item})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES deps)
    list(JOIN deps " " deps)
    string(APPEND text "${lib}: ${deps}\n")
  endforeach()
  file(CONFIGURE OUTPUT ${file} CONTENT "${text}" @ONLY)
endfunction()
