#!/usr/bin/env bash
# Builds and runs tools/gen_sinf_cr/gen.cpp: the constants of include/rotkit/detail/sinf_cr.hpp.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "${root}/build/gen_sinf_cr"
g++ -std=c++17 -O1 -Wall -Wextra -Werror "${root}/tools/gen_sinf_cr/gen.cpp" -o "${root}/build/gen_sinf_cr/gen" -lmpfr -lgmp
exec "${root}/build/gen_sinf_cr/gen"
