#!/usr/bin/env bash
# Builds and runs rotkit's demo: tools/demo.sh [ANGLE_DEG]
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh --demo

# The workflow builds the demo and runs it once as a test; its log is kept
# out of the way and shown only if something fails.
mkdir -p build
if ! cmake --workflow --preset demo > build/demo-workflow.log 2>&1; then
  cat build/demo-workflow.log >&2
  echo "demo: build failed (log: build/demo-workflow.log)" >&2
  exit 1
fi

exec build/demo/examples/rotkit_demo "$@"
