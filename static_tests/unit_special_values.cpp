// Compile-time suite: every row of the special-value table of sin, cos, sincos and tan
// (docs/accuracy.md, "Special values") in degrees, turns, gradians and radians, float and double,
// compared bit for bit (the sign of every zero, the payload and quiet bit of every NaN). The flag
// column of the table is run time only: tests/unit_special_values_test.cpp checks it with the
// same rows, and checks every rounded value written here as a literal against MPFR.
// covers: REQ-BAD-13, REQ-ACC-3
#include <rotkit/trig.hpp>

#include <cstdint>
#include <limits>

#include "test_tools.h"

namespace {
using namespace rotkit;
using rotkit_test::same_bits;
using Ld = std::numeric_limits<double>;
using Lf = std::numeric_limits<float>;

constexpr double inf = Ld::infinity(), dmin = Ld::denorm_min(), nmin = Ld::min(), big = Ld::max();
constexpr float inff = Lf::infinity(), dminf = Lf::denorm_min(), nminf = Lf::min(), bigf = Lf::max();
// RN of the exact values at 45 and 30 degrees (MPFR; tests/constants_test.cpp re-derives them).
constexpr double r2 = 0x1.6a09e667f3bcdp-1, r3 = 0x1.bb67ae8584caap-1, t30 = 0x1.279a74590331cp-1,
                 t60 = 0x1.bb67ae8584caap+0;
constexpr float r2f = 0x1.6a09e6p-1f, r3f = 0x1.bb67aep-1f, t30f = 0x1.279a74p-1f, t60f = 0x1.bb67aep+0f;

constexpr double bits_d(std::uint64_t b) { return __builtin_bit_cast(double, b); }
constexpr float bits_f(std::uint32_t b) { return __builtin_bit_cast(float, b); }

// sin, cos, both members of sincos and tan of the angle a (unit U) have the expected bits.
template <class T, class U>
constexpr bool row(T a, T s, T c, T t) {
  const angle<T, U> x{a};
  const sincos_result<T> sc = sincos(x);
  return same_bits(sin(x), s) && same_bits(cos(x), c) && same_bits(sc.sin, s) && same_bits(sc.cos, c) &&
         same_bits(tan(x), t);
}

// The row of the angle k quarter turns in all three periodic units (k * quarter is exact for
// every k used here), for T = double and float.
template <class T>
constexpr bool quarter_row_of(T k, T s, T c, T t) {
  return row<T, degree>(k * T(90), s, c, t) && row<T, turn>(k * T(0.25), s, c, t) &&
         row<T, gradian>(k * T(100), s, c, t);
}
constexpr bool quarter_row(double k, double s, double c, double t) {
  return quarter_row_of<double>(k, s, c, t) && quarter_row_of<float>(static_cast<float>(k), static_cast<float>(s),
                                                                     static_cast<float>(c), static_cast<float>(t));
}
// The same row for NaN results: every unit and type, with the NaN bits each type gives.
template <class U>
constexpr bool nan_row(std::uint64_t in, std::uint64_t out, std::uint32_t inf_, std::uint32_t outf) {
  return row<double, U>(bits_d(in), bits_d(out), bits_d(out), bits_d(out)) &&
         row<float, U>(bits_f(inf_), bits_f(outf), bits_f(outf), bits_f(outf));
}
constexpr bool nan_rows(std::uint64_t in, std::uint64_t out, std::uint32_t inf_, std::uint32_t outf) {
  return nan_row<degree>(in, out, inf_, outf) && nan_row<turn>(in, out, inf_, outf) &&
         nan_row<gradian>(in, out, inf_, outf);
}

// ---------------------------------------------------------------------------------------------
// Periodic units: zero and whole quarter turns (IEEE 754-2019 9.2.1, sinPi/cosPi/tanPi of 2a/period)
// ---------------------------------------------------------------------------------------------
static_assert(quarter_row(0.0, 0.0, 1.0, 0.0), "+0: sin +0, cos 1, tan +0");
static_assert(quarter_row(-0.0, -0.0, 1.0, -0.0), "-0: sin -0, cos 1, tan -0");
// a whole number k of quarter turns, k = 0 mod 4: sin has the sign of a, tan too
static_assert(quarter_row(4, 0.0, 1.0, 0.0) && quarter_row(8, 0.0, 1.0, 0.0) && quarter_row(1024, 0.0, 1.0, 0.0));
static_assert(quarter_row(-4, -0.0, 1.0, -0.0) && quarter_row(-8, -0.0, 1.0, -0.0) &&
              quarter_row(-1024, -0.0, 1.0, -0.0));
// k = 2 mod 4 (a half turn and its odd multiples): sin has the sign of a, cos -1, tan the opposite sign
static_assert(quarter_row(2, 0.0, -1.0, -0.0) && quarter_row(6, 0.0, -1.0, -0.0) && quarter_row(1026, 0.0, -1.0, -0.0));
static_assert(quarter_row(-2, -0.0, -1.0, 0.0) && quarter_row(-6, -0.0, -1.0, 0.0) &&
              quarter_row(-1026, -0.0, -1.0, 0.0));
// k = 1 mod 4: sin 1, cos +0, tan +Inf (the pole: tanPi(n + 1/2) = +Inf for even n)
static_assert(quarter_row(1, 1.0, 0.0, inf) && quarter_row(5, 1.0, 0.0, inf) && quarter_row(-3, 1.0, 0.0, inf) &&
              quarter_row(-7, 1.0, 0.0, inf) && quarter_row(1025, 1.0, 0.0, inf));
// k = 3 mod 4: sin -1, cos +0 (never -0), tan -Inf
static_assert(quarter_row(3, -1.0, 0.0, -inf) && quarter_row(7, -1.0, 0.0, -inf) && quarter_row(-1, -1.0, 0.0, -inf) &&
              quarter_row(-5, -1.0, 0.0, -inf) && quarter_row(-1021, -1.0, 0.0, -inf));

// The largest multiples of a quarter turn with each residue k mod 4 (python's fractions, exact),
// and the largest finite values, which are multiples of a full turn where marked.
static_assert(row<double, degree>(0x1.fffffffffff59p+53, 1.0, 0.0, inf) &&      // k = 200159983438685
              row<double, degree>(0x1.fffffffffffb3p+54, 0.0, -1.0, -0.0) &&    // k = 400319966877374
              row<double, degree>(0x1.fffffffffffb3p+53, -1.0, 0.0, -inf) &&    // k = 200159983438687
              row<double, degree>(-0x1.fffffffffffb3p+54, -0.0, -1.0, 0.0) &&   // k = -400319966877374
              row<double, degree>(0x1.fffffffffffe0p+1023, 0.0, 1.0, 0.0) &&    // the largest multiple
              row<double, degree>(-0x1.fffffffffffe0p+1023, -0.0, 1.0, -0.0));  // of 90 deg: k = 0 mod 4
static_assert(row<float, degree>(0x1.ffff4ap+24f, 1.0f, 0.0f, inff) &&
              row<float, degree>(0x1.fffffep+25f, 0.0f, -1.0f, -0.0f) &&
              row<float, degree>(0x1.fffffep+24f, -1.0f, 0.0f, -inff) && row<float, degree>(bigf, 0.0f, 1.0f, 0.0f) &&
              row<float, degree>(-bigf, -0.0f, 1.0f, -0.0f));  // FLT_MAX = 2^104 (2^24 - 1) is a multiple of 360
static_assert(row<double, turn>(0x1.ffffffffffffdp+50, 1.0, 0.0, inf) &&
              row<double, turn>(0x1.fffffffffffffp+51, 0.0, -1.0, -0.0) &&
              row<double, turn>(0x1.fffffffffffffp+50, -1.0, 0.0, -inf) && row<double, turn>(big, 0.0, 1.0, 0.0) &&
              row<double, turn>(-big, -0.0, 1.0, -0.0));  // every double from 2^52 on is a whole number of turns
static_assert(row<float, turn>(0x1.fffffap+21f, 1.0f, 0.0f, inff) &&
              row<float, turn>(0x1.fffffep+22f, 0.0f, -1.0f, -0.0f) &&
              row<float, turn>(0x1.fffffep+21f, -1.0f, 0.0f, -inff) && row<float, turn>(bigf, 0.0f, 1.0f, 0.0f) &&
              row<float, turn>(-bigf, -0.0f, 1.0f, -0.0f));
static_assert(row<double, gradian>(0x1.fffffffffffbdp+54, 1.0, 0.0, inf) &&
              row<double, gradian>(0x1.fffffffffffefp+55, 0.0, -1.0, -0.0) &&
              row<double, gradian>(0x1.fffffffffffefp+54, -1.0, 0.0, -inf) &&
              row<double, gradian>(0x1.fffffffffffefp+1023, 0.0, 1.0, 0.0) &&
              row<double, gradian>(-0x1.fffffffffffefp+1023, -0.0, 1.0, -0.0));
static_assert(row<float, gradian>(0x1.ffff4ap+25f, 1.0f, 0.0f, inff) &&
              row<float, gradian>(0x1.ffffaep+26f, 0.0f, -1.0f, -0.0f) &&
              row<float, gradian>(0x1.ffffaep+25f, -1.0f, 0.0f, -inff) &&
              row<float, gradian>(0x1.ffffep+127f, 0.0f, 1.0f, 0.0f) &&
              row<float, gradian>(-0x1.ffffep+127f, -0.0f, 1.0f, -0.0f));

// Every whole and half quarter turn for |k| <= 256, in a loop: the signs of the zeros and the
// exact values, from k alone.
template <class T, class U>
constexpr bool quarter_turn_sweep(T quarter, T r) {
  for (int n = -256; n <= 256; ++n) {
    const int m = ((n % 4) + 4) % 4;
    const T x = static_cast<T>(n) * quarter, z = n < 0 ? -T(0) : T(0), inf_t = std::numeric_limits<T>::infinity();
    const T s = m == 1 ? T(1) : m == 3 ? T(-1) : z;
    const T c = m == 0 ? T(1) : m == 2 ? T(-1) : T(0);
    const T t = m == 1 ? inf_t : m == 3 ? -inf_t : m == 0 ? z : -z;
    if (!row<T, U>(x, s, c, t)) return false;
    // (2n + 1) eighth turns: octant o; sin > 0 in octants 1, 3; cos > 0 in 1, 7; tan = +1 in 1, 5
    const int o = (((2 * n + 1) % 8) + 8) % 8;
    const T h = (static_cast<T>(n) + T(0.5)) * quarter;
    if (!row<T, U>(h, o < 4 ? r : -r, (o == 1 || o == 7) ? r : -r, (o == 1 || o == 5) ? T(1) : T(-1))) return false;
  }
  return true;
}
static_assert(quarter_turn_sweep<double, degree>(90.0, r2) && quarter_turn_sweep<float, degree>(90.0f, r2f));
static_assert(quarter_turn_sweep<double, turn>(0.25, r2) && quarter_turn_sweep<float, turn>(0.25f, r2f));
static_assert(quarter_turn_sweep<double, gradian>(100.0, r2) && quarter_turn_sweep<float, gradian>(100.0f, r2f));

// ---------------------------------------------------------------------------------------------
// Periodic units: the other exact values (returned as constants)
// ---------------------------------------------------------------------------------------------
static_assert(quarter_row(0.5, r2, r2, 1.0) && quarter_row(1.5, r2, -r2, -1.0) && quarter_row(2.5, -r2, -r2, 1.0) &&
              quarter_row(-0.5, -r2, r2, -1.0));
static_assert(row<double, degree>(30, 0.5, r3, t30) && row<double, degree>(60, r3, 0.5, t60) &&
              row<double, degree>(120, r3, -0.5, -t60) && row<double, degree>(150, 0.5, -r3, -t30) &&
              row<double, degree>(-30, -0.5, r3, -t30) && row<double, degree>(210, -0.5, -r3, t30) &&
              row<double, degree>(-240, r3, -0.5, -t60) && row<double, degree>(330, -0.5, r3, -t30));
static_assert(row<float, degree>(30, 0.5f, r3f, t30f) && row<float, degree>(60, r3f, 0.5f, t60f) &&
              row<float, degree>(-120, -r3f, -0.5f, t60f) && row<float, degree>(9999750.0f, 0.5f, r3f, t30f));

// ---------------------------------------------------------------------------------------------
// Periodic units: tiny angles (below 2^-916 double, 2^-78 float): sin = tan = RN(a * 2 pi / period)
// with the sign of a, +-0 where that rounds to zero; cos = 1. The literals are RN(a * radians per
// unit), checked against MPFR by tests/unit_special_values_test.cpp.
// ---------------------------------------------------------------------------------------------
static_assert(row<double, degree>(dmin, 0.0, 1.0, 0.0) && row<double, degree>(-dmin, -0.0, 1.0, -0.0) &&
              row<double, gradian>(dmin, 0.0, 1.0, 0.0) && row<double, gradian>(-dmin, -0.0, 1.0, -0.0) &&
              row<double, turn>(dmin, 6 * dmin, 1.0, 6 * dmin) && row<double, turn>(-dmin, -6 * dmin, 1.0, -6 * dmin));
static_assert(row<float, degree>(dminf, 0.0f, 1.0f, 0.0f) && row<float, degree>(-dminf, -0.0f, 1.0f, -0.0f) &&
              row<float, gradian>(-dminf, -0.0f, 1.0f, -0.0f) && row<float, turn>(dminf, 6 * dminf, 1.0f, 6 * dminf));
static_assert(row<double, degree>(nmin, 0x0.0477d1a894a75p-1022, 1.0, 0x0.0477d1a894a75p-1022) &&
              row<double, gradian>(-nmin, -0x0.04056fe485c9cp-1022, 1.0, -0x0.04056fe485c9cp-1022) &&
              row<double, turn>(nmin, 0x1.921fb54442d18p-1020, 1.0, 0x1.921fb54442d18p-1020));
static_assert(row<float, degree>(nminf, 0x1.1df48p-132f, 1.0f, 0x1.1df48p-132f) &&
              row<float, gradian>(-nminf, -0x1.015cp-132f, 1.0f, -0x1.015cp-132f) &&
              row<float, turn>(nminf, 0x1.921fb6p-124f, 1.0f, 0x1.921fb6p-124f));

// ---------------------------------------------------------------------------------------------
// Periodic units: +-Inf gives the default quiet NaN, a quiet NaN itself, a signalling NaN the same
// NaN with its quiet bit set (sign and payload kept)
// ---------------------------------------------------------------------------------------------
static_assert(nan_rows(0x7ff0000000000000u, 0x7ff8000000000000u, 0x7f800000u, 0x7fc00000u), "+Inf");
static_assert(nan_rows(0xfff0000000000000u, 0x7ff8000000000000u, 0xff800000u, 0x7fc00000u), "-Inf");
static_assert(nan_rows(0x7ff8000000000000u, 0x7ff8000000000000u, 0x7fc00000u, 0x7fc00000u), "qNaN");
static_assert(nan_rows(0xfff8000000000123u, 0xfff8000000000123u, 0xffc00123u, 0xffc00123u), "-qNaN, payload");
static_assert(nan_rows(0x7ff0000000000012u, 0x7ff8000000000012u, 0x7f800012u, 0x7fc00012u), "sNaN");
static_assert(nan_rows(0xfff0000000000001u, 0xfff8000000000001u, 0xff800001u, 0xffc00001u), "-sNaN");

// ---------------------------------------------------------------------------------------------
// Radians (math::sin/cos/sincos/tan; rotkit:: of radians<T> is the same call): not a unit
// function, the values of C Annex F (F.10.1.5-7)
// ---------------------------------------------------------------------------------------------
template <class T>
constexpr bool radian_row(T a, T s, T c, T t) {
  const sincos_result<T> sc = math::sincos(a);
  return row<T, radian>(a, s, c, t) && same_bits(math::sin(a), s) && same_bits(math::cos(a), c) &&
         same_bits(sc.sin, s) && same_bits(sc.cos, c) && same_bits(math::tan(a), t);
}
static_assert(radian_row(0.0, 0.0, 1.0, 0.0) && radian_row(-0.0, -0.0, 1.0, -0.0) &&
              radian_row(0.0f, 0.0f, 1.0f, 0.0f) && radian_row(-0.0f, -0.0f, 1.0f, -0.0f));
static_assert(radian_row(dmin, dmin, 1.0, dmin) && radian_row(-dmin, -dmin, 1.0, -dmin) &&
              radian_row(dminf, dminf, 1.0f, dminf) && radian_row(-nminf, -nminf, 1.0f, -nminf));
// RN(pi) and RN(pi/2) are not pi and pi/2: nonzero, finite results (tan of RN(pi/2) included)
static_assert(radian_row(0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53, -1.0, -0x1.1a62633145c07p-53) &&
              radian_row(0x1.921fb54442d18p+0, 1.0, 0x1.1a62633145c07p-54, 0x1.d02967c31cdb5p+53));
static_assert(radian_row(0x1.921fb6p+1f, -0x1.777a5cp-24f, -1.0f, 0x1.777a5cp-24f) &&
              radian_row(0x1.921fb6p+0f, 1.0f, -0x1.777a5cp-25f, -0x1.5d1494p+24f));
// +-Inf: the default quiet NaN; a quiet NaN: itself
static_assert(radian_row(inf, bits_d(0x7ff8000000000000u), bits_d(0x7ff8000000000000u), bits_d(0x7ff8000000000000u)) &&
              radian_row(-inff, bits_f(0x7fc00000u), bits_f(0x7fc00000u), bits_f(0x7fc00000u)) &&
              radian_row(bits_d(0xfff8000000000123u), bits_d(0xfff8000000000123u), bits_d(0xfff8000000000123u),
                         bits_d(0xfff8000000000123u)) &&
              radian_row(bits_f(0xffc00123u), bits_f(0xffc00123u), bits_f(0xffc00123u), bits_f(0xffc00123u)));
// A signalling NaN: double sin/cos/sincos/tan and float tan return it as it is (still signalling);
// float sin/cos/sincos set its quiet bit (the correctly rounded kernel, detail/sinf_cr.hpp).
static_assert(radian_row(bits_d(0x7ff0000000000012u), bits_d(0x7ff0000000000012u), bits_d(0x7ff0000000000012u),
                         bits_d(0x7ff0000000000012u)));
static_assert(radian_row(bits_f(0x7f800012u), bits_f(0x7fc00012u), bits_f(0x7fc00012u), bits_f(0x7f800012u)));

}  // namespace
