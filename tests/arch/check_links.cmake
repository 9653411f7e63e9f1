# cmake -DRULES=<link_rules.txt> -DGRAPH=<ob_link_graph.txt> -P check_links.cmake
#
# The link direction of the libraries: every ob_* library in GRAPH may link (PUBLIC or PRIVATE)
# only the ob_* libraries its line in RULES names, and every library in GRAPH needs a line. Both
# files hold lines "ob_name: ob_dep ob_dep ..."; '#' starts a comment. The top-level
# CMakeLists.txt writes GRAPH from the targets' LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES.
# Prints one line per violation and fails when there is any.
cmake_minimum_required(VERSION 3.22)
if(NOT RULES OR NOT GRAPH)
  message(FATAL_ERROR "usage: cmake -DRULES=<rules> -DGRAPH=<graph> -P check_links.cmake")
endif()

# Reads `file` into <prefix>_names (the libraries) and <prefix>_<name> (their links).
function(read_links file prefix)
  file(STRINGS ${file} lines REGEX "^ob_")
  set(names "")
  foreach(line ${lines})
    if(NOT line MATCHES "^(ob_[a-z0-9_]+):(.*)$")
      message(FATAL_ERROR "${file}: expected \"ob_name: ob_dep ...\", got \"${line}\"")
    endif()
    set(name ${CMAKE_MATCH_1})
    string(REGEX MATCHALL "ob_[a-z0-9_]+" deps "${CMAKE_MATCH_2}")
    list(APPEND names ${name})
    set(${prefix}_${name} "${deps}" PARENT_SCOPE)
  endforeach()
  set(${prefix}_names "${names}" PARENT_SCOPE)
endfunction()

read_links(${RULES} rule)
read_links(${GRAPH} graph)

set(violations 0)
foreach(lib ${graph_names})
  if(NOT lib IN_LIST rule_names)
    message("${lib}: no line in ${RULES} (links: ${graph_${lib}})")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  foreach(dep ${graph_${lib}})
    if(NOT dep IN_LIST rule_${lib})
      message("${lib} links ${dep} (allowed: ${rule_${lib}})")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()

list(LENGTH graph_names n)
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} link(s) point the wrong way (${n} libraries checked)")
endif()
message("link direction ok (${n} libraries checked)")
