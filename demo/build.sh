#!/usr/bin/env bash
# Builds the interactive cloth page: the C++ simulations compiled to WebAssembly with emscripten,
# and the page (HTML, CSS, a little JS) copied beside them.
#
#   demo/build.sh [--student] [--out DIR]
#
#   --student  the workbook mode runs the student's chapters 05-07 (chapters/NN/*.cpp) instead
#              of the reference (solutions/NN/*.cpp + chapters/NN/given_*.cpp)
#   --out DIR  the build folder (default: build-demo/reference or build-demo/student); the page
#              goes to DIR/site (serve that folder), the objects to DIR/obj
#
# Objects are recompiled only when their source or any header is newer.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/.." && pwd)"
BUILD=reference
OUT=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --student) BUILD=student ;;
    --reference) BUILD=reference ;;
    --out) OUT="$2"; shift ;;
    --out=*) OUT="${1#--out=}" ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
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
WORKBOOK_CHAPTERS=(05_springs_3d 06_assembly 07_pins)
have_workbook=1
for ch in "${WORKBOOK_CHAPTERS[@]}"; do
  compgen -G "$ROOT/chapters/$ch/*.h" >/dev/null || have_workbook=0
  if [[ $BUILD == reference ]]; then
    compgen -G "$ROOT/solutions/$ch/*.cpp" >/dev/null || have_workbook=0
  fi
done
if [[ $have_workbook == 1 ]]; then
  SOURCES+=("$HERE/src/implicit_cloth.cpp" "$HERE/src/bindings_workbook.cpp")
  # The given code, but for obj.cpp: the demo reads no OBJ file, and tinyobjloader is a
  # native library.
  for src in "$ROOT"/chapters/common/*.cpp; do
    [[ "$(basename "$src")" == obj.cpp ]] || SOURCES+=("$src")
  done
  INCLUDES+=(-I"$ROOT/chapters/common" -I/usr/include/eigen3)
  # Chapter 7's driver offers the scene as chapter 3's wb::Dynamics (mesh_dynamics): chapter
  # 3's header and its given integrator code, never its exercises.
  INCLUDES+=(-I"$ROOT/chapters/03_euler")
  SOURCES+=("$ROOT/chapters/03_euler/given_integrator.cpp")
  for ch in "${WORKBOOK_CHAPTERS[@]}"; do
    INCLUDES+=(-I"$ROOT/chapters/$ch")
    if [[ $BUILD == reference ]]; then
      SOURCES+=("$ROOT"/solutions/$ch/*.cpp)
      compgen -G "$ROOT/chapters/$ch/given_*.cpp" >/dev/null && SOURCES+=("$ROOT"/chapters/$ch/given_*.cpp)
    else
      SOURCES+=("$ROOT"/chapters/$ch/*.cpp)
    fi
  done
else
  echo "build.sh: chapters 05-07 are not all there yet: building the article mode only" >&2
  DEFINES+=(-DDEMO_NO_WORKBOOK)
fi

if [[ $BUILD == student ]]; then
  # Eigen's checks stay on and throw (src/eigen_checks.h): a shape mistake becomes a message.
  CHECKS=(-include "$HERE/src/eigen_checks.h")
else
  CHECKS=(-DNDEBUG)
fi
CXXFLAGS=(-std=c++17 -O2 "${CHECKS[@]}" -fexceptions -Wall -Wno-unused-parameter "${DEFINES[@]}" "${INCLUDES[@]}")
LDFLAGS=(-O2 -fexceptions --bind -sMODULARIZE=1 -sEXPORT_NAME=createClothModule
         -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -sFILESYSTEM=0)

# ---------------------------------------------------------------- compile (incremental)
OBJ="$OUT/obj"
mkdir -p "$OBJ"
# A header newer than an object forces that object to be rebuilt (cheap and safe).
newest_header=0
while IFS= read -r -d '' h; do
  t=$(stat -c %Y "$h"); (( t > newest_header )) && newest_header=$t
done < <(find "$HERE/src" "$ROOT/chapters" -name '*.h' -print0)
flags_stamp="$OBJ/flags.txt"
printf '%s\n' "${CXXFLAGS[@]}" > "$flags_stamp.new"
if ! cmp -s "$flags_stamp.new" "$flags_stamp"; then rm -f "$OBJ"/*.o; mv "$flags_stamp.new" "$flags_stamp"; else rm -f "$flags_stamp.new"; fi

OBJECTS=()
compiled=0
for src in "${SOURCES[@]}"; do
  rel="${src#"$ROOT"/}"
  obj="$OBJ/$(echo "$rel" | tr '/' '_').o"
  OBJECTS+=("$obj")
  if [[ -f "$obj" && "$obj" -nt "$src" ]] && (( $(stat -c %Y "$obj") >= newest_header )); then
    continue
  fi
  echo "  emcc $rel"
  emcc "${CXXFLAGS[@]}" -c "$src" -o "$obj"
  compiled=1
done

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
