# cmake -DMODE=render|render_costmap|dataset|bad_scenario|bad_flags -DBIN=orchard-bench -DOUT=dir -P cli_check.cmake
# Runs one orchard-bench subcommand of the simulator and checks its exit code and output files.
file(REMOVE_RECURSE ${OUT})
# Mesa's own leaks must not fail an ASan build's run (a no-op without ASan).
set(ENV{LSAN_OPTIONS} "suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp")
set(world scenarios/worlds/flat_field.yaml)
if(MODE STREQUAL "render")
  execute_process(COMMAND ${BIN} render ${world} --frames 2 --out ${OUT} --speed 1.0
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render exited ${rc}: ${out} ${err}")
  endif()
  foreach(f rgb_0000.png depth_0001.png labels_0000.png labels_color_0001.png camera_info_0000.json
            camera_pose_0001.json scan_0001.json map_0000.png)
    if(NOT EXISTS ${OUT}/${f})
      message(FATAL_ERROR "render did not write ${f}")
    endif()
  endforeach()
  file(READ ${OUT}/scan_0000.json scan)
  string(JSON n LENGTH "${scan}" ranges)
  if(NOT n EQUAL 541)
    message(FATAL_ERROR "scan_0000.json has ${n} ranges, expected 541 (LMS111 at 0.5 deg)")
  endif()
elseif(MODE STREQUAL "render_costmap")
  # The render -> costmap round trip: a rendered scan_NNNN.json is a `costmap --scan` file. The
  # local costmap around the file's robot pose gets lethal cells from the scan (orchard trunks) on
  # top of those of the map, compared with the same costmap at the same pose without the scan.
  execute_process(COMMAND ${BIN} render scenarios/worlds/orchard_grass.yaml --frames 1 --out ${OUT}/render
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render exited ${rc}: ${out} ${err}")
  endif()
  file(READ ${OUT}/render/scan_0000.json scan)
  string(JSON x GET "${scan}" robot_pose x)
  string(JSON y GET "${scan}" robot_pose y)
  string(JSON yaw GET "${scan}" robot_pose yaw)
  string(JSON laser_x GET "${scan}" laser_pose x)
  string(JSON frame GET "${scan}" header frame_id)
  if(NOT frame STREQUAL "laser" OR NOT laser_x GREATER x)
    message(FATAL_ERROR "scan_0000.json: expected the laser frame ahead of the robot (LMS111 mount x 0.42 m): ${scan}")
  endif()
  set(costmap costmap --map assets/maps/orchard_block.yaml --params assets/params/nav2_params.yaml
              --node local_costmap)
  foreach(run with_scan without_scan)
    if(run STREQUAL "with_scan")
      set(input --scan ${OUT}/render/scan_0000.json)
    else()
      set(input --pose ${x},${y},${yaw})
    endif()
    execute_process(COMMAND ${BIN} ${costmap} ${input} --out ${OUT}/${run}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "costmap ${input} exited ${rc}: ${out} ${err}")
    endif()
    if(NOT out MATCHES "in frame odom, origin \\(([-0-9.e]+), ([-0-9.e]+)\\); ([0-9]+) lethal")
      message(FATAL_ERROR "costmap ${input}: unexpected summary: ${out}")
    endif()
    set(${run}_origin "${CMAKE_MATCH_1},${CMAKE_MATCH_2}")
    set(${run}_lethal ${CMAKE_MATCH_3})
    set(${run}_out "${out}")
  endforeach()
  if(NOT with_scan_origin STREQUAL without_scan_origin)
    message(FATAL_ERROR "the scan's costmap is not around its robot_pose (${x},${y}):\n${with_scan_out}\n${without_scan_out}")
  endif()
  if(NOT with_scan_lethal GREATER without_scan_lethal)
    message(FATAL_ERROR "the rendered scan marked no obstacle:\n${with_scan_out}\n${without_scan_out}")
  endif()
elseif(MODE STREQUAL "dataset")
  execute_process(COMMAND ${BIN} dataset ${world} --frames 3 --val 0.34 --out ${OUT}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dataset exited ${rc}: ${out} ${err}")
  endif()
  foreach(f data.yaml poses.jsonl images/train/000000.png images/train/000001.png images/val/000002.png
            labels/train/000000.txt labels/val/000002.txt masks/val/000002.png depth/train/000001.png)
    if(NOT EXISTS ${OUT}/${f})
      message(FATAL_ERROR "dataset did not write ${f}")
    endif()
  endforeach()
  file(READ ${OUT}/data.yaml yaml)
  if(NOT yaml MATCHES "names:\n  0: obstacle\n  1: traversable")
    message(FATAL_ERROR "data.yaml lacks the two classes: ${yaml}")
  endif()
elseif(MODE STREQUAL "bad_scenario")
  set(bad tests/sim/fixtures/bad_worlds/negative_density.yaml)
  execute_process(COMMAND ${BIN} render ${bad} --frames 1 --out ${OUT}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(expected "orchard-bench: error: ${bad}:8: world.patches[0].density: expected a positive number, got \"-20\"\n")
  if(NOT rc EQUAL 2 OR NOT err STREQUAL expected)
    message(FATAL_ERROR "expected exit 2 and\n${expected}got exit ${rc} and\n${err}")
  endif()
  if(EXISTS ${OUT})
    message(FATAL_ERROR "a failed render left ${OUT} behind")
  endif()
elseif(MODE STREQUAL "bad_flags")
  # Each case: the arguments, then the start of the one error line. Non-finite numbers parse as
  # doubles, so they need their own check; a folder given as the scenario must not be read as one;
  # CLI11 reads "-1" into an unsigned seed as 2^64 - 1, so seeds are digits only.
  set(cases
      "render|${world}|--frames|1|--speed|nan@--speed: expected a finite number, got nan"
      "render|${world}|--frames|1|--yaw-rate|inf@--yaw-rate: expected a finite number, got inf"
      "dataset|${world}|--frames|2|--val|nan@--val: expected a finite number, got nan"
      "dataset|${world}|--frames|2|--test|-inf@--test: expected a finite number, got -inf"
      "render|scenarios|--frames|1@scenarios: cannot read file (it is a directory)"
      "render|${world}|--frames|1|--seed|-1@--seed: expected an unsigned integer (digits only), got -1"
      "dataset|${world}|--frames|2|--seed|3.5@--seed: expected an unsigned integer (digits only), got 3.5"
      "run|scenarios/ci/open_grass.yaml|--seed|-1@--seed: expected an unsigned integer (digits only), got -1"
      "render|${world}|--frames|1|--pcd|${OUT}.pcd@${world}: sensors.lidar3d.enabled: expected true for render --pcd"
      "render|${world}|--frames|1|--pcd-format|zip@--pcd-format: zip not in {ascii,binary,binary_compressed}")
  foreach(c ${cases})
    string(FIND "${c}" "@" at)
    string(SUBSTRING "${c}" 0 ${at} args)
    math(EXPR at "${at} + 1")
    string(SUBSTRING "${c}" ${at} -1 expected)
    string(REPLACE "|" ";" args "${args}")
    execute_process(COMMAND ${BIN} ${args} --out ${OUT}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(FIND "${err}" "${expected}" pos)
    string(REGEX MATCHALL "\n" newlines "${err}")
    list(LENGTH newlines nlines)
    if(NOT rc EQUAL 2 OR pos EQUAL -1 OR NOT nlines EQUAL 1)
      message(FATAL_ERROR "${args}: expected exit 2 and one line with\n${expected}\ngot exit ${rc} and\n${err}")
    endif()
    if(EXISTS ${OUT})
      message(FATAL_ERROR "${args}: a rejected command left ${OUT} behind")
    endif()
  endforeach()
  # An output folder that cannot be made (its staging sibling neither).
  execute_process(COMMAND ${BIN} render ${world} --frames 1 --out /proc/ob_no_such_folder
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^orchard-bench: error: /proc/ob_no_such_folder: cannot create the output folder: [^\n]*\n$")
    message(FATAL_ERROR "render --out /proc/...: expected exit 2 and one line, got exit ${rc} and\n${err}")
  endif()
endif()
