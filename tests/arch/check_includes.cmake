# cmake -DROOT=<tree> -P check_includes.cmake
#
# The dependency direction of the folders (README.md, "Architecture"), checked on every
# #include "..." of every C++ file under ROOT, and on every #include <...> that names a project
# folder (every library has the repository root on its include path, so <sim/world.hpp> compiles):
#   common/              -> common/
#   msgs/                -> common/, msgs/
#   pipeline/costmap/    -> common/, msgs/, pipeline/costmap/
#   pipeline/perception/ -> common/, msgs/, pipeline/perception/
#   sim/                 -> common/, msgs/, sim/
#   planner/             -> common/, msgs/, pipeline/costmap/, planner/
#   navigation/          -> common/, msgs/, pipeline/costmap/, planner/, navigation/
#   records/             -> common/, records/
#   report/              -> common/, msgs/, records/, report/  (msgs: the PNG codecs its figures use)
#   runner/              -> anything but report/, apps/ and tests/
#   apps/, tests/        -> anything (not checked)
# And the rule that keeps heavy third-party headers out of shared headers: a .hpp in any of these
# folders may not include OpenCV, OMPL, Bullet or GL headers unless it is an adapter header named
# *_cv.hpp, *_ompl.hpp, *_bt.hpp or *_gl.hpp.
# Prints one line per violation and fails when there is any.
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<tree> -P check_includes.cmake")
endif()

set(folders common msgs pipeline/costmap pipeline/perception sim planner navigation records report runner)
set(allowed_common "common/")
set(allowed_msgs "common/;msgs/")
set(allowed_pipeline/costmap "common/;msgs/;pipeline/costmap/")
set(allowed_pipeline/perception "common/;msgs/;pipeline/perception/")
set(allowed_sim "common/;msgs/;sim/")
set(allowed_planner "common/;msgs/;pipeline/costmap/;planner/")
set(allowed_navigation "common/;msgs/;pipeline/costmap/;planner/;navigation/")
set(allowed_records "common/;records/")
set(allowed_report "common/;msgs/;records/;report/")
set(allowed_runner "common/;msgs/;pipeline/;sim/;planner/;navigation/;records/;runner/")

set(globs "")
foreach(folder ${folders})
  list(APPEND globs ${ROOT}/${folder}/*.hpp ${ROOT}/${folder}/*.cpp)
endforeach()
file(GLOB_RECURSE files RELATIVE ${ROOT} ${globs})
list(REMOVE_DUPLICATES files)
list(SORT files)

set(violations 0)
set(project_folder "^(common|msgs|pipeline|sim|planner|navigation|records|report|runner|apps|tests)/")

# Counts a violation when the project header `inc`, included by `f`, is outside `allowed`.
function(check_folder f inc allowed shown)
  foreach(prefix ${allowed})
    string(FIND "${inc}" "${prefix}" pos)
    if(pos EQUAL 0)
      return()
    endif()
  endforeach()
  message("${f}: includes ${shown} (allowed: ${allowed})")
  math(EXPR v "${violations} + 1")
  set(violations ${v} PARENT_SCOPE)
endfunction()

foreach(f ${files})
  # The folder of `f`: the longest entry of `folders` it lies in (pipeline/costmap before pipeline).
  set(folder "")
  foreach(candidate ${folders})
    string(FIND "${f}" "${candidate}/" pos)
    if(pos EQUAL 0)
      set(folder ${candidate})
    endif()
  endforeach()
  set(allowed ${allowed_${folder}})
  file(STRINGS ${ROOT}/${f} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${lines})
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(inc ${CMAKE_MATCH_1})
      # Project includes name their folder; a bare "x.hpp" would be resolved relative to the file.
      if(inc MATCHES "${project_folder}")
        check_folder("${f}" "${inc}" "${allowed}" "\"${inc}\"")
      elseif(NOT inc MATCHES "version_info\\.hpp$")
        message("${f}: includes \"${inc}\": name the folder (\"common/...\", \"msgs/...\")")
        math(EXPR violations "${violations} + 1")
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      set(inc ${CMAKE_MATCH_1})
      if(inc MATCHES "${project_folder}")
        check_folder("${f}" "${inc}" "${allowed}" "<${inc}>")
      endif()
      if(f MATCHES "\\.hpp$" AND NOT f MATCHES "_(cv|ompl|bt|gl)\\.hpp$"
         AND inc MATCHES "^(opencv2/|ompl/|bullet/|btBullet|BulletCollision/|BulletDynamics/|LinearMath/|GL/)")
        message("${f}: shared header includes <${inc}>; keep it in a .cpp or an adapter header (*_cv.hpp, *_ompl.hpp, *_bt.hpp, *_gl.hpp)")
        math(EXPR violations "${violations} + 1")
      endif()
    endif()
  endforeach()
endforeach()

list(LENGTH files nfiles)
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) point the wrong way (${nfiles} files checked)")
endif()
message("include direction ok (${nfiles} files checked)")
