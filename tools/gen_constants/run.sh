#!/usr/bin/env bash
# Rebuilds and runs the constant generator (needs libmpfr-dev).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
g++ -std=c++17 -O1 -o "$out/gen_constants" "$here/gen_constants.cpp" -lmpfr -lgmp
"$out/gen_constants"
rm -rf "$out"
