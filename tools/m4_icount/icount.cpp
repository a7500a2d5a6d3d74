// tools/m4_icount/icount.cpp — instructions per call of the float-only path of
// detail/sinf_cr.hpp (what math::sin, cos and sincos of a float run on the Cortex-M4F) and of
// newlib's sinf and cosf, counted under QEMU with -icount shift=0 (one instruction per virtual
// nanosecond) by SysTick on the 25 MHz system clock (one tick per 40 instructions). The counter is validated first on
// 40,000 NOPs (expected 1,000 ticks plus the loop's own instructions). Per function and input range: 1024 inputs, the
// time of the loop of calls minus that of the same loop calling an empty out-of-line function, divided by 1024.
//   tools/m4_icount/run.sh
#include <rotkit/detail/sinf_cr.hpp>
#include <rotkit/math/sincos.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace {
volatile std::uint32_t* const syst_csr = reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t* const syst_rvr = reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t* const syst_cvr = reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);

std::uint32_t now() { return *syst_cvr; }
std::uint32_t ticks(std::uint32_t t0, std::uint32_t t1) { return (t0 - t1) & 0xffffffu; }

constexpr int n = 1024;
float xs_pi[n], xs_1e4[n];
volatile float sink;

__attribute__((noinline)) float empty(float x) { return x; }
__attribute__((noinline)) float cr_sin(float x) { return rotkit::detail::sinf_cr<0, true>(x); }
__attribute__((noinline)) float cr_cos(float x) { return rotkit::detail::sinf_cr<1, true>(x); }
__attribute__((noinline)) float cr_sincos(float x) {
  const auto r = rotkit::detail::sincosf_cr<true>(x);
  return r.sin + r.cos;
}
__attribute__((noinline)) float math_sin(float x) { return rotkit::math::sin(x); }
__attribute__((noinline)) float newlib_sin(float x) { return ::sinf(x); }
__attribute__((noinline)) float newlib_cos(float x) { return ::cosf(x); }

__attribute__((noinline)) std::uint32_t loop(float (*f)(float), const float* xs) {
  const std::uint32_t t0 = now();
  float acc = 0;
  for (int i = 0; i < n; ++i) acc += f(xs[i]);
  const std::uint32_t t1 = now();
  sink = acc;
  return ticks(t0, t1);
}

void say(const char* s) {
  int len = 0;
  while (s[len] != 0) ++len;
  (void)write(1, s, static_cast<unsigned>(len));
}
}  // namespace

extern "C" int rotkit_fw_main() {
  *syst_rvr = 0xffffffu;
  *syst_cvr = 0u;
  *syst_csr = 5u;  // enable, processor clock, no interrupt
  char buf[160];
  // Validation: 40 x 1000 NOPs.
  {
    const std::uint32_t t0 = now();
    for (int k = 0; k < 40; ++k) __asm__ volatile(".rept 1000\n\tnop\n\t.endr" ::: "memory");
    const std::uint32_t t1 = now();
    std::snprintf(buf, sizeof buf,
                  "validation: 40000 NOPs (+ about 120 loop instructions) = %lu ticks = %lu instructions\n",
                  static_cast<unsigned long>(ticks(t0, t1)), static_cast<unsigned long>(ticks(t0, t1) * 40u));
    say(buf);
  }
  std::uint32_t s = 12345u;
  for (int i = 0; i < n; ++i) {
    s = s * 1664525u + 1013904223u;
    const float u = static_cast<float>(s >> 8) * 0x1p-24f;  // [0, 1)
    xs_pi[i] = (2.0f * u - 1.0f) * 3.14159265f;
    xs_1e4[i] = (2.0f * u - 1.0f) * 1e4f;
  }
  const struct {
    const char* name;
    float (*f)(float);
  } fs[] = {{"sinf_cr<0, soft>", cr_sin},   {"sinf_cr<1, soft>", cr_cos}, {"sincosf_cr<soft> (+ sum)", cr_sincos},
            {"math::sin<float>", math_sin}, {"newlib sinf", newlib_sin},  {"newlib cosf", newlib_cos}};
  const float* sets[2] = {xs_pi, xs_1e4};
  const char* set_names[2] = {"[-pi, pi]", "[-1e4, 1e4]"};
  for (int r = 0; r < 2; ++r) {
    const std::uint32_t base = loop(empty, sets[r]);
    for (const auto& f : fs) {
      const std::uint32_t t = loop(f.f, sets[r]);
      std::snprintf(buf, sizeof buf, "%-26s %-12s %lu instructions per call\n", f.name, set_names[r],
                    static_cast<unsigned long>((t - base) * 40u / n));
      say(buf);
    }
  }
  return 0;
}
