// Run-time tests of rotkit/boost_units.hpp: the properties of static_tests/boost_units.cpp, with
// inputs the compiler cannot fold (read through volatile, or drawn from a seeded generator).
#include <rotkit/boost_units.hpp>

#ifdef ROTKIT_CATCH2_V3
#include <catch2/catch_test_macros.hpp>
#else
#include <catch2/catch.hpp>
#endif

#include <boost/units/systems/si/length.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;
using rotkit_test::same_bits;
using rotkit_test::same_bits_or_both_nan;

namespace bu = boost::units;
using namespace rotkit::literals;
using rotkit::degrees;
using rotkit::gradians;
using rotkit::radians;
using rotkit::turns;

using u_arcmin = bu::angle::arcminute_base_unit::unit_type;
using u_arcsec = bu::angle::arcsecond_base_unit::unit_type;

// Finite values of every kind, and the non-finite ones, none of them known at compile time.
template <class T>
std::vector<T> sample_values() {
  using lim = std::numeric_limits<T>;
  std::vector<T> v = {T(0),
                      -T(0),
                      T(1),
                      T(-1),
                      T(30),
                      T(45),
                      T(90),
                      T(-90),
                      T(180),
                      T(360),
                      T(0.1),
                      T(-0.3),
                      T(1e-3),
                      T(123.456),
                      T(1e6),
                      T(1e15),
                      lim::min(),
                      lim::denorm_min(),
                      -lim::min(),
                      lim::max(),
                      -lim::max(),
                      lim::infinity(),
                      -lim::infinity(),
                      lim::quiet_NaN()};
  std::mt19937_64 gen(20240611u);
  std::uniform_real_distribution<T> small(T(-1000), T(1000));
  std::uniform_int_distribution<int> exponent(-60, 60);
  for (int i = 0; i < 2000; ++i) {
    v.push_back(small(gen));
    v.push_back(std::ldexp(small(gen), exponent(gen)));
  }
  for (T& x : v) x = opaque(x);
  return v;
}

template <class A>
void check_angle_round_trip(const std::vector<typename A::value_type>& values) {
  for (const auto x : values) {
    const A a{x};
    const auto q = rotkit::to_boost(a);
    const auto back = rotkit::from_boost(q);
    STATIC_REQUIRE(std::is_same_v<std::remove_const_t<decltype(back)>, A>);
    REQUIRE(same_bits(q.value(), x));
    REQUIRE(same_bits(back.value(), x));
  }
}

template <class BoostUnit, class T>
void check_quantity_round_trip(const std::vector<T>& values) {
  using Q = bu::quantity<BoostUnit, T>;
  for (const T x : values) {
    const Q q = Q::from_value(x);
    const auto back = rotkit::to_boost(rotkit::from_boost(q));
    STATIC_REQUIRE(std::is_same_v<std::remove_const_t<decltype(back)>, Q>);
    REQUIRE(same_bits(back.value(), x));
  }
}

}  // namespace

TEST_CASE("boost_units: from_boost keeps the unit, the value type and the number", "[boost_units][REQ-API-14]") {
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0 * bu::si::radians)), radians<double>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0 * bu::degree::degrees)), degrees<double>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0 * bu::gradian::gradians)), gradians<double>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0 * bu::revolution::revolutions)), turns<double>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0f * bu::degree::degrees)), degrees<float>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rotkit::from_boost(1.0 * u_arcmin{})), degrees<double>>);

  for (const double x : sample_values<double>()) {
    REQUIRE(same_bits(rotkit::from_boost(x * bu::si::radians).value(), x));
    REQUIRE(same_bits(rotkit::from_boost(x * bu::degree::degrees).value(), x));
    REQUIRE(same_bits(rotkit::from_boost(x * bu::gradian::gradians).value(), x));
    REQUIRE(same_bits(rotkit::from_boost(x * bu::revolution::revolutions).value(), x));
  }
  for (const float x : sample_values<float>()) {
    REQUIRE(same_bits(rotkit::from_boost(x * bu::degree::degrees).value(), x));
    REQUIRE(same_bits(rotkit::from_boost(x * bu::si::radians).value(), x));
  }
}

TEST_CASE("boost_units: round trips through to_boost and from_boost, per unit", "[boost_units][REQ-API-14]") {
  const auto d = sample_values<double>();
  const auto f = sample_values<float>();
  check_angle_round_trip<radians<double>>(d);
  check_angle_round_trip<degrees<double>>(d);
  check_angle_round_trip<gradians<double>>(d);
  check_angle_round_trip<turns<double>>(d);
  check_angle_round_trip<radians<float>>(f);
  check_angle_round_trip<degrees<float>>(f);
  check_angle_round_trip<gradians<float>>(f);
  check_angle_round_trip<turns<float>>(f);
  check_quantity_round_trip<bu::si::plane_angle>(d);
  check_quantity_round_trip<bu::degree::plane_angle>(d);
  check_quantity_round_trip<bu::gradian::plane_angle>(d);
  check_quantity_round_trip<bu::revolution::plane_angle>(d);
  check_quantity_round_trip<bu::si::plane_angle>(f);
  check_quantity_round_trip<bu::degree::plane_angle>(f);
  check_quantity_round_trip<bu::gradian::plane_angle>(f);
  check_quantity_round_trip<bu::revolution::plane_angle>(f);
}

TEST_CASE("boost_units: arcminutes and arcseconds become degrees, divided once", "[boost_units][REQ-API-14]") {
  for (const double x : sample_values<double>()) {
    if (!rotkit::detail::is_finite(x) || std::abs(x) > 1e300) continue;
    // Correctly rounded: the same as the IEEE division.
    REQUIRE(same_bits(rotkit::from_boost(x * u_arcmin{}).value(), x / 60.0));
    REQUIRE(same_bits(rotkit::from_boost(x * u_arcsec{}).value(), x / 3600.0));
  }
  for (const float x : sample_values<float>()) {
    if (!rotkit::detail::is_finite(x) || std::abs(x) > 1e30f) continue;
    REQUIRE(same_bits(rotkit::from_boost(x * u_arcmin{}).value(), x / 60.0f));
  }
  // Whole degrees stay exact, and take the exact degree path.
  for (int k = -2000; k <= 2000; ++k) {
    const double deg = opaque(static_cast<double>(k));
    REQUIRE(rotkit::from_boost((60.0 * deg) * u_arcmin{}) == degrees<double>{deg});
    REQUIRE(rotkit::from_boost((3600.0 * deg) * u_arcsec{}) == degrees<double>{deg});
    REQUIRE(same_bits(rotkit::sin((60.0 * deg) * u_arcmin{}), rotkit::sin(degrees<double>{deg})));
  }
  REQUIRE(rotkit::is_boost_angle_v<bu::quantity<u_arcmin>>);
  REQUIRE(rotkit::is_boost_angle_v<bu::quantity<u_arcsec, float>>);
}

TEST_CASE("boost_units: sin, cos, sincos take the exact path of the quantity's unit", "[boost_units][REQ-API-14]") {
  // Every multiple of a quarter turn is exact, in degrees, gradians and revolutions.
  for (int k = -4000; k <= 4000; ++k) {
    const double n = opaque(static_cast<double>(k));
    const double s = (k % 4 + 4) % 4 == 1 ? 1.0 : (k % 4 + 4) % 4 == 3 ? -1.0 : 0.0;
    const double c = (k % 4 + 4) % 4 == 0 ? 1.0 : (k % 4 + 4) % 4 == 2 ? -1.0 : 0.0;
    REQUIRE(rotkit::sin((90.0 * n) * bu::degree::degrees) == s);
    REQUIRE(rotkit::cos((90.0 * n) * bu::degree::degrees) == c);
    REQUIRE(rotkit::sin((100.0 * n) * bu::gradian::gradians) == s);
    REQUIRE(rotkit::cos((0.25 * n) * bu::revolution::revolutions) == c);
    REQUIRE(rotkit::sin((90.0f * static_cast<float>(n)) * bu::degree::degrees) == static_cast<float>(s));
  }
  REQUIRE(rotkit::sin(opaque(90.0) * bu::degree::degrees) == 1.0);
  REQUIRE(rotkit::sin(opaque(30.0) * bu::degree::degrees) == 0.5);
  REQUIRE(rotkit::sin(opaque(1e17 + 90.0) * bu::degree::degrees) == rotkit::sin(degrees<double>{1e17 + 90.0}));
  // Not through radians: sin(pi rounded) is not 0, sin(180 deg) is.
  REQUIRE(rotkit::sin(opaque(180.0) * bu::degree::degrees) == 0.0);
  REQUIRE(rotkit::sin(radians<double>(degrees<double>{opaque(180.0)})) != 0.0);

  // Bit for bit the same as the rotkit angle of the same unit and number.
  for (const double x : sample_values<double>()) {
    const auto same = [](double a, double b) { return same_bits_or_both_nan(a, b); };
    REQUIRE(same(rotkit::sin(x * bu::degree::degrees), rotkit::sin(degrees<double>{x})));
    REQUIRE(same(rotkit::cos(x * bu::degree::degrees), rotkit::cos(degrees<double>{x})));
    REQUIRE(same(rotkit::sin(x * bu::si::radians), rotkit::sin(radians<double>{x})));
    REQUIRE(same(rotkit::cos(x * bu::gradian::gradians), rotkit::cos(gradians<double>{x})));
    const auto sc = rotkit::sincos(x * bu::revolution::revolutions);
    const auto expected = rotkit::sincos(turns<double>{x});
    REQUIRE(same(sc.sin, expected.sin));
    REQUIRE(same(sc.cos, expected.cos));
  }
  for (const float x : sample_values<float>()) {
    const auto same = [](float a, float b) { return same_bits_or_both_nan(a, b); };
    REQUIRE(same(rotkit::sin(x * bu::degree::degrees), rotkit::sin(degrees<float>{x})));
    REQUIRE(same(rotkit::cos(x * bu::si::radians), rotkit::cos(radians<float>{x})));
  }
}

TEST_CASE("boost_units: rotations from Boost angles equal rotations from rotkit angles", "[boost_units][REQ-API-14]") {
  std::mt19937_64 gen(7u);
  std::uniform_real_distribution<double> dist(-720.0, 720.0);
  for (int i = 0; i < 500; ++i) {
    const double x = opaque(dist(gen));
    REQUIRE(rotkit::rot_x(x * bu::degree::degrees) == rotkit::rot_x(degrees<double>{x}));
    REQUIRE(rotkit::rot_y(x * bu::gradian::gradians) == rotkit::rot_y(gradians<double>{x}));
    REQUIRE(rotkit::rot_z(x * bu::si::radians) == rotkit::rot_z(radians<double>{x}));
    REQUIRE(rotkit::rot_z((x / 360.0) * bu::revolution::revolutions) == rotkit::rot_z(turns<double>{x / 360.0}));
    REQUIRE(rotkit::make_rotation2(x * bu::degree::degrees) == rotkit::rotation2(degrees<double>{x}));
    const float xf = static_cast<float>(x);
    REQUIRE(rotkit::make_rotation2(xf * bu::si::radians) == rotkit::rotation2(radians<float>{xf}));
    REQUIRE(rotkit::rot_x(xf * bu::degree::degrees) == rotkit::rot_x(degrees<float>{xf}));
  }
  const auto v = rotkit::make_rotation2(opaque(90.0) * bu::degree::degrees) * rotkit::vec2<double>{1, 0};
  REQUIRE(v == rotkit::vec2<double>{0, 1});
  const auto w = rotkit::rot_z(opaque(90.0) * bu::degree::degrees) * rotkit::vec3<double>{1, 0, 0};
  REQUIRE(w == rotkit::vec3<double>{0, 1, 0});
}

TEST_CASE("boost_units: angle_cast and explicit mixed arithmetic", "[boost_units][REQ-API-14]") {
  for (const double x : sample_values<double>()) {
    if (!rotkit::detail::is_finite(x)) continue;
    const auto q = x * bu::degree::degrees;
    REQUIRE(same_bits(rotkit::angle_cast<radians<float>>(q).value(),
                      rotkit::angle_cast<radians<float>>(degrees<double>{x}).value()));
    REQUIRE(same_bits((30_deg + rotkit::from_boost(q)).value(), 30.0 + x));
    REQUIRE(same_bits((rotkit::to_boost(30_deg) + q).value(), 30.0 + x));
  }
  REQUIRE(!rotkit::is_boost_angle_v<bu::quantity<bu::si::length>>);
  REQUIRE(!rotkit::is_boost_angle_v<bu::quantity<bu::degree::plane_angle, int>>);
}
