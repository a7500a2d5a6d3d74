// Compile-time tests of rotkit/boost_units.hpp: Boost.Units plane-angle quantities as rotkit
// angles, keeping their unit. Namespace-scope static_asserts only: compiling is passing.
// covers: REQ-API-14
#include <rotkit/boost_units.hpp>

#include <boost/units/systems/si/length.hpp>
#include <boost/units/systems/si/prefixes.hpp>
#include <type_traits>
#include <utility>

#include "test_tools.h"

namespace {
using rotkit_test::bits_of;

namespace bu = boost::units;
using namespace rotkit::literals;
using rotkit::degrees;
using rotkit::gradians;
using rotkit::radians;
using rotkit::turns;

using q_rad = bu::quantity<bu::si::plane_angle, double>;
using q_deg = bu::quantity<bu::degree::plane_angle, double>;
using q_grad = bu::quantity<bu::gradian::plane_angle, double>;
using q_rev = bu::quantity<bu::revolution::plane_angle, double>;
using q_degf = bu::quantity<bu::degree::plane_angle, float>;
using q_radf = bu::quantity<bu::si::plane_angle, float>;
using u_arcmin = bu::angle::arcminute_base_unit::unit_type;
using u_arcsec = bu::angle::arcsecond_base_unit::unit_type;
using q_arcmin = bu::quantity<u_arcmin, double>;
using q_arcsec = bu::quantity<u_arcsec, double>;
using q_length = bu::quantity<bu::si::length, double>;
using q_dimensionless = bu::quantity<bu::si::dimensionless, double>;

// ---------------------------------------------------------------------------------------------
// Boost.Units 1.74 in constant expressions: the parts the bridge relies on
// ---------------------------------------------------------------------------------------------

constexpr q_deg ninety_deg = 90.0 * bu::degree::degrees;  // number * unit constant
static_assert(ninety_deg.value() == 90.0);
static_assert(q_rev::from_value(0.25).value() == 0.25);
static_assert((ninety_deg + ninety_deg).value() == 180.0);
static_assert(ninety_deg == q_deg::from_value(90.0));
static_assert(bu::quantity<bu::gradian::plane_angle, float>::from_value(100.0f).value() == 100.0f);

// ---------------------------------------------------------------------------------------------
// from_boost: the rotkit angle of the same unit, value type and number
// ---------------------------------------------------------------------------------------------

static_assert(std::is_same_v<decltype(rotkit::from_boost(q_rad{})), radians<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_deg{})), degrees<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_grad{})), gradians<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_rev{})), turns<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_degf{})), degrees<float>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_radf{})), radians<float>>);

static_assert(rotkit::from_boost(1.0 * bu::si::radians) == 1_rad);
static_assert(rotkit::from_boost(30.0 * bu::degree::degrees) == 30_deg);
static_assert(rotkit::from_boost(50.0 * bu::gradian::gradians) == 50_grad);
static_assert(rotkit::from_boost(0.25 * bu::revolution::revolutions) == 0.25_turn);
static_assert(rotkit::from_boost(0.1f * bu::degree::degrees) == 0.1_degf);
static_assert(rotkit::from_boost(q_rad::from_value(0.1)).value() == 0.1);  // same number, not reconverted

// Other spellings of the same units: BaseUnit::unit_type, and arithmetic that cancels a length.
static_assert(std::is_same_v<decltype(rotkit::from_boost(bu::quantity<bu::angle::degree_base_unit::unit_type>{})),
                             degrees<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(bu::quantity<bu::angle::radian_base_unit::unit_type>{})),
                             radians<double>>);
static_assert(rotkit::from_boost(2.0 * bu::angle::revolution_base_unit::unit_type{}) == 2_turn);
// A user's homogeneous system with degrees for angles (and meters for lengths).
using survey_system = bu::make_system<bu::si::meter_base_unit, bu::angle::degree_base_unit>::type;
using survey_angle = bu::unit<bu::plane_angle_dimension, survey_system>;
static_assert(std::is_same_v<decltype(rotkit::from_boost(bu::quantity<survey_angle>{})), degrees<double>>);
static_assert(rotkit::from_boost(45.0 * survey_angle{}) == 45_deg);
constexpr auto deg_via_length = (3.0 * bu::si::meters * bu::degree::degrees) / (1.5 * bu::si::meters);
static_assert(!std::is_same_v<std::remove_const_t<decltype(deg_via_length)>, q_deg>);  // a heterogeneous unit
static_assert(rotkit::from_boost(deg_via_length) == 2_deg);

// Arcminutes and arcseconds: degrees, divided once, exact when the degrees are representable.
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_arcmin{})), degrees<double>>);
static_assert(std::is_same_v<decltype(rotkit::from_boost(q_arcsec{})), degrees<double>>);
static_assert(rotkit::from_boost(5400.0 * u_arcmin{}) == 90_deg);
static_assert(rotkit::from_boost(30.0 * u_arcmin{}) == 0.5_deg);
static_assert(rotkit::from_boost(3600.0 * u_arcsec{}) == 1_deg);
static_assert(rotkit::from_boost(-324000.0 * u_arcsec{}) == -90_deg);
static_assert(rotkit::from_boost(1.0 * u_arcmin{}).value() == 1.0 / 60.0);  // correctly rounded
static_assert(rotkit::from_boost(1.0f * u_arcsec{}).value() == 1.0f / 3600.0f);
static_assert(rotkit::sin(5400.0 * u_arcmin{}) == 1.0);

// The sign of zero survives.
static_assert(bits_of(rotkit::from_boost(-0.0 * bu::degree::degrees).value()) == bits_of(-0.0));
static_assert(bits_of(rotkit::from_boost(-0.0 * u_arcmin{}).value()) == bits_of(-0.0));

// ---------------------------------------------------------------------------------------------
// to_boost: the Boost quantity of the matching unit
// ---------------------------------------------------------------------------------------------

static_assert(std::is_same_v<decltype(rotkit::to_boost(1_rad)), q_rad>);
static_assert(std::is_same_v<decltype(rotkit::to_boost(1_deg)), q_deg>);
static_assert(std::is_same_v<decltype(rotkit::to_boost(1_grad)), q_grad>);
static_assert(std::is_same_v<decltype(rotkit::to_boost(1_turn)), q_rev>);
static_assert(std::is_same_v<decltype(rotkit::to_boost(1_degf)), q_degf>);
static_assert(rotkit::to_boost(30_deg).value() == 30.0);
static_assert(rotkit::to_boost(0.75_turnf).value() == 0.75f);
static_assert(rotkit::to_boost(30_deg) == 30.0 * bu::degree::degrees);

// ---------------------------------------------------------------------------------------------
// Round trips, per unit: same type, same bits
// ---------------------------------------------------------------------------------------------

template <class A>
constexpr bool angle_round_trip(A a) noexcept {
  const auto back = rotkit::from_boost(rotkit::to_boost(a));
  return std::is_same_v<decltype(back), const A> && bits_of(back.value()) == bits_of(a.value());
}
static_assert(angle_round_trip(0.1_rad));
static_assert(angle_round_trip(-1e300_rad));
static_assert(angle_round_trip(30_deg));
static_assert(angle_round_trip(-0.0_deg));
static_assert(angle_round_trip(123.456_grad));
static_assert(angle_round_trip(0.1_turn));
static_assert(angle_round_trip(0.1_radf));
static_assert(angle_round_trip(1e-40_degf));  // subnormal
static_assert(angle_round_trip(7.5_gradf));
static_assert(angle_round_trip(3.0_turnf));

template <class Q>
constexpr bool quantity_round_trip(Q q) noexcept {
  const auto back = rotkit::to_boost(rotkit::from_boost(q));
  return std::is_same_v<decltype(back), const Q> && bits_of(back.value()) == bits_of(q.value());
}
static_assert(quantity_round_trip(0.1 * bu::si::radians));
static_assert(quantity_round_trip(1e17 * bu::degree::degrees));
static_assert(quantity_round_trip(-0.0 * bu::gradian::gradians));
static_assert(quantity_round_trip(0.3 * bu::revolution::revolutions));
static_assert(quantity_round_trip(0.3f * bu::si::radians));
static_assert(quantity_round_trip(45.0f * bu::degree::degrees));

// ---------------------------------------------------------------------------------------------
// sin, cos, sincos: the exact path of the quantity's own unit
// ---------------------------------------------------------------------------------------------

static_assert(rotkit::sin(90.0 * bu::degree::degrees) == 1.0);
static_assert(rotkit::cos(90.0 * bu::degree::degrees) == 0.0);
static_assert(rotkit::sin(30.0 * bu::degree::degrees) == 0.5);
static_assert(rotkit::sin(45.0 * bu::degree::degrees) == 0x1.6a09e667f3bcdp-1);
static_assert(rotkit::cos(1e17 * bu::degree::degrees) == rotkit::cos(1e17_deg));
static_assert(rotkit::sin(100.0 * bu::gradian::gradians) == 1.0);
static_assert(rotkit::cos(200.0 * bu::gradian::gradians) == -1.0);
static_assert(rotkit::sin(0.25 * bu::revolution::revolutions) == 1.0);
static_assert(rotkit::cos(0.5 * bu::revolution::revolutions) == -1.0);
static_assert(rotkit::sin(1.0 * bu::si::radians) == rotkit::sin(1_rad));
static_assert(rotkit::cos(0.5 * bu::si::radians) == rotkit::cos(0.5_rad));
static_assert(rotkit::sincos(30.0 * bu::degree::degrees).sin == 0.5);
static_assert(rotkit::sincos(60.0 * bu::degree::degrees).cos == 0.5);
static_assert(rotkit::sincos(2.0 * bu::si::radians).sin == rotkit::sincos(2_rad).sin);

// Float quantities give floats.
static_assert(std::is_same_v<decltype(rotkit::sin(q_degf{})), float>);
static_assert(std::is_same_v<decltype(rotkit::sincos(q_radf{})), rotkit::sincos_result<float>>);
static_assert(rotkit::sin(90.0f * bu::degree::degrees) == 1.0f);
static_assert(rotkit::cos(0.5f * bu::revolution::revolutions) == -1.0f);

// The unit is kept: 180 degrees is not taken through radians (where sin(pi) is not 0).
static_assert(rotkit::sin(180.0 * bu::degree::degrees) == 0.0);
static_assert(bits_of(rotkit::sin(180.0 * bu::degree::degrees)) == bits_of(rotkit::sin(180_deg)));
static_assert(rotkit::sin(radians<double>(180_deg)) != 0.0);
static_assert(rotkit::cos(270.0 * bu::degree::degrees) == 0.0);
static_assert(bits_of(rotkit::sin(-0.0 * bu::degree::degrees)) == bits_of(-0.0));

// ---------------------------------------------------------------------------------------------
// Rotations from Boost angles equal rotations from rotkit literals
// ---------------------------------------------------------------------------------------------

static_assert(std::is_same_v<decltype(rotkit::rot_x(q_deg{})), rotkit::axis_rotation<rotkit::axis::x, double>>);
static_assert(std::is_same_v<decltype(rotkit::rot_z(q_degf{})), rotkit::axis_rotation<rotkit::axis::z, float>>);
static_assert(rotkit::rot_x(30.0 * bu::degree::degrees) == rotkit::rot_x(30_deg));
static_assert(rotkit::rot_y(50.0 * bu::gradian::gradians) == rotkit::rot_y(50_grad));
static_assert(rotkit::rot_z(0.25 * bu::revolution::revolutions) == rotkit::rot_z(0.25_turn));
static_assert(rotkit::rot_z(0.7 * bu::si::radians) == rotkit::rot_z(0.7_rad));
static_assert(rotkit::rot_z(90.0 * bu::degree::degrees).matrix() == rotkit::mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
static_assert(rotkit::rot_x(5400.0 * u_arcmin{}) == rotkit::rot_x(90_deg));
static_assert(rotkit::rot_x(90.0f * bu::degree::degrees) == rotkit::rot_x(90_degf));

static_assert(std::is_same_v<decltype(rotkit::make_rotation2(q_deg{})), rotkit::rotation2<double>>);
static_assert(std::is_same_v<decltype(rotkit::make_rotation2(q_radf{})), rotkit::rotation2<float>>);
static_assert(rotkit::make_rotation2(90.0 * bu::degree::degrees) == rotkit::rotation2(90_deg));
static_assert(rotkit::make_rotation2(90.0 * bu::degree::degrees).matrix() == rotkit::mat2<double>{0, -1, 1, 0});
static_assert(rotkit::make_rotation2(0.1 * bu::revolution::revolutions) == rotkit::rotation2(0.1_turn));
static_assert(rotkit::make_rotation2(1.0 * bu::si::radians) == rotkit::rotation2(1_rad));
static_assert(rotkit::make_rotation2(-30.0f * bu::degree::degrees) == rotkit::rotation2(-30_degf));

// ---------------------------------------------------------------------------------------------
// angle_cast and explicit mixed arithmetic
// ---------------------------------------------------------------------------------------------

static_assert(std::is_same_v<decltype(rotkit::angle_cast<radians<float>>(q_deg{})), radians<float>>);
static_assert(rotkit::angle_cast<radians<float>>(30.0 * bu::degree::degrees) ==
              rotkit::angle_cast<radians<float>>(30_deg));
static_assert(rotkit::angle_cast<turns<double>>(90.0 * bu::degree::degrees) == 0.25_turn);

static_assert(30_deg + rotkit::from_boost(60.0 * bu::degree::degrees) == 90_deg);
static_assert(rotkit::from_boost(0.5 * bu::revolution::revolutions) - 0.25_turn == 0.25_turn);
static_assert(rotkit::to_boost(30_deg) + 60.0 * bu::degree::degrees == 90.0 * bu::degree::degrees);
static_assert(rotkit::sin(rotkit::to_boost(30_deg) + 60.0 * bu::degree::degrees) == 1.0);

// ---------------------------------------------------------------------------------------------
// is_boost_angle_v
// ---------------------------------------------------------------------------------------------

static_assert(rotkit::is_boost_angle_v<q_rad>);
static_assert(rotkit::is_boost_angle_v<q_deg>);
static_assert(rotkit::is_boost_angle_v<q_grad>);
static_assert(rotkit::is_boost_angle_v<q_rev>);
static_assert(rotkit::is_boost_angle_v<q_degf>);
static_assert(rotkit::is_boost_angle_v<q_arcmin>);
static_assert(rotkit::is_boost_angle_v<q_arcsec>);
static_assert(rotkit::is_boost_angle_v<std::remove_const_t<decltype(deg_via_length)>>);
static_assert(!rotkit::is_boost_angle_v<q_length>);
static_assert(!rotkit::is_boost_angle_v<q_dimensionless>);
static_assert(!rotkit::is_boost_angle_v<bu::quantity<bu::degree::plane_angle, int>>);
static_assert(!rotkit::is_boost_angle_v<bu::quantity<bu::degree::plane_angle, long double>>);
using u_milliradian = std::remove_const_t<decltype(bu::si::milli * bu::si::radians)>;
static_assert(!rotkit::is_boost_angle_v<bu::quantity<u_milliradian, double>>);  // scaled
using u_deg2_per_rad = std::remove_const_t<decltype(bu::degree::degrees * bu::degree::degrees / bu::si::radians)>;
static_assert(!rotkit::is_boost_angle_v<bu::quantity<u_deg2_per_rad, double>>);  // not a single unit
static_assert(!rotkit::is_boost_angle_v<double>);
static_assert(!rotkit::is_boost_angle_v<degrees<double>>);
static_assert(!rotkit::is_boost_angle_v<bu::degree::plane_angle>);  // a unit, not a quantity

// ---------------------------------------------------------------------------------------------
// Detection: what the bridge accepts is detectably invocable with the right result; arguments
// that are not Boost quantities match none of its overloads. (Quantities of other dimensions and
// angle + quantity hit a static_assert at the call, by design, so they are not SFINAE-detectable:
// see fail/degrees_plus_boost_length.cpp; generic code asks is_boost_angle_v first.)
// ---------------------------------------------------------------------------------------------

struct sin_fn {
  template <class A>
  constexpr auto operator()(const A& a) const noexcept -> decltype(rotkit::sin(a)) {
    return rotkit::sin(a);
  }
};
struct rot_x_fn {
  template <class A>
  constexpr auto operator()(const A& a) const noexcept -> decltype(rotkit::rot_x(a)) {
    return rotkit::rot_x(a);
  }
};
struct from_boost_fn {
  template <class Q>
  constexpr auto operator()(const Q& q) const noexcept -> decltype(rotkit::from_boost(q)) {
    return rotkit::from_boost(q);
  }
};
struct to_boost_fn {
  template <class A>
  constexpr auto operator()(const A& a) const noexcept -> decltype(rotkit::to_boost(a)) {
    return rotkit::to_boost(a);
  }
};
struct make_rotation2_fn {
  template <class Q>
  constexpr auto operator()(const Q& q) const noexcept -> decltype(rotkit::make_rotation2(q)) {
    return rotkit::make_rotation2(q);
  }
};
struct plus_fn {
  template <class A, class B>
  constexpr auto operator()(const A& a, const B& b) const noexcept -> decltype(a + b) {
    return a + b;
  }
};

static_assert(std::is_invocable_r_v<double, sin_fn, q_deg>);
static_assert(std::is_invocable_r_v<float, sin_fn, q_radf>);
static_assert(std::is_invocable_r_v<rotkit::axis_rotation<rotkit::axis::x, double>, rot_x_fn, q_rad>);
static_assert(std::is_invocable_r_v<degrees<double>, from_boost_fn, q_deg>);
static_assert(std::is_invocable_r_v<q_grad, to_boost_fn, gradians<double>>);
static_assert(std::is_invocable_r_v<rotkit::rotation2<double>, make_rotation2_fn, q_grad>);
static_assert(std::is_invocable_r_v<degrees<double>, plus_fn, degrees<double>, degrees<double>>);

// A Boost unit is not a quantity: 90.0 * degree::degrees is.
static_assert(!std::is_invocable_v<sin_fn, bu::degree::plane_angle>);
static_assert(!std::is_invocable_v<rot_x_fn, bu::si::plane_angle>);
static_assert(!std::is_invocable_v<from_boost_fn, bu::degree::plane_angle>);
static_assert(!std::is_invocable_v<make_rotation2_fn, bu::si::plane_angle>);
static_assert(!std::is_invocable_v<plus_fn, degrees<double>, bu::degree::plane_angle>);
// from_boost takes Boost quantities, to_boost rotkit angles, make_rotation2 Boost quantities.
static_assert(!std::is_invocable_v<from_boost_fn, degrees<double>>);
static_assert(!std::is_invocable_v<from_boost_fn, double>);
static_assert(!std::is_invocable_v<to_boost_fn, q_deg>);
static_assert(!std::is_invocable_v<to_boost_fn, double>);
static_assert(!std::is_invocable_v<make_rotation2_fn, double>);

}  // namespace
