#!/usr/bin/env bash
# Builds the interactive cloth page: the C++ simulations compiled to WebAssembly with emscripten,
# and the page (HTML, CSS, a little JS) copied beside them.
#
#   demo/build.sh [--student] [--out DIR] [--bench]
#
#   --student  the workbook mode runs the student's chapters 05-07 (chapters/NN/*.cpp) through
#              chapter 7's driver (the textbook kernels) instead of the fast engine (sim/) and
#              the reference (solutions/NN/*.cpp + chapters/NN/given_*.cpp) the page can
#              switch to (?kernels=textbook)
#   --out DIR  the build folder (default: build-demo/reference or build-demo/student); the page
#              goes to DIR/site (serve that folder), the objects to DIR/obj
#   --bench    also DIR/bench/demo_step.js: the demo's step timed under node (bench/demo_step.cpp,
#              the page's objects and flags; `./workbook bench --only demo_step` runs it)
#
# Objects are recompiled only when their source or any header is newer.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/.." && pwd)"
BUILD=reference
OUT=""
BENCH=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --student) BUILD=student ;;
    --reference) BUILD=reference ;;
    --out) OUT="$2"; shift ;;
    --out=*) OUT="${1#--out=}" ;;
    --bench) BENCH=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "build.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
OUT="${OUT:-$ROOT/build-demo/$BUILD}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"

command -v emcc >/dev/null || {
  echo "build.sh: emcc not found. Install Debian's emscripten: apt-get install emscripten" >&2
  exit 1
}
# Debian's emscripten runs its JS optimizer with the system node, which needs Debian's modules.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
# Keep emscripten's cache out of the system folder when that is not writable.
if [[ ! -w /usr/share/emscripten/cache && -z "${EM_CACHE:-}" ]]; then
  export EM_CACHE="$ROOT/build-demo/emcache"
fi

# ---------------------------------------------------------------- sources
SOURCES=("$HERE/src/verlet_cloth.cpp" "$HERE/src/bindings_article.cpp")
INCLUDES=(-I"$HERE/src")
DEFINES=()
WORKBOOK_CHAPTERS=(01_spring_1d 03_euler 04_runge_kutta 05_springs_3d 06_assembly 07_pins)
have_workbook=1
for ch in "${WORKBOOK_CHAPTERS[@]}"; do
  compgen -G "$ROOT/chapters/$ch/*.h" >/dev/null || have_workbook=0
  if [[ $BUILD == reference ]]; then
    compgen -G "$ROOT/solutions/$ch/*.cpp" >/dev/null || have_workbook=0
  fi
done
if [[ $have_workbook == 1 ]]; then
  SOURCES+=("$HERE/src/implicit_cloth.cpp" "$HERE/src/bindings_workbook.cpp"
            "$HERE/src/cloth_kernels.cpp")
  # The given code, but for obj.cpp: the demo reads no OBJ file, and tinyobjloader is a
  # native library.
  for src in "$ROOT"/chapters/common/*.cpp; do
    [[ "$(basename "$src")" == obj.cpp ]] || SOURCES+=("$src")
  done
  INCLUDES+=(-I"$ROOT/chapters/common" -I/usr/include/eigen3)
  # Chapter 7's driver takes every integrator a scene names: the explicit ones are chapter 3's
  # and 4's steps on the scene as a wb::Dynamics, so chapters 3 and 4 (and chapter 1, which
  # chapter 3 uses) are compiled in too.
  for ch in "${WORKBOOK_CHAPTERS[@]}"; do
    INCLUDES+=(-I"$ROOT/chapters/$ch")
    if [[ $BUILD == reference ]]; then
      SOURCES+=("$ROOT"/solutions/$ch/*.cpp)
      compgen -G "$ROOT/chapters/$ch/given_*.cpp" >/dev/null && SOURCES+=("$ROOT"/chapters/$ch/given_*.cpp)
    else
      SOURCES+=("$ROOT"/chapters/$ch/*.cpp)
    fi
  done
  if [[ $BUILD == reference ]]; then
    # The fast engine, sim/: its portable code (its AVX variant and SSE2 force kernel are x86
    # only; see SIMD below).
    SOURCES+=("$HERE/src/fast_kernels.cpp")
    for src in "$ROOT"/sim/*.cpp; do
      [[ "$(basename "$src")" == adaptive.cpp ]] || SOURCES+=("$src")  # the demo has no adaptive pairs
    done
    INCLUDES+=(-I"$ROOT/sim/include")
  else
    DEFINES+=(-DDEMO_STUDENT -DDEMO_NO_FAST_ENGINE)
  fi
else
  echo "build.sh: chapters 01 and 03-07 are not all there yet: building the article mode only" >&2
  DEFINES+=(-DDEMO_NO_WORKBOOK)
fi

if [[ $BUILD == student ]]; then
  # Eigen's checks stay on and throw (chapters/common/eigen_checks.h, as in the workbook's
  # student build): a shape mistake becomes a message.
  CHECKS=(-include "$ROOT/chapters/common/eigen_checks.h")
else
  CHECKS=(-DNDEBUG)
fi
# WebAssembly SIMD (-msimd128): DEMO_SIMD=1 lets the compiler vectorise the step's loops with
# it. Off by default: measured under node, the demo's step was as fast without (within the
# noise of this shared machine, demo/README.md), and a browser without wasm SIMD could not
# load the page at all. (Not -msse2 either, which would turn on the SSE2 intrinsics of sim's
# force kernel: emscripten's emulation lacks headers that Eigen 3.4 then includes.)
SIMD=()
[[ ${DEMO_SIMD:-0} == 1 ]] && SIMD=(-msimd128)
# C++ exceptions (the chapters' NotImplemented, Eigen's checks in the student's build and
# wb::Diverged reach the page through them): WebAssembly's own (-fwasm-exceptions: Chrome 95,
# Firefox 100, Safari 15.2 and node 17 on). Emscripten's JavaScript-based ones (DEMO_EH=js) route every
# call that may unwind through a JavaScript trampoline: measured at 64^2, rebuilding the cloth
# at a slider change took 62-104 ms with them and 6-7 ms without, and a textbook step 1.2-1.4x
# as long (the fast engine's loops were the same).
EH=(-fwasm-exceptions)
[[ ${DEMO_EH:-wasm} == js ]] && EH=(-fexceptions)
CXXFLAGS=(-std=c++17 -O2 "${SIMD[@]}" "${CHECKS[@]}" "${EH[@]}" -Wall -Wno-unused-parameter "${DEFINES[@]}" "${INCLUDES[@]}")
LDFLAGS=(-O2 "${SIMD[@]}" "${EH[@]}" --bind -sMODULARIZE=1 -sEXPORT_NAME=createClothModule
         -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -sFILESYSTEM=0)

# ---------------------------------------------------------------- compile (incremental)
OBJ="$OUT/obj"
mkdir -p "$OBJ"
# A header newer than an object forces that object to be rebuilt (cheap and safe).
newest_header=0
while IFS= read -r -d '' h; do
  t=$(stat -c %Y "$h"); (( t > newest_header )) && newest_header=$t
done < <(find "$HERE/src" "$ROOT/chapters" "$ROOT/sim" -name '*.h' -print0)
flags_stamp="$OBJ/flags.txt"
printf '%s\n' "${CXXFLAGS[@]}" > "$flags_stamp.new"
if ! cmp -s "$flags_stamp.new" "$flags_stamp"; then rm -f "$OBJ"/*.o; mv "$flags_stamp.new" "$flags_stamp"; else rm -f "$flags_stamp.new"; fi

# ccache, when installed (the CMake build uses it too): emcc runs its clang through it, so a
# fresh build folder or another clone compiles from the cache (cold: no slower). Paths inside
# the tree are hashed relative to it (emcc runs from $ROOT). DEMO_CCACHE=0 turns it off.
if [[ ${DEMO_CCACHE:-1} == 1 ]] && command -v ccache >/dev/null; then
  export EM_COMPILER_WRAPPER=ccache CCACHE_BASEDIR="$ROOT" CCACHE_NOHASHDIR=1
fi

# compile SOURCE...: each into $OBJ (when it or a header is newer), its object in OBJECTS;
# compiled=1 when any was.
compile() {
  OBJECTS=()
  compiled=0
  local src rel obj
  for src in "$@"; do
    rel="${src#"$ROOT"/}"
    obj="$OBJ/$(echo "$rel" | tr '/' '_').o"
    OBJECTS+=("$obj")
    if [[ -f "$obj" && "$obj" -nt "$src" ]] && (( $(stat -c %Y "$obj") >= newest_header )); then
      continue
    fi
    echo "  emcc $rel"
    (cd "$ROOT" && emcc "${CXXFLAGS[@]}" -c "$src" -o "$obj")
    compiled=1
  done
}
compile "${SOURCES[@]}"

# ---------------------------------------------------------------- link and copy the page
SITE="$OUT/site"
mkdir -p "$SITE"
if [[ $compiled == 1 || ! -f "$SITE/cloth.js" || ! -f "$SITE/cloth.wasm" ]]; then
  echo "  emcc -> cloth.js + cloth.wasm"
  emcc "${LDFLAGS[@]}" "${OBJECTS[@]}" -o "$SITE/cloth.js"
fi
cp "$HERE"/web/* "$SITE"/
cat > "$SITE/build.json" <<EOF
{"build": "$BUILD", "workbook": $([[ $have_workbook == 1 ]] && echo true || echo false)}
EOF
echo "demo built ($BUILD): $SITE/index.html"

# ---------------------------------------------------------------- the step under node (--bench)
if [[ $BENCH == 1 ]]; then
  [[ $have_workbook == 1 && $BUILD == reference ]] || {
    echo "build.sh: --bench needs the reference build with chapters 01 and 03-07" >&2; exit 1; }
  bench_sources=("$ROOT/bench/demo_step.cpp" "$ROOT/bench/harness.cpp")
  for src in "${SOURCES[@]}"; do  # the page's objects but the page's own (its bindings)
    [[ "$(basename "$src")" == bindings_* || "$(basename "$src")" == verlet_cloth.cpp ]] || bench_sources+=("$src")
  done
  CXXFLAGS+=(-I"$ROOT/bench")
  compile "${bench_sources[@]}"
  mkdir -p "$OUT/bench"
  if [[ $compiled == 1 || ! -f "$OUT/bench/demo_step.js" ]]; then
    echo "  emcc -> bench/demo_step.js (node)"
    # NODERAWFS: the program writes its CSV into the real folder given by --out; SINGLE_FILE:
    # the wasm inside the .js (this emscripten would fetch() a path, which node 18+ refuses)
    emcc -O2 "${SIMD[@]}" "${EH[@]}" -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node -sNODERAWFS=1 -sSINGLE_FILE=1 \
      "${OBJECTS[@]}" -o "$OUT/bench/demo_step.js"
  fi
  echo "demo step benchmark built: node $OUT/bench/demo_step.js --out DIR"
fi
