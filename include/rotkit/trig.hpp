// rotkit/trig.hpp — sin, cos, sincos of typed angles, and atan2 returning radians.
//
//   using namespace rotkit::literals;
//   static_assert(rotkit::sin(30_deg) == 0.5);
//   static_assert(rotkit::cos(90_deg) == 0.0);            // exact: reduced in degrees
//   static_assert(rotkit::sin(45_deg) == 0x1.6a09e667f3bcdp-1);  // sqrt(2)/2 correctly rounded
//
// Radians go to math::sin/cos. Degrees, turns and gradians are reduced exactly in their own unit
// (x mod full turn, then to the nearest quarter turn: both steps exact), so every multiple of a
// quarter turn gives exactly 0 or +-1 at any magnitude (sin(1e17 + 90 deg) included). The
// remainder, at most an eighth of a turn, is converted to radians with a double-word constant
// and evaluated by the same kernels. Where the remainder is exactly 45 degrees or 30 degrees the
// results are the exact or correctly rounded values (1/2, sqrt(2)/2, sqrt(3)/2): by Niven's
// theorem these are the only rational-degree angles in range with such closed forms that matter.
#ifndef ROTKIT_TRIG_HPP
#define ROTKIT_TRIG_HPP

#include "angle.hpp"
#include "math/atan.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"

namespace rotkit {
namespace detail {

// sin and cos of an angle in a periodic unit, reduced exactly.
template <class T, class U>
constexpr sincos_result<T> sincos_periodic(T x) noexcept {
  if (!is_finite(x)) {
    const T n = is_nan(x) ? x : quiet_nan<T>();
    return {n, n};
  }
  constexpr T p = static_cast<T>(U::period);
  constexpr T quarter = p / T(4);
  constexpr T eighth = p / T(8);
  const T w = wrap_period(x, U::period);  // [-p/2, p/2), exact
  // Nearest quarter turn by exact comparisons; w - k*quarter is exact (Sterbenz).
  int k = 0;
  if (w >= T(3) * eighth) k = 2;
  else if (w >= eighth) k = 1;
  else if (w < -T(3) * eighth) k = -2;
  else if (w < -eighth) k = -1;
  const T rem = w - static_cast<T>(k) * quarter;  // [-p/8, p/8]
  const unsigned q = static_cast<unsigned>(k + 4) & 3u;
  T s = T(0);
  T c = T(1);
  if (abs(rem) == eighth) {  // 45 degrees
    s = copysign(constants<T>::sqrt1_2, rem);
    c = constants<T>::sqrt1_2;
  } else if (U::period % 12 == 0 && abs(rem) == p / T(12)) {  // 30 degrees, where representable
    s = copysign(T(0.5), rem);
    c = constants<T>::sqrt3_2;
  } else if (abs(rem) < pow2<T>(float_format<T>::min_exponent + 2 * float_format<T>::digits)) {
    // So small that sin(r) rounds to r: round r = rem * (radians per unit) once, even where
    // it is subnormal (the double-word product would lose its low part there).
    s = mul_rounded(rem, unit_traits<U>::template to_radians<T>);
    c = T(1);
  } else {
    const dword<T> r = mul(rem, unit_traits<U>::template to_radians<T>);
    s = sin_kernel(r);
    c = cos_kernel(r);
    if (rem == T(0)) s = rem;  // keeps the sign of zero: sin(-0 deg) = -0
  }
  return rotate_quadrant(s, c, q);
}

}  // namespace detail

/// sin and cos of an angle of any unit, computed together. `.sin`, `.cos`.
template <class T, class U>
constexpr sincos_result<T> sincos(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::sincos_periodic<T, U>(a.value());
  } else {
    return math::sincos(a.value());
  }
}

/// sin of an angle of any unit. Exact at multiples of a quarter turn for degrees, turns, gradians.
template <class T, class U>
constexpr T sin(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::sincos_periodic<T, U>(a.value()).sin;
  } else {
    return math::sin(a.value());
  }
}

/// cos of an angle of any unit.
template <class T, class U>
constexpr T cos(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::sincos_periodic<T, U>(a.value()).cos;
  } else {
    return math::cos(a.value());
  }
}

/// The angle of the point (x, y), in (-pi, pi], as radians<T>. C Annex F special cases.
template <class T>
constexpr radians<T> atan2(T y, T x) noexcept {
  return radians<T>{math::atan2(y, x)};
}

// A plain number is not an angle: say so instead of "no matching function".
template <class N, class = std::enable_if_t<std::is_arithmetic_v<N>>>
constexpr void sin(N) noexcept {
  static_assert(detail::dependent_false<N>::value,
                "rotkit: sin takes an angle, not a plain number; write sin(30_deg), sin(radians<double>{x}) or math::sin(x) for radians");
}
template <class N, class = std::enable_if_t<std::is_arithmetic_v<N>>>
constexpr void cos(N) noexcept {
  static_assert(detail::dependent_false<N>::value,
                "rotkit: cos takes an angle, not a plain number; write cos(30_deg), cos(radians<double>{x}) or math::cos(x) for radians");
}
template <class N, class = std::enable_if_t<std::is_arithmetic_v<N>>>
constexpr void sincos(N) noexcept {
  static_assert(detail::dependent_false<N>::value,
                "rotkit: sincos takes an angle, not a plain number; write sincos(30_deg) or math::sincos(x) for radians");
}

}  // namespace rotkit

#endif  // ROTKIT_TRIG_HPP
