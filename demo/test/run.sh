#!/usr/bin/env bash
# The demo's end-to-end test, as one command (ctest's demo.browser runs this):
# builds the page with emscripten, installs playwright-core with `npm ci` when it is missing, and
# drives Debian's headless Chromium through the page.
#
#   demo/test/run.sh [--out DIR] [--reference | --student]
#
#   --out DIR     build folder (default: build-demo/test); the reference page goes to
#                 DIR/site, the student's to DIR/student/site, screenshots beside each
#   --reference   test the reference build only
#   --student     test the build of the student's chapters 05-07 only (on the untouched
#                 skeleton the page must name the exercise to write instead of crashing)
# By default both builds are tested.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
OUT="$ROOT/build-demo/test"
BUILDS=(reference student)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) OUT="$2"; shift ;;
    --out=*) OUT="${1#--out=}" ;;
    --student) BUILDS=(student) ;;
    --reference) BUILDS=(reference) ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done

for tool in emcc node npm; do
  command -v "$tool" >/dev/null || {
    echo "demo test: '$tool' not found; install the Debian packages in tools/packages/demo.txt" >&2
    exit 1
  }
done
[[ -x /usr/bin/chromium ]] || { echo "demo test: /usr/bin/chromium not found (apt-get install chromium)" >&2; exit 1; }

"$HERE/check_node.sh"
# (Re)install when playwright-core is missing or is not the version package.json pins.
pinned="$(sed -n 's/.*"playwright-core": *"\([^"]*\)".*/\1/p' "$HERE/package.json")"
installed="$(sed -n 's/^  "version": *"\([^"]*\)".*/\1/p' "$HERE/node_modules/playwright-core/package.json" 2>/dev/null || true)"
if [[ $installed != "$pinned" ]]; then
  echo "== installing playwright-core $pinned (npm ci; it never downloads a browser)"
  (cd "$HERE" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi

status=0
for build in "${BUILDS[@]}"; do
  dir="$OUT"
  [[ $build == student ]] && dir="$OUT/student"
  echo "== building the page, $build build (emscripten)"
  if ! "$ROOT/demo/build.sh" --$build --out "$dir"; then
    echo "demo.browser: the $build build failed"
    status=1
    continue
  fi
  echo "== driving headless Chromium through the page ($build build)"
  node "$HERE/browser_test.mjs" --site "$dir/site" --screenshots "$dir/screenshots" || status=1
done
exit $status
