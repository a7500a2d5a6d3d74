#!/usr/bin/env bash
# Builds tools/exhaustive/constexpr_check.cpp (detail/sinf_cr.hpp: both paths, constant
# evaluation against run time) under {g++, clang++-19} x {-O0 -O1 -O2 -O3 -Os} x
# {-ffp-contract=off, fast} x {-march=x86-64, x86-64-v3}, and for the Cortex-M4F (-O0, -O2, -Os,
# -ffp-contract=fast, run under QEMU), with the project's warnings; prints one line per build and
# exits non-zero on any mismatch or failure.   tools/exhaustive/flag_check.sh [host|m4f|all]
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out="${root}/build/flag_check"
mkdir -p "${out}"
warn=(-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Wold-style-cast -Werror)
src="${root}/tools/exhaustive/constexpr_check.cpp"
mode="${1:-all}"
fail=0
if [[ "$mode" == host || "$mode" == all ]]; then
  for cxx in g++ clang++-19; do
    for o in -O0 -O1 -O2 -O3 -Os; do
      for c in off fast; do
        for m in x86-64 x86-64-v3; do
          exe="${out}/cc_${cxx}${o}_${c}_${m}"
          if "$cxx" -std=c++17 "$o" -ffp-contract=$c -march=$m "${warn[@]}" -I"${root}/include" "$src" -o "$exe" 2>"${exe}.err"; then
            r=$("$exe" 2>&1) || fail=1
          else
            r="build failed: $(head -n 3 "${exe}.err")"; fail=1
          fi
          echo "$cxx $o -ffp-contract=$c -march=$m: $r"
        done
      done
    done
  done
fi
if [[ "$mode" == m4f || "$mode" == all ]]; then
  cpu=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
  # The object of the three entry points (sinf_cr_auto, which is the float-only path there) may
  # reference no soft-double helper and no libm function.
  printf '%s\n' '#include <rotkit/detail/sinf_cr.hpp>' \
    'extern "C" float cr_sinf(float x) { return rotkit::detail::sinf_cr_auto<0>(x); }' \
    'extern "C" float cr_cosf(float x) { return rotkit::detail::sinf_cr_auto<1>(x); }' \
    'extern "C" void cr_sincosf(float x, float* s, float* c) { const auto r = rotkit::detail::sincosf_cr_auto(x); *s = r.sin; *c = r.cos; }' \
    > "${out}/m4f_entry.cpp"
  for o in -O0 -O2 -Os; do
    arm-none-eabi-g++ -std=c++17 "$o" "${cpu[@]}" "${warn[@]}" -fno-exceptions -fno-rtti -I"${root}/include" -c "${out}/m4f_entry.cpp" -o "${out}/m4f_entry${o}.o" || fail=1
    u=$(arm-none-eabi-nm -u "${out}/m4f_entry${o}.o" | tr -s ' \n' ' ')
    echo "arm-none-eabi-g++ $o: undefined symbols of the entry points: [${u}]"
    [[ -z "${u// /}" ]] || fail=1
  done
  for o in -O0 -O2 -Os; do
    exe="${out}/m4f${o}.elf"
    if arm-none-eabi-g++ -std=c++17 "$o" -ffp-contract=fast "${cpu[@]}" "${warn[@]}" -fno-exceptions -fno-rtti -fconstexpr-ops-limit=1000000000 \
         -DROTKIT_CONSTEXPR_CHECK_FIRMWARE -I"${root}/include" "$src" "${root}/firmware/startup.cpp" \
         --specs=rdimon.specs -nostartfiles -T"${root}/firmware/mps2-an386.ld" -o "$exe" 2>"${exe}.err"; then
      r=$(timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel "$exe" </dev/null 2>&1) || fail=1
    else
      r="build failed: $(head -n 3 "${exe}.err")"; fail=1
    fi
    echo "arm-none-eabi-g++ $o -ffp-contract=fast (Cortex-M4F, QEMU): $r"
  done
fi
exit $fail
