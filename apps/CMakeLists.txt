add_executable(orchard-bench main.cpp)
target_link_libraries(orchard-bench PRIVATE ob_runner)
ob_set_warnings(orchard-bench)
