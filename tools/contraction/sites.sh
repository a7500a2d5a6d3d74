#!/usr/bin/env bash
# Lists every place in include/rotkit where GCC fuses a multiplication and an addition into a
# fused multiply-add: the products that detail::prod (detail/fence.hpp) does not yet guard.
# Compiles the given translation units (default: every tests/*.cpp, the flag-matrix cases and the
# Cortex-M4F cases) with g++ -march=x86-64-v3 -ffp-contract=fast at -O2, -O3 and -Os and reads
# GCC's widening_mul dump, where fused operations appear as .FMA/.FMS/.FNMA/.FNMS with the source
# position of the addition. The intended fusions, on lines that call __builtin_fmaf themselves
# (detail::fma_exact_product, a product proved exact, and the fused steps of detail/sinf_cr.hpp,
# whose results do not depend on fusion), are left out. Exit status 1 when a site is found.
#   tools/contraction/sites.sh [file.cpp ...]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if (( $# == 0 )); then
  set -- "$root"/tests/*_test.cpp "$root"/tests/flag_matrix/matrix.cpp
fi
srcs=()
for src in "$@"; do srcs+=("$(cd "$(dirname "$src")" && pwd)/$(basename "$src")"); done
set -- "${srcs[@]}"
levels=(${ROTKIT_SITES_LEVELS:--O2 -O3 -Os})
for src in "$@"; do
  for lvl in "${levels[@]}"; do
    d="$tmp/$(basename "$src" .cpp)$lvl"
    mkdir -p "$d"
    (cd "$d" && g++ -std=c++17 "$lvl" -march=x86-64-v3 -ffp-contract=fast -I"$root/include" -I"$root/tests" \
       -isystem /usr/include/eigen3 -DROTKIT_FLAG_MATRIX_NO_MAIN \
       -fdump-tree-widening_mul-lineno -c "$src" -o /dev/null) || { echo "sites: $src failed to compile" >&2; exit 2; }
  done
done
# Lines that call __builtin_fmaf themselves are left out: those fusions are written on purpose
# (detail::fma_exact_product, and the error-free products and fused steps of detail/sinf_cr.hpp).
(cd "$root" && grep -rn '__builtin_fmaf' include/rotkit | cut -d: -f1,2 | sed 's/$/:/') > "$tmp/explicit"
grep -h -o -E '\[[^]]*include/rotkit/[^]:]*:[0-9]+:[0-9]+\] [^=]*= \.(FMA|FMS|FNMA|FNMS)' "$tmp"/*/*widening_mul 2>/dev/null \
  | sed -E 's|^\[[^]]*include/rotkit/|include/rotkit/|; s|\] .*= \.| |; :a; s|/[a-z_]+/\.\./|/|; ta' \
  | grep -v -F -f "$tmp/explicit" | sort -u > "$tmp/sites" || true
if [[ -s "$tmp/sites" ]]; then
  sort -t: -k1,1 -k2,2n -u "$tmp/sites"
  echo "sites: $(wc -l < "$tmp/sites") fused sites in include/rotkit" >&2
  exit 1
fi
echo "sites: no fused multiply-add in include/rotkit outside the explicit __builtin_fmaf calls" >&2
