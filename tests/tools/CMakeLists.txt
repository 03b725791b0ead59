# Tests of the tools, run by ctest (`./workbook test`):
#   grader.*          the grader on real submissions (label "grader"): the hardening cases of
#                     submissions/ (one ctest each), full marks for the reference, 0 for the
#                     skeleton, the Gradescope zip's run_autograder run by hand (with the
#                     sandbox's fallback forced, WB_GRADER_ISOLATION=uid), each chapter as the
#                     skeleton with a forged passing report (0), case l under the fallback (no
#                     network), the handout.
#                     They share one grading build (the "cache", a ctest fixture), so the
#                     reference side is compiled once.
#   workbook.sanitize the reference suite under ASan + UBSan, in ${CMAKE_BINARY_DIR}-asan.
# All of them honour WB_CHAPTER_FILTER, so a build of a few chapters tests only those.
set(grader_tests ${CMAKE_CURRENT_SOURCE_DIR}/grader_tests.py)
set(grader_cache ${CMAKE_BINARY_DIR}/grader-cache)
set(grader_out ${CMAKE_BINARY_DIR}/grader-tests)
# The grader is the same code for every chapter, and each grade compiles a private copy of the
# workbook: on CI's two cores, grading all seven chapters several times costs more than the rest of
# the suite together. So the grader's own tests grade chapters 01-02 unless told otherwise
# (-DWB_GRADER_CHAPTERS='' grades every chapter of the build); `verify` already proves, for every
# chapter, that the reference passes and the skeleton fails each graded test.
set(WB_GRADER_CHAPTERS "^0[12]_" CACHE STRING
    "Regular expression: the chapters the grader's own tests grade (empty: every chapter)")
if(WB_CHAPTER_FILTER STREQUAL "")
  set(grader_env "WB_CHAPTER_FILTER=${WB_GRADER_CHAPTERS}")
else()
  set(grader_env "WB_CHAPTER_FILTER=${WB_CHAPTER_FILTER}")
endif()

# COST: the seconds a test takes, roughly (ctest starts the costly ones first; see ../../CMakeLists.txt).
function(wb_grader_test name)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "ARGS;SETUP;REQUIRES" ${ARGN})
  add_test(NAME grader.${name} COMMAND python3 ${grader_tests} ${T_ARGS})
  set_tests_properties(grader.${name} PROPERTIES LABELS "grader" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "${grader_env}")
  if(T_COST)
    set_tests_properties(grader.${name} PROPERTIES COST ${T_COST})
  endif()
  if(T_SETUP)
    set_tests_properties(grader.${name} PROPERTIES FIXTURES_SETUP "${T_SETUP}")
  endif()
  if(T_REQUIRES)
    set_tests_properties(grader.${name} PROPERTIES FIXTURES_REQUIRED "${T_REQUIRES}")
  endif()
endfunction()

# The reference side of every chapter, built once into the cache.
wb_grader_test(prepare ARGS prepare --cache ${grader_cache} TIMEOUT 1800 SETUP grader_cache
               COST 250)

# Hardening: every submissions/CASE graded at once (builds take turns in the cache), then one
# check per case.
wb_grader_test(hardening ARGS hardening --cache ${grader_cache} --out ${grader_out}/hardening
               TIMEOUT 900 REQUIRES grader_cache SETUP grader_hardening COST 100)
file(GLOB cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/submissions/*)
foreach(case ${cases})
  if(IS_DIRECTORY ${case})
    get_filename_component(case ${case} NAME)
    wb_grader_test(case.${case} ARGS case ${case} --out ${grader_out}/hardening TIMEOUT 60
                   REQUIRES grader_hardening)
  endif()
endforeach()

wb_grader_test(full_marks ARGS full --cache ${grader_cache} --out ${grader_out}/full
               TIMEOUT 1800 REQUIRES grader_cache COST 60)
wb_grader_test(zero ARGS zero --cache ${grader_cache} --out ${grader_out}/zero
               TIMEOUT 900 REQUIRES grader_cache)
wb_grader_test(gradescope ARGS gradescope --cache ${grader_cache} --out ${grader_out}/gradescope
               TIMEOUT 900 REQUIRES grader_cache)
# Each chapter left as the skeleton plus a static initializer that writes a passing report: 0.
wb_grader_test(forged_skeleton ARGS forged_skeleton --cache ${grader_cache}
               --out ${grader_out}/forged_skeleton TIMEOUT 900 REQUIRES grader_cache)
# Case l under the forced fallback (WB_GRADER_ISOLATION=uid), as root: no network.
wb_grader_test(no_network ARGS no_network --cache ${grader_cache} --out ${grader_out}/no_network
               TIMEOUT 300 REQUIRES grader_cache)
wb_grader_test(release ARGS release --out ${grader_out}/release TIMEOUT 1800 SETUP grader_handout
               COST 150)
wb_grader_test(hint_leaks ARGS hint_leaks --out ${grader_out}/hint_leaks TIMEOUT 300)
wb_grader_test(student_commands ARGS student --out ${grader_out}/student TIMEOUT 600
               REQUIRES grader_handout)

add_test(NAME workbook.sanitize
         COMMAND python3 ${WB_TOOL} sanitize --build-dir ${CMAKE_BINARY_DIR}-asan
                 --chapter-filter "${WB_CHAPTER_FILTER}")
# The longest of all (a build of its own, then every test under the sanitizers): it starts first.
set_tests_properties(workbook.sanitize PROPERTIES LABELS "sanitize" TIMEOUT 3000 COST 400)

# The observations' predicates, the trusted verdict and the diagnosis, on made-up observations.
add_test(NAME tools.diagnosis COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_diagnosis.py)
set_tests_properties(tools.diagnosis PROPERTIES LABELS "tools" TIMEOUT 60)

# The repair search and the sanitizer's report on small wrong solutions of its own
# (tests/tools/repairs/); after workbook.sanitize, whose build it reuses for the sanitizer case.
if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/solutions)
  add_test(NAME tools.repair COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_repair.py
           ${CMAKE_BINARY_DIR})
  set_tests_properties(tools.repair PROPERTIES LABELS "tools" TIMEOUT 900 COST 60
                       DEPENDS workbook.sanitize)
endif()

# ./workbook simulate: every example of data/scenes/ briefly, the scene files it must refuse
# (tests/tools/scenes/), and --student on the skeleton (test_simulate.py).
if(TARGET simulate_reference AND TARGET simulate_student)
  set(simulate_test python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_simulate.py --build-dir ${CMAKE_BINARY_DIR}
      --out ${CMAKE_BINARY_DIR}/simulate-tests)
  file(GLOB scenes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/scenes/*.json)
  foreach(scene ${scenes})
    get_filename_component(name ${scene} NAME_WE)
    if(NOT name STREQUAL "scene")  # scene.schema.json is the format, not a scene
      add_test(NAME simulate.example.${name} COMMAND ${simulate_test} example ${name})
      list(APPEND simulate_tests simulate.example.${name})
    endif()
  endforeach()
  add_test(NAME simulate.bad_scenes COMMAND ${simulate_test} bad)
  add_test(NAME simulate.student_skeleton COMMAND ${simulate_test} student)
  set_tests_properties(${simulate_tests} simulate.bad_scenes simulate.student_skeleton PROPERTIES
                       LABELS "simulate" TIMEOUT 120)
endif()
