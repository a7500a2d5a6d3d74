// rotkit/math/sincos.hpp — sin, cos and sincos of a plain number in radians, for float and double.
//
// Pure C++, constexpr, the same code at compile time and at run time (no <cmath>, no builtins
// that Clang rejects in constant evaluation), so a table built by the compiler equals the values
// computed on the target bit for bit.
//
// Method: exact-to-double-word reduction x = q*pi/2 + r (detail/reduce.hpp), then a kernel on
// |r| <= pi/4 that also takes r's low word into account:
//   double: a table kernel, detail/sincos_double.hpp (nodes in detail/sincos_table.hpp);
//   float:  the correctly rounded kernel of detail/sinf_cr.hpp (math::sin, cos, sincos): with
//           double hardware a double evaluation, on targets without it (ROTKIT_DETAIL_SOFT_DOUBLE:
//           the Cortex-M4F, RISC-V without D) float and integer operations only; both give the
//           correctly rounded result, so the same bits, as constant evaluation does; the dword
//           kernels use the Taylor polynomials of detail/sincos_float.hpp.
// The dword kernels below (sin_kernel, cos_kernel, sincos_kernel) are the entry for arguments
// already reduced elsewhere (trig.hpp's periodic units, lut.hpp).
//
// Accuracy (measured against MPFR, see docs/accuracy.md and tests/trig_accuracy_test.cpp): float
// sin, cos and sincos are correctly rounded (round to nearest) for every input, checked on all
// 2^32 (docs/sinf-cr.md); double below 1 ULP for every finite input. Special values: sin(+-0) =
// +-0, cos(+-0) = 1, sin/cos(+-Inf) = NaN (a quiet NaN made from bits: no floating-point
// exception is raised). Double: NaN in gives the same NaN out; sin of a tiny x returns x itself
// and cos 1, with no arithmetic. Float: a NaN comes back with its quiet bit set (a signalling NaN
// becomes quiet), nothing raised; every finite nonzero x raises FE_INEXACT (the results are
// inexact), a subnormal x also FE_UNDERFLOW (sin x = x, tiny and inexact), nothing else.
#ifndef ROTKIT_MATH_SINCOS_HPP
#define ROTKIT_MATH_SINCOS_HPP

#include "../config.hpp"

#include <type_traits>

#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"
#include "../detail/sincos_double.hpp"
#include "../detail/sincos_float.hpp"
#include "../detail/sinf_cr.hpp"
#include "sincos_result.hpp"

namespace rotkit {
namespace detail {

// sin and cos of a reduced argument r (|r| <= pi/4 plus rounding, quadrant 0). Float: sin_poly
// and cos_poly behind the tiny-argument test (below 2^-13 sin r rounds to r.hi and cos r to 1,
// returned without arithmetic, so a tiny or subnormal argument raises no underflow). Double: the
// specialisations below, the table kernel (which has its own tiny test).
template <class T>
constexpr T sin_kernel(dword<T> r) noexcept {
  return abs(r.hi) < trig_coefficients<T>::tiny ? r.hi : sin_poly(r);
}

template <class T>
constexpr T cos_kernel(dword<T> r) noexcept {
  return abs(r.hi) < trig_coefficients<T>::tiny ? T(1) : cos_poly(r);
}

template <>
constexpr double sin_kernel<double>(dword<double> r) noexcept {
  return sincos_core<false, 0>(r.hi, r.lo);
}

template <>
constexpr double cos_kernel<double>(dword<double> r) noexcept {
  return sincos_core<false, 1>(r.hi, r.lo);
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

// Both kernels at once; each member equal to what sin_kernel / cos_kernel return (the double
// path shares the node look-up, which evaluates the same expressions).
template <class T>
constexpr sincos_result<T> sincos_kernel(dword<T> r) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    return sincos_core<false, 2>(r.hi, r.lo);
  } else {
    return {sin_kernel(r), cos_kernel(r)};
  }
}

}  // namespace detail

namespace math {

/// sin(x), x in radians. T is float (correctly rounded) or double (below 1 ULP for every finite x).
/// Example: `static_assert(rotkit::math::sin(0.0) == 0.0);`
template <class T>
constexpr T sin(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sin takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 0>(x, 0.0);
  } else {
    return detail::sinf_cr_auto<0>(x);
  }
}

/// cos(x), x in radians. T is float (correctly rounded) or double (below 1 ULP for every finite x).
/// Example: `static_assert(rotkit::math::cos(0.0) == 1.0);`
template <class T>
constexpr T cos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::cos takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 1>(x, 0.0);
  } else {
    return detail::sinf_cr_auto<1>(x);
  }
}

/// {sin(x), cos(x)} with one reduction; each equal to what sin(x) and cos(x) return.
/// Example: `static_assert(rotkit::math::sincos(0.0).cos == 1.0);`
template <class T>
constexpr sincos_result<T> sincos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sincos takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 2>(x, 0.0);
  } else {
    const detail::sincosf_cr_result r = detail::sincosf_cr_auto(x);
    return {r.sin, r.cos};
  }
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_SINCOS_HPP
