// rotkit/math/asin.hpp — asin and acos of plain numbers, constexpr, float and double.
//
// Pure C++, no libm, the same bits at compile time and at run time; float is computed in float
// arithmetic only. Results in radians: asin in [-pi/2, pi/2], acos in [0, pi].
//
// Method (the classical reduction, e.g. Cody & Waite; Sun fdlibm e_asin.c):
//   |x| <= 1/2:  asin x = x + x^3 R(x^2),                acos x = pi/2 - asin x;
//   |x| >  1/2:  asin |x| = pi/2 - 2 asin(s),            with s = sqrt((1 - |x|)/2) <= 1/2;
//                acos x  = 2 asin(s) (x > 0),  pi - 2 asin(s) (x < 0),  s = sqrt((1 - |x|)/2).
// 1 - |x| is exact for |x| >= 1/2 (Sterbenz) and so is the halving, so near +-1 nothing is lost
// before the square root: acos(1 - d) = 2 asin(sqrt(d/2)) keeps full relative accuracy for the
// smallest d, and asin(+-1) = +-RN(pi/2), acos(1) = +0, acos(-1) = RN(pi).
// R(t) = P(t)/Q(t) is a rational minimax approximation of (asin(a) - a)/a^3 on t = a^2 <= 1/4:
//   double: Sun fdlibm 5.3 e_asin.c pS0..pS5, qS1..qS4 (numbers only; Remez error < 2^-58.75);
//   float:  FreeBSD msun e_asinf.c (2008) pS0..pS2, qS1 (numbers only).
// The kernel evaluates asin(a) = a + pS0 a^3 + a^5 D(t)/Q(t), where D(t) = (P(t) - pS0 Q(t))/t
// has its coefficients formed from fdlibm's at compile time. a^3 is formed from a double-word a
// and t to ~u^2, pS0 a^3 as a double-word, so only a^5 D/Q (at most 0.0055 asin a) carries the
// ~6u of rounding of a rational evaluation: <= 0.035u relative (u = 2^-p). s carries the
// rounding error of sqrt as a low word ((z - s^2)/(2s), s^2 exact by Dekker's product).
// Error budget (a relative error d costs at most d/u ULP): the unrounded result is within
// ~0.04u (|x| <= 1/2), ~0.08u (asin, |x| > 1/2: pi/2 - 2 asin s can halve the magnitude) plus
// the approximation error of R, then one rounding (0.5 ULP). Measured in docs/accuracy.md.
//
// Special values (C Annex F.10.1.1, F.10.1.2): asin(+-0) = +-0; acos(1) = +0; asin and acos of
// |x| > 1 (and of +-Inf) are NaN; NaN in gives NaN out. The NaN is made from bits, so no
// floating-point exception is raised (C raises "invalid" there; rotkit raises nothing but
// inexact). Tiny |x| returns asin x = x without arithmetic (no underflow exception).
//
//   static_assert(rotkit::math::asin(1.0) == 0x1.921fb54442d18p+0);   // RN(pi/2)
//   static_assert(rotkit::math::acos(-1.0) == 0x1.921fb54442d18p+1);  // RN(pi)
#ifndef ROTKIT_MATH_ASIN_HPP
#define ROTKIT_MATH_ASIN_HPP

#include "../config.hpp"

#include <cstddef>

#include "../detail/constants.hpp"
#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"
#include "sqrt.hpp"

namespace rotkit {
namespace detail {

template <class T>
struct asin_coefficients;

// D(t) = (P(t) - p0 Q(t)) / t has the coefficients d[k] = p[k+1] - p0 q[k+1] (q[k] = 0 past its
// end), each rounded at compile time; their rounding only touches the a^5 term.
template <>
struct asin_coefficients<double> {
  // fdlibm 5.3 e_asin.c (hexadecimal spellings of its bit patterns 0x3FC55555 55555555, ...).
  static constexpr double p[6] = {0x1.5555555555555p-3,  -0x1.4d61203eb6f7dp-2, 0x1.9c1550e884455p-3,
                                  -0x1.48228b5688f3bp-5, 0x1.9efe07501b288p-11, 0x1.23de10dfdf709p-15};
  static constexpr double q[5] = {1.0, -0x1.33a271c8a2d4bp+1, 0x1.02ae59c598ac8p+1, -0x1.6066c1b8d0159p-1,
                                  0x1.3b8c5b12e9282p-4};
  static constexpr double d[5] = {p[1] - p[0] * q[1], p[2] - p[0] * q[2], p[3] - p[0] * q[3], p[4] - p[0] * q[4], p[5]};
  static constexpr double tiny = 0x1p-27;  // below it asin(x) rounds to x (x^2/6 < 2^-56)
};

template <>
struct asin_coefficients<float> {
  // FreeBSD e_asinf.c: 1.6666586697e-01, -4.2743422091e-02, -8.6563630030e-03, -7.0662963390e-01
  // rounded to float (hexadecimal spellings).
  static constexpr float p[3] = {0x1.5554eap-3f, -0x1.5e2774p-5f, -0x1.1ba6d6p-7f};
  static constexpr float q[2] = {1.0f, -0x1.69cb5cp-1f};
  static constexpr float d[2] = {p[1] - p[0] * q[1], p[2]};
  static constexpr float tiny = 0x1p-12f;  // x^2/6 < 2^-26
};

template <class T, std::size_t N>
constexpr T asin_poly(const T (&c)[N], T t) noexcept {
  T r = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) r = c[k] + ROTKIT_MUL(t, r);
  return r;
}

// asin(a.hi + a.lo) as a double-word, for tiny <= |a| <= 1/2, with t = a^2 as a double-word
// (exact or to ~u^2). Nothing under- or overflows in that range.
template <class T>
constexpr dword<T> asin_kernel(dword<T> a, dword<T> t) noexcept {
  using c = asin_coefficients<T>;
  dword<T> a3 = two_prod(a.hi, t.hi);
  a3.lo += ROTKIT_MUL(a.hi, t.lo) + ROTKIT_MUL(a.lo, t.hi);  // a^3
  dword<T> m = two_prod(a3.hi, c::p[0]);
  m.lo += ROTKIT_MUL(a3.lo, c::p[0]);  // p0 a^3 (p0 ~ 1/6 is a T: exact)
  const T tail = ROTKIT_MUL(a3.hi * t.hi, asin_poly(c::d, t.hi) / asin_poly(c::q, t.hi));  // a^5 D/Q
  const dword<T> s = two_sum(a.hi, m.hi);
  const T lo = ((m.lo + tail) + a.lo) + s.lo;
  return fast_two_sum(s.hi, lo);
}

// 2 asin(sqrt((1 - ax)/2)) as a double-word, for 1/2 < ax <= 1.
template <class T>
constexpr dword<T> twice_asin_sqrt_half(T ax) noexcept {
  const T z = ROTKIT_MUL(T(1) - ax, T(0.5));  // exact: Sterbenz, then a halving of a normal number
  if (exactly_equal(z, T(0))) return {T(0), T(0)};
  const T s = math::sqrt(z);  // correctly rounded
  const dword<T> s2 = two_prod(s, s);
  const T ds = ((z - s2.hi) - s2.lo) / (T(2) * s);  // sqrt z = s + ds to ~u^2 (z - s2.hi exact)
  const dword<T> k = asin_kernel(fast_two_sum(s, ds), dword<T>{z, T(0)});
  return {ROTKIT_MUL(T(2), k.hi), ROTKIT_MUL(T(2), k.lo)};
}

}  // namespace detail

namespace math {

/// asin(x) in radians, in [-pi/2, pi/2], for x in [-1, 1]; below 1 ULP (see the header comment).
/// asin(+-0) = +-0, asin(+-1) = +-RN(pi/2); NaN for |x| > 1, +-Inf and NaN.
/// Example: `static_assert(rotkit::math::asin(0.5) == 0x1.0c152382d7366p-1);  // RN(pi/6)`
template <class T>
constexpr T asin(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::asin takes float or double");
  using c = detail::constants<T>;
  if (detail::is_nan(x)) return x;
  const T ax = detail::abs(x);
  if (ax > T(1)) return detail::quiet_nan<T>();           // also +-Inf
  if (ax < detail::asin_coefficients<T>::tiny) return x;  // +-0 and subnormals included
  T r = T(0);
  if (ax <= T(0.5)) {
    const detail::dword<T> k = detail::asin_kernel(detail::dword<T>{ax, T(0)}, detail::two_prod(ax, ax));
    r = k.hi + k.lo;
  } else {  // pi/2 - 2 asin(s); the difference is at least pi/6, no cancellation
    const detail::dword<T> k = detail::twice_asin_sqrt_half(ax);
    const detail::dword<T> d = detail::two_sum(c::pi_2.hi, -k.hi);
    r = d.hi + ((d.lo + c::pi_2.lo) - k.lo);
  }
  return detail::sign_bit(x) ? -r : r;
}

/// acos(x) in radians, in [0, pi], for x in [-1, 1]; below 1 ULP (see the header comment).
/// acos(1) = +0, acos(0) = RN(pi/2), acos(-1) = RN(pi); NaN for |x| > 1, +-Inf and NaN.
/// Example: `static_assert(rotkit::math::acos(0.5) == 0x1.0c152382d7366p+0);  // RN(pi/3)`
template <class T>
constexpr T acos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::acos takes float or double");
  using c = detail::constants<T>;
  if (detail::is_nan(x)) return x;
  const T ax = detail::abs(x);
  if (ax > T(1)) return detail::quiet_nan<T>();
  if (ax <= T(0.5)) {             // pi/2 - asin x, at least pi/3: no cancellation
    detail::dword<T> k{x, T(0)};  // asin x = x below tiny (no arithmetic on a subnormal x)
    if (ax >= detail::asin_coefficients<T>::tiny) k = detail::asin_kernel(k, detail::two_prod(x, x));
    const detail::dword<T> d = detail::two_sum(c::pi_2.hi, -k.hi);
    return d.hi + ((d.lo + c::pi_2.lo) - k.lo);
  }
  const detail::dword<T> k = detail::twice_asin_sqrt_half(ax);
  if (!detail::sign_bit(x)) return k.hi + k.lo;                 // 2 asin(s); acos(1) = +0
  const detail::dword<T> d = detail::two_sum(c::pi.hi, -k.hi);  // pi - 2 asin(s) >= 2 pi/3
  return d.hi + ((d.lo + c::pi.lo) - k.lo);
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_ASIN_HPP
