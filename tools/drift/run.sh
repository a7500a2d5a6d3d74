#!/usr/bin/env bash
# Builds tools/drift/drift.cpp with g++ -O2 (rotkit needs no floating-point flag,
# docs/conventions.md) and runs it; prints the tables of docs/representations.md
# ("Drift"). The binary goes to build/drift/ (ignored by git; ROTKIT_DRIFT_BUILD_DIR overrides).
# Takes a few seconds.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out="${ROTKIT_DRIFT_BUILD_DIR:-${root}/build/drift}"
mkdir -p "${out}"
g++ -std=c++17 -O2 \
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion \
  -Wold-style-cast -Werror \
  -I"${root}/include" "${root}/tools/drift/drift.cpp" -o "${out}/drift"
exec "${out}/drift" "$@"
