#!/usr/bin/env bash
# rotkit's demo: builds rotkit-gen (the demo preset: g++, cmake and ninja only) and runs it.
#   tools/demo.sh                 a 256-entry Q15 {sin, cos} table as a C99 header, on stdout
#   tools/demo.sh -t float -n 1024 -f sin -o sin_f32.h      any rotkit-gen options (--help)
# The derivation demo (examples/demo.cpp) is built too: build/demo/examples/rotkit_demo 30
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

# Build in the repository, but run rotkit-gen from the caller's directory, so that a relative
# -o FILE lands where the caller expects.
(
  cd "${root}"
  tools/install-deps.sh --demo
  # The workflow builds everything in the preset and runs the derivation demo once as a test;
  # its log is kept out of the way (stdout is the generated header) and shown only on failure.
  mkdir -p build
  if ! cmake --workflow --preset demo > build/demo-workflow.log 2>&1; then
    cat build/demo-workflow.log >&2
    echo "demo: build failed (log: build/demo-workflow.log)" >&2
    exit 1
  fi
) >&2

exec "${root}/build/demo/tools/rotkit-gen/rotkit-gen" "$@"
