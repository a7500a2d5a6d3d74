#!/usr/bin/env bash
# Builds tools/exhaustive/exhaustive.cpp with g++ -O2 (and the project's warnings) and runs it;
# arguments are passed on (see the top of exhaustive.cpp), e.g.
#   tools/exhaustive/run.sh                                  # rotkit's float sin, cos, sincos, all 2^32
#   tools/exhaustive/run.sh --impl soft --stride 4099        # the float-only kernel, sampled
#   tools/exhaustive/run.sh --impl host --from 3f000000 --to 3fffffff
# Needs libmpfr-dev (and libgmp-dev). The binary goes to build/exhaustive/ (ignored by git).
# Run it niced on a shared machine: nice -n 10 tools/exhaustive/run.sh ...
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out="${root}/build/exhaustive"
mkdir -p "${out}"
"${CXX:-g++}" -std=c++17 -O2 ${EXHAUSTIVE_CXXFLAGS:-} \
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion \
  -Wold-style-cast -Werror \
  -I"${root}/include" -pthread \
  "${root}/tools/exhaustive/exhaustive.cpp" -o "${out}/exhaustive" -lmpfr -lgmp -lm
exec "${out}/exhaustive" "$@"
