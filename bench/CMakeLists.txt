# Benchmarks (bench/*.cpp) of the fast simulator (sim/) against the chapters, GSL and odeint.
# `./workbook bench [--quick] [--out DIR]` builds and runs them; ctest's bench.quick runs the
# quick mode as a smoke test. They compare the workbook with its own chapters' reference, so
# they need every chapter they use and the solutions (the student handout has none).
# The fast simulator (sim/, top-level CMakeLists) exists where the solutions and chapters 3-7 do.
if(NOT TARGET wb_sim)
  message(STATUS "bench: no fast simulator in this build, so no benchmarks")
  return()
endif()

wb_all_libraries(reference wb_bench_chapter_libs)  # what the benchmarks compare the engine with

# The benchmark programs share a small harness (timing rounds, CSV, Markdown).
# GSL's odeiv2 behind plain function pointers; Boost.Odeint is header-only.
add_library(wb_bench_harness STATIC harness.cpp gsl_runner.cpp)
target_include_directories(wb_bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wb_bench_harness PUBLIC wb_sim ${wb_bench_chapter_libs} GSL::gsl Boost::headers
                      PRIVATE wb_warnings)

set(WB_BENCH_PROGRAMS work_precision rk4_step linear_scenes cloth_scaling skips stability)
foreach(b ${WB_BENCH_PROGRAMS})
  add_executable(bench_${b} ${b}.cpp)
  target_link_libraries(bench_${b} PRIVATE wb_bench_harness wb_sim wb_warnings)
  set_target_properties(bench_${b} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()

# The demo's step (demo/src: its cloth and both sets of kernels), natively; the same source
# compiled to WebAssembly by demo/build.sh --bench runs under node beside it (cmd_bench.py).
add_executable(bench_demo_step demo_step.cpp ${CMAKE_SOURCE_DIR}/demo/src/implicit_cloth.cpp
               ${CMAKE_SOURCE_DIR}/demo/src/cloth_kernels.cpp ${CMAKE_SOURCE_DIR}/demo/src/fast_kernels.cpp)
target_include_directories(bench_demo_step PRIVATE ${CMAKE_SOURCE_DIR}/demo/src)
target_link_libraries(bench_demo_step PRIVATE wb_bench_harness wb_sim wb_warnings)
set_target_properties(bench_demo_step PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)


# The smoke test of `./workbook bench --quick`: every benchmark runs and writes its CSV files
# and plots (checked non-empty). Numbers are never asserted.
add_test(NAME bench.quick
         COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/wb.py bench --quick --no-build --check
                 --build-dir ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/bench-quick)
set_tests_properties(bench.quick PROPERTIES LABELS "bench" TIMEOUT 300)
