#!/usr/bin/env bash
# Measures the ULP error of double math::sin (and glibc's std::sin) on the seven double sin rows
# of the default run (7 * 10^6 inputs, seed 20240601), writes the bin counts as a CSV and renders
# docs/img/sin_double_ulp_histogram.png with gnuplot:
#   tools/accuracy/histogram.sh [CSV]          # CSV defaults to build/accuracy/sin_hist.csv
# Needs libmpfr-dev, libgmp-dev and gnuplot (Debian: gnuplot-nox; a documentation tool only,
# not a build dependency of rotkit). Extra arguments after CSV go to the accuracy tool.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
csv="${1:-${root}/build/accuracy/sin_hist.csv}"
shift || true
command -v gnuplot > /dev/null || { echo "histogram.sh: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }
mkdir -p "$(dirname "${csv}")"
"${root}/tools/accuracy/run.sh" --only trig --histogram "${csv}" "$@" > /dev/null
total=$(awk -F, 'NR > 1 { s += $3 } END { print s }' "${csv}")
gnuplot -e "in='${csv}'; out='${root}/docs/img/sin_double_ulp_histogram.png'; n='${total}'" \
  "${root}/tools/accuracy/sin_histogram.gp"
echo "wrote ${root}/docs/img/sin_double_ulp_histogram.png from ${csv} (${total} inputs)"
