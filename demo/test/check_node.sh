#!/usr/bin/env bash
# Checks that this machine's Node.js is one the browser test's packages accept: the "engines"
# range of demo/test/package.json (">=N"), which is also what the pinned playwright-core declares.
# Prints what is wrong and what to do, and exits 1, when it is not; prints nothing otherwise.
#   demo/test/check_node.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
need="$(sed -n 's/.*"node": *">= *\([0-9][0-9]*\).*/\1/p' "$here/package.json" | head -n 1)"
[[ -n $need ]] || { echo "check_node: no \"engines\": {\"node\": \">=N\"} in $here/package.json" >&2; exit 1; }
if ! command -v node >/dev/null 2>&1; then
  echo "workbook: Node.js is not installed; the demo needs Node.js >= $need (Debian: apt-get install nodejs npm)" >&2
  exit 1
fi
have="$(node --version)"          # v18.20.4
major="${have#v}"; major="${major%%.*}"
if ! [[ $major =~ ^[0-9]+$ ]] || (( major < need )); then
  echo "workbook: Node.js $have at $(command -v node) is too old: the demo's browser test needs" >&2
  echo "Node.js >= $need (demo/test/package.json, \"engines\"). Debian 12's nodejs package is 18," >&2
  echo "which is enough: put it first on PATH, or install a newer Node.js." >&2
  exit 1
fi
