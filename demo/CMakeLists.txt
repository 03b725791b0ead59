# The interactive cloth page (demo/): its end-to-end test in a real browser.
#
# demo.browser builds the page with emscripten into ${CMAKE_BINARY_DIR}/demo (objects in obj/,
# the page in site/, screenshots in screenshots/), installs playwright-core with `npm ci` when
# demo/test/node_modules is missing, and drives Debian's headless Chromium through both modes.
# It prints one line per check and fails on any failed check. The Debian packages it needs are
# in tools/packages/demo.txt.
add_test(NAME demo.browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/run.sh --out ${CMAKE_BINARY_DIR}/demo)
# It compiles one file at a time and then reports steps/s (a MEASURED line, not a check), so it
# takes one core: another test runs beside it. COST: it is among the longest, start it first.
set_tests_properties(demo.browser PROPERTIES LABELS "demo" TIMEOUT 1200 COST 290)
