# cmake -DBIN=<orchard-bench> -DSRC=<source root> -DOUT=<scratch folder> -P cli_user_paths.cmake
#
# Paths the user names that common/ cannot use: an --out that is an existing file or lies under
# /proc (writeFileAtomic cannot create the folder), and a YAML path that is a folder
# (YamlParams::loadFile). Each must exit 2 with one line naming the path, never "internal error".
if(NOT BIN OR NOT SRC OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DBIN=... -DSRC=... -DOUT=... -P cli_user_paths.cmake")
endif()
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/outfile "not a folder\n")
set(MAP ${SRC}/assets/maps/orchard_block.yaml)
set(PARAMS ${SRC}/assets/params/nav2_params.yaml)

function(expect_one_line expected)
  execute_process(COMMAND ${BIN} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err STREQUAL "orchard-bench: error: ${expected}\n")
    message(FATAL_ERROR "orchard-bench ${ARGN}:\nexpected exit 2 and\norchard-bench: error: ${expected}\n"
                        "got exit ${rc} and\n${err}")
  endif()
endfunction()

# costmap's --out must be new or empty (as render's and dataset's): a file there is refused first.
expect_one_line("${OUT}/outfile: already exists and is not an empty folder (expected a new output folder)"
                costmap --map ${MAP} --params ${PARAMS} --out ${OUT}/outfile)
expect_one_line("/proc/ob_no_such_folder: cannot create the output folder: No such file or directory"
                costmap --map ${MAP} --params ${PARAMS} --out /proc/ob_no_such_folder)
expect_one_line("${SRC}/assets: cannot read file (it is a directory)"
                costmap --map ${MAP} --params ${SRC}/assets --out ${OUT}/params_folder)
file(READ ${OUT}/outfile content)
if(NOT content STREQUAL "not a folder\n")
  message(FATAL_ERROR "the file in the way of --out was changed")
endif()
