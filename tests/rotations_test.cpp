// Run-time checks of the rotation types: the static suites' properties with non-constant inputs,
// plus random-angle properties (composition = matrix product, R R^T = I, det R = 1).
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::all_nan;
using rotkit_test::max_abs_diff;
using rotkit_test::opaque;
using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::vec3;

// Run-time values the optimiser cannot fold.
constexpr int samples = 20000;

}  // namespace

TEST_CASE("derivation matrices at run time equal the compile-time ones",
          "[derivation][REQ-DER-1][REQ-DER-3][REQ-DER-4][REQ-DER-5][REQ-DET-3]") {
  constexpr auto z30 = rotkit::rot_z(30_deg).matrix();
  constexpr auto x45 = rotkit::rot_x(45_deg).matrix();
  constexpr auto y60 = rotkit::rot_y(60_deg).matrix();
  constexpr auto r2 = rotkit::rotation2(1.25_rad).matrix();
  CHECK(rotkit::rot_z(rotkit::degrees<double>{opaque(30.0)}).matrix() == z30);
  CHECK(rotkit::rot_x(rotkit::degrees<double>{opaque(45.0)}).matrix() == x45);
  CHECK(rotkit::rot_y(rotkit::degrees<double>{opaque(60.0)}).matrix() == y60);
  CHECK(rotkit::rotation2(rotkit::radians<double>{opaque(1.25)}).matrix() == r2);
  const double c = std::cos(opaque(0.7)), s = std::sin(opaque(0.7));
  const auto rz = rotkit::rot_z(rotkit::radians<double>{opaque(0.7)}).matrix();
  CHECK(std::abs(rz(0, 0) - c) <= 2e-16);
  CHECK(std::abs(rz(0, 1) + s) <= 2e-16);
  CHECK(rz(2, 2) == 1.0);
  const auto ry = rotkit::rot_y(rotkit::radians<double>{opaque(0.7)}).matrix();
  CHECK(ry(0, 2) == rz(1, 0));  // +sin above the diagonal for y: z toward x
  CHECK(ry(2, 0) == rz(0, 1));
}

TEST_CASE("right-hand rule at run time", "[derivation][REQ-DER-3][REQ-DER-4][REQ-DER-5]") {
  const auto q = rotkit::degrees<double>{opaque(90.0)};
  CHECK(rotkit::rot_z(q) * vec3<double>{1, 0, 0} == vec3<double>{0, 1, 0});
  CHECK(rotkit::rot_x(q) * vec3<double>{0, 1, 0} == vec3<double>{0, 0, 1});
  CHECK(rotkit::rot_y(q) * vec3<double>{0, 0, 1} == vec3<double>{1, 0, 0});
  CHECK(rotkit::rotation2(q) * rotkit::vec2<double>{1, 0} == rotkit::vec2<double>{0, 1});
}

TEST_CASE("random rotations: composition, orthonormality, determinant, inverse", "[property][REQ-ACC-12][REQ-DER-8]") {
  std::mt19937_64 gen(20261213);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  // Entries are products of at most 3 factors of < 1 ULP sin/cos plus 2 sums: a few epsilon.
  const double tol = 16 * std::numeric_limits<double>::epsilon();
  double worst_orth = 0, worst_det = 0, worst_apply = 0;
  for (int i = 0; i < samples; ++i) {
    const rotkit::degrees<double> a{angle(gen)}, b{angle(gen)}, c{angle(gen)};
    const rotkit::rotation3<double> R = rotkit::rot_z(a) * rotkit::rot_y(b) * rotkit::rot_x(c);
    // composition equals the matrix product, bit for bit (same operations in the same order)
    REQUIRE(R.matrix() == rotkit::rot_z(a).matrix() * rotkit::rot_y(b).matrix() * rotkit::rot_x(c).matrix());
    worst_orth = std::max(worst_orth, rotkit::orthonormality_error(R.matrix()));
    worst_det = std::max(worst_det, std::abs(rotkit::determinant(R.matrix()) - 1));
    REQUIRE(rotkit::is_rotation(R.matrix()));
    REQUIRE(R.inverse().matrix() == rotkit::transpose(R.matrix()));
    REQUIRE(max_abs_diff((R * R.inverse()).matrix(), rotkit::identity<double, 3>()) <= tol);
    const vec3<double> p{coord(gen), coord(gen), coord(gen)};
    // applying the composition = applying the factors in turn
    const vec3<double> d = R * p - rotkit::rot_z(a) * (rotkit::rot_y(b) * (rotkit::rot_x(c) * p));
    worst_apply = std::max(worst_apply, rotkit::norm(d) / rotkit::norm(p));
    // same-axis composition adds the angles: 2 products and a sum of < 1 ULP factors, plus the
    // rounding of a + b itself (half an ulp of the sum, in degrees, times pi/180)
    const auto zz = rotkit::rot_z(a) * rotkit::rot_z(b);
    const auto zab = rotkit::rot_z(a + b);
    const double sum_tol = 4 * std::numeric_limits<double>::epsilon() +
                           0.5 * std::abs((a + b).value()) * std::numeric_limits<double>::epsilon() * 0.0174533;
    REQUIRE(std::abs(zz.cos() - zab.cos()) <= sum_tol);
    REQUIRE(std::abs(zz.sin() - zab.sin()) <= sum_tol);
    // lengths are preserved
    REQUIRE(std::abs(rotkit::norm(R * p) - rotkit::norm(p)) <= tol * rotkit::norm(p));
  }
  INFO("worst |R R^T - I| = " << worst_orth << ", worst |det - 1| = " << worst_det
                              << ", worst apply = " << worst_apply);
  CHECK(worst_orth <= tol);
  CHECK(worst_det <= tol);
  CHECK(worst_apply <= tol);
}

TEST_CASE("random float rotations stay rotations", "[property][float][REQ-ACC-12]") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> angle(-3.5f, 3.5f);
  for (int i = 0; i < samples; ++i) {
    const rotkit::radians<float> a{angle(gen)}, b{angle(gen)};
    const auto R = rotkit::rot_x(a) * rotkit::rot_y(b);
    REQUIRE(rotkit::is_rotation(R.matrix()));
    REQUIRE(rotkit::is_rotation(rotkit::rotation2(a).matrix()));
  }
}

TEST_CASE("rotation3 from matrices at run time", "[rotation3][REQ-API-12][REQ-BAD-4]") {
  const double e = opaque(0.01);
  const mat3<double> skewed{1, e, 0, 0, 1, 0, 0, 0, 1};
  CHECK_FALSE(rotkit::rotation3<double>::try_make(skewed).has_value());
  CHECK(rotkit::rotation3<double>::try_make(skewed, 0.1).has_value());
  const mat3<double> reflection{opaque(-1.0), 0, 0, 0, 1, 0, 0, 0, 1};
  CHECK_FALSE(rotkit::rotation3<double>::try_make(reflection).has_value());
  const mat3<double> nan_m{opaque(std::numeric_limits<double>::quiet_NaN()), 0, 0, 0, 1, 0, 0, 0, 1};
  CHECK_FALSE(rotkit::rotation3<double>::try_make(nan_m).has_value());
  // rotation3(m) at run time with a bad matrix: all-NaN, rejected by every check (documented)
  const auto poisoned = rotkit::rotation3<double>{skewed};
  CHECK_FALSE(rotkit::is_rotation(poisoned.matrix()));
  CHECK(std::isnan(poisoned.matrix()(1, 1)));
  const auto ok = rotkit::rotation3<double>::try_make(rotkit::rot_x(rotkit::radians<double>{opaque(0.3)}).matrix());
  REQUIRE(ok.has_value());
  CHECK(ok->matrix() == rotkit::rot_x(0.3_rad).matrix());
}

TEST_CASE("angles at run time: conversion and normalisation", "[angle][REQ-API-2][REQ-API-4]") {
  std::mt19937_64 gen(99);
  std::uniform_real_distribution<double> mag(-1e6, 1e6);
  for (int i = 0; i < samples; ++i) {
    const double x = mag(gen);
    const auto n = rotkit::degrees<double>{x}.wrapped().value();
    REQUIRE(n >= -180.0);
    REQUIRE(n < 180.0);
    // exact: x - n is a multiple of 360 (checked exactly with fmod, which is exact too)
    const double back = std::fmod(x - n, 360.0);
    REQUIRE((back == 0.0 || std::abs(back) == 360.0));
    const double r = rotkit::radians<double>{x}.wrapped().value();
    REQUIRE(r >= -3.141592653589793);
    REQUIRE(r < 3.141592653589794);
    REQUIRE(std::abs(std::remainder(x, 2 * 3.14159265358979323846) - r) <= 1e-9);
  }
  CHECK(rotkit::radians<double>(rotkit::degrees<double>{opaque(180.0)}).value() == 3.141592653589793);
  CHECK(rotkit::angle_cast<rotkit::degrees<float>>(rotkit::turns<double>{opaque(0.25)}).value() == 90.0f);
}

// ---- run-time outcomes the other cases leave untaken (found with tools/analysis.sh coverage) ----

TEST_CASE("angle: == is false when only the second operand is NaN and when a > b",
          "[coverage][angle][REQ-API-3][REQ-ASR-3]") {
  using D = rotkit::degrees<double>;
  using F = rotkit::radians<float>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const D one{opaque(1.0)}, two{opaque(2.0)}, dnan{opaque(nan)};
  CHECK_FALSE(two == one);   // a > b: the last comparison decides
  CHECK_FALSE(one == two);   // a < b
  CHECK_FALSE(one == dnan);  // NaN on the right only
  CHECK_FALSE(dnan == one);
  CHECK_FALSE(dnan == dnan);
  CHECK(two != one);
  CHECK(one != dnan);
  CHECK(one == D{opaque(1.0)});
  CHECK(D{opaque(-0.0)} == D{opaque(0.0)});  // -0 == +0
  const F fa{opaque(0.5f)}, fb{opaque(0.25f)};
  CHECK_FALSE(fa == fb);
  CHECK_FALSE(fb == F{opaque(std::numeric_limits<float>::quiet_NaN())});
  CHECK(fa == F{opaque(0.5f)});
}

TEST_CASE("mat: == finds an element where the left matrix is larger", "[coverage][mat][REQ-API-8][REQ-ASR-3]") {
  const auto id = opaque(rotkit::identity<double, 3>());
  auto smaller = id;
  smaller(2, 1) = opaque(-0.5);  // below the identity's 0 at (2, 1)
  CHECK_FALSE(id == smaller);    // id(2, 1) > smaller(2, 1): a <= b fails first
  CHECK_FALSE(smaller == id);    // smaller(2, 1) < id(2, 1): b <= a fails
  CHECK(id != smaller);
  CHECK(id == opaque(rotkit::identity<double, 3>()));
  rotkit::mat3<float> f{};
  f(0, 0) = opaque(1.0f);
  CHECK_FALSE(f == rotkit::mat3<float>{});
  CHECK_FALSE(rotkit::mat3<float>{} == f);
}

TEST_CASE("rotation3: the checked constructor at run time gives the all-NaN rotation for each defect",
          "[coverage][rotation3][REQ-BAD-4][REQ-ASR-3]") {
  using R = rotkit::rotation3<double>;
  const double n = std::numeric_limits<double>::quiet_NaN();
  const rotkit::mat3<double> bad[3] = {{1, 0, 0, 0, n, 0, 0, 0, 1},    // non-finite
                                       {1, 0.5, 0, 0, 1, 0, 0, 0, 1},  // not orthonormal
                                       {1, 0, 0, 0, 1, 0, 0, 0, -1}};  // reflection
  for (const auto& m : bad) {
    CHECK(all_nan(R{m}.matrix()));
    CHECK_FALSE(R::try_make(m).has_value());
    CHECK_FALSE(rotkit::is_rotation(R{m}.matrix()));
  }
  CHECK(all_nan(R::from_rows({1, 0, 0}, {0, 1, 0}, {0, 0, -1}).matrix()));  // left-handed frame
  CHECK(R{rotkit::identity<double, 3>()} == R{});
  // Unequal rotations, element by element (operator== of mat3 stops at the first difference).
  for (std::size_t k = 0; k < 9; ++k) {
    rotkit::mat3<double> a = rotkit::identity<double, 3>(), b = a;
    b(k / 3, k % 3) += 0.25;
    CHECK_FALSE(a == b);
    CHECK(a != b);
    CHECK((a + b)(k / 3, k % 3) == a(k / 3, k % 3) * 2 + 0.25);
  }
  CHECK(rotkit::orthonormality_error(rotkit::mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, n}) != 0);  // NaN
  CHECK_FALSE(rotkit::is_rotation(rotkit::mat2<double>{1, 0, 0, -1}));
}
