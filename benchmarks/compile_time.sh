#!/usr/bin/env bash
# Compile-time cost of constexpr sincos tables (a benchmark, not a test).
#
#   benchmarks/compile_time.sh [N ...]      default N: 1024 4096 16384 65536
#   benchmarks/compile_time.sh --max [STEP]  largest N within each compiler's default limits
#
# For each N and compiler it compiles (-std=c++17 -O2 -fsyntax-only, DEFAULT constexpr limits) a
# TU holding `constexpr std::array<sincos_result<double>, N>` of sin/cos at N evenly spaced angles
# over a full turn in radians, and prints the wall time, or the limit that stopped it. For GCC it
# also compiles the same table built with GCC's own constant-folded std::sin/std::cos (Clang
# cannot fold those), and the last column gives rotkit's GCC time over the builtin's.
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

measure() {  # compiler, file -> "seconds" or "limit: ..."
  local start end out
  start=$(date +%s.%N)
  if out=$("$1" -std=c++17 -O2 -fsyntax-only -I"$inc" "$2" 2>&1); then
    end=$(date +%s.%N)
    printf '%.2f s' "$(echo "$end - $start" | bc)"
  else
    if grep -q "constexpr-ops-limit\|constexpr evaluation operation count exceeds" <<<"$out"; then echo "exceeds -fconstexpr-ops-limit"
    elif grep -q "constexpr-steps\|maximum number of steps\|constexpr evaluation hit maximum step limit" <<<"$out"; then echo "exceeds -fconstexpr-steps"
    elif grep -q "constexpr-loop-limit" <<<"$out"; then echo "exceeds -fconstexpr-loop-limit"
    else echo "error: $(grep -m1 error <<<"$out" | cut -c1-80)"; fi
  fi
}

echo "| N | g++ $(g++ -dumpversion) rotkit | clang++-19 rotkit | g++ builtin std::sin/cos | g++ rotkit / builtin |"
echo "| ---: | ---: | ---: | ---: | ---: |"
for n in "${sizes[@]}"; do
  gen "$n" rotkit >"$tmp/r$n.cpp"
  gen "$n" builtin >"$tmp/b$n.cpp"
  g=$(measure g++ "$tmp/r$n.cpp")
  c=$(measure clang++-19 "$tmp/r$n.cpp")
  b=$(measure g++ "$tmp/b$n.cpp")
  ratio="–"
  if [[ $g == *" s" && $b == *" s" ]]; then ratio=$(echo "scale=2; ${g% s} / ${b% s}" | bc); fi
  echo "| $n | $g | $c | $b | $ratio |"
done
