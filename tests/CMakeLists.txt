# Tests mirror the source tree. Each folder's CMakeLists registers its gtests (ob_add_gtest) and
# benchmarks (ob_add_benchmark, with a ctest smoke run).
add_subdirectory(arch)
add_subdirectory(build_config)
if(OB_BUILD_TESTS)
  add_subdirectory(common)
endif()
add_subdirectory(pipeline)
add_subdirectory(planner)
add_subdirectory(navigation)
add_subdirectory(records)
add_subdirectory(report)
add_subdirectory(runner)
add_subdirectory(sim)
