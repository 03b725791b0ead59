# The figure programs: every plots/*.cpp figure source is compiled once and linked twice,
# against the reference (figures_reference) and against the student's code (figures_student).
find_path(GNUPLOT_IOSTREAM_INCLUDE gnuplot-iostream.h REQUIRED)
set(figure_src "")
foreach(ch ${WB_CHAPTERS})  # plots/NN_name.cpp draws chapter NN_name's figures
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ch}.cpp)
    list(APPEND figure_src ${CMAKE_CURRENT_SOURCE_DIR}/${ch}.cpp)
  endif()
endforeach()
# The figure context (data files, gnuplot runs) on its own: ./workbook simulate draws with it too.
add_library(wb_figure_context STATIC figure.cpp)
target_include_directories(wb_figure_context PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GNUPLOT_IOSTREAM_INCLUDE})
target_link_libraries(wb_figure_context PUBLIC Boost::iostreams Boost::filesystem PRIVATE wb_warnings)
# render_figure: a script to PNG + SVG with the same context (bench plots, grade-all's report).
add_executable(render_figure render_main.cpp)
target_link_libraries(render_figure PRIVATE wb_figure_context wb_warnings)
add_library(wb_figures OBJECT ${figure_src})
target_link_libraries(wb_figures PUBLIC wb_common wb_figure_context PRIVATE wb_warnings)
# data/ by its absolute path: __FILE__ is relative under ccache's base_dir, so it cannot say.
target_compile_definitions(wb_figures PRIVATE WB_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
foreach(mode reference student)
  wb_all_libraries(${mode} libs)
  add_executable(figures_${mode} figures_main.cpp $<TARGET_OBJECTS:wb_figures>)
  target_compile_definitions(figures_${mode} PRIVATE WB_FIGURES_BUILD="${mode}"
                             WB_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(figures_${mode} PRIVATE wb_figures ${libs} wb_warnings)
endforeach()
