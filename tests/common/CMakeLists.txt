ob_add_gtest(common_test
  SOURCES yaml_params_test.cpp atomic_file_test.cpp random_test.cpp
  LIBS ob_common)
