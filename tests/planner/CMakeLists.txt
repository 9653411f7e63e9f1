if(OB_BUILD_TESTS)
  ob_add_gtest(planner_test
    SOURCES grid_search_test.cpp ompl_planner_test.cpp planner_factory_test.cpp regulated_pure_pursuit_test.cpp navigator_test.cpp planner_benchmark_test.cpp
    LIBS ob_planner)
endif()
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_planner
    SOURCES bench_planner.cpp
    LIBS ob_planner)
endif()

# The plan / plan-bench subcommands on the two-row fixture (assets/maps/planner).
if(TARGET orchard-bench)
  set(_plan_args --map assets/maps/planner/two_rows.yaml --params assets/maps/planner/planner_params.yaml)
  add_test(NAME cli.plan.writes_path
           COMMAND orchard-bench plan ${_plan_args} --start 1,0.75 --goal 9,5.25,1.57 --planner GridBased
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan.writes_path PROPERTIES
    PASS_REGULAR_EXPRESSION "smac_2d: Success, [0-9.]+ m.*wrote .*path.csv, path.json, path.png")
  add_test(NAME cli.plan.unknown_planner
           COMMAND orchard-bench plan ${_plan_args} --start 1,0.75 --goal 9,5.25 --planner astar --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
  set_tests_properties(cli.plan.unknown_planner PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PASS_REGULAR_EXPRESSION "error: --planner: expected a planner_server plugin id .* got \"astar\"")
  add_test(NAME cli.plan.bad_pose
           COMMAND orchard-bench plan ${_plan_args} --start 1,a --goal 9,5.25 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
  set_tests_properties(cli.plan.bad_pose PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PASS_REGULAR_EXPRESSION "error: --start: expected X,Y or X,Y,YAW")
  add_test(NAME cli.plan_bench.writes_log
           COMMAND orchard-bench plan-bench ${_plan_args} --planners GridBased,NavFn,lazyprmstar --pairs 5
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_bench
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan_bench.writes_log PROPERTIES
    PASS_REGULAR_EXPRESSION "smac_2d +5/ *5.*wrote .*plan_bench.log")
endif()
