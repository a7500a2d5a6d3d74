// rotkit/math/atan.hpp — atan and atan2 of plain numbers, constexpr, float and double.
//
// Method (the classical one, e.g. Cody & Waite, "Software Manual for the Elementary Functions"):
// |x| is mapped onto |t| <= 7/16 through atan(x) = atan(c) + atan((x - c) / (1 + c x)) for
// c in {1/2, 1, 3/2, Inf}, with atan(c) stored as a double-word, and atan(t) = t - t^3 P(t^2).
// Coefficients: double, Sun fdlibm s_atan.c aT[0..10]; float, fdlibm s_atanf.c aT[0..4]
// (numbers only). atan2 divides with a remainder-corrected quotient and applies C Annex F's
// special cases (signed zeros, infinities, quadrants) before anything else.
#ifndef ROTKIT_MATH_ATAN_HPP
#define ROTKIT_MATH_ATAN_HPP

#include "../config.hpp"

#include <cstddef>
#include <type_traits>

#include "../detail/constants.hpp"
#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"

namespace rotkit {
namespace detail {

template <class T>
struct atan_coefficients;

template <>
struct atan_coefficients<double> {
  static constexpr double c[11] = {0x1.555555555550dp-2,  -0x1.999999998ebc4p-3, 0x1.24924920083ffp-3,
                                   -0x1.c71c6fe231671p-4, 0x1.745cdc54c206ep-4,  -0x1.3b0f2af749a6dp-4,
                                   0x1.10d66a0d03d51p-4,  -0x1.dde2d52defd9ap-5, 0x1.97b4b24760debp-5,
                                   -0x1.2b4442c6a6c2fp-5, 0x1.0ad3ae322da11p-6};
  static constexpr double tiny = 0x1p-27;  // atan(t) rounds to t below it
  static constexpr double huge = 0x1p66;   // atan(t) rounds to pi/2 above it
};

template <>
struct atan_coefficients<float> {
  static constexpr float c[5] = {3.3333328366e-01f, -1.9999158382e-01f, 1.4253635705e-01f, -1.0648017377e-01f,
                                 6.1687607318e-02f};
  static constexpr float tiny = 0x1p-12f;
  static constexpr float huge = 0x1p26f;
};

// atan(t + dt) for t >= 0 and a small correction dt (|dt| <= ulp(t)), returned as a double-word
// so that atan2 can add pi without losing the low part.
template <class T>
constexpr dword<T> atan_positive(T t, T dt) noexcept {
  using k = atan_coefficients<T>;
  using c = constants<T>;
  if (t > k::huge) return c::pi_2;
  if (t < k::tiny) return {t, dt};
  dword<T> base{T(0), T(0)};
  T u = t;
  T du = dt;  // derivative factor for dt: d/dt of the mapped argument
  if (t < T(7) / T(16)) {
    u = t;
    du = dt;
  } else if (t < T(11) / T(16)) {
    base = c::atan_half;
    const T den = T(2) + t;
    u = (ROTKIT_MUL(T(2), t) - T(1)) / den;
    du = dt * T(5) / (den * den);
  } else if (t < T(19) / T(16)) {
    base = c::pi_4;
    const T den = t + T(1);
    u = (t - T(1)) / den;
    du = dt * T(2) / (den * den);
  } else if (t < T(39) / T(16)) {
    base = c::atan_3_2;
    const T den = T(1) + ROTKIT_MUL(T(1.5), t);
    u = (t - T(1.5)) / den;
    du = dt * T(3.25) / (den * den);
  } else {
    base = c::pi_2;
    u = -T(1) / t;
    du = dt / (t * t);
  }
  const T z = ROTKIT_MUL(u, u);
  constexpr std::size_t n = std::extent_v<decltype(k::c)>;
  T p = k::c[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) p = k::c[i] + ROTKIT_MUL(z, p);
  // atan(u) = u - u^3 * (c0 - c1 u^2 + ...) written as u - u*z*Q(z) with alternating signs
  // already in the coefficients.
  const T tail = ROTKIT_MUL(u * z, p);
  // base + u - tail + du/(1+u^2)
  const dword<T> s = two_sum(base.hi, u);
  const T lo = ((base.lo - tail) + du / (T(1) + z)) + s.lo;
  return fast_two_sum(s.hi, lo);
}

}  // namespace detail

namespace math {

/// atan(x) in radians, in [-pi/2, pi/2]. atan(+-0) = +-0, atan(+-Inf) = +-pi/2 (rounded).
template <class T>
constexpr T atan(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::atan takes float or double");
  if (detail::is_nan(x)) return x;
  const detail::dword<T> a = detail::atan_positive(detail::abs(x), T(0));
  const T r = a.hi + a.lo;
  return detail::sign_bit(x) ? -r : r;
}

/// atan2(y, x) in radians, in [-pi, pi], with every special case of C Annex F (F.10.1.4):
/// atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi, atan2(+-y, +-Inf) as specified, and so on.
template <class T>
constexpr T atan2(T y, T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::atan2 takes float or double");
  using c = detail::constants<T>;
  if (detail::is_nan(x)) return x;  // no arithmetic on NaN: Clang rejects it in constant evaluation
  if (detail::is_nan(y)) return y;
  const bool y_neg = detail::sign_bit(y);
  const bool x_neg = detail::sign_bit(x);
  const auto with_sign = [y_neg](T v) { return y_neg ? -v : v; };
  const T pi = c::pi.hi;
  const T pi_2 = c::pi_2.hi;
  if (detail::exactly_equal(y, T(0))) return with_sign(x_neg ? pi : T(0));
  if (detail::exactly_equal(x, T(0))) return with_sign(pi_2);
  if (detail::is_inf(x)) {
    if (detail::is_inf(y)) return with_sign(x_neg ? T(3) * c::pi_4.hi : c::pi_4.hi);
    return with_sign(x_neg ? pi : T(0));
  }
  if (detail::is_inf(y)) return with_sign(pi_2);

  const T ay = detail::abs(y);
  const T ax = detail::abs(x);
  // Decide the far cases by exponents, before a quotient could overflow or underflow.
  const int ey = detail::decompose(ay).e;
  const int ex = detail::decompose(ax).e;
  constexpr int span = detail::float_format<T>::digits + 12;
  detail::dword<T> a{T(0), T(0)};
  if (ey - ex > span) {
    a = c::pi_2;
  } else if (ex - ey > span) {
    // |y/x| < 2^-(digits+11): atan(t) = t to working precision. Scale to keep t's bits.
    if (x_neg) return with_sign(pi);
    return with_sign(ay / ax);
  } else {
    // Scale both to near 1 so the residual below is exact.
    const T ys = detail::scale2(ay, -ey - detail::float_format<T>::digits + 1);
    const T xs = detail::scale2(ax, -ey - detail::float_format<T>::digits + 1);
    const T t = ys / xs;
    const detail::dword<T> p = detail::two_prod(t, xs);
    const T dt = ((ys - p.hi) - p.lo) / xs;  // ys/xs = t + dt to twice the precision
    a = detail::atan_positive(t, dt);
  }
  if (x_neg) {  // pi - a, keeping the low words
    const detail::dword<T> d = detail::two_sum(c::pi.hi, -a.hi);
    return with_sign(d.hi + ((d.lo + c::pi.lo) - a.lo));
  }
  return with_sign(a.hi + a.lo);
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_ATAN_HPP
