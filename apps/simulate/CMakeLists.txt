# `./workbook simulate SCENE.json`: simulate_reference runs the fast engine (sim/, wb_sim),
# simulate_student the student's chapters through their given drivers. Everything but the
# engine choice is compiled once (wb_simulate) and linked into both, as the figures are.
foreach(ch 03_euler 04_runge_kutta 05_springs_3d 06_assembly 07_pins)
  if(NOT ch IN_LIST WB_CHAPTERS)
    message(STATUS "simulate: chapter ${ch} is not configured, so no simulate programs")
    return()
  endif()
endforeach()
find_package(nlohmann_json 3 REQUIRED)  # reading the scene files (Debian nlohmann-json3-dev)
add_library(wb_simulate OBJECT scene_file.cpp progress.cpp recorder.cpp engine_textbook.cpp
            output.cpp main.cpp)
target_link_libraries(wb_simulate PUBLIC wb_common wb_figure_context nlohmann_json::nlohmann_json
                      PRIVATE wb_warnings)
target_compile_definitions(wb_simulate PRIVATE WB_SIMULATE_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}")

wb_all_libraries(student student_libs)
add_executable(simulate_student engine_student.cpp)
target_link_libraries(simulate_student PRIVATE wb_simulate ${student_libs} wb_warnings)
# The fast engine exists where the solutions do (sim/CMakeLists.txt builds wb_sim); the
# student handout has only the student program, which is then its reference too.
if(TARGET wb_sim)
  wb_all_libraries(reference reference_libs)
  add_executable(simulate_reference engine_fast.cpp)
  target_link_libraries(simulate_reference PRIVATE wb_simulate wb_sim ${reference_libs} wb_warnings)
endif()
