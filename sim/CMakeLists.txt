# wb_sim: the workbook's fast mass-spring simulator (library code, not an exercise): the stages
# a scene needs and no more, the sparse system built once, the 1D spring's step maps, and the
# stability theory the stress tests compare with. It links the reference of every chapter so
# that its users (tests/sim, bench/) can compare it with the chapters' functions.
wb_all_libraries(reference wb_sim_chapter_libs)
add_library(wb_sim STATIC simulator.cpp sparse_system.cpp multigrid.cpp stability.cpp
            adaptive.cpp)
target_include_directories(wb_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wb_sim PUBLIC ${wb_sim_chapter_libs} PRIVATE wb_warnings)
