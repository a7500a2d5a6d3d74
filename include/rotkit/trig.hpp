// rotkit/trig.hpp — sin, cos, sincos, tan of typed angles; atan2, asin, acos returning radians.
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
//
// Special values (docs/accuracy.md, "Special values", lists every row). Degrees, turns and
// gradians follow IEEE 754-2019 9.2.1's sinPi, cosPi and tanPi of 2a/period: at a whole number
// of quarter turns sin and cos are exactly 0 or +-1, a zero sine has the sign of the angle
// (sin(+-180 deg) = +-0, sin(+-360 deg) = +-0: sin(-a) == -sin(a) bit for bit), a zero cosine is
// +0 (cos(+-90 deg) = cos(270 deg) = +0), and tan(a) is exactly sin(a)/cos(a) there, its poles
// included (+Inf at 90 deg, -Inf at -90 deg and 270 deg), but made from bits: these rows raise no
// floating-point exception at all (no FE_DIVBYZERO at the poles, no FE_INEXACT). A NaN angle gives
// that NaN with its quiet bit set (a signalling NaN comes back quiet), +-Inf the default quiet
// NaN, both without an exception. Radians are math::sin/cos/tan (math/sincos.hpp, math/tan.hpp):
// RN(pi) is not pi, so sin(radians{RN(pi)}) is the nonzero 1.2246e-16.
//
//   static_assert(rotkit::detail::sign_bit(rotkit::sin(-180_deg)));   // -0
//   static_assert(!rotkit::detail::sign_bit(rotkit::cos(90_deg)));    // +0
#ifndef ROTKIT_TRIG_HPP
#define ROTKIT_TRIG_HPP

#include "config.hpp"

#include "angle.hpp"
#include "detail/not_an_angle.hpp"
#include "math/asin.hpp"
#include "math/atan.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"
#include "math/tan.hpp"

namespace rotkit {
namespace detail {

// The double kernel's node-0 evaluation for |r| < 2^-27 (its precondition is |r| >= 2^-61,
// which the radian reductions meet and a tiny remainder of sincos_periodic does not), term by term
// the same sums and products: sin r = r.hi + (r.lo + RN(RN(r.hi^2) r.hi) RN(-1/6)) (the r^5 term
// and the rest of the polynomial round away below 2^-27), and cos r = 1 (r^2/2 < 2^-55). The
// kernel's r^2 and r^4 products, and r^3 for |r.hi| < 2^-335, are below the smallest normal there
// (FE_UNDERFLOW on results that are not small); the cube is left out below 2^-335, where it is
// under half an ulp of r.lo and cannot change the sum.
template <class T>
constexpr bool tiny_double_remainder(dword<T> r) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    return abs(r.hi) < 0x1p-27;
  } else {
    return false;  // the float kernels test for tiny arguments themselves
  }
}
constexpr double sin_of_tiny_double(dword<double> r) noexcept {
  const double cube =
      abs(r.hi) >= 0x1p-335 ? ROTKIT_MUL(ROTKIT_MUL(ROTKIT_MUL(r.hi, r.hi), r.hi), -0x1.5555555555555p-3) : 0.0;
  return r.hi + (r.lo + cube);
}
template <class T>
constexpr T sin_of_tiny_double(dword<T> r) noexcept {
  return r.hi;  // not reached (tiny_double_remainder is false for float)
}

// sin and cos of an angle in a periodic unit, reduced exactly. NeedSin = false (cos alone) skips
// the sine of a tiny remainder, which cos does not use: see the tiny path below.
template <class T, class U, bool NeedSin = true>
constexpr sincos_result<T> sincos_periodic(T x) noexcept {
  if (!is_finite(x)) {  // NaN: that NaN, quiet; +-Inf: the default quiet NaN (no exception)
    const T n = is_nan(x) ? quieted(x) : quiet_nan<T>();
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
  const T rem = w - ROTKIT_MUL(static_cast<T>(k), quarter);  // [-p/8, p/8]
  const unsigned q = static_cast<unsigned>(k + 4) & 3u;
  if (exactly_equal(rem, T(0))) {
    // A whole number n of quarter turns: the exact values of IEEE 754-2019 9.2.1's sinPi and
    // cosPi (sin a = sinPi(2a/p)), made without arithmetic. A zero sine has the sign of x
    // (sinPi(+n) = +0, sinPi(-n) = -0, so sin is odd bit for bit: sin(180 deg) = +0,
    // sin(-180 deg) = -0); a zero cosine is +0 (cosPi(n + 1/2) = +0: cos(+-90 deg) = +0).
    const T z = copysign(T(0), x);
    switch (q) {
      case 0: return {z, T(1)};
      case 1: return {T(1), T(0)};
      case 2: return {z, T(-1)};
      default: return {T(-1), T(0)};
    }
  }
  T s = T(0);
  T c = T(1);
  if (exactly_equal(abs(rem), eighth)) {  // 45 degrees
    s = copysign(constants<T>::sqrt1_2, rem);
    c = constants<T>::sqrt1_2;
  } else if (U::period % 12 == 0 && exactly_equal(abs(rem), p / T(12))) {  // 30 degrees, where representable
    s = copysign(T(0.5), rem);
    c = constants<T>::sqrt3_2;
  } else if (abs(rem) < pow2<T>(float_format<T>::min_exponent + 2 * float_format<T>::digits)) {
    // So small that sin(r) rounds to r: round r = rem * (radians per unit) once, even where
    // it is subnormal (the double-word product would lose its low part there). A tiny rem != 0
    // only arises with k = 0 (for k != 0, rem is a multiple of ulp(p/8)), so cos is c = 1 and
    // never s; cos alone skips the product, whose subnormal result would raise FE_UNDERFLOW
    // (tests/special_values_test.cpp). rem != 0 here (zero returned above).
    if constexpr (NeedSin) {
      s = mul_rounded(rem, unit_traits<U>::template to_radians<T>);
    } else {
      s = rem;
    }
    c = T(1);
  } else {
    const dword<T> r = mul(rem, unit_traits<U>::template to_radians<T>);
    if (tiny_double_remainder(r)) {
      s = sin_of_tiny_double(r);
      c = T(1);
    } else {
      s = sin_kernel(r);
      c = cos_kernel(r);
    }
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

/// sin of an angle of any unit. Exact at multiples of a quarter turn for degrees, turns, gradians,
/// a zero with the sign of the angle (IEEE sinPi): sin(180_deg) is +0, sin(-180_deg) is -0.
/// Precondition: none (NaN and +-Inf give NaN). Example: `static_assert(rotkit::sin(30_deg) == 0.5);`
template <class T, class U>
constexpr T sin(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::sincos_periodic<T, U>(a.value()).sin;
  } else {
    return math::sin(a.value());
  }
}

/// cos of an angle of any unit. Exact at multiples of a quarter turn for degrees, turns, gradians;
/// a zero cosine is +0 (IEEE cosPi): cos(90_deg) and cos(-90_deg) are +0.
/// Example: `static_assert(rotkit::cos(60_deg) == 0.5);`
template <class T, class U>
constexpr T cos(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::sincos_periodic<T, U, false>(a.value()).cos;
  } else {
    return math::cos(a.value());
  }
}

/// tan of an angle of any unit, below 1 ULP. Degrees, turns, gradians are reduced exactly:
/// tan(45_deg) == 1, tan(180_deg) == -0, and at the poles IEEE tanPi's (and C23 tanpi's) values,
/// tan(90_deg) == +Inf, tan(-90_deg) == tan(270_deg) == -Inf, which is sin(a)/cos(a) there,
/// raising no exception (see math/tan.hpp). Radians: math::tan, always finite.
template <class T, class U>
constexpr T tan(angle<T, U> a) noexcept {
  if constexpr (detail::unit_traits<U>::periodic) {
    return detail::tan_periodic(a.value(), U::period, detail::unit_traits<U>::template to_radians<T>);
  } else {
    return math::tan(a.value());
  }
}

/// The angle of the point (x, y), in (-pi, pi], as radians<T>. C Annex F special cases.
template <class T>
constexpr radians<T> atan2(T y, T x) noexcept {
  return radians<T>{math::atan2(y, x)};
}

/// The angle in [-pi/2, pi/2] whose sine is x, as radians<T>; NaN outside [-1, 1] (math/asin.hpp).
/// Example: `rotkit::asin(0.5).value() == 0x1.0c152382d7366p-1` (RN(pi/6)).
template <class T>
constexpr radians<T> asin(T x) noexcept {
  return radians<T>{math::asin(x)};
}

/// The angle in [0, pi] whose cosine is x, as radians<T>; NaN outside [-1, 1]; acos(1) = +0.
template <class T>
constexpr radians<T> acos(T x) noexcept {
  return radians<T>{math::acos(x)};
}

// A plain number is not an angle: a deleted overload whose diagnostic names the fix, invisible to
// a detection idiom (detail/not_an_angle.hpp).
ROTKIT_DETAIL_DELETED_BEGIN
template <class N, class = detail::if_plain_number<N>>
detail::sin_takes_an_angle_not_a_plain_number_write_sin_30_deg_or_sin_radians_x_or_math_sin_x sin(N) =
    ROTKIT_DETAIL_DELETED(
        "rotkit: sin takes an angle, not a plain number; write sin(30_deg), sin(radians<double>{x}) or "
        "math::sin(x) for radians");
template <class N, class = detail::if_plain_number<N>>
detail::cos_takes_an_angle_not_a_plain_number_write_cos_30_deg_or_cos_radians_x_or_math_cos_x cos(N) =
    ROTKIT_DETAIL_DELETED(
        "rotkit: cos takes an angle, not a plain number; write cos(30_deg), cos(radians<double>{x}) or "
        "math::cos(x) for radians");
template <class N, class = detail::if_plain_number<N>>
detail::sincos_takes_an_angle_not_a_plain_number_write_sincos_30_deg_or_math_sincos_x sincos(N) = ROTKIT_DETAIL_DELETED(
    "rotkit: sincos takes an angle, not a plain number; write sincos(30_deg) or math::sincos(x) for radians");
template <class N, class = detail::if_plain_number<N>>
detail::tan_takes_an_angle_not_a_plain_number_write_tan_30_deg_or_tan_radians_x_or_math_tan_x tan(N) =
    ROTKIT_DETAIL_DELETED(
        "rotkit: tan takes an angle, not a plain number; write tan(30_deg), tan(radians<double>{x}) or "
        "math::tan(x) for radians");
ROTKIT_DETAIL_DELETED_END

}  // namespace rotkit

#endif  // ROTKIT_TRIG_HPP
