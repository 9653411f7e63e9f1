# Tests of sim/ (mirroring the source tree) and its Google Benchmarks. Everything runs headless:
# the renderer uses OSMesa (llvmpipe), no display and no GPU.
if(OB_BUILD_TESTS)
  ob_add_gtest(sim_test
    SOURCES
      world_config_test.cpp
      world_budget_test.cpp
      scene_test.cpp
      render_agreement_test.cpp
      lidar_test.cpp
      localisation_test.cpp
      robot_test.cpp
      scheduler_test.cpp
      ground_test.cpp
      ground_truth_test.cpp
      determinism_test.cpp
      camera_model_test.cpp
      lazy_camera_test.cpp
      lazy_lidar_test.cpp
      simulator_test.cpp
      lsan_suppressions.cpp
    LIBS ob_sim
    LABELS sim)
  # The CLI end to end: a small render and dataset, a rendered scan fed to `costmap --scan`, and a
  # bad scenario and bad flags that must exit 2 with one line and write nothing.
  foreach(mode render render_costmap dataset bad_scenario bad_flags)
    add_test(NAME sim.cli_${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBIN=$<TARGET_FILE:orchard-bench>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(sim.cli_${mode} PROPERTIES LABELS "unit;sim" TIMEOUT 120)
  endforeach()
endif()
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_sim SOURCES bench_sim.cpp lsan_suppressions.cpp LIBS ob_sim)
endif()
