// tools/gen_sinf_cr/gen.cpp — prints the integer constants of include/rotkit/detail/sinf_cr.hpp
// (MPFR at 256 bits): the nodes sin and cos of (pi/2) j/32, j = 1 .. 31, as round(v 2^64); pi/2 as
// round(pi/2 2^63); the Taylor coefficients 1/n! in the fixed-point formats the kernel uses.
//   tools/gen_sinf_cr/run.sh
#include <mpfr.h>

#include <cstdint>
#include <cstdio>

namespace {
// round(v * 2^q) as an unsigned 64-bit integer (v >= 0, v 2^q < 2^64).
std::uint64_t fixed(mpfr_t v, int q) {
  mpfr_t t;
  mpfr_init2(t, 256);
  mpfr_mul_2si(t, v, q, MPFR_RNDN);
  mpfr_rint(t, t, MPFR_RNDN);
  // 64 bits as two halves (mpfr_get_ui may be 32-bit).
  mpfr_t h;
  mpfr_init2(h, 256);
  mpfr_div_2ui(h, t, 32, MPFR_RNDN);
  mpfr_rint_floor(h, h, MPFR_RNDN);
  const std::uint64_t hi = mpfr_get_ui(h, MPFR_RNDN);
  mpfr_mul_2ui(h, h, 32, MPFR_RNDN);
  mpfr_sub(h, t, h, MPFR_RNDN);
  const std::uint64_t lo = mpfr_get_ui(h, MPFR_RNDN);
  mpfr_clear(h);
  mpfr_clear(t);
  return (hi << 32) | lo;
}
}  // namespace

int main() {
  mpfr_t pi2, a, s, c;
  mpfr_inits2(256, pi2, a, s, c, static_cast<mpfr_ptr>(nullptr));
  mpfr_const_pi(pi2, MPFR_RNDN);
  mpfr_div_2ui(pi2, pi2, 1, MPFR_RNDN);
  std::printf("// pi/2 * 2^63\ninline constexpr std::uint64_t sinf_cr_pi_2_q63 = 0x%016llxu;\n",
              static_cast<unsigned long long>(fixed(pi2, 63)));
  std::printf("// {sin, cos} of (pi/2) j/32 times 2^64, j = 0 .. 31 (j = 0 unused)\n");
  for (int j = 0; j < 32; ++j) {
    mpfr_mul_ui(a, pi2, static_cast<unsigned long>(j), MPFR_RNDN);
    mpfr_div_ui(a, a, 32, MPFR_RNDN);
    mpfr_sin_cos(s, c, a, MPFR_RNDN);
    const std::uint64_t sv = j == 0 ? 0 : fixed(s, 64), cv = j == 0 ? 0 : fixed(c, 64);
    std::printf("    {0x%016llxu, 0x%016llxu},  // %d\n", static_cast<unsigned long long>(sv),
                static_cast<unsigned long long>(cv), j);
  }
  // 1/n! in the formats of the kernel: {n, q}.
  const int coef[][2] = {{3, 66}, {5, 56}, {7, 46}, {9, 36}, {4, 68}, {6, 58}, {8, 48}};
  for (const auto& nq : coef) {
    mpfr_set_ui(a, 1, MPFR_RNDN);
    for (int k = 2; k <= nq[0]; ++k) mpfr_div_ui(a, a, static_cast<unsigned long>(k), MPFR_RNDN);
    std::printf("// 1/%d! * 2^%d\n0x%016llxu\n", nq[0], nq[1], static_cast<unsigned long long>(fixed(a, nq[1])));
  }
  // Cody-Waite pieces of pi/2 for the double path: P1, P2 truncated to 33 bits each (P1 on the
  // grid 2^-32, P2 on 2^-65), P3 = RN(pi/2 - P1 - P2) in double.
  mpfr_mul_2ui(a, pi2, 32, MPFR_RNDN);
  mpfr_rint_floor(a, a, MPFR_RNDN);
  mpfr_div_2ui(a, a, 32, MPFR_RNDN);
  mpfr_sub(s, pi2, a, MPFR_RNDN);
  std::printf("// Cody-Waite pi/2 = P1 + P2 + P3\nP1 %a\n", mpfr_get_d(a, MPFR_RNDN));
  mpfr_mul_2ui(c, s, 65, MPFR_RNDN);
  mpfr_rint_floor(c, c, MPFR_RNDN);
  mpfr_div_2ui(c, c, 65, MPFR_RNDN);
  std::printf("P2 %a\n", mpfr_get_d(c, MPFR_RNDN));
  mpfr_sub(s, s, c, MPFR_RNDN);
  std::printf("P3 %a\nRN(pi/2) %a\n", mpfr_get_d(s, MPFR_RNDN), mpfr_get_d(pi2, MPFR_RNDN));
  mpfr_ui_div(a, 1, pi2, MPFR_RNDN);
  std::printf("RN(2/pi) %a\n", mpfr_get_d(a, MPFR_RNDN));
  // The double path: RN(sin(k pi/32)), k = 0 .. 63; pi/32 = Q1 + Q2 + Q3 with Q1, Q2 of 29 bits
  // (Q1 on the grid 2^-32, Q2 on 2^-61), Q3 = RN(the rest); RN(32/pi).
  std::printf("// RN(sin(k pi/32)), k = 0 .. 63\n");
  for (int k = 0; k < 64; ++k) {
    mpfr_mul_ui(a, pi2, static_cast<unsigned long>(k), MPFR_RNDN);
    mpfr_div_ui(a, a, 16, MPFR_RNDN);
    mpfr_sin(s, a, MPFR_RNDN);
    if (k % 32 == 0) mpfr_set_ui(s, 0, MPFR_RNDN);  // sin 0 = sin pi = 0 exactly
    std::printf("%a,%s", mpfr_get_d(s, MPFR_RNDN), k % 4 == 3 ? "\n" : " ");
  }
  mpfr_t q;
  mpfr_init2(q, 256);
  mpfr_div_ui(q, pi2, 16, MPFR_RNDN);  // pi/32
  mpfr_mul_2ui(a, q, 32, MPFR_RNDN);
  mpfr_rint_floor(a, a, MPFR_RNDN);
  mpfr_div_2ui(a, a, 32, MPFR_RNDN);
  mpfr_sub(s, q, a, MPFR_RNDN);
  std::printf("Q1 %a\n", mpfr_get_d(a, MPFR_RNDN));
  mpfr_mul_2ui(c, s, 61, MPFR_RNDN);
  mpfr_rint_floor(c, c, MPFR_RNDN);
  mpfr_div_2ui(c, c, 61, MPFR_RNDN);
  std::printf("Q2 %a\n", mpfr_get_d(c, MPFR_RNDN));
  mpfr_sub(s, s, c, MPFR_RNDN);
  std::printf("Q3 %a\n", mpfr_get_d(s, MPFR_RNDN));
  mpfr_ui_div(a, 1, q, MPFR_RNDN);
  std::printf("RN(32/pi) %a\n", mpfr_get_d(a, MPFR_RNDN));
  // 32/pi = K1 + K2 + K3: K1, K2 of 29 bits (K1 on the grid 2^-25, K2 on 2^-54), K3 = RN(rest).
  mpfr_mul_2ui(c, a, 25, MPFR_RNDN);
  mpfr_rint_floor(c, c, MPFR_RNDN);
  mpfr_div_2ui(c, c, 25, MPFR_RNDN);
  std::printf("K1 %a\n", mpfr_get_d(c, MPFR_RNDN));
  mpfr_sub(a, a, c, MPFR_RNDN);
  std::printf("RN(32/pi - K1) %a\n", mpfr_get_d(a, MPFR_RNDN));
  mpfr_mul_2ui(c, a, 54, MPFR_RNDN);
  mpfr_rint_floor(c, c, MPFR_RNDN);
  mpfr_div_2ui(c, c, 54, MPFR_RNDN);
  std::printf("K2 %a\n", mpfr_get_d(c, MPFR_RNDN));
  mpfr_sub(a, a, c, MPFR_RNDN);
  std::printf("K3 %a\nRN(pi/32) %a\n", mpfr_get_d(a, MPFR_RNDN), mpfr_get_d(q, MPFR_RNDN));
  // Taylor coefficients of sin((pi/32) f) and cos((pi/32) f) - 1 in f: RN((pi/32)^k / k!) with sign.
  for (int kk = 1; kk <= 6; ++kk) {
    mpfr_pow_ui(a, q, static_cast<unsigned long>(kk), MPFR_RNDN);
    for (int j = 2; j <= kk; ++j) mpfr_div_ui(a, a, static_cast<unsigned long>(j), MPFR_RNDN);
    if (kk % 4 == 2 || kk % 4 == 3) mpfr_neg(a, a, MPFR_RNDN);
    std::printf("%s%d %a\n", kk % 2 != 0 ? "A" : "B", kk, mpfr_get_d(a, MPFR_RNDN));
  }
  // The float-only fast path: sin(j pi/128), j = 0 .. 64, as hi = RN_float(v), lo = RN_float(v - hi);
  // pi/128 = A1 + A2 + A3 with A1 = RN_float(pi/128), A2 = RN_float(pi/128 - A1), A3 = RN_float(the
  // rest); RN_float(128/pi); pi/2 = PH + PL (float).
  std::printf("// {hi, lo} of sin(j pi/128), j = 0 .. 64\n");
  mpfr_t fh, fl, pq;
  mpfr_inits2(256, fh, fl, pq, static_cast<mpfr_ptr>(nullptr));
  mpfr_div_ui(pq, pi2, 64, MPFR_RNDN);  // pi/128
  for (int j = 0; j <= 64; ++j) {
    mpfr_mul_ui(a, pq, static_cast<unsigned long>(j), MPFR_RNDN);
    mpfr_sin(s, a, MPFR_RNDN);
    if (j == 0) mpfr_set_ui(s, 0, MPFR_RNDN);
    if (j == 64) mpfr_set_ui(s, 1, MPFR_RNDN);
    const float h = mpfr_get_flt(s, MPFR_RNDN);
    mpfr_sub_d(fl, s, static_cast<double>(h), MPFR_RNDN);
    const float l = mpfr_get_flt(fl, MPFR_RNDN);
    std::printf("{%a, %a},%s", static_cast<double>(h), static_cast<double>(l), j % 2 == 1 ? "\n" : " ");
  }
  std::printf("\n");
  {
    const float a1 = mpfr_get_flt(pq, MPFR_RNDN);
    mpfr_sub_d(fh, pq, static_cast<double>(a1), MPFR_RNDN);
    const float a2 = mpfr_get_flt(fh, MPFR_RNDN);
    mpfr_sub_d(fh, fh, static_cast<double>(a2), MPFR_RNDN);
    const float a3 = mpfr_get_flt(fh, MPFR_RNDN);
    mpfr_sub_d(fh, fh, static_cast<double>(a3), MPFR_RNDN);
    std::printf("A1 %a A2 %a A3 %a (rest %a)\n", static_cast<double>(a1), static_cast<double>(a2),
                static_cast<double>(a3), mpfr_get_d(fh, MPFR_RNDN));
    mpfr_ui_div(fh, 1, pq, MPFR_RNDN);
    std::printf("RN_float(128/pi) %a\n", static_cast<double>(mpfr_get_flt(fh, MPFR_RNDN)));
    const float ph = mpfr_get_flt(pi2, MPFR_RNDN);
    mpfr_sub_d(fh, pi2, static_cast<double>(ph), MPFR_RNDN);
    std::printf("pi/2: PH %a PL %a\n", static_cast<double>(ph), static_cast<double>(mpfr_get_flt(fh, MPFR_RNDN)));
  }
  mpfr_clears(fh, fl, pq, static_cast<mpfr_ptr>(nullptr));
  mpfr_clear(q);
  mpfr_clears(pi2, a, s, c, static_cast<mpfr_ptr>(nullptr));
  return 0;
}
