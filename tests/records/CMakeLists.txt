if(OB_BUILD_TESTS)
  ob_add_gtest(records_test
    SOURCES results_test.cpp
    LIBS ob_records)
endif()
