// tests/coverage_paths_test.cpp — run-time tests of the paths the other suites reach only at
// compile time or not at all: the error paths (poisoned results of bad input), the outcomes
// "unequal" of the comparisons, the rounding and saturation cases of the fixed-point helpers
// (against a 128-bit integer reference), Payne-Hanek reduction of huge arguments, both wraps of
// the periodic reduction, the half-turn canonical forms of quaternions, and every Euler sequence
// at and away from gimbal lock. Each test checks a documented result, not only that code ran.
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/fixed.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "catch.hpp"
#include "mpfr_oracle.hpp"

namespace {

using rotkit::detail::is_nan;

template <class M>
bool all_nan(const M& m) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!std::isnan(m(i, j))) return false;
  return true;
}

__extension__ typedef unsigned __int128 u128;  // the reference only (GCC and Clang)

// round(|x| * k / 2^s) to nearest, ties to even, with x's sign: the specification of
// detail::mul_round_shift, in 128-bit integer arithmetic.
std::int64_t reference_mul_round_shift(std::int64_t x, std::uint64_t k, int s) {
  const bool neg = x < 0;
  const u128 p = u128(neg ? std::uint64_t(0) - static_cast<std::uint64_t>(x) : static_cast<std::uint64_t>(x)) * k;
  u128 q = p >> s;
  const u128 rem = p & ((u128(1) << s) - 1);
  const u128 half = u128(1) << (s - 1);
  if (rem > half || (rem == half && (q & 1u) != 0)) q += 1;
  const auto m = static_cast<std::int64_t>(q);
  return neg ? -m : m;
}

}  // namespace

TEST_CASE("coverage: mul_round_shift equals a 128-bit reference, every shift 1..126",
          "[coverage][fixed][REQ-ACC-10][REQ-ASR-3]") {
  std::mt19937_64 gen(6);
  std::size_t bad = 0, n = 0;
  for (int s = 1; s <= 126; ++s) {
    for (int i = 0; i < 400; ++i) {
      // |x| < 2^40 and k < 2^63 (the documented domain); small values make ties and exact
      // quotients likely, large ones the carries between limbs.
      const int xb = static_cast<int>(gen() % 41), kb = static_cast<int>(gen() % 64);
      std::int64_t x = static_cast<std::int64_t>(gen() & ((std::uint64_t{1} << xb) - 1));
      if ((gen() & 1u) != 0) x = -x;
      std::uint64_t k = gen() & ((std::uint64_t{1} << kb) - 1);
      if (i % 7 == 0) k = std::uint64_t{1} << (gen() % 63);               // powers of two: exact ties
      if (i % 11 == 0) x = static_cast<std::int64_t>(3) << (gen() % 38);  // 3 * 2^j: halves
      const u128 p = u128(static_cast<std::uint64_t>(x < 0 ? -x : x)) * k;
      if ((p >> s) >= (u128(1) << 62)) continue;  // the callers keep the quotient below 2^62
      ++n;
      if (rotkit::detail::mul_round_shift(x, k, s) != reference_mul_round_shift(x, k, s)) ++bad;
    }
    // The exact halfway cases for this shift, both parities, both signs.
    for (std::int64_t base : {std::int64_t{2}, std::int64_t{3}}) {
      if (s > 62) break;
      const std::uint64_t k = std::uint64_t{1} << (s - 1);  // x * 2^(s-1) / 2^s = x / 2
      for (std::int64_t x : {base, -base, base + 2, -(base + 2)}) {
        ++n;
        if (rotkit::detail::mul_round_shift(x, k, s) != reference_mul_round_shift(x, k, s)) ++bad;
      }
    }
  }
  INFO(bad << " of " << n << " differ");
  CHECK(n > 40000);
  CHECK(bad == 0);
  // s = 64 and s > 64 take the high word alone; halfway exactly at 2^63 of the low word.
  CHECK(rotkit::detail::mul_round_shift(1, std::uint64_t{1} << 63, 64) == 0);  // 1/2: to even 0
  CHECK(rotkit::detail::mul_round_shift(3, std::uint64_t{1} << 63, 64) == 2);  // 3/2: to even 2
  CHECK(rotkit::detail::mul_round_shift(-3, std::uint64_t{1} << 63, 64) == -2);
  CHECK(rotkit::detail::mul_round_shift(std::int64_t{1} << 39, std::uint64_t{1} << 62, 100) == 2);  // 2^101/2^100
}

TEST_CASE("coverage: round_saturate and fixed-point saturation",
          "[coverage][fixed][REQ-ACC-10][REQ-BAD-5][REQ-ASR-3]") {
  using rotkit::detail::round_saturate;
  CHECK(round_saturate(std::numeric_limits<double>::quiet_NaN(), -8, 7) == 0);
  CHECK(round_saturate(7.0, -8, 7) == 7);
  CHECK(round_saturate(1e300, -8, 7) == 7);
  CHECK(round_saturate(-8.0, -8, 7) == -8);
  CHECK(round_saturate(-1e300, -8, 7) == -8);
  CHECK(round_saturate(2.5, -8, 7) == 2);  // tie to even
  CHECK(round_saturate(3.5, -8, 7) == 4);
  CHECK(round_saturate(-2.5, -8, 7) == -2);  // floor(-2.5) = -3, f = 0.5, -3 odd: up to -2
  CHECK(round_saturate(-3.5, -8, 7) == -4);
  CHECK(round_saturate(-2.75, -8, 7) == -3);
  CHECK(round_saturate(6.75, -8, 7) == 7);
  CHECK(round_saturate(-7.75, -8, 7) == -8);
  // q15 arithmetic saturates at both ends; -min() saturates to max().
  using rotkit::q15;
  CHECK((q15::max() + q15::max()) == q15::max());
  CHECK((q15::min() - q15::max()) == q15::min());
  CHECK((-q15::min()) == q15::max());
  CHECK((q15::min() * q15::min()) == q15::max());  // (-1) * (-1) = 1 saturates
  CHECK(q15::from_double(0.5).raw() == 16384);
  CHECK(q15::from_double(-0.5).raw() == -16384);
  CHECK(q15::from_double(0x1p-16).raw() == 0);      // half an LSB: tie to even 0
  CHECK(q15::from_double(3 * 0x1p-16).raw() == 2);  // one and a half LSB: tie to even 2
}

TEST_CASE("coverage: the checked rotation3 constructor at run time gives the all-NaN rotation for each defect",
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

TEST_CASE("coverage: quaternion defects, canonical half turns, interpolation edge cases",
          "[coverage][quaternion][REQ-BAD-4][REQ-REP-3][REQ-REP-10][REQ-ASR-3]") {
  using Q = rotkit::quaternion<double>;
  const double n = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  // The checked constructor at run time: each defect, each component position, gives the poison.
  const double comps[4][4] = {{n, 0, 0, 0}, {1, inf, 0, 0}, {1, 0, -inf, 0}, {1, 0, 0, n}};
  for (const auto& c : comps) {
    const Q q{c[0], c[1], c[2], c[3]};
    CHECK(rotkit::detail::is_poisoned(q));
    CHECK(std::isnan(q.w()));
    CHECK_FALSE(Q::try_make(c[0], c[1], c[2], c[3]).has_value());
  }
  CHECK(rotkit::detail::is_poisoned(Q{0, 0, 0, 0}));  // zero
  CHECK(rotkit::detail::is_poisoned(Q{1, 1, 0, 0}));  // not unit
  CHECK(rotkit::detail::is_poisoned(Q::from_unnormalized(0, 0, 0, 0)));
  CHECK(rotkit::detail::is_poisoned(Q::from_unnormalized(1, n, 0, 0)));
  CHECK_FALSE(Q::try_from_unnormalized(0, -0.0, 0, 0).has_value());
  CHECK(Q::try_make(0, 0, 0, 1).has_value());
  CHECK_FALSE(rotkit::detail::is_poisoned(Q{}));
  // canonical(): w > 0, or for w = 0 the first non-zero component positive; zeros are +0.
  const double v[8][4] = {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 1, 0, 0},       {0, 0, -1, 0},
                          {0, 0, 1, 0},  {0, 0, 0, -1}, {0, -0.0, -0.0, 1}, {-0.6, 0, 0.8, 0}};
  for (const auto& c : v) {
    const Q q = Q{c[0], c[1], c[2], c[3]}.canonical();
    INFO(c[0] << " " << c[1] << " " << c[2] << " " << c[3]);
    CHECK(rotkit::same_rotation(q, Q{c[0], c[1], c[2], c[3]}));
    const double first = q.w() != 0 ? q.w() : q.x() != 0 ? q.x() : q.y() != 0 ? q.y() : q.z();
    CHECK(first > 0);
    CHECK_FALSE(std::signbit(q.w()));
  }
  // same_rotation: a == -b is the same rotation; within a tolerance, each sign.
  const Q a{0.6, 0.8, 0, 0};
  CHECK(rotkit::same_rotation(a, -a));
  CHECK_FALSE(rotkit::same_rotation(a, Q{0.8, 0.6, 0, 0}));
  CHECK(rotkit::same_rotation(a, -a, 1e-12));
  CHECK_FALSE(rotkit::same_rotation(a, Q{0.8, 0.6, 0, 0}, 1e-12));
  // slerp/nlerp: non-finite t poisons; equal ends return a; opposite signs take the short arc.
  CHECK(rotkit::detail::is_poisoned(rotkit::slerp(a, a, n)));
  CHECK(rotkit::detail::is_poisoned(rotkit::nlerp(a, a, inf)));
  CHECK(rotkit::slerp(a, a, 0.5) == a);
  const Q b = -Q{0.8, 0.6, 0, 0};  // the same rotation as (0.8, 0.6, 0, 0), far side
  const Q h = rotkit::slerp(a, b, 0.5), g = rotkit::nlerp(a, b, 0.5);
  CHECK(h.w() > 0);  // short arc: between a and -b, both with w > 0
  CHECK(std::fabs(h.w() - h.x()) < 1e-15);
  CHECK(rotkit::same_rotation(h, g, 1e-15));
}

TEST_CASE("coverage: axis_angle defects and comparisons at run time",
          "[coverage][axis_angle][REQ-BAD-4][REQ-REP-4][REQ-ASR-3]") {
  using A = rotkit::axis_angle<double, rotkit::degree>;
  const double n = std::numeric_limits<double>::quiet_NaN();
  const A zero_axis{{0, 0, 0}, rotkit::degrees<double>{30}};
  const A nan_axis{{0, n, 1}, rotkit::degrees<double>{30}};
  const A nan_angle{{0, 0, 1}, rotkit::degrees<double>{n}};
  for (const A* p : {&zero_axis, &nan_axis, &nan_angle}) {
    CHECK(rotkit::detail::is_poisoned(*p));
    CHECK(all_nan(p->matrix()));
  }
  const A r{{0, 0, 2}, rotkit::degrees<double>{30}};
  CHECK_FALSE(rotkit::detail::is_poisoned(r));
  CHECK(r == A{{0, 0, 1}, rotkit::degrees<double>{30}});
  CHECK(r != A{{0, 1, 0}, rotkit::degrees<double>{30}});  // axis differs
  CHECK(r != A{{0, 0, 1}, rotkit::degrees<double>{31}});  // angle differs
  CHECK(r.inverse() == A{{0, 0, 1}, rotkit::degrees<double>{-30}});
  // The identity quaternion has no axis: the documented (1, 0, 0), angle 0.
  const auto id = rotkit::detail::axis_angle_from_quaternion(rotkit::quaternion<double>{});
  CHECK(id.axis() == rotkit::vec3<double>{1, 0, 0});
  CHECK(id.angle().value() == 0);
  CHECK(rotkit::vec3<double>{1, 0, 0} != rotkit::vec3<double>{1, 0, n});
}

TEST_CASE("coverage: huge arguments (Payne-Hanek) and both wraps of the periodic reduction",
          "[coverage][trig][REQ-ACC-1][REQ-ACC-2][REQ-ASR-3]") {
  using rotkit_test::mp;
  // Payne-Hanek for |x| >= 2^20 (double) / 2^12 (float): against MPFR, < 1 ULP, both signs.
  std::mt19937_64 gen(7);
  for (int i = 0; i < 2000; ++i) {
    const double x = std::ldexp(1.0 + static_cast<double>(gen() >> 12) * 0x1p-52, 20 + static_cast<int>(gen() % 1000)) *
                     ((i & 1) != 0 ? -1.0 : 1.0);
    mp s, c;
    rotkit_test::exact_sin_cos(s, c, x);
    const auto r = rotkit::math::sincos(x);
    INFO("x = " << x);
    CHECK(rotkit_test::ulp_error(r.sin, s) < 1.0);
    CHECK(rotkit_test::ulp_error(r.cos, c) < 1.0);
    const float xf = static_cast<float>(
        std::ldexp(1.0 + static_cast<double>(gen() >> 41) * 0x1p-23, 12 + static_cast<int>(gen() % 115)));
    mp sf, cf;
    rotkit_test::exact_sin_cos(sf, cf, -xf);
    CHECK(rotkit_test::ulp_error(rotkit::math::sin(-xf), sf) < 1.0);
    CHECK(rotkit_test::ulp_error(rotkit::math::cos(-xf), cf) < 1.0);
  }
  // wrap_period: r >= half goes down a turn, r < -half up a turn; exact results.
  CHECK(rotkit::degrees<double>{540}.wrapped().value() == -180);
  CHECK(rotkit::degrees<double>{-540.5}.wrapped().value() == 179.5);
  CHECK(rotkit::degrees<double>{190}.wrapped().value() == -170);
  CHECK(rotkit::degrees<double>{-190}.wrapped().value() == 170);
  CHECK(rotkit::turns<double>{0x1p60 + 0.75 * 0x1p8}.wrapped().value() == 0);  // an integer: 0 turns
  CHECK(rotkit::gradians<float>{-0x1.8p+20f}.wrapped().value() == -64);        // -1572864 = -3932 * 400 - 64
  CHECK(rotkit::degrees<double>{1e300}.wrapped().value() >= -180);
  // wrap_radians at and around +-RN(pi): RN(pi) < pi for double, so RN(pi) stays.
  const double pi = 0x1.921fb54442d18p+1;
  CHECK(rotkit::radians<double>{pi}.wrapped().value() == pi);
  CHECK(rotkit::radians<double>{-pi}.wrapped().value() < 0);
  for (double x : {3 * pi, -3 * pi, 5 * pi}) {  // odd multiples: next to +-pi, inside [-pi, pi)
    const double w = rotkit::radians<double>{x}.wrapped().value();
    CHECK((w >= -pi && w <= pi));
    CHECK(std::fabs(std::fabs(w) - pi) < 1e-14);
  }
  CHECK(rotkit::radians<double>{1e300}.wrapped().value() < pi);
  CHECK(std::isnan(rotkit::radians<double>{std::numeric_limits<double>::infinity()}.wrapped().value()));
  CHECK(std::isnan(rotkit::degrees<float>{std::numeric_limits<float>::quiet_NaN()}.wrapped().value()));
}

namespace {
// R = R_A1(a1) R_A2(a2) R_A3(a3) (intrinsic) from euler, back to euler: the same rotation, and at
// gimbal lock (the middle angle at its lock value) the third angle is 0 (the documented rule).
template <class E>
void check_euler_sequence(double lock_b) {
  using D = rotkit::degrees<double>;
  const E e{D{20}, D{-35}, D{50}};
  const rotkit::rotation3<double> r = rotkit::rotation_cast<rotkit::rotation3<double>>(e);
  const E back = rotkit::rotation_cast<E>(r);
  CHECK(rotkit::same_rotation(back, e, 64 * std::numeric_limits<double>::epsilon()));
  const auto p = e * rotkit::vec3<double>{1, 2, 3};
  const auto q = r * rotkit::vec3<double>{1, 2, 3};
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::fabs(p[i] - q[i]) < 1e-14);
  CHECK(rotkit::is_rotation((e * e.inverse()).matrix()));
  const E locked{D{30}, D{lock_b}, D{40}};
  const E lb = rotkit::rotation_cast<E>(rotkit::rotation_cast<rotkit::rotation3<double>>(locked));
  INFO("locked: " << lb.first().value() << " " << lb.second().value() << " " << lb.third().value());
  // The intrinsic sequence's last angle is 0 at lock; an extrinsic <A1, A2, A3> is the intrinsic
  // <A3, A2, A1> with the angles reversed, so there the first angle is 0.
  if constexpr (std::is_same_v<typename E::order, rotkit::intrinsic>) {
    CHECK(lb.third().value() == 0);
  } else {
    CHECK(lb.first().value() == 0);
  }
  CHECK(rotkit::same_rotation(lb, locked, 64 * std::numeric_limits<double>::epsilon()));
  CHECK(e != locked);
}
}  // namespace

TEST_CASE("coverage: every Euler sequence, intrinsic and extrinsic, away from and at gimbal lock",
          "[coverage][euler][REQ-REP-5][REQ-REP-6][REQ-ASR-3]") {
  using namespace rotkit;
  using x = axis::x;
  using y = axis::y;
  using z = axis::z;
  // Tait-Bryan: locked at +-90 degrees; proper Euler: at 0 and 180.
  check_euler_sequence<euler<x, y, z, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<x, z, y, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<y, x, z, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<y, z, x, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<z, x, y, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<z, y, x, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<x, y, x, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<x, z, x, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<y, x, y, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<y, z, y, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<z, x, z, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<z, y, z, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<x, y, z, extrinsic, double, degree>>(90);
  check_euler_sequence<euler<z, y, x, extrinsic, double, degree>>(-90);
  check_euler_sequence<euler<z, x, z, extrinsic, double, degree>>(180);
  check_euler_sequence<euler<y, x, y, extrinsic, double, degree>>(0);
}
