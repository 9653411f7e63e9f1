# Tests of navigation/: the controller and the navigator on fake robots and costmaps.
if(OB_BUILD_TESTS)
  ob_add_gtest(navigation_test
    SOURCES behaviors_test.cpp regulated_pure_pursuit_test.cpp navigator_test.cpp
    LIBS ob_navigation ob_planner)
endif()
