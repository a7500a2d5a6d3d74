// rotkit/math/tan.hpp — tan of a plain number in radians (math::tan), and the exact-reduction
// core of rotkit::tan for degrees, turns and gradians (detail::tan_periodic), float and double.
//
// Pure C++, constexpr, no libm: the same bits at compile time and at run time. Float is computed
// in float arithmetic only.
//
// Method. x = q*pi/2 + r with |r| <= pi/4 carried as a double-word (detail/reduce.hpp, the same
// reduction as sin/cos, exact to about twice the working precision for every finite x). Then
//   tan x = sin r / cos r          (q even)
//   tan x = -cos r / sin r         (q odd: the poles, where |tan x| is large)
// with sin r and cos r evaluated as double-words S, C (not rounded to T) and the quotient taken
// in double-word arithmetic: t = RN(S.hi / C.hi), the remainder S - t*C computed exactly with
// Dekker's product, and t + remainder / C.hi rounded once. Near a pole r is small but known to
// about 2^-2p relative (it is never below 2^-61 in double, Muller, "Elementary Functions",
// ch. 11), so -cos r / sin r is as accurate there as anywhere: no cancellation happens.
//
// Error analysis (u = 2^-p, p = 24 or 53; a relative error d costs at most d/u ULP):
//   * sin r = r + s1 r^3 + r^5 P(r^2): r^3 is formed exactly to ~u^2 (two Dekker products),
//     s1 r^3 as a double-word (double: fdlibm's S1, an exact double; float: -1/6 as a
//     double-word), so only r^5 P, at most 0.0025 |sin r|, carries rounding errors (about 4u
//     of it): <= 0.01u relative. Polynomial error: double fdlibm's < 2^-58 (0.03u), float
//     Taylor truncation < 2^-33 (< 0.002u).
//   * cos r = w + tail with w = RN(1 - r^2/2) and its rounding error recovered exactly (as in
//     math::cos); tail <= 0.016 cos r carries about 4u of rounding: <= 0.09u relative.
//   * the double-word quotient adds about 2u^2.
//   So the unrounded tan is within about 0.13u relative, and the result within 0.5 + 0.13 ULP
//   (measured: docs/accuracy.md). Tiny |r| (below 2^-27 double, 2^-13 float): tan r = r + r^3/3
//   and -cot r = -(1/r - r/3) with a double-word reciprocal.
//
// Special values (C Annex F.10.1.7): tan(+-0) = +-0, tan(+-Inf) = NaN, NaN in gives that NaN out
// (math::tan returns it as it is; tan of a periodic unit sets its quiet bit). No
// floating-point exception other than inexact is raised for finite x (the NaN of tan(Inf) is
// made from bits, as in math::sin). tan is odd: tan(-x) == -tan(x) bit for bit.
//
// Periodic units (degrees, turns, gradians): x is reduced exactly (x mod period, then to the
// nearest quarter turn k), the remainder is at most an eighth of a turn. Exact values: tan = +-1 at
// odd multiples of an eighth turn, RN(1/sqrt 3) and RN(sqrt 3) at 30 and 60 degrees (and every
// angle congruent to them), +-0 at multiples of a half turn and +-Inf at the poles, with the
// signs of C23's tanpi (F.10.1.14), i.e. tan(a) = tanpi(2a / period):
//   tan(n half turns)                = +0 for n even, -0 for n odd, when a >= +0;
//                                      -0 for n even, +0 for n odd, when a <= -0;
//   tan(quarter turn + n half turns) = +Inf for n even, -Inf for n odd;
// so tan(90 deg) = +Inf and tan(-90 deg) = tan(270 deg) = -Inf (the sign alternates from pole
// to pole; it is not a one-sided limit). These are the values MPFR's mpfr_tanu returns
// (tests/inverse_trig_test.cpp checks them against it). Why an infinity and not NaN: the input
// is a valid angle and the tangent is unbounded there, as a nonzero number divided by zero is;
// C23 and MPFR agree on these signs, so code ported from either keeps its behaviour. The
// infinities are made from bits: no divide-by-zero exception is raised (IEEE 754 and C23 would
// raise one; at an exact quarter turn rotkit raises nothing, not even inexact). One rule covers
// every exact quarter turn: tan(a) is bit for bit the IEEE quotient sin(a)/cos(a) of rotkit's own
// sin and cos (IEEE sinPi and cosPi: cos is +0 at every pole, sin +-1; a zero sine has the sign
// of a, cos is +-1 there), without the quotient's FE_DIVBYZERO (static_tests/unit_special_values.cpp).
//
//   static_assert(rotkit::math::tan(0.0) == 0.0);
//   static_assert(rotkit::tan(45_deg) == 1.0 && rotkit::tan(90_deg) == infinity);
#ifndef ROTKIT_MATH_TAN_HPP
#define ROTKIT_MATH_TAN_HPP

#include "../config.hpp"

#include <cstddef>
#include <cstdint>

#include "../detail/constants.hpp"
#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"
#include "../detail/reduce.hpp"
#include "sincos.hpp"

namespace rotkit {
namespace detail {

template <class T>
struct tan_constants;

// tan_constants<T>: the coefficients of sin_dword and cos_dword (sin[] from r^3, cos[] from
// r^4), sin's cubic coefficient as a double-word, and the exact values at 30 and 60 degrees.
template <>
struct tan_constants<double> {
  // Sun fdlibm 5.3, k_sin.c S1..S6 and k_cos.c C1..C6 (as hexadecimal literals; the decimal and
  // bit-pattern spellings in fdlibm's source agree with these): minimax on [-pi/4, pi/4].
  static constexpr double sin[6] = {-0x1.5555555555549p-3, 0x1.111111110f8a6p-7,   -0x1.a01a019c161d5p-13,
                                    0x1.71de357b1fe7dp-19, -0x1.ae5e68a2b9cebp-26, 0x1.5d93a5acfd57cp-33};
  static constexpr double cos[6] = {0x1.555555555554cp-5,   -0x1.6c16c16c15177p-10, 0x1.a01a019cb1590p-16,
                                    -0x1.27e4f809c52adp-22, 0x1.1ee9ebdb4b1c4p-29,  -0x1.8fae9be8838d4p-37};
  // sin's cubic coefficient as a double-word: fdlibm's S1 is a double, used exactly.
  static constexpr dword<double> s1{sin[0], 0.0};
  static constexpr double tiny_floor = 0x1p-80;              // below it r^3/3 is below u^2 |r|
  static constexpr double sqrt3 = 0x1.bb67ae8584caap+0;      // RN(sqrt 3), MPFR (checked by the tests)
  static constexpr double inv_sqrt3 = 0x1.279a74590331cp-1;  // RN(1/sqrt 3), MPFR (checked by the tests)
};

template <>
struct tan_constants<float> {
  // Taylor: sin r = r - r^3/3! + ..., cos r = 1 - r^2/2! + r^4/4! - ...; every n! here is exact in
  // float, so each coefficient is correctly rounded.
  static constexpr float sin[5] = {-1.0f / 6.0f, 1.0f / 120.0f, -1.0f / 5040.0f, 1.0f / 362880.0f, -1.0f / 39916800.0f};
  static constexpr float cos[5] = {1.0f / 24.0f, -1.0f / 720.0f, 1.0f / 40320.0f, -1.0f / 3628800.0f,
                                   1.0f / 479001600.0f};
  // -1/6 = hi + lo exactly to 2^-50 (hi = RN(-1/6), lo = RN(-1/6 - hi); checked by the tests):
  // float's Taylor coefficient -1/6 rounded to float would cost up to 0.08 ULP here.
  static constexpr dword<float> s1{-0x1.555556p-3f, 0x1.555556p-28f};
  static constexpr float tiny_floor = 0x1p-40f;
  static constexpr float sqrt3 = 0x1.bb67aep+0f;      // RN(sqrt 3), MPFR
  static constexpr float inv_sqrt3 = 0x1.279a74p-1f;  // RN(1/sqrt 3), MPFR
};

// c[first] + z (c[first + 1] + z (... + z c[N - 1])).
template <class T, std::size_t N>
constexpr T horner(const T (&c)[N], std::size_t first, T z) noexcept {
  T p = c[N - 1];
  for (std::size_t i = N - 1; i-- > first;) p = c[i] + ROTKIT_MUL(z, p);
  return p;
}

// sin(r) as a double-word, for tiny <= |r.hi| <= pi/4 (no underflow in any product there).
template <class T>
constexpr dword<T> sin_dword(dword<T> r) noexcept {
  using k = tan_constants<T>;
  const dword<T> z = two_prod(r.hi, r.hi);  // r.hi^2 exactly
  dword<T> r3 = two_prod(z.hi, r.hi);
  r3.lo += ROTKIT_MUL(z.lo, r.hi) + ROTKIT_MUL(T(3) * z.hi, r.lo);   // r^3 = r.hi^3 + 3 r.hi^2 r.lo + O(r.lo^2)
  const dword<T> m = mul(r3, tan_constants<T>::s1);                  // s1 r^3
  const T tail = ROTKIT_MUL(r3.hi, z.hi * horner(k::sin, 1, z.hi));  // r^5 P(r^2): <= 0.0025 |r|
  const dword<T> s = two_sum(r.hi, m.hi);
  const T lo = ((m.lo + tail) + r.lo) + s.lo;
  return fast_two_sum(s.hi, lo);
}

// cos(r) as a double-word, for tiny <= |r.hi| <= pi/4: math::cos's kernel with its last sum
// left unevaluated.
template <class T>
constexpr dword<T> cos_dword(dword<T> r) noexcept {
  using k = tan_constants<T>;
  const dword<T> z = two_prod(r.hi, r.hi);
  const T hz = ROTKIT_MUL(T(0.5), z.hi);
  const T w = T(1) - hz;
  // (1 - w) - hz is the exact rounding error of w (Sterbenz: w >= 1/2).
  const T tail = (((T(1) - w) - hz) - ROTKIT_MUL(T(0.5), z.lo)) +
                 (ROTKIT_MUL(z.hi * z.hi, horner(k::cos, 0, z.hi)) - ROTKIT_MUL(r.hi, r.lo));
  return fast_two_sum(w, tail);
}

// RN((n.hi + n.lo) / (d.hi + d.lo)) to within about 2u^2 relative before the final rounding.
// d.hi != 0; the operands here are sin and cos of |r| <= pi/4, so nothing over- or underflows.
template <class T>
constexpr T div_dword(dword<T> n, dword<T> d) noexcept {
  const T q = n.hi / d.hi;
  const dword<T> p = two_prod(q, d.hi);
  const T rem = (((n.hi - p.hi) - p.lo) + n.lo) - ROTKIT_MUL(q, d.lo);  // n.hi - p.hi is exact (Sterbenz)
  return q + rem / d.hi;
}

// tan(r) (odd = false) or -cot(r) (odd = true) for |r| <= pi/4 (plus rounding), r a double-word.
template <class T>
constexpr T tan_kernel(dword<T> r, bool odd) noexcept {
  using tc = tan_constants<T>;
  if (abs(r.hi) < trig_coefficients<T>::tiny) {
    if (!odd) {
      // tan r = r + r^3/3 + ...: below tiny, r^3/3 is under 0.17 ULP of r, and under 2^-80 |r|
      // below tiny_floor. r.lo == 0 (an unreduced input, possibly subnormal) returns r itself:
      // correctly rounded, and no arithmetic that could underflow.
      if (exactly_equal(r.lo, T(0))) return r.hi;
      if (abs(r.hi) < tc::tiny_floor) return r.hi + r.lo;
      return r.hi + (r.lo + ROTKIT_MUL(r.hi * (r.hi * r.hi), T(1) / T(3)));
    }
    // -cot r = -(1/r - r/3 - ...): the reciprocal of r.hi + r.lo as q + q*e. Near a pole in
    // radians |r| >= 2^-61 (double) / 2^-30 (float), so 1/r cannot overflow.
    if (exactly_equal(r.hi, T(0)))
      return sign_bit(r.hi) ? infinity<T>() : -infinity<T>();  // unreachable from math::tan
    const T q = T(1) / r.hi;
    const dword<T> p = two_prod(q, r.hi);
    const T e = ((T(1) - p.hi) - p.lo) - ROTKIT_MUL(q, r.lo);  // 1 - q r, to ~u^2
    return -(q + (ROTKIT_MUL(q, e) - ROTKIT_MUL(r.hi, T(1) / T(3))));
  }
  const dword<T> s = sin_dword(r);
  const dword<T> c = cos_dword(r);
  return odd ? -div_dword(c, s) : div_dword(s, c);
}

// tan of an angle in a unit whose full turn is `period` units (360, 400, 1), reduced exactly;
// to_radians is the double-word radians per unit. See the header comment for the exact values.
template <class T>
constexpr T tan_periodic(T x, std::uint32_t period, dword<T> to_radians) noexcept {
  if (!is_finite(x)) return is_nan(x) ? quieted(x) : quiet_nan<T>();  // a signalling NaN comes back quiet
  const T p = static_cast<T>(period);
  const T quarter = p / T(4);  // exact: period is 1, 360 or 400
  const T eighth = p / T(8);
  const T w = wrap_period(x, period);  // [-p/2, p/2), exact
  int k = 0;                           // nearest quarter turn, by exact comparisons
  if (w >= T(3) * eighth) k = 2;
  else if (w >= eighth) k = 1;
  else if (w < -T(3) * eighth) k = -2;
  else if (w < -eighth) k = -1;
  const T rem = w - ROTKIT_MUL(static_cast<T>(k), quarter);  // [-p/8, p/8], exact (Sterbenz)
  const bool odd = (k & 1) != 0;
  if (exactly_equal(rem, T(0))) {
    // C23 tanpi: poles +Inf at +quarter (w = p/4), -Inf at -quarter (w = -p/4); zeros at whole
    // half turns, signed by x and by the parity of the number of half turns (w = -p/2: odd).
    if (odd) return k > 0 ? infinity<T>() : -infinity<T>();
    const bool negative = sign_bit(x) != (k != 0);
    return negative ? -T(0) : T(0);
  }
  const T ar = abs(rem);
  if (exactly_equal(ar, eighth)) return (rem > T(0)) != odd ? T(1) : T(-1);  // tan(+-45 deg) = +-1
  if (period % 12 == 0 && exactly_equal(ar, p / T(12))) {  // 30 degrees: tan = 1/sqrt 3, -cot = -sqrt 3
    const T v = odd ? -tan_constants<T>::sqrt3 : tan_constants<T>::inv_sqrt3;
    return rem > T(0) ? v : -v;
  }
  if (!odd && ar < pow2<T>(float_format<T>::min_exponent + 2 * float_format<T>::digits)) {
    // tan r rounds to r: round r = rem * (radians per unit) once, even where it is subnormal.
    return mul_rounded(rem, to_radians);
  }
  return tan_kernel(mul(rem, to_radians), odd);
}

}  // namespace detail

namespace math {

/// tan(x), x in radians, T float or double. Below 1 ULP for every finite x (see the analysis at
/// the top of this header). tan(+-0) = +-0; tan(+-Inf) and tan(NaN) are NaN. The result is finite
/// for every finite x (no double is close enough to a pole to overflow).
/// Example: `static_assert(rotkit::math::tan(0.5) == 0x1.17b4f5bf3474ap-1);`
template <class T>
constexpr T tan(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::tan takes float or double");
  if (!detail::is_finite(x)) return detail::is_nan(x) ? x : detail::quiet_nan<T>();
  const detail::quadrant_reduced<T> red = detail::reduce_half_pi(x);
  return detail::tan_kernel(red.r, (red.quadrant & 1u) != 0);
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_TAN_HPP
