#!/usr/bin/env bash
# tools/flag_matrix.sh — builds tests/flag_matrix/matrix.cpp once per compiler option set and runs
# it: every rotkit function family, run time against constant evaluation, bit for bit (REQ-FW-9).
#
#   tools/flag_matrix.sh all            the whole matrix: {g++, clang++-19} x {-O0 -O1 -O2 -O3 -Os}
#                                       x {-std=c++17, gnu++17, c++20} x {-ffp-contract=off, on,
#                                       fast} x {-march=x86-64, x86-64-v3, native} (270 builds),
#                                       then the Cortex-M4F (arm-none-eabi-g++, -mfpu=fpv4-sp-d16
#                                       -mfloat-abi=hard) x {-O0 -O1 -O2 -O3 -Os} x the three -std
#                                       x the three -ffp-contract (45 builds, run under QEMU);
#                                       each build with a quarter of the CI builds' cases (about
#                                       22,700 results: ROTKIT_FLAG_MATRIX_CASE_SHIFT=2)
#   tools/flag_matrix.sh ci [gcc|clang|m4f]
#                                       the subset CI runs: per compiler five option sets that
#                                       together use every option value, and the negative control;
#                                       with an argument, only that compiler's share
#   tools/flag_matrix.sh one CXX FLAG...
#                                       one build with the given compiler and flags
#   tools/flag_matrix.sh names ci [gcc|clang|m4f]
#                                       the names of the CI option sets (one per line)
#   tools/flag_matrix.sh run NAME       the CI option set NAME alone (a CTest test each)
#   -j N (before the mode)              parallel builds (default 2)
#   ROTKIT_FLAG_MATRIX_RESUME=1         skip an option set whose earlier output in the work
#                                       directory (ROTKIT_FLAG_MATRIX_DIR, default build/flag_matrix)
#                                       already shows 0 mismatches: a long run can be continued
#
# Each build prints one line, "<compiler> <flags>: flag-matrix: <N> results compared (...), <M>
# mismatches", and the script ends with a summary; the exit status is 0 only if every build
# compiled and showed 0 mismatches (and the negative control showed mismatches). The flags are the
# project's warnings plus the option set and nothing else: no rotkit flag, because rotkit needs none.
# The compilers' constant-evaluation budgets are raised for this file only (its tables are large);
# that changes what compiles, never a result.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs=2
if [[ "${1:-}" == "-j" ]]; then
  jobs="$2"
  shift 2
fi
mode="${1:-}"
shift || true

warnings=(-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Wold-style-cast -Werror)
work="${ROTKIT_FLAG_MATRIX_DIR:-${root}/build/flag_matrix}"
mkdir -p "$work"
src="$root/tests/flag_matrix/matrix.cpp"
m4f_cpu=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
qemu_timeout=300

have_boost=0
if [[ -f /usr/include/boost/units/quantity.hpp ]]; then have_boost=1; fi

# build_and_run NAME CXX FLAG... : prints the result line; returns non-zero on any failure.
build_and_run() {
  local name="$1" cxx="$2"
  shift 2
  if [[ "${ROTKIT_FLAG_MATRIX_RESUME:-0}" == 1 && -f "$work/$name.out" &&
        ( ! -f "$work/$name.flags" || "$(cat "$work/$name.flags" 2>/dev/null)" == "$cxx $*" ) ]] &&
     grep -q -E '^flag-matrix: [0-9]+ results compared .*, 0 mismatches' "$work/$name.out"; then
    echo "$cxx $*: $(grep -E '^flag-matrix: [0-9]+ results' "$work/$name.out" | tail -n 1) (earlier run)"
    return 0
  fi
  echo "$cxx $*" > "$work/$name.flags"
  local exe="$work/$name" log="$work/$name.log" limits=() extra=(-DROTKIT_FLAG_MATRIX_CASE_SHIFT="${ROTKIT_FLAG_MATRIX_SHIFT:-0}")
  case "$cxx" in
    clang*) limits=(-fconstexpr-steps=100000000) ;;
    *) limits=(-fconstexpr-ops-limit=1073741824 -fconstexpr-loop-limit=1048576) ;;
  esac
  if [[ "$cxx" == arm-none-eabi-* ]]; then
    extra+=("${m4f_cpu[@]}" -fno-exceptions -fno-rtti -DROTKIT_FLAG_MATRIX_NO_MAIN --specs=rdimon.specs -nostartfiles
           "-T$root/firmware/mps2-an386.ld" "$root/firmware/startup.cpp" "$root/tests/flag_matrix/m4f_main.cpp")
  elif (( have_boost )); then
    extra+=(-DROTKIT_FLAG_MATRIX_BOOST)
  fi
  if ! "$cxx" "$@" "${warnings[@]}" "${limits[@]}" -I"$root/include" -I"$root/tests/flag_matrix" "${extra[@]}" "$src" -o "$exe" > "$log" 2>&1; then
    echo "$cxx $*: BUILD FAILED (see $log)"
    return 1
  fi
  local out status=0
  if [[ "$cxx" == arm-none-eabi-* ]]; then
    # As firmware/run_qemu.cmake runs the Cortex-M4F suite: semihosting carries write() and the
    # exit status.
    out="$(timeout "$qemu_timeout" qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel "$exe" < /dev/null 2>&1)" || status=$?
  else
    out="$("$exe" 2>&1)" || status=$?
  fi
  echo "$out" > "$work/$name.out"
  local line
  line="$(grep -E '^flag-matrix: [0-9]+ results' <<< "$out" | tail -n 1 || true)"
  if grep -q 'negative control' <<< "$out"; then line="$line; $(grep 'negative control' <<< "$out" | sed 's/^flag-matrix: //')"; fi
  echo "$cxx $*: ${line:-no result line} (exit $status)"
  return "$status"
}

configs=()  # each: "name|cxx|flags..."
add() { configs+=("$1"); }

host_matrix() {
  local cxx n=0
  for cxx in g++ clang++-19; do
    for o in -O0 -O1 -O2 -O3 -Os; do
      for s in c++17 gnu++17 c++20; do
        for c in off on fast; do
          for m in x86-64 x86-64-v3 native; do
            add "m$((n++))|$cxx|$o -std=$s -ffp-contract=$c -march=$m"
          done
        done
      done
    done
  done
}
m4f_matrix() {
  local n=0
  for o in -O0 -O1 -O2 -O3 -Os; do
    for s in c++17 gnu++17 c++20; do
      for c in off on fast; do
        add "f$((n++))|arm-none-eabi-g++|$o -std=$s -ffp-contract=$c"
      done
    done
  done
}
# Five option sets per host compiler: every -O level once, every -std, -ffp-contract and -march
# value at least once, among them the sets the issue names (clang -O2 with its default
# contraction; gcc -O2 -march=x86-64-v3; clang -O3 -march=x86-64-v3 -ffp-contract=fast; gcc -Os
# -std=gnu++17), the negative control, which must mismatch, and a build whose run-time half is
# given FMA by a target attribute in a translation unit without it, with ROTKIT_ALWAYS_FENCE.
ci_gcc() {
  add "gcc-O2-v3|g++|-O2 -std=c++17 -march=x86-64-v3"
  add "gcc-Os-gnu|g++|-Os -std=gnu++17 -march=x86-64-v3 -ffp-contract=fast"
  add "gcc-O0|g++|-O0 -std=c++20 -ffp-contract=on -march=native"
  add "gcc-O1|g++|-O1 -std=c++17 -ffp-contract=off -march=x86-64"
  add "gcc-O3|g++|-O3 -std=gnu++17 -ffp-contract=fast -march=native"
  add "gcc-control|g++|-O2 -std=c++17 -march=x86-64-v3 -ffp-contract=fast -DROTKIT_FLAG_MATRIX_CONTROL"
  add "gcc-attribute|g++|-O2 -std=c++17 -march=x86-64 -DROTKIT_FLAG_MATRIX_FMA_ATTRIBUTE -DROTKIT_ALWAYS_FENCE"
}
ci_clang() {
  add "clang-O2|clang++-19|-O2 -std=c++17 -march=x86-64-v3"
  add "clang-O3-fast|clang++-19|-O3 -std=c++17 -march=x86-64-v3 -ffp-contract=fast"
  add "clang-O0|clang++-19|-O0 -std=gnu++17 -ffp-contract=fast -march=native"
  add "clang-O1|clang++-19|-O1 -std=c++20 -ffp-contract=off -march=x86-64"
  add "clang-Os|clang++-19|-Os -std=c++20 -ffp-contract=on -march=native"
  add "clang-control|clang++-19|-O2 -std=c++17 -march=x86-64-v3 -DROTKIT_FLAG_MATRIX_CONTROL"
  add "clang-attribute|clang++-19|-O2 -std=c++17 -march=x86-64 -DROTKIT_FLAG_MATRIX_FMA_ATTRIBUTE -DROTKIT_ALWAYS_FENCE"
}
ci_m4f() {
  add "m4f-O2-fast|arm-none-eabi-g++|-O2 -std=gnu++17 -ffp-contract=fast"
  add "m4f-Os-on|arm-none-eabi-g++|-Os -std=c++17 -ffp-contract=on"
  add "m4f-control|arm-none-eabi-g++|-O2 -std=c++17 -ffp-contract=fast -DROTKIT_FLAG_MATRIX_CONTROL"
}

case "$mode" in
  all) host_matrix; m4f_matrix; export ROTKIT_FLAG_MATRIX_SHIFT=2 ;;
  ci)
    case "${1:-}" in
      gcc) ci_gcc ;;
      clang) ci_clang ;;
      m4f) ci_m4f ;;
      "") ci_gcc; ci_clang; ci_m4f ;;
      *) echo "flag_matrix: ci takes gcc, clang or m4f" >&2; exit 2 ;;
    esac
    ;;
  names)
    [[ "${1:-}" == ci ]] || { echo "flag_matrix: names takes ci" >&2; exit 2; }
    case "${2:-}" in gcc) ci_gcc ;; clang) ci_clang ;; m4f) ci_m4f ;; *) ci_gcc; ci_clang; ci_m4f ;; esac
    for c in "${configs[@]}"; do echo "${c%%|*}"; done
    exit 0
    ;;
  run)
    ci_gcc; ci_clang; ci_m4f
    for c in "${configs[@]}"; do
      if [[ "${c%%|*}" == "$1" ]]; then
        IFS='|' read -r name cxx flags <<< "$c"
        # shellcheck disable=SC2086
        build_and_run "$name" "$cxx" $flags
        exit $?
      fi
    done
    echo "flag_matrix: no CI option set named $1" >&2
    exit 2
    ;;
  one)
    cxx="$1"
    shift
    build_and_run one "$cxx" "$@"
    exit $?
    ;;
  *) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac

export -f build_and_run
export root work src have_boost qemu_timeout ROTKIT_FLAG_MATRIX_SHIFT="${ROTKIT_FLAG_MATRIX_SHIFT:-0}" ROTKIT_FLAG_MATRIX_RESUME="${ROTKIT_FLAG_MATRIX_RESUME:-0}"
export warnings_str="${warnings[*]}" m4f_str="${m4f_cpu[*]}"
results="$work/results.txt"
: > "$results"
run_one() {
  local spec="$1" name cxx flags
  IFS='|' read -r name cxx flags <<< "$spec"
  warnings=($warnings_str)
  m4f_cpu=($m4f_str)
  # shellcheck disable=SC2086
  if build_and_run "$name" "$cxx" $flags; then echo "ok"; else echo "FAILED"; fi
}
export -f run_one
printf '%s\n' "${configs[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {} | tee "$results"
total=$(grep -c -E '^(ok|FAILED)$' "$results" || true)
failed=$(grep -c -E '^FAILED$' "$results" || true)
compared=$(grep -o -E 'flag-matrix: [0-9]+ results' "$results" | awk '{s += $2} END {print s + 0}')
echo "flag_matrix: $total option sets, $failed failed; $compared results compared in all"
(( failed == 0 && total == ${#configs[@]} ))
