#!/usr/bin/env bash
# Compile-time cost of constexpr sincos tables (a benchmark, not a test).
#
#   benchmarks/compile_time.sh [N ...]      default N: 1024 4096 16384 65536
#   benchmarks/compile_time.sh --max [STEP]  largest N within each compiler's default limits
#
# For each N and compiler it compiles (-std=c++17 -O2 -fsyntax-only, DEFAULT constexpr limits) a
# TU holding `constexpr std::array<sincos_result<double>, N>` of sin/cos at N evenly spaced angles
# over a full turn in radians, written the way a user writes such a table (a loop over
# math::sincos in a constexpr lambda), and prints the compiler's user CPU time (not wall time:
# the machine is shared), or the limit that stopped it. For GCC it also compiles the same table
# built with GCC's own constant-folded std::sin/std::cos (Clang cannot fold those). The last two
# columns give rotkit's GCC time over the builtin's: in total, and per entry, i.e. after
# subtracting each TU's time at N = 256 (parsing the headers, which is not a cost per entry).
# Output: a Markdown table on stdout.
#
# --max bisects, for g++ and clang++-19 with rotkit, the largest N (a multiple of STEP, default
# 256) whose table still compiles with the default limits (Clang -fconstexpr-steps 1,048,576,
# GCC -fconstexpr-ops-limit 2^25), between 1024 and 262144. The cost per entry is not quite the
# same for every N (entries with |x| <= pi/4 skip the reduction), so the answer is for this TU.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
inc="$here/../include"
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(1024 4096 16384 65536)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

gen() {  # $1 = N, $2 = rotkit|builtin
  if [[ $2 == rotkit ]]; then
    cat <<CPP
#include <rotkit/rotkit.hpp>
#include <array>
constexpr auto table = [] {
  std::array<rotkit::sincos_result<double>, $1> t{};
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = rotkit::math::sincos(static_cast<double>(i) * (6.283185307179586 / $1));
  return t;
}();
static_assert(table[0].cos == 1.0);
int main() { return table[$1 / 4].sin > 0.9 ? 0 : 1; }
CPP
  else
    cat <<CPP
#include <array>
#include <cmath>
struct sc { double sin, cos; };
constexpr auto table = [] {
  std::array<sc, $1> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double x = static_cast<double>(i) * (6.283185307179586 / $1);
    t[i] = {std::sin(x), std::cos(x)};
  }
  return t;
}();
static_assert(table[0].cos == 1.0);
int main() { return table[$1 / 4].sin > 0.9 ? 0 : 1; }
CPP
  fi
}

fits() {  # compiler, N -> exit status 0 if the rotkit table compiles with the default limits
  gen "$2" rotkit >"$tmp/m$2.cpp"
  "$1" -std=c++17 -O2 -fsyntax-only -I"$inc" "$tmp/m$2.cpp" >/dev/null 2>&1
}

if [[ ${1:-} == --max ]]; then
  step=${2:-256}
  echo "| compiler | largest N within the default limits (multiple of $step) |"
  echo "| --- | ---: |"
  for cxx in g++ clang++-19; do
    lo=$((1024 / step)) hi=$((262144 / step))  # in units of step; lo fits, hi is assumed not to
    if ! fits "$cxx" $((lo * step)); then echo "| $cxx | below $((lo * step)) |"; continue; fi
    while (( hi - lo > 1 )); do
      mid=$(( (lo + hi) / 2 ))
      if fits "$cxx" $((mid * step)); then lo=$mid; else hi=$mid; fi
    done
    echo "| $cxx $("$cxx" -dumpversion) | $((lo * step)) |"
  done
  exit 0
fi

user_cpu() {  # compiler, file, output file -> the compiler's user CPU seconds; exit status of the compiler
  # `times` in the subshell reports its children's CPU time (line 2: "user sys"), i.e. the
  # compiler's, whatever else runs on the machine: wall time on a shared machine measures the load.
  local res
  res=$("$1" -std=c++17 -O2 -fsyntax-only -I"$inc" "$2" >"$3" 2>&1; rc=$?; times; exit $rc)  # not `times | ...`: a pipe's subshell has no children
  local rc=$?
  res=${res##*$'\n'}
  local u=${res%% *}
  local m=${u%%m*} sec=${u#*m}
  echo "$m * 60 + ${sec%s}" | bc
  return $rc
}

measure() {  # compiler, file -> "seconds" or "limit: ..."
  local secs out
  if secs=$(user_cpu "$1" "$2" "$tmp/out"); then
    printf '%.2f s' "$secs"
  else
    out=$(cat "$tmp/out")
    if grep -q "constexpr-ops-limit\|constexpr evaluation operation count exceeds" <<<"$out"; then echo "exceeds -fconstexpr-ops-limit"
    elif grep -q "constexpr-steps\|maximum number of steps\|constexpr evaluation hit maximum step limit" <<<"$out"; then echo "exceeds -fconstexpr-steps"
    elif grep -q "constexpr-loop-limit" <<<"$out"; then echo "exceeds -fconstexpr-loop-limit"
    else echo "error: $(grep -m1 error <<<"$out" | cut -c1-80)"; fi
  fi
}

gen 256 rotkit >"$tmp/r256.cpp"
gen 256 builtin >"$tmp/b256.cpp"
g0=$(measure g++ "$tmp/r256.cpp")
b0=$(measure g++ "$tmp/b256.cpp")
echo "| N | g++ $(g++ -dumpversion) rotkit | clang++-19 rotkit | g++ builtin std::sin/cos | g++ rotkit / builtin | per entry (above N = 256) |"
echo "| ---: | ---: | ---: | ---: | ---: | ---: |"
echo "| 256 | $g0 | – | $b0 | – | – |"
for n in "${sizes[@]}"; do
  (( n == 256 )) && continue  # the baseline row above
  gen "$n" rotkit >"$tmp/r$n.cpp"
  gen "$n" builtin >"$tmp/b$n.cpp"
  g=$(measure g++ "$tmp/r$n.cpp")
  c=$(measure clang++-19 "$tmp/r$n.cpp")
  b=$(measure g++ "$tmp/b$n.cpp")
  ratio="–" per="–"
  if [[ $g == *" s" && $b == *" s" ]]; then
    ratio=$(printf '%.2f' "$(echo "scale=4; ${g% s} / ${b% s}" | bc)")  # bc alone prints ".68"
    if [[ $g0 == *" s" && $b0 == *" s" ]] && (( n > 256 )); then
      # below about N = 4096 the builtin's difference is within the 0.01 s resolution: "–"
      per=$(echo "d = ${b% s} - ${b0% s}; if (d >= 0.05) { scale = 4; (${g% s} - ${g0% s}) / d }" | bc)
      if [[ -n $per ]]; then per=$(printf '%.2f' "$per"); else per="–"; fi
    fi
  fi
  echo "| $n | $g | $c | $b | $ratio | $per |"
done
