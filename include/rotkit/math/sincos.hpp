// rotkit/math/sincos.hpp — sin, cos and sincos of a plain number in radians, for float and double.
//
// Pure C++, constexpr, the same code at compile time and at run time (no <cmath>, no builtins
// that Clang rejects in constant evaluation), so a table built by the compiler equals the values
// computed on the target bit for bit.
//
// Method: exact-to-double-word reduction x = q*pi/2 + r (detail/reduce.hpp), then a polynomial
// on |r| <= pi/4 that also takes r's low word into account:
//   double: Sun fdlibm's minimax coefficients (k_sin.c, k_cos.c; numbers only, evaluated by
//           rotkit's own code), polynomial error below 2^-58;
//   float:  Taylor coefficients 1/n! rounded to float, up to r^11 (sin) and r^12 (cos); the
//           truncation error is below 2^-33 on [-pi/4, pi/4]; float arithmetic only.
// cos computes r^2 exactly (Dekker) so that 1 - r^2/2 loses nothing.
//
// Accuracy (measured against MPFR, see docs/accuracy.md and tests/trig_accuracy_test.cpp): below
// 1 ULP for every finite input in both types. Special values: sin(+-0) = +-0, cos(+-0) = 1,
// sin/cos(+-Inf) = NaN (a quiet NaN made from bits: no floating-point exception is raised), NaN
// in gives NaN out.
#ifndef ROTKIT_MATH_SINCOS_HPP
#define ROTKIT_MATH_SINCOS_HPP

#include <cstddef>

#include "../detail/constants.hpp"
#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"
#include "../detail/reduce.hpp"

namespace rotkit {

// The pair returned by sincos(); `.sin` and `.cos` name the two results.
template <class T>
struct sincos_result {
  T sin;
  T cos;
};

namespace detail {

template <class T>
struct trig_coefficients;

template <>
struct trig_coefficients<double> {
  // Sun fdlibm 5.3, k_sin.c S1..S6 and k_cos.c C1..C6 (as hexadecimal literals; the decimal and
  // bit-pattern spellings in fdlibm's source agree with these).
  static constexpr double sin[6] = {-0x1.5555555555549p-3, 0x1.111111110f8a6p-7,
                                    -0x1.a01a019c161d5p-13, 0x1.71de357b1fe7dp-19,
                                    -0x1.ae5e68a2b9cebp-26, 0x1.5d93a5acfd57cp-33};
  static constexpr double cos[6] = {0x1.555555555554cp-5, -0x1.6c16c16c15177p-10,
                                    0x1.a01a019cb1590p-16, -0x1.27e4f809c52adp-22,
                                    0x1.1ee9ebdb4b1c4p-29, -0x1.8fae9be8838d4p-37};
  static constexpr double tiny = 0x1p-27;  // below it sin(r) rounds to r and cos(r) to 1
};

template <>
struct trig_coefficients<float> {
  // Taylor: sin r = r - r^3/3! + ..., cos r = 1 - r^2/2! + r^4/4! - ...; every n! here is exact in
  // float, so each coefficient is correctly rounded.
  static constexpr float sin[5] = {-1.0f / 6.0f, 1.0f / 120.0f, -1.0f / 5040.0f, 1.0f / 362880.0f,
                                   -1.0f / 39916800.0f};
  static constexpr float cos[5] = {1.0f / 24.0f, -1.0f / 720.0f, 1.0f / 40320.0f,
                                   -1.0f / 3628800.0f, 1.0f / 479001600.0f};
  static constexpr float tiny = 0x1p-13f;
};

template <class T, std::size_t N>
constexpr T horner(const T (&c)[N], std::size_t first, T z) noexcept {
  T p = c[N - 1];
  for (std::size_t i = N - 1; i-- > first;) p = c[i] + z * p;
  return p;
}

// sin(r.hi + r.lo) for |r| <= pi/4.
template <class T>
constexpr T sin_kernel(dword<T> r) noexcept {
  using k = trig_coefficients<T>;
  if (abs(r.hi) < k::tiny) return r.hi;
  const T z = r.hi * r.hi;
  const T v = z * r.hi;
  const T p = horner(k::sin, 1, z);
  // sin(r + e) = sin r + e cos r; with cos r ~ 1 - z/2 the low word contributes e - e*z/2.
  const T small = k::sin[0] * v + (v * (z * p) + (r.lo - T(0.5) * z * r.lo));
  return r.hi + small;
}

// cos(r.hi + r.lo) for |r| <= pi/4.
template <class T>
constexpr T cos_kernel(dword<T> r) noexcept {
  using k = trig_coefficients<T>;
  if (abs(r.hi) < k::tiny) return T(1);
  const dword<T> z = two_prod(r.hi, r.hi);  // r^2 exactly
  const T hz = T(0.5) * z.hi;
  const T w = T(1) - hz;
  // (1 - w) - hz is the exact rounding error of w (Sterbenz: w >= 1/2).
  const T tail = (((T(1) - w) - hz) - T(0.5) * z.lo) + (z.hi * z.hi * horner(k::cos, 0, z.hi) - r.hi * r.lo);
  return w + tail;
}

template <class T>
constexpr sincos_result<T> rotate_quadrant(T s, T c, unsigned quadrant) noexcept {
  switch (quadrant & 3u) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace detail

namespace math {

/// sin(x), x in radians. T is float or double. Below 1 ULP for every finite x.
/// Example: `static_assert(rotkit::math::sin(0.0) == 0.0);`
template <class T>
constexpr T sin(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sin takes float or double");
  if (!detail::is_finite(x)) return detail::is_nan(x) ? x : detail::quiet_nan<T>();
  const detail::quadrant_reduced<T> red = detail::reduce_half_pi(x);
  switch (red.quadrant) {
    case 0: return detail::sin_kernel(red.r);
    case 1: return detail::cos_kernel(red.r);
    case 2: return -detail::sin_kernel(red.r);
    default: return -detail::cos_kernel(red.r);
  }
}

/// cos(x), x in radians. T is float or double. Below 1 ULP for every finite x.
template <class T>
constexpr T cos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::cos takes float or double");
  if (!detail::is_finite(x)) return detail::is_nan(x) ? x : detail::quiet_nan<T>();
  const detail::quadrant_reduced<T> red = detail::reduce_half_pi(x);
  switch (red.quadrant) {
    case 0: return detail::cos_kernel(red.r);
    case 1: return -detail::sin_kernel(red.r);
    case 2: return -detail::cos_kernel(red.r);
    default: return detail::sin_kernel(red.r);
  }
}

/// {sin(x), cos(x)} with one reduction; each equal to what sin(x) and cos(x) return.
template <class T>
constexpr sincos_result<T> sincos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sincos takes float or double");
  if (!detail::is_finite(x)) {
    const T n = detail::is_nan(x) ? x : detail::quiet_nan<T>();
    return {n, n};
  }
  const detail::quadrant_reduced<T> red = detail::reduce_half_pi(x);
  return detail::rotate_quadrant(detail::sin_kernel(red.r), detail::cos_kernel(red.r), red.quadrant);
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_SINCOS_HPP
