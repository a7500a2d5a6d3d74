#!/usr/bin/env bash
# The largest table each rotkit::lut generator produces within the compilers' DEFAULT constexpr
# limits, and the compile time of a 4096-entry Q15 sincos table (a measurement, not a test; the
# figures are in docs/embedded.md, "Constexpr cost and the largest tables").
#
#   tools/rotkit-gen/constexpr_limits.sh [MAX_N]      default MAX_N 16384
#
# Each table is one `inline constexpr` namespace-scope variable in a TU of its own, compiled with
# -std=c++17 -O2 -fsyntax-only and no limit flags. N runs over powers of two from 4096 up to MAX_N
# (down to 1024 if 4096 fails) and stops at the first failure; the failure's limit is printed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
inc="$here/../../include"
max=${1:-16384}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
compilers=(${ROTKIT_LIMITS_COMPILERS:-g++ clang++-19})  # e.g. ROTKIT_LIMITS_COMPILERS=clang++-19
flags=(-std=c++17 -O2 -fsyntax-only -I"$inc")

# sin_table and cos_table of a full turn evaluate the same N/4 + 1 quarter-wave values as
# sincos_table and fill one array instead of two: sincos is the costliest of the three, so its
# limit holds for all three (sin float is measured too, as a check of that).
tables=(
  "sin_table<float, N>()" "sincos_table<float, N>()" "sincos_table<double, N>()"
  "sincos_table<rotkit::q15, N>()" "sincos_table<rotkit::q31, N>()"
  "rotation_table<rotkit::rotation2<double>, N>()"
  "rotation_table<rotkit::axis_rotation<rotkit::axis::z, float>, N>()"
  "rotation_table<rotkit::fixed_rotation2<rotkit::q15>, N>()"
)

try() {  # $1 compiler, $2 table expression with N, $3 N; prints "ok SECONDS" or "fail REASON"
  local src="$tmp/t.cpp" expr=${2//N/$3}
  printf '#include <rotkit/lut.hpp>\ninline constexpr auto t = rotkit::lut::%s;\nint main() { return static_cast<int>(sizeof t) > 0 ? 0 : 1; }\n' "$expr" > "$src"
  local start end
  start=$(date +%s.%N)
  if "$1" "${flags[@]}" "$src" > "$tmp/log" 2>&1; then
    end=$(date +%s.%N)
    echo "ok $(printf '%.1f' "$(echo "$end - $start" | bc)")"
  else
    # The diagnostic naming the limit, shortened.
    echo "fail $(grep -oE 'constexpr-(steps|ops-limit|loop-limit)[^ ]*|constexpr evaluation hit maximum step limit|exceeded [^;]*limit[^;]*|maximum step limit|-fconstexpr-[a-z-]+' "$tmp/log" | head -n 1)"
  fi
}

echo "load: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
echo
echo "| table |$(printf " %s |" "${compilers[@]}")"
echo "| --- |$(printf " --- |%.0s" "${compilers[@]}")"
for t in "${tables[@]}"; do
  row="| \`$t\` |"
  for cxx in "${compilers[@]}"; do
    best="" why="" n=4096
    [[ $cxx == g++ ]] && n=8192  # GCC's limits are far above Clang's: start higher, save time
    while (( n <= max )); do
      r=$(try "$cxx" "$t" "$n")
      if [[ $r == ok* ]]; then best="$n (${r#ok } s)"; n=$((n * 2)); else why=${r#fail }; break; fi
    done
    if [[ -z $best ]]; then  # the first size failed: go down
      n=$((n / 2))
      while (( n >= 1024 )); do
        r=$(try "$cxx" "$t" "$n")
        if [[ $r == ok* ]]; then best="$n (${r#ok } s)"; break; fi
        n=$((n / 2))
      done
    fi
    [[ -n $why ]] && best="$best; $((n)) exceeds ${why:-a limit}"
    (( n > max )) && best="$best; larger not tried"
    row="$row ${best:-< 1024} |"
  done
  echo "$row"
done

echo
echo "sincos_table<q15, 4096> against an empty TU (including <rotkit/lut.hpp>), best of 3:"
printf '#include <rotkit/lut.hpp>\nint main() { return 0; }\n' > "$tmp/empty.cpp"
printf '#include <rotkit/lut.hpp>\ninline constexpr auto t = rotkit::lut::sincos_table<rotkit::q15, 4096>();\nstatic_assert(t[1024].sin == rotkit::q15::max());\nint main() { return t[0].cos.raw() == 32767 ? 0 : 1; }\n' > "$tmp/q15.cpp"
for cxx in "${compilers[@]}"; do
  for f in empty q15; do
    best=999
    for _ in 1 2 3; do
      start=$(date +%s.%N)
      "$cxx" -std=c++17 -O2 -c -I"$inc" "$tmp/$f.cpp" -o "$tmp/$f.o" || exit 1
      end=$(date +%s.%N)
      best=$(echo "t = $end - $start; if (t < $best) t else $best" | bc)
      best=$(printf '%.2f' "$best")
    done
    echo "$cxx -O2 -c $f.cpp: $best s"
  done
done
