# (Built from the top-level CMakeLists.txt when the folder exists: not in the student handout.)
foreach(ch 01_spring_1d 03_euler 04_runge_kutta 05_springs_3d 06_assembly 07_pins)  # (tests/sim use 1)
  if(NOT ch IN_LIST WB_CHAPTERS)
    message(STATUS "sim: chapter ${ch} is not configured, so no fast simulator and no sim tests")
    return()
  endif()
endforeach()
if(NOT IS_DIRECTORY ${CMAKE_SOURCE_DIR}/solutions)
  return()
endif()

# wb_sim: the workbook's fast mass-spring simulator (library code, not an exercise): the stages
# a scene needs and no more, the sparse system built once, the 1D spring's step maps, and the
# stability theory the stress tests compare with. Its generic path (Skips::pattern off, the
# benchmarks' baseline) is the chapters' own assembly and reduction, so it links the chapters'
# reference privately; its users that compare it with the chapters (tests/sim, bench/,
# simulate) name the reference themselves.
wb_all_libraries(reference wb_sim_textbook_kernels)
# The simulator by concern: the fast kernels of the workbook's step driver (wb/step_driver.h)
# are declared in fast_kernels.h; scene.cpp (names, scene, validation, energy), simulator.cpp
# (the kernels' construction and descriptions; Simulator: the driver on them, with the state),
# explicit_step.cpp, rk4_nystrom.cpp (the fused RK4 passes and their AVX variant),
# implicit_step.cpp (assemble, factorise, solve: forwarded to the scene's solver path),
# the solver paths, one class each (solver_paths.h: path_ldlt.cpp, path_cg.cpp, and
# path_choice.cpp for the matrix factorised once and the automatic choice), newton_safeguard.cpp,
# spectrum.cpp (Lanczos); the implicit step's systems in implicit_systems.h. The stable step
# bound is the driver's (wb/mode_stability.h).
add_library(wb_sim STATIC simulator.cpp scene.cpp explicit_step.cpp rk4_nystrom.cpp
            implicit_step.cpp path_ldlt.cpp path_cg.cpp path_choice.cpp newton_safeguard.cpp
            spectrum.cpp sparse_system.cpp multigrid.cpp adaptive.cpp)
target_include_directories(wb_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wb_sim PUBLIC wb_core PRIVATE ${wb_sim_textbook_kernels} wb_warnings)

# Its tests: against the chapters' reference, the stress tests (tests/sim/).
add_subdirectory(${CMAKE_SOURCE_DIR}/tests/sim ${CMAKE_BINARY_DIR}/tests/sim)
