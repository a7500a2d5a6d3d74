#!/usr/bin/env bash
# Installs the Debian 12 packages rotkit's build needs; only the missing ones.
#   tools/install-deps.sh          everything: all presets and tests
#   tools/install-deps.sh --demo   just enough for the demo preset
set -euo pipefail

packages=(g++ cmake ninja-build)
if [[ "${1:-}" != "--demo" ]]; then
  packages+=(
    clang-19 libclang-rt-19-dev  # clang presets; clang's sanitizer runtimes
    clang-format-19              # tools/format.sh (the one clang-format version of .clang-format)
    make pkgconf                 # package.pkg_config: a Makefile consumer using pkg-config
    catch2                       # Catch2 v2 (catch2/catch.hpp, CMake package Catch2)
    libmpfr-dev libgmp-dev       # reference results in the tests
    libboost-dev                 # Boost.Units bridge and its tests
    libeigen3-dev libglm-dev     # independent oracles in the tests, peers in the benchmarks
    libbenchmark-dev             # benchmarks/ (Google Benchmark)
    gcovr python3                # coverage gate (tools/analysis.sh coverage merges gcov's JSON)
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
                                 # Cortex-M4F target build (firmware/)
    qemu-system-arm              # runs the Cortex-M4F suite (mps2-an386)
  )
fi

missing=()
for p in "${packages[@]}"; do
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
    missing+=("$p")
  fi
done
if (( ${#missing[@]} == 0 )); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
# env, not export: sudo resets the environment.
as_root=(env DEBIAN_FRONTEND=noninteractive)
if (( EUID != 0 )); then
  if command -v sudo >/dev/null; then
    as_root=(sudo "${as_root[@]}")
  else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
