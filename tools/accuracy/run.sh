#!/usr/bin/env bash
# Builds the accuracy tool (tools/accuracy/*.cpp) with g++ -O2 and runs it; arguments are passed on, e.g.
#   tools/accuracy/run.sh                                  # default: 1e6 samples per row
#   tools/accuracy/run.sh --samples 1e5 --histogram sin_hist.csv
#   tools/accuracy/run.sh --samples 0 --exhaustive-float   # only the 2^32 float sin/cos rows
#   tools/accuracy/run.sh --samples 0 --exhaustive-float=tan,asin,acos,atan   # other functions
#     (FUNCS from sin cos tan asin acos atan sqrt, or all; --exhaustive-slice K: K/256 of it;
#      --exhaustive-chunks A:B: chunks A to B-1 of the 256 only, e.g. 63:64 is [0.5, 2))
# Needs libmpfr-dev (and libgmp-dev). The binary goes to build/accuracy/ (ignored by git).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out="${root}/build/accuracy"
mkdir -p "${out}"
g++ -std=c++17 -O2 \
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion \
  -Wold-style-cast -Werror \
  -I"${root}/include" -I"${root}/tests" -pthread \
  "${root}"/tools/accuracy/*.cpp -o "${out}/accuracy" -lmpfr -lgmp
exec "${out}/accuracy" "$@"
