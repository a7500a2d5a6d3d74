#!/usr/bin/env bash
# tools/fuzz.sh — build and run rotkit's libFuzzer targets (fuzz/, docs/static-analysis.md "Fuzzing").
#
#   tools/fuzz.sh smoke           every target for FUZZ_SMOKE_RUNS executions (default 50000; at most
#                                 FUZZ_SMOKE_SECONDS, default 20) with a fixed seed, so the same tree
#                                 gives the same run: fails on any crash, sanitizer report or
#                                 property violation
#   tools/fuzz.sh long [SECONDS]  every target for SECONDS (default 600) each, random seed
#   tools/fuzz.sh build           build only
#
# The seed corpus (fuzz/corpus/<target>/) is copied to a work directory first, so runs never modify
# the repository; new inputs and crash reproducers stay in the work directory
# (FUZZ_WORK_DIR, default build/fuzz-work; crash-* files there are reproducers: run
# `<build>/fuzz/rotkit_fuzz_<target> <crash file>`). Prints the executions of every target
# (libFuzzer's stat::number_of_executed_units) and one summary line per target.
#
# Environment: FUZZ_SMOKE_RUNS, FUZZ_SMOKE_SECONDS, FUZZ_BUILD_DIR (default build/fuzz; configured with the `fuzz` preset, clang++-19),
# FUZZ_WORK_DIR, FUZZ_SMOKE_SECONDS, FUZZ_TARGETS (default: every target built), FUZZ_JOBS (build
# jobs, default 2), FUZZ_SEED (smoke seed, default 20241213).
# covers: REQ-ASR-5 (the smoke run is in .ci/run)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-smoke}"
build="${FUZZ_BUILD_DIR:-$root/build/fuzz}"
work="${FUZZ_WORK_DIR:-$root/build/fuzz-work}"
jobs="${FUZZ_JOBS:-2}"

case "$mode" in
  smoke) seconds="${FUZZ_SMOKE_SECONDS:-20}"; runs="${FUZZ_SMOKE_RUNS:-50000}"; seed="${FUZZ_SEED:-20241213}" ;;
  long) seconds="${2:-600}"; runs=-1; seed=0 ;;  # -seed=0: libFuzzer picks one (printed in the log)
  build) ;;
  *) echo "usage: tools/fuzz.sh smoke | long [SECONDS] | build" >&2; exit 2 ;;
esac

if ! command -v clang++-19 >/dev/null 2>&1; then
  echo "tools/fuzz.sh: clang++-19 not found (Debian: apt-get install clang-19 libclang-rt-19-dev)" >&2
  exit 1
fi

# Configure with the preset (its binaryDir overridden) and build the fuzz targets only.
(cd "$root" && cmake --preset fuzz -B "$build" >/dev/null)
nice -n 10 cmake --build "$build" -j "$jobs"
[[ "$mode" == build ]] && exit 0

targets="${FUZZ_TARGETS:-}"
if [[ -z "$targets" ]]; then
  for exe in "$build"/fuzz/rotkit_fuzz_*; do
    [[ -x "$exe" ]] && targets+="${targets:+ }$(basename "$exe" | sed 's/^rotkit_fuzz_//')"
  done
fi
[[ -n "$targets" ]] || { echo "tools/fuzz.sh: no fuzz targets built in $build/fuzz" >&2; exit 1; }

mkdir -p "$work"
failed=0
total=0
for t in $targets; do
  exe="$build/fuzz/rotkit_fuzz_$t"
  corpus="$work/corpus-$t"
  rm -rf "$corpus"
  mkdir -p "$corpus"
  if [[ -d "$root/fuzz/corpus/$t" ]]; then cp "$root/fuzz/corpus/$t/." "$corpus/" -r; fi
  dict=()
  [[ -f "$root/fuzz/$t.dict" ]] && dict=(-dict="$root/fuzz/$t.dict")
  log="$work/$t.log"
  # -timeout: one input taking 5 s is a hang (every target's inputs take microseconds).
  # -rss_limit_mb: ASan's shadow memory and MPFR's caches stay far below it.
  set +e
  "$exe" "${dict[@]}" -runs="$runs" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -seed="$seed" \
    -print_final_stats=1 -artifact_prefix="$work/$t-" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  execs="${execs:-0}"
  total=$((total + execs))
  if [[ $rc -ne 0 ]]; then
    failed=1
    echo "fuzz $t: FAILED (exit $rc) after $execs executions; log $log"
    grep -E -m1 -A12 'VIOLATION|ERROR: (AddressSanitizer|libFuzzer)|runtime error' "$log" || true
    ls "$work/$t-"* 2>/dev/null | sed 's/^/  reproducer: /' || true
  else
    secs="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)"
    echo "fuzz $t: ok, $execs executions in ${secs:-?} s (seed $seed; corpus $(ls "$corpus" | wc -l) inputs)"
  fi
done
echo "fuzz $mode: $( [[ $failed -eq 0 ]] && echo ok || echo FAILED ), $total executions in total"
exit $failed
