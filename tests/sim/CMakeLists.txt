# tests/sim: the fast path (sim/) against the chapters' reference functions, the stability
# stress tests (fixed thresholds, no timings), the benchmarks' systems, and "no allocation in
# the step loop". Plain GoogleTest TESTs (not graded), one process per test, label "stress".
add_executable(test_sim test_fast_vs_reference.cpp test_stability.cpp test_bench_problems.cpp
                        test_adaptive.cpp test_anchors.cpp test_one_driver.cpp)
target_include_directories(test_sim PRIVATE ${CMAKE_SOURCE_DIR}/bench)
wb_all_libraries(reference wb_textbook_libs)  # the chapters the fast path is tested against
target_link_libraries(test_sim PRIVATE wb_sim ${wb_textbook_libs} GSL::gsl Boost::headers
                      GTest::gtest_main wb_warnings)
gtest_discover_tests(test_sim TEST_PREFIX "sim." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS "stress" TIMEOUT 120)

# The textbook step under stress: chapter 7's given driver on stiff cloths (reference build).
add_executable(test_textbook_stress test_textbook_stress.cpp)
target_link_libraries(test_textbook_stress PRIVATE ${wb_textbook_libs} GTest::gtest_main wb_warnings)
# (a 32 x 32 cloth takes 5 s of CPU, but over a minute on a loaded 2-core machine)
gtest_discover_tests(test_textbook_stress TEST_PREFIX "stress." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS "stress" TIMEOUT 300)

# Counting malloc means interposing it: not under the sanitizers, which interpose it themselves.
if(NOT WB_SANITIZE)
  add_executable(test_sim_alloc test_no_allocation.cpp)
  target_link_libraries(test_sim_alloc PRIVATE wb_sim GTest::gtest_main wb_warnings)
  gtest_discover_tests(test_sim_alloc TEST_PREFIX "sim." DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS "stress" TIMEOUT 120)
endif()
