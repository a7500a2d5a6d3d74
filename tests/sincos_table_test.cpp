// tests/sincos_table_test.cpp — the stored numbers of the double sin/cos kernel, re-derived with
// MPFR at 2048 bits and compared bit for bit (tools/gen_constants/run.sh prints them).
//
// * detail::trig_nodes[k], k = 0 .. 101, for x_k = k/128: sin_hi = sin x_k rounded to nearest with
//   26 significant bits, sin_lo = RN(sin x_k - sin_hi) in double, sin = RN(sin x_k); likewise
//   for cos. Also the properties the kernel relies on: hi has at most 26 significant bits (so that
//   hi * dh is exact for |dh| <= 2^-8 a multiple of 2^-35), every |r| <= pi/4 + 2^-10 rounds to a
//   node k <= 101, sin_hi >= 2^-8 for k >= 1 and cos_hi >= 0.7 (FastTwoSum's preconditions
//   against |cos_hi dh|, |sin_hi dh| <= 2^-8).
// * detail::cody_waite_small_pi_2: pi/2 minus the pieces before it truncated to 47 significant
//   bits (twice), then RN of the rest; cody_waite_small_limit a power of two with
//   k = round(x * 2/pi) < 2^(53 - 47) for |x| below it (k * piece exact).
#include <rotkit/math/sincos.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"

namespace {

using rotkit_test::mp;
constexpr mpfr_prec_t prec = 2048;

using rotkit_test::hex;

// Significant bits of a finite double (0 for 0).
int significant_bits(double v) {
  if (v == 0.0) return 0;
  int e = 0;
  double m = std::frexp(std::fabs(v), &e);  // [1/2, 1)
  int bits = 0;
  while (m != 0.0) {
    m = m * 2.0;
    const double whole = std::floor(m);
    m -= whole;
    ++bits;
  }
  return bits;
}

struct split {
  double hi, lo, rn;
};

// hi = RN_26(v), lo = RN(v - hi), rn = RN(v).
split short_split(mpfr_srcptr v) {
  mp hi(26);
  mpfr_set(hi, v, MPFR_RNDN);
  mp rest(prec);
  mpfr_sub(rest, v, hi, MPFR_RNDN);
  return {mpfr_get_d(hi, MPFR_RNDN), mpfr_get_d(rest, MPFR_RNDN), mpfr_get_d(v, MPFR_RNDN)};
}

// The six stored numbers of a node, bit for bit.
void check_same_node(const rotkit::detail::trig_node& got, const rotkit::detail::trig_node& want) {
  CHECK(rotkit_test::same_bits(got.sin_hi, want.sin_hi));
  CHECK(rotkit_test::same_bits(got.sin_lo, want.sin_lo));
  CHECK(rotkit_test::same_bits(got.sin, want.sin));
  CHECK(rotkit_test::same_bits(got.cos_hi, want.cos_hi));
  CHECK(rotkit_test::same_bits(got.cos_lo, want.cos_lo));
  CHECK(rotkit_test::same_bits(got.cos, want.cos));
}

}  // namespace

TEST_CASE("sin/cos node table: every entry equals MPFR's, bit for bit", "[constants][REQ-ACC-6]") {
  using rotkit::detail::trig_node_count;
  using rotkit::detail::trig_nodes;
  REQUIRE(trig_node_count == 102);
  // The largest |r| the kernel sees is pi/4 plus rounding: it rounds to a node k <= 101 (the
  // index is clamped anyway, but no valid input should need the clamp).
  CHECK((static_cast<double>(trig_node_count - 1) + 0.5) / 128.0 > 0x1.921fb54442d19p-1 + 0x1p-10);
  mp x(prec), s(prec), c(prec);
  for (std::size_t k = 0; k < trig_node_count; ++k) {
    mpfr_set_ui(x, static_cast<unsigned long>(k), MPFR_RNDN);
    mpfr_div_2ui(x, x, 7, MPFR_RNDN);
    mpfr_sin_cos(s, c, x, MPFR_RNDN);
    const split es = short_split(s), ec = short_split(c);
    const rotkit::detail::trig_node& n = trig_nodes[k];
    INFO("k = " << k << " sin {" << hex(n.sin_hi) << ", " << hex(n.sin_lo) << ", " << hex(n.sin) << "} expected {"
                << hex(es.hi) << ", " << hex(es.lo) << ", " << hex(es.rn) << "}; cos {" << hex(n.cos_hi) << ", "
                << hex(n.cos_lo) << ", " << hex(n.cos) << "} expected {" << hex(ec.hi) << ", " << hex(ec.lo) << ", "
                << hex(ec.rn) << "}");
    check_same_node(n, rotkit::detail::trig_node{es.hi, es.lo, ec.hi, ec.lo, es.rn, ec.rn});
    CHECK(significant_bits(n.sin_hi) <= 26);
    CHECK(significant_bits(n.cos_hi) <= 26);
    if (k >= 1) CHECK(n.sin_hi >= 0x1p-8);
    CHECK(n.cos_hi >= 0.7);
  }
}

TEST_CASE("signed node table: the nodes of -k are those of k with the sine negated", "[constants][REQ-ACC-6]") {
  using rotkit::detail::trig_node_count;
  using rotkit::detail::trig_nodes;
  using rotkit::detail::trig_signed_node_count;
  using rotkit::detail::trig_signed_nodes;
  REQUIRE(trig_signed_node_count == 2 * trig_node_count - 1);
  for (std::size_t k = 0; k < trig_node_count; ++k) {
    INFO("k = " << k);
    const rotkit::detail::trig_node& n = trig_nodes[k];
    check_same_node(trig_signed_nodes.v[trig_node_count - 1 + k], n);
    // Node 0 appears once, with +0 sines; the others mirrored.
    const rotkit::detail::trig_node mirrored =
        k == 0 ? n : rotkit::detail::trig_node{-n.sin_hi, -n.sin_lo, n.cos_hi, n.cos_lo, -n.sin, n.cos};
    check_same_node(trig_signed_nodes.v[trig_node_count - 1 - k], mirrored);
  }
}

TEST_CASE("small-argument Cody-Waite pieces of pi/2 equal MPFR's", "[constants][REQ-ACC-6]") {
  using rotkit::detail::cody_waite_small_limit;
  using rotkit::detail::cody_waite_small_pi_2;
  constexpr int bits = 47;
  mp rest(prec), part(bits), last(53);
  mpfr_const_pi(rest, MPFR_RNDN);
  mpfr_div_2ui(rest, rest, 1, MPFR_RNDN);
  for (int i = 0; i < 2; ++i) {
    mpfr_set(part, rest, MPFR_RNDZ);
    INFO("piece " << i << " = " << hex(cody_waite_small_pi_2[i]));
    CHECK(rotkit_test::same_bits(cody_waite_small_pi_2[i], mpfr_get_d(part, MPFR_RNDN)));
    CHECK(significant_bits(cody_waite_small_pi_2[i]) <= bits);
    mpfr_sub(rest, rest, part, MPFR_RNDN);
  }
  mpfr_set(last, rest, MPFR_RNDN);
  CHECK(rotkit_test::same_bits(cody_waite_small_pi_2[2], mpfr_get_d(last, MPFR_RNDN)));
  // |x| < limit: k <= RN(limit * 2/pi) + 1 < 2^(53 - bits), so k * piece is exact.
  int e = 0;
  CHECK(std::frexp(cody_waite_small_limit, &e) == 0.5);  // a power of two
  CHECK(std::floor(cody_waite_small_limit * 0.6366197723675814) + 1.0 < std::ldexp(1.0, 53 - bits));
}

// math::sin/cos/sincos<double> reduce pi/4 < |x| < 2^6 inside the kernel function
// (detail::sincos_core, a copy of reduce_half_pi's Cody-Waite branch for that range, so that a
// table over a turn makes one call per value). Its results must equal, bit for bit, those of the
// separate steps: reduce_half_pi, the dword kernel, the quadrant rotation. 2^20 random x of
// either sign in (pi/4, 2^6), the doubles within 8 ULP of each multiple q pi/2 (q = 1 .. 40, where
// r is smallest and the low word matters most) and the ends of the range.
TEST_CASE("double sin/cos/sincos: the kernel's own Cody-Waite branch equals reduce_half_pi, bit for bit",
          "[reduce][REQ-ACC-1]") {
  using namespace rotkit::detail;
  std::vector<double> xs = {std::nextafter(0.78539816339744830962, 1.0), std::nextafter(64.0, 0.0)};
  rotkit_test::seeded_rng<0x5c0de5u> g(1);
  for (int i = 0; i < (1 << 20); ++i) {
    const double x = 0.78539816339744830962 + g.unit() * (64.0 - 0.78539816339744830962);
    xs.push_back((i & 1) != 0 ? -x : x);
  }
  for (int q = 1; q <= 40; ++q) {
    double x = q * 1.5707963267948966;
    for (int i = 0; i < 8; ++i) x = std::nextafter(x, 0.0);
    for (int i = 0; i < 17; ++i, x = std::nextafter(x, 100.0)) {
      if (x > 0.78539816339744830962 && x < 64.0) {
        xs.push_back(x);
        xs.push_back(-x);
      }
    }
  }
  std::size_t mismatches = 0;
  for (const double x : xs) {
    const quadrant_reduced<double> red = reduce_half_pi(x);
    const rotkit::sincos_result<double> k = sincos_kernel(red.r), want = rotate_quadrant(k.sin, k.cos, red.quadrant),
                                        got = rotkit::math::sincos(x);
    const bool same = rotkit_test::same_bits(got.sin, want.sin) && rotkit_test::same_bits(got.cos, want.cos) &&
                      rotkit_test::same_bits(rotkit::math::sin(x), want.sin) &&
                      rotkit_test::same_bits(rotkit::math::cos(x), want.cos);
    if (!same && mismatches++ < 5) UNSCOPED_INFO("x = " << hex(x));
  }
  INFO(xs.size() << " inputs");
  CHECK(mismatches == 0);
}

// The float reduction's constants (detail/reduce.hpp): pi/2 = p0 + p1 + p2 + p3 + rest with
// p0 + p1 = pi/2 rounded to a multiple of 2^-24, p0 its leading 18 bits (truncated), p2 the
// leading 18 bits of pi/2 - p0 - p1 (truncated), p3 = RN of the rest; and the Payne-Hanek
// product's P1 = pi/2 rounded to 12 bits, P2 = RN(pi/2 - P1).
TEST_CASE("float reduction constants equal MPFR's", "[constants][REQ-ACC-6]") {
  using rotkit::detail::cody_waite_small_pi_2_float;
  mp half_pi(prec), grid(prec), rest(prec), part18(18), last(24), d(prec);
  mpfr_const_pi(half_pi, MPFR_RNDN);
  mpfr_div_2ui(half_pi, half_pi, 1, MPFR_RNDN);
  mpfr_mul_2ui(grid, half_pi, 24, MPFR_RNDN);
  mpfr_rint(grid, grid, MPFR_RNDN);
  mpfr_div_2ui(grid, grid, 24, MPFR_RNDN);  // p0 + p1
  mpfr_set(part18, grid, MPFR_RNDZ);
  CHECK(rotkit_test::same_bits(cody_waite_small_pi_2_float[0], mpfr_get_flt(part18, MPFR_RNDN)));
  mpfr_sub(d, grid, part18, MPFR_RNDN);  // exact: p1 fits in a float
  CHECK(rotkit_test::same_bits(cody_waite_small_pi_2_float[1], mpfr_get_flt(d, MPFR_RNDN)));
  mpfr_sub(rest, half_pi, grid, MPFR_RNDN);
  mpfr_set(part18, rest, MPFR_RNDZ);
  CHECK(rotkit_test::same_bits(cody_waite_small_pi_2_float[2], mpfr_get_flt(part18, MPFR_RNDN)));
  mpfr_sub(rest, rest, part18, MPFR_RNDN);
  mpfr_set(last, rest, MPFR_RNDN);
  CHECK(rotkit_test::same_bits(cody_waite_small_pi_2_float[3], mpfr_get_flt(last, MPFR_RNDN)));
  // What the exactness argument needs: k < 2^6 below the limit, so k * p_i is exact for pieces
  // of at most 18 bits; p1 a multiple of 2^-24 (so h1 stays on the 2^-24 grid).
  for (int i = 0; i < 3; ++i) CHECK(significant_bits(static_cast<double>(cody_waite_small_pi_2_float[i])) <= 18);
  CHECK(std::ldexp(static_cast<double>(cody_waite_small_pi_2_float[1]), 24) ==
        std::floor(std::ldexp(static_cast<double>(cody_waite_small_pi_2_float[1]), 24)));
  CHECK(std::floor(static_cast<double>(rotkit::detail::cody_waite_small_limit_float) * 0.6366197723675814) + 1.0 <
        64.0);
  mp p12(12);
  mpfr_set(p12, half_pi, MPFR_RNDN);
  CHECK(rotkit_test::same_bits(rotkit::detail::payne_hanek_pi_2_float[0], mpfr_get_flt(p12, MPFR_RNDN)));
  mpfr_sub(d, half_pi, p12, MPFR_RNDN);
  CHECK(rotkit_test::same_bits(rotkit::detail::payne_hanek_pi_2_float[1], mpfr_get_flt(d, MPFR_RNDN)));
}

// The reductions' claims about how close a float comes to a multiple of pi/2, by trying every
// float in (pi/4, 2^6) (the double reduction, accurate to far below these distances, is the
// reference), and the float reduction's remainder against it on the same inputs: within
// 2^-48 |r| + 2^-60 (the bound in detail/reduce.hpp, with margin for the reference's 2^-53).
TEST_CASE("float Cody-Waite: every float below 2^6 reduced to its documented accuracy", "[reduce][REQ-ACC-1]") {
  double min_r = 1.0;
  float min_x = 0.0f;
  double worst = 0.0;
  std::uint32_t first = 0;
  const float start = 0x1.921fb6p-1f;  // pi/4 rounded up: the first float above pi/4
  std::memcpy(&first, &start, sizeof first);
  for (std::uint32_t b = first; b < 0x42800000u; ++b) {
    float x = 0.0f;
    std::memcpy(&x, &b, sizeof x);
    const auto want = rotkit::detail::reduce_half_pi(static_cast<double>(x));
    const auto got = rotkit::detail::reduce_half_pi(x);
    const double r = want.r.hi + want.r.lo;
    if (got.quadrant != want.quadrant) {
      // a tie of the rounding of k: both remainders within pi/4 + 2^-17 of zero
      REQUIRE(std::fabs(r) > 0.78);
      continue;
    }
    if (std::fabs(r) < min_r) {
      min_r = std::fabs(r);
      min_x = x;
    }
    const double err = std::fabs((static_cast<double>(got.r.hi) - r) + static_cast<double>(got.r.lo));
    worst = std::max(worst, err / (std::ldexp(std::fabs(r), -48) + 0x1p-60));
  }
  INFO("closest: |r| = " << hex(min_r) << " at x = " << hex(static_cast<double>(min_x)));
  CHECK(min_r >= 0x1.99bc5bp-27);
  CHECK(std::ldexp(min_r, 26) < 0.81);  // it is 2^-26.32, as documented
  INFO("largest error / bound: " << worst);
  CHECK(worst <= 1.0);
}

// payne_hanek_float (|x| >= 2^6) against the double reduction: 2^20 random float bit patterns of
// every exponent and the floats closest to a multiple of pi/2 (x = 0x1.f37c8ap+95, |r| =
// 2^-29.21, the closest of all floats; x = 0x1.f9cbe2p+7, 2^-27.83, the closest below 2^20),
// within 2^-33 relative (the bound derived in detail/reduce.hpp; the reference adds 2^-53).
TEST_CASE("float Payne-Hanek: remainders within 2^-33 relative", "[reduce][REQ-ACC-1]") {
  std::mt19937 gen(20261214u);
  std::uniform_int_distribution<std::uint32_t> bits(0x42800000u, 0x7f7fffffu);
  double worst = 0.0;
  for (int i = 0; i <= (1 << 20); ++i) {
    const std::uint32_t b = i == 0 ? 0x6f79be45u : (i == 1 ? 0x437ce5f1u : bits(gen));  // the two first
    float x = 0.0f;
    std::memcpy(&x, &b, sizeof x);
    for (const float y : {x, -x}) {
      const auto want = rotkit::detail::reduce_half_pi(static_cast<double>(y));
      const auto got = rotkit::detail::payne_hanek_float(y);
      const double r = want.r.hi + want.r.lo;
      INFO("x = " << hex(static_cast<double>(y)));
      REQUIRE(got.quadrant == want.quadrant);
      const double err = std::fabs((static_cast<double>(got.r.hi) - r) + static_cast<double>(got.r.lo));
      worst = std::max(worst, err / std::fabs(r));
    }
  }
  INFO("largest relative error: 2^" << std::log2(worst));
  CHECK(worst <= 0x1p-33);
}
