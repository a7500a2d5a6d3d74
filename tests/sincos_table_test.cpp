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

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "catch.hpp"
#include "mpfr_oracle.hpp"

namespace {

using rotkit_test::mp;
constexpr mpfr_prec_t prec = 2048;

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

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

}  // namespace

TEST_CASE("sin/cos node table: every entry equals MPFR's, bit for bit", "[constants]") {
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
                << hex(n.cos_lo) << ", " << hex(n.cos) << "} expected {" << hex(ec.hi) << ", " << hex(ec.lo)
                << ", " << hex(ec.rn) << "}");
    CHECK(rotkit_test::same_bits(n.sin_hi, es.hi));
    CHECK(rotkit_test::same_bits(n.sin_lo, es.lo));
    CHECK(rotkit_test::same_bits(n.sin, es.rn));
    CHECK(rotkit_test::same_bits(n.cos_hi, ec.hi));
    CHECK(rotkit_test::same_bits(n.cos_lo, ec.lo));
    CHECK(rotkit_test::same_bits(n.cos, ec.rn));
    CHECK(significant_bits(n.sin_hi) <= 26);
    CHECK(significant_bits(n.cos_hi) <= 26);
    if (k >= 1) CHECK(n.sin_hi >= 0x1p-8);
    CHECK(n.cos_hi >= 0.7);
  }
}

TEST_CASE("signed node table: the nodes of -k are those of k with the sine negated", "[constants]") {
  using rotkit::detail::trig_node_count;
  using rotkit::detail::trig_nodes;
  using rotkit::detail::trig_signed_node_count;
  using rotkit::detail::trig_signed_nodes;
  REQUIRE(trig_signed_node_count == 2 * trig_node_count - 1);
  for (std::size_t k = 0; k < trig_node_count; ++k) {
    INFO("k = " << k);
    const rotkit::detail::trig_node& p = trig_signed_nodes.v[trig_node_count - 1 + k];
    const rotkit::detail::trig_node& m = trig_signed_nodes.v[trig_node_count - 1 - k];
    const rotkit::detail::trig_node& n = trig_nodes[k];
    CHECK(rotkit_test::same_bits(p.sin_hi, n.sin_hi));
    CHECK(rotkit_test::same_bits(p.sin_lo, n.sin_lo));
    CHECK(rotkit_test::same_bits(p.sin, n.sin));
    CHECK(rotkit_test::same_bits(p.cos_hi, n.cos_hi));
    CHECK(rotkit_test::same_bits(p.cos_lo, n.cos_lo));
    CHECK(rotkit_test::same_bits(p.cos, n.cos));
    // Node 0 appears once, with +0 sines; the others mirrored.
    CHECK(rotkit_test::same_bits(m.sin_hi, k == 0 ? n.sin_hi : -n.sin_hi));
    CHECK(rotkit_test::same_bits(m.sin_lo, k == 0 ? n.sin_lo : -n.sin_lo));
    CHECK(rotkit_test::same_bits(m.sin, k == 0 ? n.sin : -n.sin));
    CHECK(rotkit_test::same_bits(m.cos_hi, n.cos_hi));
    CHECK(rotkit_test::same_bits(m.cos_lo, n.cos_lo));
    CHECK(rotkit_test::same_bits(m.cos, n.cos));
  }
}

TEST_CASE("small-argument Cody-Waite pieces of pi/2 equal MPFR's", "[constants]") {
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
