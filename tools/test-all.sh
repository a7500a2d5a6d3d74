#!/usr/bin/env bash
# Configures, builds and tests every preset, stopping at the first failure.
# The last line printed is CTest's summary line, totalled over every preset's test run:
#   "100% tests passed, 0 tests failed out of N"
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh

presets=(gcc clang gcc-cxx20 clang-cxx20 sanitize gcc-cxx23 clang-cxx23 cortex-m4 demo)
logdir=build/test-all
mkdir -p "${logdir}"
passed=0
failed=0
tests_total=0
tests_failed=0
summary=()
for preset in "${presets[@]}"; do
  echo "=== workflow ${preset}"
  start=${SECONDS}
  log="${logdir}/${preset}.log"
  status=0
  cmake --workflow --preset "${preset}" 2>&1 | tee "${log}" || status=$?
  # CTest's own summary line of this preset: "<p>% tests passed, <f> tests failed out of <n>".
  line="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "${log}" | tail -n 1 || true)"
  if [[ -n "${line}" ]]; then
    n="$(sed -E 's/.* out of ([0-9]+).*/\1/' <<< "${line}")"
    f="$(sed -E 's/.*passed, ([0-9]+) tests? failed.*/\1/' <<< "${line}")"
    tests_total=$((tests_total + n))
    tests_failed=$((tests_failed + f))
  fi
  if (( status == 0 )); then
    passed=$((passed + 1))
    summary+=("passed  ${preset} ($((SECONDS - start)) s) ${line}")
  else
    failed=$((failed + 1))
    summary+=("FAILED  ${preset} ($((SECONDS - start)) s) ${line}")
    # A failure outside CTest (configure or build) still has to show in the total.
    if [[ -z "${line}" ]]; then
      tests_total=$((tests_total + 1))
      tests_failed=$((tests_failed + 1))
    fi
    break
  fi
done

echo "=== summary"
printf '%s\n' "${summary[@]}"
echo "${passed} workflows passed, ${failed} failed"
if (( tests_total > 0 )); then
  percent=$(( (tests_total - tests_failed) * 100 / tests_total ))
else
  percent=0
fi
echo ""
echo "${percent}% tests passed, ${tests_failed} tests failed out of ${tests_total}"
(( failed == 0 ))
