// Run-time tests of signed_permutation and the board orientations: int16 samples at their edge
// values through every one of the 24 rotations in both forms, the poisoned value from run-time bad
// input, RN(sqrt(1/2)) against MPFR, run-time conversions with the bits of constant evaluation,
// and the MAVLink look-up. Inputs go through volatile (opaque, pick) so the code under test runs.
#include <rotkit/board_orientation.hpp>
#include <rotkit/rotkit.hpp>
#include <rotkit/signed_permutation.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "test_tools.hpp"

namespace {
using rotkit::signed_axis;
using rotkit::signed_permutation;
using rotkit::vec3;
using rotkit_test::opaque;
using rotkit_test::same_bits;
using i16 = std::int16_t;

// One of the 24, chosen through a volatile index.
signed_permutation pick(std::size_t k) {
  volatile std::size_t i = k;
  return rotkit::all_signed_permutations[i];
}
signed_axis opaque_axis(int code) {
  volatile int c = code;
  return static_cast<signed_axis>(c);
}

// The reference: P v from the matrix, in int64 (no overflow possible).
std::array<std::int64_t, 3> reference(const signed_permutation& p, const vec3<i16>& v) {
  const rotkit::mat3<double> m = p.matrix();
  std::array<std::int64_t, 3> r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r[i] += static_cast<std::int64_t>(m(i, j)) * v[j];
  return r;
}

constexpr i16 lo = std::numeric_limits<i16>::min();
constexpr i16 hi = std::numeric_limits<i16>::max();

}  // namespace

TEST_CASE("signed_permutation: int16 samples at the edges, saturating and widening, all 24", "[REQ-MNT-4]") {
  const i16 edges[] = {lo, static_cast<i16>(lo + 1), -2, -1, 0, 1, 2, static_cast<i16>(hi - 1), hi};
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < 24; ++k) {
    const signed_permutation p = pick(k);
    for (const i16 a : edges)
      for (const i16 b : edges)
        for (const i16 c : edges) {
          volatile i16 va = a, vb = b, vc = c;
          const vec3<i16> v{va, vb, vc};
          const std::array<std::int64_t, 3> ref = reference(p, v);
          const vec3<std::int32_t> w = p.apply_widening(v);
          const vec3<i16> s = p.apply_saturating(v);
          const std::array<std::int32_t, 3> wa = p.apply_widening(std::array<i16, 3>{va, vb, vc});
          const std::array<i16, 3> sa = p.apply_saturating(std::array<i16, 3>{va, vb, vc});
          for (std::size_t i = 0; i < 3; ++i) {
            REQUIRE(w[i] == ref[i]);  // exact
            REQUIRE(wa[i] == ref[i]);
            const std::int64_t clamped = ref[i] > hi ? hi : ref[i];  // only -(-32768) can leave the range
            REQUIRE(ref[i] >= lo);
            REQUIRE(s[i] == clamped);
            REQUIRE(sa[i] == clamped);
            saturated += ref[i] > hi ? 1U : 0U;
          }
        }
  }
  // Each of the 24 negates at least one axis except the identity and the 3 pure permutations,
  // so -32768 really went through the saturating branch.
  REQUIRE(saturated > 0);
}

TEST_CASE("signed_permutation: int32 and float samples at run time", "[REQ-MNT-4]") {
  volatile std::int32_t m32 = std::numeric_limits<std::int32_t>::min();
  const signed_permutation p = pick(0);  // x' = -z, y' = -y, z' = -x (all negated)
  REQUIRE(p.sign(0) < 0);
  const vec3<std::int32_t> v{m32, m32, 7};
  const vec3<std::int32_t> s = p.apply_saturating(v);
  const vec3<std::int64_t> w = p.apply_widening(v);
  REQUIRE(w == vec3<std::int64_t>{-7, std::int64_t{1} << 31, std::int64_t{1} << 31});
  for (std::size_t i = 0; i < 3; ++i) {
    REQUIRE(s[i] ==
            (w[i] > std::numeric_limits<std::int32_t>::max() ? std::numeric_limits<std::int32_t>::max() : w[i]));
  }
  const vec3<float> f = p * vec3<float>{opaque(1.5F), opaque(-0.0F), opaque(3.0F)};
  const vec3<float> expect = p.matrix<float>() * vec3<float>{1.5F, -0.0F, 3.0F};
  for (std::size_t i = 0; i < 3; ++i) REQUIRE(f[i] == expect[i]);
  REQUIRE(same_bits(f[1], 0.0F));  // -(-0) = +0: negation, not a product
}

TEST_CASE("signed_permutation: bad input at run time gives the poisoned value", "[REQ-MNT-2]") {
  const signed_axis bad[][3] = {
      {opaque_axis(1), opaque_axis(2), opaque_axis(-3)},  // det -1
      {opaque_axis(1), opaque_axis(1), opaque_axis(3)},   // repeated
      {opaque_axis(0), opaque_axis(2), opaque_axis(3)},   // not a signed axis
      {opaque_axis(1), opaque_axis(2), opaque_axis(7)},
  };
  for (const auto& b : bad) {
    REQUIRE(!signed_permutation::try_make(b[0], b[1], b[2]));
    const signed_permutation p{b[0], b[1], b[2]};
    REQUIRE(p.is_poisoned());
    REQUIRE(p.sign(0) == 0);
    REQUIRE(p.source_index(1) == 0);
    REQUIRE(rotkit_test::all_nan(p.matrix()));
    REQUIRE(rotkit_test::all_nan(rotkit::rotation_cast<rotkit::rotation3<double>>(p).matrix()));
    const auto q = rotkit::rotation_cast<rotkit::quaternion<float>>(p);
    REQUIRE((std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z())));
    REQUIRE(!rotkit::try_rotation_cast<rotkit::quaternion<double>>(p));
    REQUIRE(!rotkit::try_rotation_cast<rotkit::yaw_pitch_roll<float>>(p));
    REQUIRE((p * pick(3)).is_poisoned());
    REQUIRE((pick(3) * p).is_poisoned());
    REQUIRE(p.inverse().is_poisoned());
    REQUIRE(p == p.inverse());
    const vec3<double> v = p * vec3<double>{1, 2, 3};
    REQUIRE((std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2])));
    REQUIRE(p.apply_saturating(vec3<i16>{lo, 1, 2}) == vec3<i16>{0, 0, 0});
    REQUIRE(p.apply_widening(vec3<i16>{lo, 1, 2}) == vec3<std::int32_t>{0, 0, 0});
    REQUIRE(rotkit_test::all_nan((p * rotkit::board::yaw_45<double>).matrix()));
    REQUIRE(rotkit_test::all_nan((rotkit::board::yaw_45<float> * p).matrix()));
  }
  // Good input at run time: the value, not poisoned.
  const signed_permutation g{opaque_axis(-2), opaque_axis(1), opaque_axis(3)};
  REQUIRE(g == rotkit::board::yaw_90);
  REQUIRE(*signed_permutation::try_make(opaque_axis(-2), opaque_axis(1), opaque_axis(3)) == g);
}

TEST_CASE("signed_permutation: RN(sqrt(1/2)) of float and double against MPFR", "[REQ-MNT-6]") {
  rotkit_test::mp half(rotkit_test::oracle_prec), root(rotkit_test::oracle_prec);
  mpfr_set_d(half.get(), 0.5, MPFR_RNDN);
  mpfr_sqrt(root.get(), half.get(), MPFR_RNDN);
  const float rf = rotkit_test::round_to<float>(root.get());
  const double rd = rotkit_test::round_to<double>(root.get());
  REQUIRE(same_bits(rf, 0x1.6a09e6p-1F));
  REQUIRE(same_bits(rd, 0x1.6a09e667f3bcdp-1));
  // The quaternion of a quarter turn carries them, at run time too, and so do the 45 degree
  // board constants.
  const signed_permutation p = pick(14);  // the identity, 15th in lexicographic order
  REQUIRE(p == signed_permutation{});
  const signed_permutation r90 = p * rotkit::board::roll_90;
  REQUIRE(same_bits(rotkit::rotation_cast<rotkit::quaternion<float>>(r90).x(), rf));
  REQUIRE(same_bits(rotkit::rotation_cast<rotkit::quaternion<double>>(r90).w(), rd));
  REQUIRE(same_bits(opaque(rotkit::board::yaw_45<float>.matrix()(1, 0)), rf));
  REQUIRE(same_bits(opaque(rotkit::board::roll_90_pitch_315<double>.matrix()(0, 0)), rd));
}

TEST_CASE("signed_permutation: run-time conversions have the bits of constant evaluation", "[REQ-MNT-3]") {
  constexpr std::array<rotkit::quaternion<float>, 24> qf = [] {
    std::array<rotkit::quaternion<float>, 24> a{};
    for (std::size_t k = 0; k < 24; ++k)
      a[k] = rotkit::rotation_cast<rotkit::quaternion<float>>(rotkit::all_signed_permutations[k]);
    return a;
  }();
  constexpr std::array<rotkit::quaternion<double>, 24> qd = [] {
    std::array<rotkit::quaternion<double>, 24> a{};
    for (std::size_t k = 0; k < 24; ++k)
      a[k] = rotkit::rotation_cast<rotkit::quaternion<double>>(rotkit::all_signed_permutations[k]);
    return a;
  }();
  for (std::size_t k = 0; k < 24; ++k) {
    const signed_permutation p = pick(k);
    REQUIRE(same_bits(rotkit::rotation_cast<rotkit::quaternion<float>>(p), qf[k]));
    REQUIRE(same_bits(rotkit::rotation_cast<rotkit::quaternion<double>>(p), qd[k]));
    REQUIRE(same_bits(*rotkit::try_rotation_cast<rotkit::quaternion<double>>(p), qd[k]));
    REQUIRE(same_bits(rotkit::rotation_cast<rotkit::rotation3<float>>(p).matrix(), p.matrix<float>()));
    const auto e = rotkit::rotation_cast<rotkit::yaw_pitch_roll<double, rotkit::degree>>(p);
    REQUIRE(rotkit::rotation_cast<rotkit::rotation3<double>>(e).matrix() == p.matrix());
    const auto r = rotkit::rotation_cast<rotkit::rotation3<double>>(p);
    REQUIRE((p * r).matrix() == (p * p).matrix());
    REQUIRE((r * p).matrix() == (p * p).matrix());
  }
}

TEST_CASE("board: MAVLink sensor orientation look-up at run time", "[REQ-MNT-5]") {
  int found = 0;
  for (int id = -2; id <= 101; ++id) {
    volatile int v = id;
    const std::optional<signed_permutation> p = rotkit::board::try_from_mav_sensor_orientation(v);
    found += p ? 1 : 0;
    if (id == 10) REQUIRE((p && *p == rotkit::board::roll_180_yaw_90));
    if (id == 9) REQUIRE(!p);
  }
  REQUIRE(found == 26);
}
