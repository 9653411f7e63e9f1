# The folders' dependency direction (tests/arch/check_includes.cmake), on the real tree and on two
# fixture trees, so the check itself is known to fail when an include points the wrong way.
add_test(NAME arch.include_direction
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
add_test(NAME arch.include_direction_detects_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(arch.include_direction_detects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "12 include\\(s\\) point the wrong way")
add_test(NAME arch.include_direction_accepts_allowed
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/good -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(arch.include_direction_accepts_allowed PROPERTIES
  PASS_REGULAR_EXPRESSION "include direction ok \\(6 files checked\\)")

# The libraries' link direction (tests/arch/check_links.cmake): the graph configuring wrote
# (ob_write_link_graph, cmake/ObHelpers.cmake) against link_rules.txt, and a fixture graph with
# wrong edges that must be reported.
add_test(NAME arch.link_direction
         COMMAND ${CMAKE_COMMAND} -DRULES=${CMAKE_CURRENT_SOURCE_DIR}/link_rules.txt
                 -DGRAPH=${PROJECT_BINARY_DIR}/ob_link_graph.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
set_tests_properties(arch.link_direction PROPERTIES PASS_REGULAR_EXPRESSION "link direction ok \\(11 libraries checked\\)")
add_test(NAME arch.link_direction_detects_violations
         COMMAND ${CMAKE_COMMAND} -DRULES=${CMAKE_CURRENT_SOURCE_DIR}/link_rules.txt
                 -DGRAPH=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/link_graph_bad.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
set_tests_properties(arch.link_direction_detects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "4 link\\(s\\) point the wrong way")
