# The mass-spring workbook: one contract per chapter, two implementations.
#
#   chapters/NN_name/*.h     the contract (headers)
#   chapters/NN_name/*.cpp   the student's exercises      -> library wb_NN_student
#   solutions/NN_name/*.cpp  the reference                -> library wb_NN_reference
#   tests/NN_name/*.cpp      graded tests, compiled ONCE  -> object library, linked
#                            against the reference, the student's code and every mutant
#   tests/mutants/NN_name/EXERCISE.MISTAKE.cpp
#                            one wrong exercise; linked before the reference archive so it
#                            replaces that one function (each exercise lives in its own file)
#
# A chapter's tests link the chosen implementation of that chapter and the reference of every
# earlier chapter, so a bug in chapter 5 costs chapter 5's points only.
cmake_minimum_required(VERSION 3.20)
project(mass_spring_workbook LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WB_WERROR "Treat warnings in the project's own code as errors (CI)" OFF)
option(WB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WB_MUTANTS "Build the mutant test executables (for ./workbook verify)" ON)
set(WB_CHAPTER_FILTER "" CACHE STRING
    "Regular expression: configure only the chapters whose folder name matches (all if empty)")

# ccache, when installed, keeps every compile's result: a second build of the same sources
# (another clone, a fresh build folder, `./workbook test` again) takes seconds. Paths inside the
# tree are hashed relative to it (base_dir), so a clone elsewhere hits the same entries. A
# launcher given on the command line (the grading build's sandbox) wins.
option(WB_CCACHE "Compile through ccache when it is installed" ON)
if(WB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(WB_CCACHE_PROGRAM ccache)
  if(WB_CCACHE_PROGRAM)
    # (the sloppiness lets ccache cache the compiles that use a precompiled header)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
        CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime
        ${WB_CCACHE_PROGRAM})
    set(WB_CCACHE_LAUNCHER ON)
  endif()
endif()
# Precompiled Eigen (and GoogleTest) headers: the reference, the tests, the mutants and the
# student's files. The student's files use wb_pch_eigen_lenient (Eigen and std only, with the
# student's flags) here and in the grading build alike, so they compile exactly as when graded;
# the grader's sandbox may read that header and nothing else of the build (grading/slot.py).
option(WB_PCH "Precompile the Eigen and GoogleTest headers" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(GTest REQUIRED)
find_package(Boost REQUIRED COMPONENTS iostreams filesystem)
find_package(Threads REQUIRED)
find_package(tinyobjloader REQUIRED)  # OBJ reading in chapters/common (Debian libtinyobjloader-dev)
include(GoogleTest)
enable_testing()

if(WB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings: strict for the project's own code, lenient for the student's (a skeleton has
# unused parameters by nature, and a student's warning must not break the build).
add_library(wb_warnings INTERFACE)
target_compile_options(wb_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${WB_WERROR}>:-Werror>)
add_library(wb_student_warnings INTERFACE)
target_compile_options(wb_student_warnings INTERFACE -Wall -Wno-unused-parameter
                       -Wno-unused-variable)
# Eigen's size and index checks stay on, and throw, in the student's files and the mutants
# (chapters/common/eigen_checks.h): an index past the end fails a test instead of passing by
# the luck of what lies beyond. It must come before Eigen: first in the lenient precompiled
# header (below), or force-included without one. Not in the sanitizer build (a Debug build:
# there Eigen's own assert aborts, and the sanitizer's report of the abort names the line).
set(WB_STUDENT_CHECKS "")
if(NOT WB_SANITIZE)
  set(WB_STUDENT_CHECKS ${CMAKE_SOURCE_DIR}/chapters/common/eigen_checks.h)
endif()
if(NOT WB_PCH AND WB_STUDENT_CHECKS)
  target_compile_options(wb_student_warnings INTERFACE -include ${WB_STUDENT_CHECKS})
endif()

# Given code: types, checks, drivers, builders (students get it whole).
file(GLOB WB_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/chapters/common/*.cpp)
add_library(wb_core STATIC ${WB_COMMON_SOURCES})
target_include_directories(wb_core PUBLIC ${CMAKE_SOURCE_DIR}/chapters/common)
target_link_libraries(wb_core PUBLIC Eigen3::Eigen PRIVATE wb_warnings
                      tinyobjloader::tinyobjloader_double)
# wb_common: the given code with every chapter's headers, for the programs that use them all
# (figures, benchmarks, the simulator, the demo, simulate, the given code's tests). A chapter's
# own code and tests get wb_NN_headers instead (below): chapters <= NN and common only, so a
# chapter that includes a later one fails to compile instead of holding by habit.
add_library(wb_common INTERFACE)
target_link_libraries(wb_common INTERFACE wb_core)
# The precompiled Eigen headers live in targets of their own, one per set of flags (GCC ignores
# a precompiled header made with other macros: wb_core has tinyobjloader's, and -Wpedantic
# changes one): wb_pch_eigen for the reference, wb_pch_eigen_lenient for the student's files
# and the mutants. Only system headers go in them (and, first in the lenient one, the given
# chapters/common/eigen_checks.h): the grading sandbox reads the lenient one (grading/slot.py).
if(WB_PCH)
  set(pch_source ${CMAKE_BINARY_DIR}/wb_pch_eigen.cpp)
  if(NOT EXISTS ${pch_source})
    file(WRITE ${pch_source} "// the precompiled Eigen headers' own translation unit\n")
  endif()
  foreach(flavour "" _lenient)
    add_library(wb_pch_eigen${flavour} OBJECT ${pch_source})
    target_link_libraries(wb_pch_eigen${flavour} PRIVATE Eigen3::Eigen)
    set(checks "")
    if(flavour STREQUAL "_lenient")
      set(checks ${WB_STUDENT_CHECKS})
    endif()
    target_precompile_headers(wb_pch_eigen${flavour} PRIVATE ${checks} <Eigen/Core> <Eigen/Sparse>
                              <vector> <string>)
  endforeach()
  target_link_libraries(wb_pch_eigen PRIVATE wb_warnings)
  target_link_libraries(wb_pch_eigen_lenient PRIVATE wb_student_warnings)
endif()
# wb_reuse_pch(<target> <from>): <target> compiles with <from>'s precompiled headers.
# A header that cannot be used is a warning, never an error: the compile then reads the headers.
function(wb_reuse_pch target from)
  if(WB_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
    target_compile_options(${target} PRIVATE -Wno-error=invalid-pch)
  endif()
endfunction()

# The chapters, in order. Chapter NN's code and tests see the headers of chapters <= NN
# (wb_NN_headers); wb_common sees them all.
file(GLOB WB_CHAPTER_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/chapters/[0-9][0-9]_*)
list(SORT WB_CHAPTER_DIRS)
set(WB_CHAPTERS "")
set(visible "")
foreach(dir ${WB_CHAPTER_DIRS})
  get_filename_component(ch ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND (WB_CHAPTER_FILTER STREQUAL "" OR ch MATCHES "${WB_CHAPTER_FILTER}"))
    list(APPEND WB_CHAPTERS ${ch})
    list(APPEND visible ${dir})
    add_library(wb_${ch}_headers INTERFACE)
    target_include_directories(wb_${ch}_headers INTERFACE ${visible})
    target_link_libraries(wb_${ch}_headers INTERFACE wb_core)
    target_include_directories(wb_common INTERFACE ${dir})
  endif()
endforeach()

add_subdirectory(tests/support)

# wb_chapter_libraries(<chapter> <mode> <out-var>): the libraries a program needs to use chapter
# <chapter> in <mode> (student|reference), earlier chapters always from the reference, listed
# newest first so that the static archives resolve in one pass.
function(wb_chapter_libraries chapter mode out)
  set(libs "wb_${chapter}_${mode}")
  foreach(ch ${WB_CHAPTERS})
    if(ch STRLESS chapter)
      list(PREPEND earlier "wb_${ch}_reference")
    endif()
  endforeach()
  set(${out} ${libs} ${earlier} wb_core PARENT_SCOPE)
endfunction()

# wb_all_libraries(<mode> <out-var>): every chapter in <mode>, newest first.
function(wb_all_libraries mode out)
  set(libs "")
  foreach(ch ${WB_CHAPTERS})
    list(PREPEND libs "wb_${ch}_${mode}")
  endforeach()
  set(${out} ${libs} wb_common PARENT_SCOPE)
endfunction()

foreach(ch ${WB_CHAPTERS})
  string(SUBSTRING ${ch} 0 2 num)
  # The two implementations of the contract.
  # chapters/NN/given_*.cpp is given code (drivers, builders): part of both libraries.
  file(GLOB ref_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solutions/${ch}/*.cpp
       ${CMAKE_SOURCE_DIR}/chapters/${ch}/given_*.cpp)
  file(GLOB stu_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/chapters/${ch}/*.cpp)
  add_library(wb_${ch}_student STATIC ${stu_src})
  target_link_libraries(wb_${ch}_student PUBLIC wb_${ch}_headers PRIVATE wb_student_warnings)
  wb_reuse_pch(wb_${ch}_student wb_pch_eigen_lenient)
  if(WB_PCH AND WB_CCACHE_LAUNCHER)
    # With the precompiled header a student's file compiles in 0.5-0.8 s; through ccache it
    # took 1.6-1.9 s after an edit (ccache preprocesses the whole header set for its hash) and
    # a hit cost as much as the compile, so the student's files compile without ccache (the
    # compile command is otherwise the same, and the grading build has no ccache either).
    set_target_properties(wb_${ch}_student PROPERTIES CXX_COMPILER_LAUNCHER "")
  endif()
  if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/solutions/${ch})
    add_library(wb_${ch}_reference STATIC ${ref_src})
    target_link_libraries(wb_${ch}_reference PUBLIC wb_${ch}_headers PRIVATE wb_warnings)
    wb_reuse_pch(wb_${ch}_reference wb_pch_eigen)
    set(modes reference student)
  else()
    # The student handout has no solutions/: later chapters link the student's own code.
    add_library(wb_${ch}_reference ALIAS wb_${ch}_student)
    set(modes student)
  endif()

  # The graded tests (public and hidden), compiled once.
  file(GLOB test_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${ch}/*.cpp
       ${CMAKE_SOURCE_DIR}/tests/hidden/${ch}/*.cpp)
  if(NOT test_src)
    continue()
  endif()
  add_library(wb_${ch}_tests OBJECT ${test_src})
  target_link_libraries(wb_${ch}_tests PUBLIC wb_${ch}_headers wb_test_support PRIVATE wb_warnings)
  wb_reuse_pch(wb_${ch}_tests wb_test_support)

  foreach(mode ${modes})
    wb_chapter_libraries(${ch} ${mode} libs)
    add_executable(test_${ch}_${mode} $<TARGET_OBJECTS:wb_${ch}_tests>)
    target_link_libraries(test_${ch}_${mode} PRIVATE ${libs} wb_test_support GTest::gtest_main)
  endforeach()
  if(NOT TARGET test_${ch}_reference)
    continue()  # no reference suite and no mutants without the solutions
  endif()
  # ctest runs the reference suite, one process per test, labelled by chapter.
  gtest_discover_tests(test_${ch}_reference TEST_PREFIX "${ch}." DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS "reference;ch${num}" TIMEOUT 120)

  if(WB_MUTANTS)
    file(GLOB mutants CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/mutants/${ch}/*.cpp)
    foreach(mutant ${mutants})
      get_filename_component(mname ${mutant} NAME_WLE)  # EXERCISE.MISTAKE
      string(REPLACE "." "__" mname ${mname})
      wb_chapter_libraries(${ch} reference libs)
      add_executable(mutant_${ch}_${mname} ${mutant} $<TARGET_OBJECTS:wb_${ch}_tests>)
      target_link_libraries(mutant_${ch}_${mname} PRIVATE ${libs} wb_test_support
                            GTest::gtest_main wb_student_warnings)
      wb_reuse_pch(mutant_${ch}_${mname} wb_pch_eigen_lenient)
      set_target_properties(mutant_${ch}_${mname} PROPERTIES
                            RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/mutants)
    endforeach()
  endif()

  # Random differential testing for `verify --repairs`' mutation score: calls one exercise on
  # random valid inputs (tests/equivalence/equivalence.h).
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/equivalence/${ch}.cpp)
    wb_chapter_libraries(${ch} reference libs)
    add_executable(equivalence_${ch} ${CMAKE_SOURCE_DIR}/tests/equivalence/${ch}.cpp)
    target_link_libraries(equivalence_${ch} PRIVATE ${libs} wb_warnings)
    wb_reuse_pch(equivalence_${ch} wb_pch_eigen)
  endif()
endforeach()

# Tests of the given code (argument checks, builders, drivers): not graded, reference only.
# They use every chapter's headers, so a build of some chapters only (WB_CHAPTER_FILTER) skips them.
file(GLOB given_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/given/*.cpp)
if(given_src AND WB_CHAPTER_FILTER STREQUAL "")
  wb_all_libraries(reference libs)
  add_executable(test_given ${given_src})
  target_link_libraries(test_given PRIVATE ${libs} wb_test_support GTest::gtest_main wb_warnings)
  # data/ by its absolute path (__FILE__ is relative under ccache's base_dir).
  target_compile_definitions(test_given PRIVATE WB_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
  wb_reuse_pch(test_given wb_test_support)
  gtest_discover_tests(test_given TEST_PREFIX "given." DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS "given" TIMEOUT 120)
endif()

add_subdirectory(plots)
if(EXISTS ${CMAKE_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)  # the fast simulator and its tests (tests/sim)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/apps/simulate/CMakeLists.txt)
  add_subdirectory(apps/simulate)  # ./workbook simulate SCENE.json (after sim/: it uses wb_sim)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/demo/CMakeLists.txt)
  add_subdirectory(demo)
endif()

# Whole-workbook checks run by ctest after the unit tests (the `workbook test` command).
# They compare with the solutions, so the student handout (no solutions/) has none.
set(WB_TOOL ${CMAKE_SOURCE_DIR}/tools/wb.py)
if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/solutions)
  add_test(NAME workbook.verify
           COMMAND python3 ${WB_TOOL} verify --build-dir ${CMAKE_BINARY_DIR} --no-build
                   --json ${CMAKE_BINARY_DIR}/verify.json)
  # COST (seconds, roughly): on a fresh clone ctest has no timings yet and starts the tests in
  # decreasing COST, so the long ones start first and the short ones fill the other core.
  set_tests_properties(workbook.verify PROPERTIES LABELS "verify" TIMEOUT 1200 COST 150)
  add_test(NAME workbook.figures
           COMMAND python3 ${WB_TOOL} figures --build-dir ${CMAKE_BINARY_DIR} --no-build
                   --out ${CMAKE_BINARY_DIR}/figures-check --require-all)
  set_tests_properties(workbook.figures PROPERTIES LABELS "figures" TIMEOUT 600 COST 40)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/tests/tools/CMakeLists.txt)
  add_subdirectory(tests/tools)
endif()
