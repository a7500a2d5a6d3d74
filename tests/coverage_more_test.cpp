// tests/coverage_more_test.cpp — run-time tests of outcomes the other suites never take at run
// time (found with the per-instantiation branch data of tools/analysis.sh coverage): the
// "unequal" outcomes of the comparisons where the difference is in a later operand or a later
// element, or the left operand is the larger one; same_rotation's "no"; try_rotation_cast of a
// valid matrix; nearest_rotation of the zero matrix.
//
// Every input goes through opaque() (a volatile round trip). Without it GCC folds calls of
// constexpr functions with constant arguments even at -O0, so a test can pass without the
// run-time code ever running; that is how some outcomes stayed untaken although tests
// appeared to use them. Each check is a documented result that fails if the code changes.
#include <rotkit/euler.hpp>
#include <rotkit/fixed.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;

}  // namespace

TEST_CASE("coverage: angle == is false when only the second operand is NaN and when a > b",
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

TEST_CASE("coverage: mat == finds an element where the left matrix is larger",
          "[coverage][mat][REQ-API-8][REQ-ASR-3]") {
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

TEST_CASE("coverage: euler == compares all three angles", "[coverage][euler][REQ-REP-5][REQ-ASR-3]") {
  using E = rotkit::yaw_pitch_roll<double, rotkit::degree>;
  using D = rotkit::degrees<double>;
  const E e{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(30.0)}};
  CHECK(e == E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(30.0)}});
  CHECK_FALSE(e == E{D{opaque(11.0)}, D{opaque(20.0)}, D{opaque(30.0)}});  // first differs
  CHECK_FALSE(e == E{D{opaque(10.0)}, D{opaque(21.0)}, D{opaque(30.0)}});  // second differs
  CHECK_FALSE(e == E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(31.0)}});  // third differs
  CHECK(e != E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(31.0)}});
}

TEST_CASE("coverage: fixed_rotation2 == compares cos and sin", "[coverage][fixed][REQ-ACC-11][REQ-ASR-3]") {
  using R = rotkit::fixed_rotation2<rotkit::q15>;
  const auto q = [](int r) { return rotkit::q15::from_raw(static_cast<std::int16_t>(opaque(r))); };
  const R r = R::from_cos_sin(q(100), q(200));
  CHECK(r == R::from_cos_sin(q(100), q(200)));
  CHECK_FALSE(r == R::from_cos_sin(q(101), q(200)));  // cos differs
  CHECK_FALSE(r == R::from_cos_sin(q(100), q(201)));  // sin differs
  CHECK(r != R::from_cos_sin(q(100), q(201)));
  CHECK(r.cos().raw() == 100);
  CHECK(r.sin().raw() == 200);
}

TEST_CASE("coverage: same_rotation says no beyond tol, try_rotation_cast of a valid matrix",
          "[coverage][rotation_cast][REQ-REP-6][REQ-REP-7][REQ-ASR-3]") {
  using R3 = rotkit::rotation3<double>;
  using Q = rotkit::quaternion<double>;
  const R3 a = rotkit::rot_z(rotkit::degrees<double>{opaque(30.0)});
  const R3 b = rotkit::rot_z(rotkit::degrees<double>{opaque(31.0)});
  // Entries differ by sin 31 - sin 30 = 0.0150 and cos 30 - cos 31 = 0.0089 (in [0, 1] otherwise).
  CHECK_FALSE(rotkit::same_rotation(a, b, opaque(1e-3)));
  CHECK_FALSE(rotkit::same_rotation(b, a, opaque(0.0149)));
  CHECK(rotkit::same_rotation(a, b, opaque(0.016)));
  CHECK(rotkit::same_rotation(a, a, opaque(0.0)));
  CHECK_FALSE(rotkit::same_rotation(a, R3{}, opaque(std::numeric_limits<double>::quiet_NaN())));  // NaN: false

  // A valid matrix: try_rotation_cast gives what rotation_cast of the checked rotation3 gives.
  const rotkit::mat3<double> m = opaque(a.matrix());
  const std::optional<Q> q = rotkit::try_rotation_cast<Q>(m);
  REQUIRE(q.has_value());
  CHECK(*q == rotkit::rotation_cast<Q>(a));
  CHECK(rotkit::same_rotation(*q, a, 4 * std::numeric_limits<double>::epsilon()));
  const auto e = rotkit::try_rotation_cast<rotkit::yaw_pitch_roll<double>>(m);
  REQUIRE(e.has_value());
  CHECK(std::abs(e->first().value() - rotkit::radians<double>(rotkit::degrees<double>{30.0}).value()) <=
        4 * std::numeric_limits<double>::epsilon());
  // One entry off by 1e-3: not a rotation, empty.
  rotkit::mat3<double> off = m;
  off(0, 0) = opaque(off(0, 0) + 1e-3);
  CHECK_FALSE(rotkit::try_rotation_cast<Q>(off).has_value());
}

TEST_CASE("coverage: nearest_rotation of the zero matrix is the identity (documented)",
          "[coverage][nearest_rotation][REQ-REP-9][REQ-ASR-3]") {
  const rotkit::mat3<double> zero = opaque(rotkit::mat3<double>{});
  CHECK(rotkit::nearest_rotation(zero).matrix() == rotkit::identity<double, 3>());
  const auto t = rotkit::try_nearest_rotation(opaque(rotkit::mat3<float>{}));
  REQUIRE(t.has_value());
  CHECK(t->matrix() == rotkit::identity<float, 3>());
}

TEST_CASE("coverage: run-time identity and half-turn conversions, normalized() of a poisoned quaternion",
          "[coverage][quaternion][axis_angle][REQ-REP-4][REQ-REP-6][REQ-ASR-3]") {
  using Q = rotkit::quaternion<double>;
  using A = rotkit::axis_angle<double, rotkit::radian>;
  // The identity has no axis: the documented (1, 0, 0) and angle 0.
  const A id = rotkit::rotation_cast<A>(Q{opaque(1.0), opaque(0.0), opaque(0.0), opaque(0.0)});
  CHECK(id.axis() == rotkit::vec3<double>{1, 0, 0});
  CHECK(id.angle().value() == 0);
  // A half turn about z from its matrix: w = 0, so the sign is that of the first non-zero
  // component (canonical form): (0, 0, 0, +1). sin(180 deg) is exactly 0 in degrees.
  const rotkit::rotation3<double> half = rotkit::rot_z(rotkit::degrees<double>{opaque(180.0)});
  CHECK(half.matrix() == rotkit::mat3<double>{-1, 0, 0, 0, -1, 0, 0, 0, 1});
  const Q qh = rotkit::rotation_cast<Q>(half);
  CHECK(qh.w() == 0);
  CHECK(qh.x() == 0);
  CHECK(qh.y() == 0);
  CHECK(qh.z() == 1);
  const Q qx =
      rotkit::rotation_cast<Q>(rotkit::rotation3<double>(rotkit::rot_x(rotkit::degrees<double>{opaque(-180.0)})));
  CHECK(qx.w() == 0);
  CHECK(qx.x() == 1);  // -180 deg and +180 deg are one rotation: the canonical sign is +
  // normalized() keeps a poisoned quaternion poisoned (NaN stays NaN).
  const Q bad{opaque(std::numeric_limits<double>::quiet_NaN()), 0, 0, 0};
  const Q n = bad.normalized();
  CHECK(std::isnan(n.w()));
  CHECK(std::isnan(n.x()));
  CHECK(std::isnan(n.y()));
  CHECK(std::isnan(n.z()));
}

TEST_CASE("coverage: mul_round_shift ties and near-ties in the high word (shift > 64)",
          "[coverage][fixed][REQ-ACC-10][REQ-ASR-3]") {
  using rotkit::detail::mul_round_shift;
  // s = 70: the remainder's top bits are in the high 64-bit word (t = s - 64 = 6), and the low
  // word decides between a tie and "above half". x * k below; the exact quotient in the comment.
  const std::uint64_t k62 = std::uint64_t{1} << 62;
  CHECK(mul_round_shift(opaque(std::int64_t{128}), opaque(k62), 70) == 0);      // 2^69 / 2^70 = 0.5: tie, to even 0
  CHECK(mul_round_shift(opaque(std::int64_t{384}), opaque(k62), 70) == 2);      // 1.5: tie, to even 2
  CHECK(mul_round_shift(opaque(std::int64_t{-384}), opaque(k62), 70) == -2);    // symmetric
  CHECK(mul_round_shift(opaque(std::int64_t{128}), opaque(k62 + 1), 70) == 1);  // 0.5 + 2^-63: above half
  CHECK(mul_round_shift(opaque(std::int64_t{384}), opaque(k62 + 1), 70) == 2);  // 1.5 + 3 * 2^-63
  CHECK(mul_round_shift(opaque(std::int64_t{127}), opaque(k62), 70) == 0);      // 127/256: below half
  CHECK(mul_round_shift(opaque(std::int64_t{129}), opaque(k62), 70) == 1);      // 129/256: above, in the high word
}
