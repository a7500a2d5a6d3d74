// rotkit/angle.hpp — typed angles, modelled on std::chrono::duration.
//
// An angle<T, Unit> is a number of Unit (radian, degree, turn, gradian) held in T (float or
// double). The unit is part of the type, so a plain number is never taken for an angle and
// degrees are never taken for radians:
//
//   using namespace rotkit::literals;
//   constexpr rotkit::degrees<double> a = 30_deg;
//   constexpr rotkit::radians<double> b = a;            // same value type: implicit, rounded once
//   static_assert(rotkit::angle_cast<rotkit::turns<double>>(90_deg).value() == 0.25);
//   static_assert((370_deg).wrapped() == 10_deg);        // exact, in the angle's own unit
//
// Invariants and conventions (docs/conventions.md): positive angles turn counter-clockwise (2D)
// or by the right-hand rule (3D). Degrees, turns and gradians are reduced exactly in their own
// unit (x mod 360 is exact in binary floating point), which is what makes sin(30_deg) == 0.5.
#ifndef ROTKIT_ANGLE_HPP
#define ROTKIT_ANGLE_HPP

#include "config.hpp"

#include <cstdint>
#include <type_traits>

#include "detail/constants.hpp"
#include "detail/double_word.hpp"
#include "detail/float_bits.hpp"
#include "detail/parse_literal.hpp"
#include "detail/reduce.hpp"

namespace rotkit {

/// Units: tag types. `period` is the number of units in a full turn for the units in which a full
/// turn is an integer (exact reduction); radians have none.
struct radian {};
struct degree {
  static constexpr std::uint32_t period = 360;
};
struct turn {
  static constexpr std::uint32_t period = 1;
};
struct gradian {
  static constexpr std::uint32_t period = 400;
};

template <class T, class Unit>
class angle;

template <class T>
using radians = angle<T, radian>;
template <class T>
using degrees = angle<T, degree>;
template <class T>
using turns = angle<T, turn>;
template <class T>
using gradians = angle<T, gradian>;

template <class A>
struct is_angle : std::false_type {};
template <class T, class U>
struct is_angle<angle<T, U>> : std::true_type {};
template <class A>
inline constexpr bool is_angle_v = is_angle<A>::value;

namespace detail {

template <class T>
struct dependent_false : std::false_type {};

template <class Unit>
struct unit_traits {
  static constexpr bool known = false;
};
template <>
struct unit_traits<radian> {
  static constexpr bool known = true;
  static constexpr bool periodic = false;
};
template <>
struct unit_traits<degree> {
  static constexpr bool known = true;
  static constexpr bool periodic = true;
  template <class T>
  static constexpr dword<T> to_radians = constants<T>::pi_180;
  template <class T>
  static constexpr dword<T> from_radians = constants<T>::deg_per_rad;
};
template <>
struct unit_traits<gradian> {
  static constexpr bool known = true;
  static constexpr bool periodic = true;
  template <class T>
  static constexpr dword<T> to_radians = constants<T>::pi_200;
  template <class T>
  static constexpr dword<T> from_radians = constants<T>::grad_per_rad;
};
template <>
struct unit_traits<turn> {
  static constexpr bool known = true;
  static constexpr bool periodic = true;
  template <class T>
  static constexpr dword<T> to_radians = constants<T>::two_pi;
  template <class T>
  static constexpr dword<T> from_radians = constants<T>::turn_per_rad;
};

// a * num / den rounded once (to within a hair of correct rounding), for integer num, den and
// every finite a: scaled by a power of two at both ends of the range (see mul_rounded).
template <class T>
constexpr T mul_ratio(T a, std::uint32_t num, std::uint32_t den) noexcept {
  if (num == den || !is_finite(a) || detail::exactly_equal(a, T(0))) return a;
  const scaled<T> s = scale_for_products(a);
  const dword<T> p = two_prod(s.value, static_cast<T>(num));  // exact
  const T d = static_cast<T>(den);
  const T q = p.hi / d;
  const dword<T> qd = two_prod(q, d);  // exact
  const T corr = ((p.hi - qd.hi) - qd.lo + p.lo) / d;
  return scale_rounded(fast_two_sum(q, corr), s.e);
}

// Reaching this in a constant expression is the compile error; the name is the message: a finite
// angle whose value in the target unit or value type is beyond the largest finite number.
inline void angle_error_conversion_overflows() noexcept {}

template <class To, class From, class T>
constexpr T convert_unit_unchecked(T v) noexcept {
  if constexpr (std::is_same_v<To, From>) {
    return v;
  } else if constexpr (unit_traits<From>::periodic && unit_traits<To>::periodic) {
    return mul_ratio(v, To::period, From::period);
  } else if constexpr (std::is_same_v<From, radian>) {
    return mul_rounded(v, unit_traits<To>::template from_radians<T>);
  } else {
    return mul_rounded(v, unit_traits<From>::template to_radians<T>);
  }
}

// The value of an angle of unit From expressed in unit To, same T, rounded once. A finite value
// that overflows (e.g. the largest double radians in degrees) is the compile error
// angle_error_conversion_overflows in a constant expression and +-Inf at run time (made from the
// bits by scale_rounded: no FE_OVERFLOW).
template <class To, class From, class T>
constexpr T convert_unit(T v) noexcept {
  const T r = convert_unit_unchecked<To, From>(v);
  if (is_inf(r) && is_finite(v)) angle_error_conversion_overflows();
  return r;
}

// RN(x) in the narrower type N, for a double x: +-Inf beyond N's range, with
// angle_error_conversion_overflows in a constant expression (GCC and Clang would otherwise
// disagree: the conversion is undefined behaviour for a value outside the range of N).
// The limit is the midpoint between N's largest finite number and the next power of two,
// max + ulp(max)/2 = 2^(emax+1) - 2^(emax-P): from there on, round to nearest gives Inf (the
// midpoint itself rounds to even, which is Inf); below it, the largest finite number.
template <class N, class T>
constexpr N narrow_value(T x) noexcept {
  constexpr int emax = float_format<N>::max_exponent;
  constexpr T limit = pow2<T>(emax + 1) - pow2<T>(emax - float_format<N>::digits);
  if (is_finite(x) && !(abs(x) < limit)) {
    angle_error_conversion_overflows();
    return from_bits<N>(static_cast<bits_t<N>>(x < T(0) ? (sign_mask<N> | exponent_mask<N>) : exponent_mask<N>));
  }
  return static_cast<N>(x);
}

// Radians reduced into [-pi, pi): from x = q*pi/2 + r, choose the representative nearest zero.
template <class T>
constexpr T wrap_radians(T x) noexcept {
  if (!is_finite(x)) return is_nan(x) ? x : quiet_nan<T>();
  // Already in [-pi, pi)? RN(pi) is below pi for double (pi.lo > 0) and above it for float.
  constexpr dword<T> pi = constants<T>::pi;
  if (abs(x) < pi.hi || (exactly_equal(x, pi.hi) && pi.lo > T(0)) || (exactly_equal(x, -pi.hi) && pi.lo >= T(0)))
    return x;
  const quadrant_reduced<T> red = reduce_half_pi(x);
  // x = q*pi/2 + r (mod 2 pi), |r| <= pi/4: take k = q, q - 4 or, for q = 2, -2 when r >= 0.
  int k = (red.quadrant == 3u) ? -1 : static_cast<int>(red.quadrant);
  if (k == 2 && !(red.r.hi < T(0))) k = -2;
  const dword<T> base = mul(static_cast<T>(k), constants<T>::pi_2);
  const dword<T> s = two_sum(base.hi, red.r.hi);
  return s.hi + ((s.lo + base.lo) + red.r.lo);
}

}  // namespace detail

/// angle<T, Unit>: a quantity of Unit held in T (float or double).
///
/// Construction from a number is explicit (`radians<double>{1.0}`); there is no conversion to or
/// from plain numbers. Angles of the same T convert implicitly between units (rounded once, see
/// docs/conventions.md); changing T needs angle_cast. Arithmetic and comparisons need equal
/// units: write the conversion you mean.
template <class T, class Unit>
class angle {
  static_assert(detail::is_supported_float_v<T>,
                "rotkit: angle<T, Unit> holds float or double (fixed point has its own types)");
  static_assert(detail::unit_traits<Unit>::known, "rotkit: angle unit must be rotkit::radian, degree, turn or gradian");

 public:
  using value_type = T;
  using unit = Unit;

  constexpr angle() noexcept = default;
  constexpr explicit angle(T number) noexcept : v_(number) {}

  /// From another unit with the same value type (implicit, like chrono's lossless conversions:
  /// the value is rounded once).
  template <class U2, class = std::enable_if_t<!std::is_same_v<U2, Unit>>>
  constexpr angle(angle<T, U2> other) noexcept  // NOLINT(google-explicit-constructor)
      : v_(detail::convert_unit<Unit, U2>(other.value())) {}

  /// A wider floating type is not rounded silently: radians<float>{1.0} does not compile.
  template <class N, class = std::enable_if_t<std::is_floating_point_v<N> && (sizeof(N) > sizeof(T))>>
  constexpr explicit angle(N) noexcept = delete;

  /// The number in the angle's own unit.
  [[nodiscard]] constexpr T value() const noexcept { return v_; }

  /// The same angle in [-half turn, half turn) of its own unit. Exact for degrees, turns and
  /// gradians (every finite value); for radians, x mod 2 pi (exact, in [-pi, pi)) rounded once,
  /// so in the closed range [-RN(pi), RN(pi)] (in float RN(pi) > pi, and -RN(pi) can occur;
  /// docs/conventions.md). NaN/Inf give NaN.
  [[nodiscard]] constexpr angle wrapped() const noexcept {
    if constexpr (detail::unit_traits<Unit>::periodic) {
      if (!detail::is_finite(v_)) return angle{detail::is_nan(v_) ? v_ : detail::quiet_nan<T>()};
      return angle{detail::wrap_period(v_, Unit::period)};
    } else {
      return angle{detail::wrap_radians(v_)};
    }
  }
  /// Deprecated spelling of wrapped() (normalized() of the rotation types renormalises instead).
  [[deprecated("use wrapped() (on the rotation types normalized() renormalises)")]] [[nodiscard]] constexpr angle
  normalized() const noexcept {
    return wrapped();
  }

  constexpr angle operator+() const noexcept { return *this; }
  constexpr angle operator-() const noexcept { return angle{-v_}; }
  constexpr angle& operator+=(angle o) noexcept {
    v_ += o.v_;
    return *this;
  }
  constexpr angle& operator-=(angle o) noexcept {
    v_ -= o.v_;
    return *this;
  }
  constexpr angle& operator*=(T s) noexcept {
    v_ = ROTKIT_MUL(v_, s);
    return *this;
  }
  constexpr angle& operator/=(T s) noexcept {
    v_ /= s;
    return *this;
  }

 private:
  T v_{};
};

namespace detail {
// Scalars allowed next to an angle<T, U>: T itself and integers (the usual "2 * a"). Other
// floating types are refused rather than silently rounded or promoted.
template <class S, class T>
inline constexpr bool is_angle_scalar_v = std::is_same_v<S, T> || (std::is_integral_v<S> && !std::is_same_v<S, bool>);
}  // namespace detail

template <class T, class U>
constexpr angle<T, U> operator+(angle<T, U> a, angle<T, U> b) noexcept {
  return angle<T, U>{a.value() + b.value()};
}
template <class T, class U>
constexpr angle<T, U> operator-(angle<T, U> a, angle<T, U> b) noexcept {
  return angle<T, U>{a.value() - b.value()};
}
template <class T, class U1, class U2, class = std::enable_if_t<!std::is_same_v<U1, U2>>>
constexpr void operator+(angle<T, U1>, angle<T, U2>) noexcept {
  static_assert(detail::dependent_false<U1>::value,
                "rotkit: adding angles of different units; convert one first, e.g. degrees<double>(x)");
}
template <class T, class U1, class U2, class = std::enable_if_t<!std::is_same_v<U1, U2>>>
constexpr void operator-(angle<T, U1>, angle<T, U2>) noexcept {
  static_assert(detail::dependent_false<U1>::value,
                "rotkit: subtracting angles of different units; convert one first, e.g. degrees<double>(x)");
}
template <class T, class U, class S, class = std::enable_if_t<detail::is_angle_scalar_v<S, T>>>
constexpr angle<T, U> operator*(angle<T, U> a, S s) noexcept {
  return angle<T, U>{ROTKIT_MUL(a.value(), static_cast<T>(s))};
}
template <class T, class U, class S, class = std::enable_if_t<detail::is_angle_scalar_v<S, T>>>
constexpr angle<T, U> operator*(S s, angle<T, U> a) noexcept {
  return angle<T, U>{ROTKIT_MUL(static_cast<T>(s), a.value())};
}
template <class T, class U, class S, class = std::enable_if_t<detail::is_angle_scalar_v<S, T>>>
constexpr angle<T, U> operator/(angle<T, U> a, S s) noexcept {
  return angle<T, U>{a.value() / static_cast<T>(s)};
}
/// The ratio of two angles of the same unit: a plain number.
template <class T, class U>
constexpr T operator/(angle<T, U> a, angle<T, U> b) noexcept {
  return a.value() / b.value();
}

template <class T, class U>
constexpr bool operator==(angle<T, U> a, angle<T, U> b) noexcept {
  // NaN first: == is a quiet comparison (IEEE 754 5.11), but < on a NaN raises FE_INVALID.
  return !detail::is_nan(a.value()) && !detail::is_nan(b.value()) && !(a.value() < b.value()) &&
         !(b.value() < a.value());
}
template <class T, class U>
constexpr bool operator!=(angle<T, U> a, angle<T, U> b) noexcept {
  return !(a == b);
}
template <class T, class U>
constexpr bool operator<(angle<T, U> a, angle<T, U> b) noexcept {
  return a.value() < b.value();
}
template <class T, class U>
constexpr bool operator>(angle<T, U> a, angle<T, U> b) noexcept {
  return b.value() < a.value();
}
template <class T, class U>
constexpr bool operator<=(angle<T, U> a, angle<T, U> b) noexcept {
  return !(b.value() < a.value()) && !detail::is_nan(a.value()) && !detail::is_nan(b.value());
}
template <class T, class U>
constexpr bool operator>=(angle<T, U> a, angle<T, U> b) noexcept {
  return b <= a;
}

/// angle_cast<To>(a): explicit conversion to another value type and/or unit. The unit is
/// converted in the wider of the two value types, then rounded once to To's value type. A finite
/// angle whose result is beyond the largest finite number of To's value type (e.g. 1e300 rad to
/// radians<float>, or the largest double in radians to degrees) is the compile error
/// angle_error_conversion_overflows in a constant expression, on GCC and Clang alike, and +-Inf
/// at run time (raising no floating-point exception).
template <class To, class T, class U>
[[nodiscard]] constexpr To angle_cast(angle<T, U> a) noexcept {
  static_assert(is_angle_v<To>, "rotkit: angle_cast<To> needs an angle type, e.g. angle_cast<radians<float>>(a)");
  using T2 = typename To::value_type;
  using U2 = typename To::unit;
  if constexpr (sizeof(T2) >= sizeof(T)) {
    return To{detail::convert_unit<U2, U>(static_cast<T2>(a.value()))};
  } else {
    return To{detail::narrow_value<T2>(detail::convert_unit<U2, U>(a.value()))};
  }
}

/// Literals: `_rad _deg _turn _grad` give double angles, `_radf _degf _turnf _gradf` float ones,
/// from integer and floating literals alike. The literal's characters are converted by rotkit
/// itself, correctly rounded to the target type (no long double on the way).
namespace literals {
template <char... Cs>
constexpr radians<double> operator""_rad() noexcept {
  return radians<double>{detail::literal_value<double, Cs...>};
}
template <char... Cs>
constexpr degrees<double> operator""_deg() noexcept {
  return degrees<double>{detail::literal_value<double, Cs...>};
}
template <char... Cs>
constexpr turns<double> operator""_turn() noexcept {
  return turns<double>{detail::literal_value<double, Cs...>};
}
template <char... Cs>
constexpr gradians<double> operator""_grad() noexcept {
  return gradians<double>{detail::literal_value<double, Cs...>};
}
template <char... Cs>
constexpr radians<float> operator""_radf() noexcept {
  return radians<float>{detail::literal_value<float, Cs...>};
}
template <char... Cs>
constexpr degrees<float> operator""_degf() noexcept {
  return degrees<float>{detail::literal_value<float, Cs...>};
}
template <char... Cs>
constexpr turns<float> operator""_turnf() noexcept {
  return turns<float>{detail::literal_value<float, Cs...>};
}
template <char... Cs>
constexpr gradians<float> operator""_gradf() noexcept {
  return gradians<float>{detail::literal_value<float, Cs...>};
}
}  // namespace literals

}  // namespace rotkit

#endif  // ROTKIT_ANGLE_HPP
