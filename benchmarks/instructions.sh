#!/bin/sh
# Instructions per item of every representations benchmark: the load-independent figure beside
# the timings of docs/performance.md ("Representations"). Runs rotkit_bench_representations under
# valgrind's callgrind (Debian package valgrind) for the in-cache size n = 1024, takes the
# instruction count (Ir) of each benchmark's out-of-line timed loop (map1 / map2 in
# representations.cpp, including everything it calls) and divides it by (calls x 1024).
# Timings on a shared machine vary by +-15 %; these counts do not (they do ignore cache misses,
# branch mispredictions and instruction latencies, so they rank work, not time).
#
#   benchmarks/instructions.sh build/bench/benchmarks/rotkit_bench_representations [filter-regex]
set -eu
bench=${1:?usage: instructions.sh path/to/rotkit_bench_representations [benchmark-filter-regex]}
filter=${2:-.}
command -v valgrind >/dev/null || { echo "instructions.sh: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bench" \
  --benchmark_filter="($filter).*/1024\$" --benchmark_min_time=0.01 >"$out/log" 2>&1 ||
  { cat "$out/log" >&2; exit 1; }
# In the caller tree, a map1/map2 entry ("*" line) is preceded by its caller lines
# "<Ir> (...) < ???:(anonymous namespace)::<benchmark>(benchmark::State&) (<calls>x)", the Ir
# of that call arc. There can be several: GCC's identical code folding (-fipa-icf, on at -O2)
# merges loops that compile to the same instructions, e.g. Eigen's apply of two matrices.
callgrind_annotate --inclusive=yes --tree=caller --threshold=100 "$out/cg" 2>/dev/null | awk '
  / < .*\(anonymous namespace\)::[a-z0-9_]+\(benchmark::State&\) \([0-9,]+x\)/ {
    name = $0; sub(/.*\(anonymous namespace\)::/, "", name); sub(/\(benchmark::State&\).*/, "", name)
    calls = $0; sub(/.*\(benchmark::State&\) \(/, "", calls); sub(/x\).*/, "", calls); gsub(/,/, "", calls)
    ir = $1; gsub(/,/, "", ir)
    k++; names[k] = name; per[k] = ir / (calls * 1024); next
  }
  /\* .*::map[12]</ { for (j = 1; j <= k; j++) printf "%-36s %8.2f instructions per item\n", names[j], per[j] }
  { k = 0 }' | sort
