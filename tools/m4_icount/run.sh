#!/usr/bin/env bash
# Cross-compiles tools/m4_icount/icount.cpp with firmware/startup.cpp and firmware/mps2-an386.ld
# (arm-none-eabi-g++, Cortex-M4F, -mfloat-abi=hard; OPT, default -O2; newlib's libm for the
# reference rows) and runs it under
#   qemu-system-arm -M mps2-an386 -icount shift=0 -semihosting
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out="${root}/build/m4_icount"
mkdir -p "${out}"
opt="${OPT:--O2}"
cpu=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
warn=(-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Wold-style-cast -Werror)
arm-none-eabi-g++ -std=c++17 "${opt}" "${cpu[@]}" "${warn[@]}" -fno-exceptions -fno-rtti -I"${root}/include" \
  "${root}/tools/m4_icount/icount.cpp" "${root}/firmware/startup.cpp" \
  --specs=rdimon.specs -nostartfiles -T"${root}/firmware/mps2-an386.ld" -o "${out}/icount.elf" -lm
timeout 120 qemu-system-arm -M mps2-an386 -icount shift=0 -nographic -semihosting -kernel "${out}/icount.elf" </dev/null
