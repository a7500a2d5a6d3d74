// Prints the numeric constants that rotkit's math kernels use, computed with MPFR at 2048 bits and
// rounded once to the target format. Run: tools/gen_constants/run.sh
// The output is pasted into include/rotkit/detail/constants.hpp (and the sin/cos node table into
// include/rotkit/detail/sincos_table.hpp); tests/constants_test.cpp and tests/sincos_table_test.cpp
// re-derive every value with MPFR at test time, so a wrong paste fails the test run.
#include <mpfr.h>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace {
constexpr mpfr_prec_t work = 2048;

void print_split(const char* name, mpfr_t v) {
  // hi = RN(v), lo = RN(v - hi): an unevaluated sum good to ~2^-106 relative (double), ~2^-48 (float).
  mpfr_t t;
  mpfr_init2(t, work);
  double hi = mpfr_get_d(v, MPFR_RNDN);
  mpfr_sub_d(t, v, hi, MPFR_RNDN);
  double lo = mpfr_get_d(t, MPFR_RNDN);
  float fhi = mpfr_get_flt(v, MPFR_RNDN);
  mpfr_sub_d(t, v, static_cast<double>(fhi), MPFR_RNDN);
  float flo = mpfr_get_flt(t, MPFR_RNDN);
  std::printf("%-14s double {%a, %a}  float {%af, %af}\n", name, hi, lo, static_cast<double>(fhi),
              static_cast<double>(flo));
  mpfr_clear(t);
}

// v as hi + lo: hi = v rounded to nearest with 26 significant bits (so that hi times a number of
// at most 27 bits is exact in double), lo = RN(v - hi) in double.
void print_short_split(mpfr_t v) {
  mpfr_t hi, t;
  mpfr_init2(hi, 26);
  mpfr_init2(t, work);
  mpfr_set(hi, v, MPFR_RNDN);
  mpfr_sub(t, v, hi, MPFR_RNDN);
  std::printf("%a, %a", mpfr_get_d(hi, MPFR_RNDN), mpfr_get_d(t, MPFR_RNDN));
  mpfr_clears(hi, t, static_cast<mpfr_ptr>(nullptr));
}

// The node table of the double sin/cos kernel (include/rotkit/detail/sincos_table.hpp): for
// x_k = k/128, k = 0 .. 101 (every |r| <= pi/4 + 2^-10 rounds to k <= 101), {sin hi, sin lo, cos hi, cos lo, RN(sin),
// RN(cos)} with the short split above. Printed as C++ initialisers, one node per line.
void print_sincos_nodes() {
  constexpr int nodes = 102;
  mpfr_t x, s, c;
  mpfr_inits2(work, x, s, c, static_cast<mpfr_ptr>(nullptr));
  std::printf("sin/cos nodes k/128, k = 0 .. %d ({sin hi, sin lo, cos hi, cos lo, sin, cos}):\n", nodes - 1);
  for (int k = 0; k < nodes; ++k) {
    mpfr_set_si(x, k, MPFR_RNDN);
    mpfr_div_2ui(x, x, 7, MPFR_RNDN);  // exact
    mpfr_sin_cos(s, c, x, MPFR_RNDN);
    std::printf("    {");
    print_short_split(s);
    std::printf(", ");
    print_short_split(c);
    std::printf(", %a, %a},  // %d\n", mpfr_get_d(s, MPFR_RNDN), mpfr_get_d(c, MPFR_RNDN), k);
  }
  mpfr_clears(x, s, c, static_cast<mpfr_ptr>(nullptr));
}
}  // namespace

int main() {
  mpfr_t pi, v, t;
  mpfr_inits2(work, pi, v, t, static_cast<mpfr_ptr>(nullptr));
  mpfr_const_pi(pi, MPFR_RNDN);

  mpfr_div_ui(v, pi, 2, MPFR_RNDN);
  print_split("pi/2", v);
  print_split("pi", pi);
  mpfr_div_ui(v, pi, 4, MPFR_RNDN);
  print_split("pi/4", v);
  mpfr_div_ui(v, pi, 180, MPFR_RNDN);
  print_split("pi/180", v);
  mpfr_div_ui(v, pi, 200, MPFR_RNDN);
  print_split("pi/200", v);
  mpfr_mul_ui(v, pi, 2, MPFR_RNDN);
  print_split("2pi", v);
  mpfr_ui_div(v, 180, pi, MPFR_RNDN);
  print_split("180/pi", v);
  mpfr_ui_div(v, 200, pi, MPFR_RNDN);
  print_split("200/pi", v);
  mpfr_ui_div(v, 1, pi, MPFR_RNDN);
  mpfr_div_ui(v, v, 2, MPFR_RNDN);
  print_split("1/(2pi)", v);
  mpfr_sqrt_ui(v, 2, MPFR_RNDN);
  mpfr_div_ui(v, v, 2, MPFR_RNDN);
  print_split("sqrt2/2", v);
  mpfr_sqrt_ui(v, 3, MPFR_RNDN);
  mpfr_div_ui(v, v, 2, MPFR_RNDN);
  print_split("sqrt3/2", v);
  mpfr_set_d(v, 0.5, MPFR_RNDN);
  mpfr_atan(v, v, MPFR_RNDN);
  print_split("atan(1/2)", v);
  mpfr_set_d(v, 1.0, MPFR_RNDN);
  mpfr_atan(v, v, MPFR_RNDN);
  print_split("atan(1)", v);
  mpfr_set_d(v, 1.5, MPFR_RNDN);
  mpfr_atan(v, v, MPFR_RNDN);
  print_split("atan(3/2)", v);

  // Cody-Waite pieces of pi/2: the leading pieces hold `bits` significant bits each (truncated),
  // so k*piece is exact for |k| < 2^(digits - bits); the last one is RN of what is left.
  // Pass 2 is the double reduction of |x| < 2^6 (k < 2^6): 47-bit pieces, three in all.
  for (int pass = 0; pass < 3; pass += 2) {  // (pass 1, float 12-bit pieces, is no longer used)
    const bool dbl = pass != 1;
    const int bits = pass == 0 ? 33 : (pass == 1 ? 12 : 47);
    const int pieces = pass == 0 ? 4 : (pass == 1 ? 5 : 3);
    mpfr_t rest, part;
    mpfr_init2(rest, work);
    mpfr_init2(part, bits);
    mpfr_div_ui(rest, pi, 2, MPFR_RNDN);
    std::printf("cody-waite pi/2 (%s, %d-bit pieces):", dbl ? "double" : "float", bits);
    for (int i = 0; i < pieces; ++i) {
      const bool last = i == pieces - 1;
      mpfr_set_prec(part, last ? (dbl ? 53 : 24) : bits);
      mpfr_set(part, rest, last ? MPFR_RNDN : MPFR_RNDZ);
      if (dbl) std::printf(" %a", mpfr_get_d(part, MPFR_RNDN));
      else std::printf(" %af", static_cast<double>(mpfr_get_flt(part, MPFR_RNDN)));
      mpfr_sub(rest, rest, part, MPFR_RNDN);
    }
    std::printf("\n");
    mpfr_clears(rest, part, static_cast<mpfr_ptr>(nullptr));
  }

  // The float reduction below 2^6 (detail/reduce.hpp): p0 + p1 = pi/2 rounded to a multiple of
  // 2^-24, p0 its leading 18 bits, p2 the leading 18 bits of the rest, p3 = RN of what remains;
  // and payne_hanek_float's pi/2 = P1 (12 bits) + RN(pi/2 - P1).
  {
    mpfr_t half, grid, rest, part, d;
    mpfr_inits2(work, half, grid, rest, d, static_cast<mpfr_ptr>(nullptr));
    mpfr_init2(part, 18);
    mpfr_div_ui(half, pi, 2, MPFR_RNDN);
    mpfr_mul_2ui(grid, half, 24, MPFR_RNDN);
    mpfr_rint(grid, grid, MPFR_RNDN);
    mpfr_div_2ui(grid, grid, 24, MPFR_RNDN);
    mpfr_set(part, grid, MPFR_RNDZ);
    std::printf("cody-waite pi/2 (float, |x| < 2^6, on the 2^-24 grid): %af",
                static_cast<double>(mpfr_get_flt(part, MPFR_RNDN)));
    mpfr_sub(d, grid, part, MPFR_RNDN);
    std::printf(" %af", static_cast<double>(mpfr_get_flt(d, MPFR_RNDN)));
    mpfr_sub(rest, half, grid, MPFR_RNDN);
    mpfr_set(part, rest, MPFR_RNDZ);
    std::printf(" %af", static_cast<double>(mpfr_get_flt(part, MPFR_RNDN)));
    mpfr_sub(rest, rest, part, MPFR_RNDN);
    std::printf(" %af\n", static_cast<double>(mpfr_get_flt(rest, MPFR_RNDN)));
    mpfr_set_prec(part, 12);
    mpfr_set(part, half, MPFR_RNDN);
    mpfr_sub(d, half, part, MPFR_RNDN);
    std::printf("payne-hanek pi/2 (float): %af %af\n", static_cast<double>(mpfr_get_flt(part, MPFR_RNDN)),
                static_cast<double>(mpfr_get_flt(d, MPFR_RNDN)));
    mpfr_clears(half, grid, rest, part, d, static_cast<mpfr_ptr>(nullptr));
  }

  // 2/pi as 32-bit limbs: limb j holds bits 32j+1 .. 32j+32 after the binary point.
  constexpr int limbs = 40;
  mpfr_ui_div(v, 2, pi, MPFR_RNDN);
  std::printf("two_over_pi limbs (%d):\n", limbs);
  for (int j = 0; j < limbs; ++j) {
    mpfr_mul_2ui(v, v, 32, MPFR_RNDN);
    mpfr_floor(t, v);
    const unsigned long limb = mpfr_get_ui(t, MPFR_RNDN);
    mpfr_sub(v, v, t, MPFR_RNDN);
    std::printf("0x%08lXu,%s", limb, (j % 6 == 5) ? "\n" : " ");
  }
  std::printf("\n");
  print_sincos_nodes();
  mpfr_clears(pi, v, t, static_cast<mpfr_ptr>(nullptr));
  return 0;
}
