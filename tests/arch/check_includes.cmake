# cmake -DROOT=<tree> -P check_includes.cmake
#
# The dependency direction of the folders (README.md, "Architecture"), checked on every
# #include "..." of every C++ file under ROOT, and on every #include <...> that names a project
# folder (every library has the repository root on its include path, so <sim/world.hpp> compiles):
#   common/          -> common/
#   msgs/            -> common/, msgs/
#   pipeline/        -> common/, msgs/, pipeline/
#   sim/             -> common/, msgs/, sim/
#   planner/         -> common/, msgs/, pipeline/costmap/, planner/
#   runner/, apps/, tests/ -> anything
# and the rule that keeps heavy third-party headers out of shared headers: a .hpp under
# pipeline/, planner/ or sim/ may not include OpenCV, OMPL, Bullet or GL headers unless it is an
# adapter header named *_cv.hpp, *_ompl.hpp, *_bt.hpp or *_gl.hpp.
# Prints one line per violation and fails when there is any.
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<tree> -P check_includes.cmake")
endif()

set(allowed_common "common/")
set(allowed_msgs "common/;msgs/")
set(allowed_pipeline "common/;msgs/;pipeline/")
set(allowed_sim "common/;msgs/;sim/")
set(allowed_planner "common/;msgs/;pipeline/costmap/;planner/")

file(GLOB_RECURSE files RELATIVE ${ROOT}
     ${ROOT}/common/*.hpp ${ROOT}/common/*.cpp
     ${ROOT}/msgs/*.hpp ${ROOT}/msgs/*.cpp
     ${ROOT}/pipeline/*.hpp ${ROOT}/pipeline/*.cpp
     ${ROOT}/sim/*.hpp ${ROOT}/sim/*.cpp
     ${ROOT}/planner/*.hpp ${ROOT}/planner/*.cpp)

set(violations 0)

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
  if(f MATCHES "^msgs/")
    set(allowed ${allowed_msgs})
  elseif(f MATCHES "^common/")
    set(allowed ${allowed_common})
  elseif(f MATCHES "^pipeline/")
    set(allowed ${allowed_pipeline})
  elseif(f MATCHES "^sim/")
    set(allowed ${allowed_sim})
  elseif(f MATCHES "^planner/")
    set(allowed ${allowed_planner})
  endif()
  file(STRINGS ${ROOT}/${f} lines REGEX "^[ \t]*#[ \t]*include")
  set(n 0)
  foreach(line ${lines})
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(inc ${CMAKE_MATCH_1})
      # Project includes name their folder; a bare "x.hpp" would be resolved relative to the file.
      if(inc MATCHES "^(common|msgs|pipeline|sim|planner|runner|apps|tests)/")
        check_folder("${f}" "${inc}" "${allowed}" "\"${inc}\"")
      elseif(NOT inc MATCHES "version_info\\.hpp$")
        message("${f}: includes \"${inc}\": name the folder (\"common/...\", \"pipeline/...\")")
        math(EXPR violations "${violations} + 1")
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      set(inc ${CMAKE_MATCH_1})
      if(inc MATCHES "^(common|msgs|pipeline|sim|planner|runner|apps|tests)/")
        check_folder("${f}" "${inc}" "${allowed}" "<${inc}>")
      endif()
      set(shared_header FALSE)
      if(f MATCHES "\\.hpp$" AND NOT f MATCHES "_(cv|ompl|bt|gl)\\.hpp$" AND NOT f MATCHES "^common/")
        set(shared_header TRUE)
      endif()
      if(shared_header AND inc MATCHES "^(opencv2/|ompl/|bullet/|btBullet|BulletCollision/|BulletDynamics/|LinearMath/|GL/)")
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
