// rotkit/boost_units.hpp — Boost.Units plane-angle quantities as rotkit angles, keeping the unit.
//
// Optional bridge: the core never includes this header, and only this header includes Boost. With
// it, every rotkit function taking an angle also takes a boost::units::quantity of plane-angle
// dimension, converted to the rotkit angle of the same unit and the same number, so a degree
// quantity gets rotkit's exact degree reduction (it is never turned into radians on the way):
//
//   #include <rotkit/boost_units.hpp>
//   namespace bu = boost::units;
//   static_assert(rotkit::sin(90.0 * bu::degree::degrees) == 1.0);           // exact
//   constexpr rotkit::degrees<double> d = rotkit::from_boost(30.0 * bu::degree::degrees);
//   constexpr auto q = rotkit::to_boost(rotkit::turns<double>{0.25});         // 0.25 revolution
//   constexpr auto r = rotkit::make_rotation2(0.25 * bu::revolution::revolutions);
//   constexpr auto z = rotkit::rot_z(100.0 * bu::gradian::gradians);
//   using namespace rotkit::literals;
//   constexpr auto s = 30_deg + rotkit::from_boost(60.0 * bu::degree::degrees);  // explicit
//
// Why not Boost's own conversions: Boost 1.74 converts degrees and gradians to radians (and to
// each other, through radians) with 6.28318530718/360 and /400, 12 digits of 2 pi, an error of
// about 7e-14 relative:
// quantity<si::plane_angle>(180.0 * degree::degrees) is 3.14159265359, 466 ulp from pi, and
// 90 degrees become 99.999999999999986 gradians. rotkit never goes through them.
//
// What is provided (all constexpr and noexcept; call them qualified, rotkit::sin(q): when
// <boost/units/cmath.hpp> is included, an unqualified sin(q) finds boost::units::sin by ADL, a
// better match, which converts through radians and returns a Boost dimensionless quantity):
//
//   from_boost(q)      the rotkit angle with q's value type and q's unit, the same number:
//                        radian (si::plane_angle)       -> radians<T>
//                        degree (degree::plane_angle)   -> degrees<T>
//                        gradian (gradian::plane_angle) -> gradians<T>
//                        revolution (revolution::...)   -> turns<T>
//                        arcminute, arcsecond           -> degrees<T>, value / 60 or / 3600
//                      rotkit has no arcminute or arcsecond unit: those are divided into degrees,
//                      rounded once (the correctly rounded x / 60 or x / 3600), so exact whenever
//                      the number of degrees is representable (5400 arcmin -> 90 deg, 30 arcmin
//                      -> 0.5 deg), and then take the exact degree path. to_boost gives degrees.
//   to_boost(a)        the Boost quantity of the matching unit, the same number: radians<T> ->
//                      quantity<si::plane_angle, T>, degrees<T> -> quantity<degree::plane_angle, T>,
//                      gradians<T> -> gradian::plane_angle, turns<T> -> revolution::plane_angle.
//                      from_boost(to_boost(a)) is a (same type, same bits); to_boost(from_boost(q))
//                      is q for those four units.
//   sin(q), cos(q), sincos(q), rot_x(q), rot_y(q), rot_z(q), angle_cast<To>(q)
//                      the same function of from_boost(q).
//   make_rotation2(q)  rotation2<T>(from_boost(q)); rotation2's constructor takes rotkit angles
//                      only and cannot deduce from a quantity, hence the helper.
//   is_boost_angle_v<Q>  true when from_boost accepts a Q (SFINAE-friendly).
//
// A unit "matches" when it is made of exactly one of the base units above, to the power 1 and
// unscaled: the named systems' plane_angle units, BaseUnit::unit_type (arcminute_base_unit's
// included), any homogeneous system whose plane-angle base unit is one of them, and results of
// arithmetic such as (q * si::meters) / si::meters. Anything else of plane-angle dimension
// (milli * si::radians, degree^2 / radian, a user's own angle base unit) and value types other
// than float and double (90 * degree::degrees holds an int) are compile errors that say so.
//
// Compile errors, as static_asserts that lead the diagnostics:
//   * a quantity of any other dimension (si::length, dimensionless, ...) passed to these
//     functions or added to / subtracted from a rotkit angle: "rotkit: a Boost.Units quantity of
//     dimension other than plane angle cannot be used as an angle";
//   * a rotkit angle plus or minus a Boost angle quantity: there is no implicit mixing, the
//     message says to write a + rotkit::from_boost(q).
// The message is the first diagnostic on GCC and Clang. The rejecting overloads deduce their
// return type to get there, so they are not SFINAE-detectable: a decltype or std::is_invocable of
// such a call is itself the error. Generic code tests rotkit::is_boost_angle_v<Q> first. Arguments
// that are not Boost quantities at all (a Boost unit, a plain number) match no overload here.
//
// Constant evaluation (checked with GCC 12 and Clang 19, C++17/20/23): Boost 1.74 marks
// quantity's constructors, value(), from_value(), number * unit (90.0 * degree::degrees), the
// unit constants and same-unit +, -, ==, < BOOST_CONSTEXPR (constexpr since C++11; compound
// assignments since C++14), and they are constant expressions. So are its unit conversions
// (quantity<si::plane_angle>(q) from degrees), though inexact as above. Not constant:
// boost::units::sin/cos/... of <boost/units/cmath.hpp>, which call std::sin (GCC folds them
// as builtins, Clang does not). This header needs only from_value(), value() and copies.
#ifndef ROTKIT_BOOST_UNITS_HPP
#define ROTKIT_BOOST_UNITS_HPP

#include "config.hpp"

#include <cstdint>
#include <type_traits>

// Boost's headers are not clean under rotkit's warning flags (old-style casts in its MPL
// assertions, sign conversions). From /usr/include, or any -isystem directory, they are system
// headers and stay quiet; for a Boost found through a plain -I, silence them here, and only them.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#include <boost/units/base_units/angle/arcminute.hpp>
#include <boost/units/base_units/angle/arcsecond.hpp>
#include <boost/units/base_units/angle/degree.hpp>
#include <boost/units/base_units/angle/gradian.hpp>
#include <boost/units/base_units/angle/radian.hpp>
#include <boost/units/base_units/angle/revolution.hpp>
#include <boost/units/heterogeneous_system.hpp>
#include <boost/units/homogeneous_system.hpp>
#include <boost/units/physical_dimensions/plane_angle.hpp>
#include <boost/units/quantity.hpp>
#include <boost/units/static_rational.hpp>
#include <boost/units/systems/angle/degrees.hpp>
#include <boost/units/systems/angle/gradians.hpp>
#include <boost/units/systems/angle/revolutions.hpp>
#include <boost/units/systems/si/plane_angle.hpp>
#include <boost/units/unit.hpp>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "rotkit.hpp"

namespace rotkit {
namespace detail {
namespace boost_bridge {

namespace bu = ::boost::units;

// A Boost unit whose dimension is plane angle (whatever its system).
template <class BoostUnit>
struct is_plane_angle_unit : std::false_type {};
template <class Dim, class System, class Enable>
struct is_plane_angle_unit<bu::unit<Dim, System, Enable>> : std::is_same<Dim, bu::plane_angle_dimension> {};
template <class BoostUnit>
inline constexpr bool is_plane_angle_unit_v = is_plane_angle_unit<BoostUnit>::value;

// The Boost base units rotkit maps: the rotkit unit, and the divisor from the Boost number to the
// rotkit number (arcminutes and arcseconds become degrees).
template <class BaseUnit>
struct base_unit_map {
  static constexpr bool known = false;
};
template <class Unit, std::uint32_t Divisor = 1>
struct base_unit_mapping {
  static constexpr bool known = true;
  using unit = Unit;
  static constexpr std::uint32_t divisor = Divisor;
};
template <>
struct base_unit_map<bu::angle::radian_base_unit> : base_unit_mapping<radian> {};
template <>
struct base_unit_map<bu::angle::degree_base_unit> : base_unit_mapping<degree> {};
template <>
struct base_unit_map<bu::angle::gradian_base_unit> : base_unit_mapping<gradian> {};
template <>
struct base_unit_map<bu::angle::revolution_base_unit> : base_unit_mapping<turn> {};
template <>
struct base_unit_map<bu::angle::arcminute_base_unit> : base_unit_mapping<degree, 60> {};
template <>
struct base_unit_map<bu::angle::arcsecond_base_unit> : base_unit_mapping<degree, 3600> {};

// In a homogeneous system's list of base units: the base units of plane-angle dimension.
template <class List>
struct find_angle_base {
  static constexpr int count = 0;
  using type = void;
};
template <class Item, class Next>
struct find_angle_base<bu::list<Item, Next>> {
  static constexpr bool here = std::is_same_v<typename Item::dimension_type, bu::plane_angle_dimension>;
  static constexpr int count = find_angle_base<Next>::count + (here ? 1 : 0);
  using type = std::conditional_t<here, Item, typename find_angle_base<Next>::type>;
};

// The one base unit (power 1, no scale) a Boost unit of plane angle is made of, or void.
template <class BoostUnit>
struct single_base_unit {
  using type = void;
};
template <class List>
struct single_base_unit<bu::unit<bu::plane_angle_dimension, bu::homogeneous_system<List>>> {
  using type = std::conditional_t<find_angle_base<List>::count == 1, typename find_angle_base<List>::type, void>;
};
template <class BaseUnit>
struct single_base_unit<
    bu::unit<bu::plane_angle_dimension,
             bu::heterogeneous_system<bu::heterogeneous_system_impl<
                 bu::list<bu::heterogeneous_system_dim<BaseUnit, bu::static_rational<1>>, bu::dimensionless_type>,
                 bu::plane_angle_dimension, bu::no_scale>>>> {
  using type = BaseUnit;
};

template <class BoostUnit>
using mapping = base_unit_map<typename single_base_unit<BoostUnit>::type>;

template <class BoostUnit, class Y>
inline constexpr bool supported_v =
    is_plane_angle_unit_v<BoostUnit> && mapping<BoostUnit>::known && is_supported_float_v<Y>;

// The rotkit angle for quantity<BoostUnit, Y> of plane-angle dimension. Instantiated in the
// return types of the accepting overloads, so its messages come first.
template <class BoostUnit, class Y, bool = supported_v<BoostUnit, Y>>
struct checked {
  static_assert(mapping<BoostUnit>::known,
                "rotkit: this Boost.Units plane-angle unit has no rotkit counterpart; rotkit maps radian "
                "(si::plane_angle), degree, gradian, revolution, arcminute and arcsecond, each alone and "
                "unscaled: convert the quantity to one of those first");
  static_assert(is_supported_float_v<Y>,
                "rotkit: a Boost.Units angle quantity must hold float or double, like rotkit angles; "
                "write 90.0 * degree::degrees, not 90 * degree::degrees, or convert the value type");
  using type = radians<double>;  // placeholder after the error, to keep the diagnostics short
  using value_type = double;
  static constexpr std::uint32_t divisor = 1;
};
template <class BoostUnit, class Y>
struct checked<BoostUnit, Y, true> {
  using type = angle<Y, typename mapping<BoostUnit>::unit>;
  using value_type = Y;
  static constexpr std::uint32_t divisor = mapping<BoostUnit>::divisor;
};

// The Boost unit to_boost gives for each rotkit unit.
template <class Unit>
struct boost_unit_of;
template <>
struct boost_unit_of<radian> {
  using type = bu::si::plane_angle;
};
template <>
struct boost_unit_of<degree> {
  using type = bu::degree::plane_angle;
};
template <>
struct boost_unit_of<gradian> {
  using type = bu::gradian::plane_angle;
};
template <>
struct boost_unit_of<turn> {
  using type = bu::revolution::plane_angle;
};

template <class BoostUnit>
using if_angle = std::enable_if_t<is_plane_angle_unit_v<BoostUnit>, int>;
template <class BoostUnit>
using if_not_angle = std::enable_if_t<!is_plane_angle_unit_v<BoostUnit>, int>;

}  // namespace boost_bridge

#define ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE \
  "rotkit: a Boost.Units quantity of dimension other than plane angle cannot be used as an angle"
#define ROTKIT_DETAIL_BOOST_MIXED(op)                                  \
  "rotkit: a rotkit angle " op                                         \
  " a Boost.Units angle quantity needs an explicit conversion; write " \
  "a " op " rotkit::from_boost(q), or rotkit::to_boost(a) " op " q for a Boost result"

}  // namespace detail

/// is_boost_angle_v<Q>: Q is a boost::units::quantity that from_boost accepts (plane-angle
/// dimension, a unit rotkit maps, float or double).
template <class Q>
struct is_boost_angle : std::false_type {};
template <class BoostUnit, class Y>
struct is_boost_angle<boost::units::quantity<BoostUnit, Y>>
    : std::bool_constant<detail::boost_bridge::supported_v<BoostUnit, Y>> {};
template <class Q>
inline constexpr bool is_boost_angle_v = is_boost_angle<Q>::value;

/// from_boost(q): the rotkit angle of q's unit and value type holding q's number (arcminutes and
/// arcseconds: degrees, x / 60 or x / 3600 correctly rounded). Constexpr.
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr typename detail::boost_bridge::checked<BoostUnit, Y>::type from_boost(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  using checked = detail::boost_bridge::checked<BoostUnit, Y>;
  using result = typename checked::type;
  using value_type = typename checked::value_type;
  constexpr std::uint32_t divisor = checked::divisor;
  if constexpr (divisor == 1) {
    return result{static_cast<value_type>(q.value())};
  } else {
    return result{detail::mul_ratio(static_cast<value_type>(q.value()), 1u, divisor)};
  }
}

/// to_boost(a): the Boost.Units quantity of a's unit holding a's number. Exact and constexpr.
template <class T, class U>
[[nodiscard]] constexpr boost::units::quantity<typename detail::boost_bridge::boost_unit_of<U>::type, T> to_boost(
    angle<T, U> a) noexcept {
  return boost::units::quantity<typename detail::boost_bridge::boost_unit_of<U>::type, T>::from_value(a.value());
}

/// sin, cos, sincos of a Boost angle quantity: those of from_boost(q), in q's own unit.
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
constexpr typename detail::boost_bridge::checked<BoostUnit, Y>::value_type sin(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return sin(from_boost(q));
}
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
constexpr typename detail::boost_bridge::checked<BoostUnit, Y>::value_type cos(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return cos(from_boost(q));
}
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
constexpr sincos_result<typename detail::boost_bridge::checked<BoostUnit, Y>::value_type> sincos(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return sincos(from_boost(q));
}

/// Principal-axis rotations by a Boost angle quantity.
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr axis_rotation<axis::x, typename detail::boost_bridge::checked<BoostUnit, Y>::value_type> rot_x(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return rot_x(from_boost(q));
}
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr axis_rotation<axis::y, typename detail::boost_bridge::checked<BoostUnit, Y>::value_type> rot_y(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return rot_y(from_boost(q));
}
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr axis_rotation<axis::z, typename detail::boost_bridge::checked<BoostUnit, Y>::value_type> rot_z(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return rot_z(from_boost(q));
}

/// make_rotation2(q): rotation2<T>(from_boost(q)), the plane rotation by a Boost angle quantity.
template <class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr rotation2<typename detail::boost_bridge::checked<BoostUnit, Y>::value_type> make_rotation2(
    const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  return rotation2<typename detail::boost_bridge::checked<BoostUnit, Y>::value_type>(from_boost(q));
}

/// angle_cast<To>(q): angle_cast<To>(from_boost(q)).
template <class To, class BoostUnit, class Y, detail::boost_bridge::if_angle<BoostUnit> = 0>
[[nodiscard]] constexpr To angle_cast(const boost::units::quantity<BoostUnit, Y>& q) noexcept {
  static_assert(is_angle_v<To>, "rotkit: angle_cast<To> needs an angle type, e.g. angle_cast<radians<float>>(q)");
  return angle_cast<To>(from_boost(q));
}

// Quantities of other dimensions: say so instead of "no matching function". The return type is
// deduced, so the body (the static_assert) is instantiated at the call, before the caller's own
// use of the result is checked: the message leads on GCC as on Clang. The price: these overloads
// are not SFINAE-detectable (a decltype of such a call is the error); test is_boost_angle_v<Q>.
#define ROTKIT_DETAIL_BOOST_REJECT(fn)                                                   \
  template <class BoostUnit, class Y, detail::boost_bridge::if_not_angle<BoostUnit> = 0> \
  constexpr auto fn(const boost::units::quantity<BoostUnit, Y>&) noexcept {              \
    static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE);  \
  }
ROTKIT_DETAIL_BOOST_REJECT(from_boost)
ROTKIT_DETAIL_BOOST_REJECT(sin)
ROTKIT_DETAIL_BOOST_REJECT(cos)
ROTKIT_DETAIL_BOOST_REJECT(sincos)
ROTKIT_DETAIL_BOOST_REJECT(rot_x)
ROTKIT_DETAIL_BOOST_REJECT(rot_y)
ROTKIT_DETAIL_BOOST_REJECT(rot_z)
ROTKIT_DETAIL_BOOST_REJECT(make_rotation2)
#undef ROTKIT_DETAIL_BOOST_REJECT

template <class To, class BoostUnit, class Y, detail::boost_bridge::if_not_angle<BoostUnit> = 0>
constexpr auto angle_cast(const boost::units::quantity<BoostUnit, Y>&) noexcept {
  static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE);
}

// A rotkit angle plus or minus a Boost quantity: never implicit. Another dimension is refused
// for what it is; a Boost angle asks for from_boost. Deduced return types, as above.
#define ROTKIT_DETAIL_BOOST_MIXED_OP(op, name)                                               \
  template <class T, class U, class BU, class Y, detail::boost_bridge::if_not_angle<BU> = 0> \
  constexpr auto operator op(angle<T, U>, const boost::units::quantity<BU, Y>&) noexcept {   \
    static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE);      \
  }                                                                                          \
  template <class T, class U, class BU, class Y, detail::boost_bridge::if_not_angle<BU> = 0> \
  constexpr auto operator op(const boost::units::quantity<BU, Y>&, angle<T, U>) noexcept {   \
    static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE);      \
  }                                                                                          \
  template <class T, class U, class BU, class Y, detail::boost_bridge::if_angle<BU> = 0>     \
  constexpr auto operator op(angle<T, U>, const boost::units::quantity<BU, Y>&) noexcept {   \
    static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_MIXED(name));       \
  }                                                                                          \
  template <class T, class U, class BU, class Y, detail::boost_bridge::if_angle<BU> = 0>     \
  constexpr auto operator op(const boost::units::quantity<BU, Y>&, angle<T, U>) noexcept {   \
    static_assert(detail::dependent_false<Y>::value, ROTKIT_DETAIL_BOOST_MIXED(name));       \
  }
ROTKIT_DETAIL_BOOST_MIXED_OP(+, "+")
ROTKIT_DETAIL_BOOST_MIXED_OP(-, "-")
#undef ROTKIT_DETAIL_BOOST_MIXED_OP
#undef ROTKIT_DETAIL_BOOST_MIXED
#undef ROTKIT_DETAIL_BOOST_NOT_AN_ANGLE

}  // namespace rotkit

#endif  // ROTKIT_BOOST_UNITS_HPP
