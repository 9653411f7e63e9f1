if(OB_BUILD_TESTS)
  ob_add_gtest(planner_test
    SOURCES grid_search_test.cpp grid_planners_test.cpp ompl_planner_test.cpp planner_factory_test.cpp
            planner_benchmark_test.cpp
    LIBS ob_planner)
endif()
if(OB_BUILD_BENCHMARKS)
  ob_add_benchmark(bench_planner
    SOURCES bench_planner.cpp
    LIBS ob_planner)
endif()

# The plan / plan-bench subcommands on the two-row fixture (assets/maps/planner).
# The plan / plan-bench CLI tests use ob_add_cli_test (cmake/ObHelpers.cmake).

if(TARGET orchard-bench)
  set(_ob $<TARGET_FILE:orchard-bench>)
  set(_plan_args --map assets/maps/planner/two_rows.yaml --params assets/maps/planner/planner_params.yaml)
  set(_bad ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
  ob_add_cli_test(cli.plan.writes_path RC 0
    REGEX "smac_2d: Success, [0-9.]+ m.*wrote .*path.csv, path.json, path.png"
    COMMAND ${_ob} plan ${_plan_args} --start 1,0.75 --goal 9,5.25,1.57 --planner GridBased
            --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan)
  ob_add_cli_test(cli.plan.unknown_planner RC 2 ABSENT ${_bad}
    REGEX "error: --planner: expected a planner_server plugin id .* got \"astar\""
    COMMAND ${_ob} plan ${_plan_args} --start 1,0.75 --goal 9,5.25 --planner astar --out ${_bad})
  # Nav2's own bringup params (Humble, and the main branch's Jazzy-and-later keys), as a robot has
  # them: `plan` reads them; what is not modelled (max_cycles_factor, amcl, filters, ...) warns.
  ob_add_cli_test(cli.plan.nav2_humble_bringup_params RC 0
    REGEX "navfn: Success, [0-9.]+ m.*wrote"
    COMMAND ${_ob} plan --map assets/maps/planner/two_rows.yaml --params tests/fixtures/nav2/humble_nav2_params.yaml
            --start 1,0.75 --goal 9,5.25 --planner GridBased --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_humble)
  ob_add_cli_test(cli.plan.nav2_main_bringup_params RC 0
    REGEX "GridBased.max_cycles_factor: a Nav2 parameter this project does not model, ignored.*navfn: Success"
    COMMAND ${_ob} plan --map assets/maps/planner/two_rows.yaml --params tests/fixtures/nav2/main_nav2_params.yaml
            --start 1,0.75 --goal 9,5.25 --planner GridBased --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_main)
  ob_add_cli_test(cli.plan.bad_pose RC 2 ABSENT ${_bad}
    REGEX "error: --start: expected X,Y or X,Y,YAW"
    COMMAND ${_ob} plan ${_plan_args} --start 1,a --goal 9,5.25 --out ${_bad})
  # A budget a planner cannot honour is a usage error, not a planner failure (exit 1) or a hang.
  ob_add_cli_test(cli.plan.prmstar_max_iterations RC 2 ABSENT ${_bad}
    REGEX "error: --max-iterations: prmstar: max_iterations: prmstar takes a time budget only"
    COMMAND ${_ob} plan ${_plan_args} --start 1,0.75 --goal 9,5.25 --planner prmstar --max-iterations 100
            --out ${_bad})
  ob_add_cli_test(cli.plan.zero_max_iterations RC 2 ABSENT ${_bad}
    REGEX "error: --max-iterations: expected >= 1, got 0"
    COMMAND ${_ob} plan ${_plan_args} --start 1,0.75 --goal 9,5.25 --planner rrtstar --max-iterations 0
            --out ${_bad})
  # Without --seed the params file's OMPL seed stands: seed 7 from the file = --seed 7, and
  # differs from the default 42 (the check is not vacuous).
  add_test(NAME cli.plan.seed_from_params
           COMMAND sh -c [=[
set -e; ob=$1; d=$2; shift 2; rm -rf "$d"; mkdir -p "$d"
sed 's/^    rrtstar:$/    rrtstar:\n      seed: 7/' assets/maps/planner/planner_params.yaml > "$d/seed7.yaml"
grep -q "seed: 7" "$d/seed7.yaml"
plan() { out=$1; shift; "$ob" plan --map assets/maps/planner/two_rows.yaml --start 1,0.75 --goal 9,5.25 \
  --planner rrtstar --out "$d/$out" "$@" >/dev/null; }
plan file --params "$d/seed7.yaml"
plan flag --params assets/maps/planner/planner_params.yaml --seed 7
plan default --params assets/maps/planner/planner_params.yaml
cmp "$d/file/path.csv" "$d/flag/path.csv"
if cmp -s "$d/file/path.csv" "$d/default/path.csv"; then echo "seed 7 and 42 gave the same path"; exit 1; fi
echo "seed from params: ok"
]=] sh ${_ob} ${CMAKE_CURRENT_BINARY_DIR}/cli_seed
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan.seed_from_params PROPERTIES PASS_REGULAR_EXPRESSION "seed from params: ok"
                                                            FAIL_REGULAR_EXPRESSION "differ")
  ob_add_cli_test(cli.plan_bench.writes_log RC 0
    REGEX "smac_2d +5/ *5.*wrote .*plan_bench.log"
    COMMAND ${_ob} plan-bench ${_plan_args} --planners GridBased,NavFn,lazyprmstar --pairs 5
            --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_bench)
  # Progress as `suite` shows it: off a terminal, a line at each tenth of the runs on stderr;
  # -q silences it; --log-level is accepted after the subcommand too.
  ob_add_cli_test(cli.plan_bench.progress_lines RC 0
    REGEX "plan-bench: 10/10 runs \\(100%\\)"
    COMMAND ${_ob} plan-bench ${_plan_args} --planners GridBased,NavFn --pairs 5 --log-level warn
            --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_bench_progress)
  add_test(NAME cli.plan_bench.quiet
           COMMAND sh -c "$1 plan-bench --map assets/maps/planner/two_rows.yaml --params assets/maps/planner/planner_params.yaml --planners GridBased --pairs 3 -q --out $2 2>&1 | grep -c 'plan-bench:' ; true"
                   sh ${_ob} ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_bench_quiet
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan_bench.quiet PROPERTIES PASS_REGULAR_EXPRESSION "^0")
  # Usage lines name the program, not the absolute path of the build's binary.
  add_test(NAME cli.help_usage_without_build_path COMMAND ${_ob} plan-bench --help)
  set_tests_properties(cli.help_usage_without_build_path PROPERTIES
    PASS_REGULAR_EXPRESSION "Usage: orchard-bench plan-bench \\[OPTIONS\\]"
    FAIL_REGULAR_EXPRESSION "/apps/orchard-bench")
  ob_add_cli_test(cli.plan_bench.zero_pairs RC 2 ABSENT ${_bad}
    REGEX "error: --pairs: expected >= 1, got 0"
    COMMAND ${_ob} plan-bench ${_plan_args} --planners GridBased --pairs 0 --out ${_bad})
  ob_add_cli_test(cli.plan_bench.unknown_planner RC 2 ABSENT ${_bad}
    REGEX "error: --planner: expected a planner_server plugin id .* got \"astar\""
    COMMAND ${_ob} plan-bench ${_plan_args} --planners GridBased,astar --pairs 2 --out ${_bad})
  ob_add_cli_test(cli.plan_bench.prmstar_max_iterations RC 2 ABSENT ${_bad}
    REGEX "error: --max-iterations: prmstar: max_iterations: prmstar takes a time budget only"
    COMMAND ${_ob} plan-bench ${_plan_args} --planners GridBased,prmstar --max-iterations 50 --pairs 2
            --out ${_bad})
  ob_add_cli_test(cli.plan_bench.negative_max_iterations RC 2 ABSENT ${_bad}
    REGEX "error: --max-iterations: expected >= 1, got -5"
    COMMAND ${_ob} plan-bench ${_plan_args} --planners rrtstar --max-iterations -5 --pairs 2 --out ${_bad})
endif()
