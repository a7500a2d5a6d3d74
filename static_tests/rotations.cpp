// Compile-time suite: rotation2, axis_rotation, rotation3 (types, composition, checks, the checked constructor).
// covers: REQ-API-9, REQ-API-10, REQ-API-12, REQ-DER-7, REQ-API-20, REQ-API-1
#include <rotkit/rotkit.hpp>

#include <type_traits>

#include "test_tools.h"

namespace {
using rotkit_test::near;
using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::rotation3;
using rotkit::vec2;
using rotkit::vec3;

// ---------------------------------------------------------------------------------------------
// The contract example
// ---------------------------------------------------------------------------------------------
constexpr auto R = rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg);
static_assert(rotkit::is_rotation(R.matrix()));
static_assert(rotkit::rot_z(90_deg).matrix() == mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});

// ---------------------------------------------------------------------------------------------
// Types: same-axis composition stays an axis rotation; different axes give rotation3
// ---------------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(rotkit::rot_x(30_deg)), rotkit::axis_rotation<rotkit::axis::x, double>>);
static_assert(std::is_same_v<decltype(rotkit::rot_y(30_degf)), rotkit::axis_rotation<rotkit::axis::y, float>>);
static_assert(std::is_same_v<decltype(rotkit::rot_z(1_rad) * rotkit::rot_z(2_rad)),
                             rotkit::axis_rotation<rotkit::axis::z, double>>);
static_assert(std::is_same_v<decltype(rotkit::rot_z(1_rad) * rotkit::rot_x(2_rad)), rotation3<double>>);
static_assert(std::is_same_v<decltype(R * rotkit::rot_y(1_rad)), rotation3<double>>);
static_assert(std::is_same_v<decltype(rotkit::rot_y(1_rad) * R), rotation3<double>>);
static_assert(std::is_same_v<decltype(rotkit::rotation2(30_deg)), rotkit::rotation2<double>>);
static_assert(std::is_same_v<decltype(rotkit::rotation2(30_degf)), rotkit::rotation2<float>>);
// an axis rotation stores (cos, sin) only
static_assert(sizeof(rotkit::axis_rotation<rotkit::axis::x, double>) == 2 * sizeof(double));
static_assert(sizeof(rotkit::rotation2<float>) == 2 * sizeof(float));
static_assert(sizeof(rotation3<double>) == 9 * sizeof(double));
static_assert(std::is_trivially_copyable_v<rotation3<double>> &&
              std::is_trivially_copyable_v<rotkit::rotation2<float>>);
// no construction from plain numbers
static_assert(!std::is_constructible_v<rotkit::rotation2<double>, double>);
static_assert(!std::is_constructible_v<rotkit::rotation2<float>, float>);
static_assert(!std::is_constructible_v<rotkit::rotation2<float>, int>);
static_assert(!std::is_convertible_v<double, rotkit::rotation2<double>>);
static_assert(!std::is_constructible_v<rotkit::axis_rotation<rotkit::axis::z, double>, double>);
// rot_x/y/z and rotation2 (its deduction guide included) of a plain number resolve to deleted
// overloads: a detection idiom sees the calls as invalid (the messages: static_tests/fail/)
ROTKIT_TEST_CALLABLE(rot_x_fn, rotkit::rot_x)
ROTKIT_TEST_CALLABLE(rot_y_fn, rotkit::rot_y)
ROTKIT_TEST_CALLABLE(rot_z_fn, rotkit::rot_z)
ROTKIT_TEST_CALLABLE(rotation2_fn, rotkit::rotation2)  // class template argument deduction
template <class F>
constexpr bool refuses_plain_numbers = !std::is_invocable_v<F, double> && !std::is_invocable_v<F, float> &&
                                       !std::is_invocable_v<F, int> && !std::is_invocable_v<F, long double>;
template <class F>
constexpr bool takes_angles =
    std::is_invocable_v<F, rotkit::radians<double>> && std::is_invocable_v<F, rotkit::degrees<float>>;
static_assert(refuses_plain_numbers<rot_x_fn> && takes_angles<rot_x_fn>);
static_assert(refuses_plain_numbers<rot_y_fn> && takes_angles<rot_y_fn>);
static_assert(refuses_plain_numbers<rot_z_fn> && takes_angles<rot_z_fn>);
static_assert(refuses_plain_numbers<rotation2_fn> && takes_angles<rotation2_fn>);
// a mat3 only through the checked constructor, which is explicit
static_assert(std::is_constructible_v<rotation3<double>, mat3<double>> &&
              !std::is_convertible_v<mat3<double>, rotation3<double>>);

// ---------------------------------------------------------------------------------------------
// Composition = matrix product; same-axis angles add
// ---------------------------------------------------------------------------------------------
static_assert((rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg)).matrix() ==
              rotkit::rot_z(30_deg).matrix() * rotkit::rot_x(45_deg).matrix());
static_assert((R * rotkit::rot_y(20_deg)).matrix() == R.matrix() * rotkit::rot_y(20_deg).matrix());
constexpr double two_ulp = 2 * std::numeric_limits<double>::epsilon();
static_assert(near((rotkit::rot_x(30_deg) * rotkit::rot_x(60_deg)).sin(), 1, two_ulp) &&
              near((rotkit::rot_x(30_deg) * rotkit::rot_x(60_deg)).cos(), 0, two_ulp));
// 45 + 45: cos = h*h - h*h is exactly 0, sin = 2 RN(h*h) is 1 + 1 ulp (h = RN(sqrt(1/2)))
static_assert((rotkit::rot_z(45_deg) * rotkit::rot_z(45_deg)).cos() == 0);
static_assert((rotkit::rot_z(45_deg) * rotkit::rot_z(45_deg)).sin() == 0x1.0000000000001p+0);
static_assert(rotkit::rot_z(90_deg) * rotkit::rot_z(90_deg) == rotkit::rot_z(180_deg));
static_assert(rotkit::rotation2(90_deg) * rotkit::rotation2(90_deg) == rotkit::rotation2(180_deg));
static_assert(near((rotkit::rot_z(30_deg) * rotkit::rot_z(30_deg)).sin(), rotkit::sin(60_deg), two_ulp));
// applying a composition = applying the factors in turn (right to left)
constexpr vec3<double> p{1, -2, 0.5};
static_assert((rotkit::rot_x(90_deg) * rotkit::rot_y(90_deg)) * p ==
              rotkit::rot_x(90_deg) * (rotkit::rot_y(90_deg) * p));
// order matters: x then z differs from z then x
static_assert((rotkit::rot_x(90_deg) * rotkit::rot_z(90_deg)).matrix() !=
              (rotkit::rot_z(90_deg) * rotkit::rot_x(90_deg)).matrix());
// the rotation angle comes back
static_assert(rotkit::rotation2(0.5_rad).angle().value() == 0.5);
static_assert(rotkit::rot_y(-1_rad).angle().value() == -1);
static_assert(rotkit::rotation2(90_deg).angle().value() == 0x1.921fb54442d18p+0);

// ---------------------------------------------------------------------------------------------
// Checks: is_orthonormal / is_rotation, tolerance
// ---------------------------------------------------------------------------------------------
constexpr mat3<double> reflection{-1, 0, 0, 0, 1, 0, 0, 0, 1};
constexpr mat3<double> skewed{1, 0.001, 0, 0, 1, 0, 0, 0, 1};
static_assert(rotkit::is_orthonormal(reflection) && !rotkit::is_rotation(reflection));
static_assert(!rotkit::is_orthonormal(skewed) && !rotkit::is_rotation(skewed));
static_assert(rotkit::is_orthonormal(skewed, 0.01) && rotkit::is_rotation(skewed, 0.01));
static_assert(!rotkit::is_rotation(mat3<double>{}));
static_assert(!rotkit::is_rotation(mat3<double>{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 1, 0, 0, 0, 1}));
static_assert(!rotkit::is_rotation(mat3<double>{std::numeric_limits<double>::infinity(), 0, 0, 0, 1, 0, 0, 0, 1}));
static_assert(rotkit::default_tolerance<double> == 64 * std::numeric_limits<double>::epsilon());
static_assert(rotkit::default_tolerance<float> == 64 * std::numeric_limits<float>::epsilon());
static_assert(rotkit::is_rotation(rotkit::rotation2(33_degf).matrix()) &&
              rotkit::is_rotation(rotkit::rot_y(2.5_radf).matrix()));
static_assert(
    rotkit::is_rotation((rotkit::rot_x(0.1_radf) * rotkit::rot_y(0.2_radf) * rotkit::rot_z(0.3_radf)).matrix()));

// ---------------------------------------------------------------------------------------------
// rotation3(m) / try_make / from_rows / try_from_rows
// ---------------------------------------------------------------------------------------------
static_assert(rotation3<double>{rotkit::rot_x(90_deg).matrix()} == rotation3<double>(rotkit::rot_x(90_deg)));
static_assert(rotation3<double>::try_make(R.matrix()).has_value());
static_assert(!rotation3<double>::try_make(reflection).has_value());
static_assert(!rotation3<double>::try_make(skewed).has_value());
static_assert(rotation3<double>::try_make(skewed, 0.01).has_value());
static_assert(!rotation3<double>::try_make(mat3<double>{std::numeric_limits<double>::infinity(), 0, 0, 0, 1, 0, 0, 0,
                                                        1})
                   .has_value());
static_assert(rotation3<double>::from_rows({1, 0, 0}, {0, 0, 1}, {0, -1, 0}).matrix() ==
              rotkit::rot_x(-90_deg).matrix());
static_assert(!rotation3<double>::try_make(rotkit::from_rows(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0},
                                                             vec3<double>{0, 0, -1}))
                   .has_value());
static_assert(rotation3<double>{} == rotation3<double>{rotkit::identity<double, 3>()});
// inverse of a composition is the reversed composition of inverses
static_assert((rotkit::rot_x(90_deg) * rotkit::rot_z(90_deg)).inverse() ==
              rotkit::rot_z(90_deg).inverse() * rotkit::rot_x(90_deg).inverse());

// re-normalisation of same-axis rotations (REQ-API-20): quarter turns unchanged, a drifted pair
// back on the unit circle with its angle
static_assert(rotkit::rot_z(90_deg).normalized() == rotkit::rot_z(90_deg));
static_assert(rotkit::rot_x(-180_deg).normalized() == rotkit::rot_x(-180_deg));
static_assert(rotkit::rotation2(270_deg).normalized() == rotkit::rotation2(270_deg));
constexpr auto drifted2 =
    rotkit::detail::access::from_cos_sin<rotkit::rotation2<double>>(0.6 * (1 + 0x1p-20), 0.8 * (1 + 0x1p-20));
constexpr double eps2 = 0x1p-52;
static_assert(drifted2.normalized().cos() * drifted2.normalized().cos() +
                  drifted2.normalized().sin() * drifted2.normalized().sin() - 1 <=
              4 * eps2);
static_assert(drifted2.normalized().cos() * drifted2.normalized().cos() +
                  drifted2.normalized().sin() * drifted2.normalized().sin() - 1 >=
              -4 * eps2);
static_assert(drifted2.normalized().cos() - 0.6 <= 2 * eps2 && 0.6 - drifted2.normalized().cos() <= 2 * eps2);

}  // namespace
