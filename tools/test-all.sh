#!/usr/bin/env bash
# Configures, builds and tests every preset, stopping at the first failure.
# The last line printed is "<N> passed, <M> failed", counting workflows.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh

presets=(gcc clang gcc-cxx20 clang-cxx20 sanitize gcc-cxx23 clang-cxx23 demo)
passed=0
failed=0
summary=()
for preset in "${presets[@]}"; do
  echo "=== workflow ${preset}"
  start=${SECONDS}
  if cmake --workflow --preset "${preset}"; then
    passed=$((passed + 1))
    summary+=("passed  ${preset} ($((SECONDS - start)) s)")
  else
    failed=$((failed + 1))
    summary+=("FAILED  ${preset} ($((SECONDS - start)) s)")
    break
  fi
done

echo "=== summary"
printf '%s\n' "${summary[@]}"
echo "${passed} passed, ${failed} failed"
(( failed == 0 ))
