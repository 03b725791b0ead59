# Support shared by every test program: the graded-test registry and main, comparison
# helpers with teaching failure messages, finite differences, and GSL reference solutions.
add_library(wb_test_support STATIC graded.cpp gsl_reference.cpp compare.cpp observations.cpp
            test_main.cpp)
target_include_directories(wb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wb_test_support PUBLIC wb_core GTest::gtest GSL::gsl Threads::Threads
                      PRIVATE wb_warnings)
if(WB_PCH)
  target_precompile_headers(wb_test_support PRIVATE <Eigen/Core> <Eigen/Sparse> <gtest/gtest.h>
                            <vector> <string> <functional>)
endif()
