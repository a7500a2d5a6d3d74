// tests/fixed_test.cpp — rotkit/fixed.hpp against exact references.
//
//   * from_double, +, -, *, fixed_cast: against independent references (std::nearbyint in the
//     default round-to-nearest-even mode on exact doubles for q15; MPFR integer arithmetic for
//     q31), on edge values and fixed-seed random samples;
//   * Clarke beta: |result - (a + 2b)/sqrt 3| <= 0.5 + 2^-28 LSB unless saturated (MPFR, 200 bits);
//   * rotation / Park / inverse Park with a given (cos, sin): equal to the exact dot product rounded
//     to nearest-even and saturated (MPFR, exact);
//   * Park / inverse Park against the exact angle, with the correctly rounded (cos, sin) of the
//     4096-entry tables: max error <= 0.5 + 0.5 (|x| + |y|) LSB; the measured maxima are printed.
#include <rotkit/clarke_park.hpp>
#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "test_tools.hpp"

namespace {

using rotkit::q15;
using rotkit::q31;
using rotkit_test::mp;
using rotkit_test::opaque;

struct lcg {
  std::uint64_t s;
  std::uint64_t next() noexcept {
    s = s * 6364136223846793005u + 1442695040888963407u;
    return s >> 16;
  }
  template <class Q>
  Q q() noexcept {
    // mostly uniform raw values, sometimes an edge neighbourhood
    const std::uint64_t r = next();
    using I = typename Q::raw_type;
    constexpr std::int64_t lo = std::numeric_limits<I>::min(), hi = std::numeric_limits<I>::max();
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    std::int64_t v = lo + static_cast<std::int64_t>(r % span);
    switch (r >> 44 & 15u) {
      case 0: v = lo + static_cast<std::int64_t>(r % 4); break;
      case 1: v = hi - static_cast<std::int64_t>(r % 4); break;
      case 2: v = static_cast<std::int64_t>(r % 7) - 3; break;
      default: break;
    }
    return Q::from_raw(static_cast<I>(v));
  }
};

template <class Q>
std::int64_t clamp(std::int64_t v) {
  return v < Q::raw_min ? Q::raw_min : (v > Q::raw_max ? Q::raw_max : v);
}

// RN-even(num * 2^-shift) for an integer num held exactly in MPFR.
std::int64_t mp_round_shift(mpfr_srcptr num, int shift) {
  mp t(256);
  mpfr_mul_2si(t, num, -shift, MPFR_RNDN);
  mpfr_rint(t, t, MPFR_RNDN);
  return mpfr_get_si(t, MPFR_RNDN);
}

TEST_CASE("fixed: from_double rounds to nearest-even and saturates", "[REQ-ACC-10][REQ-BAD-5]") {
  lcg g{1};
  int bad = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (static_cast<double>(g.next() >> 5) * 0x1p-43 - 1.0) * 1.25;     // [-1.25, 1.25)
    const double half_lsb = (i % 3 == 0) ? std::nearbyint(x * 0x1p16) * 0x1p-16 : x;  // exact midpoints too
    const auto e15 = clamp<q15>(static_cast<std::int64_t>(std::nearbyint(half_lsb * 0x1p15)));
    const auto e31 = clamp<q31>(static_cast<std::int64_t>(std::nearbyint(half_lsb * 0x1p31)));
    if (q15::from_double(half_lsb).raw() != e15 || q31::from_double(half_lsb).raw() != e31) ++bad;
    if (q15::from_double(half_lsb).to_double() != static_cast<double>(e15) * 0x1p-15) ++bad;
  }
  CHECK(bad == 0);
  CHECK(q15::from_double(1.0) == q15::max());
  CHECK(q31::from_double(0x1.fffffffcp-1) == q31::max());  // 2^31 - 0.5: tie, to even 2^31, saturates
  CHECK(q31::from_double(-std::numeric_limits<double>::infinity()) == q31::min());
  CHECK(q15::from_double(std::numeric_limits<double>::quiet_NaN()).raw() == 0);
}

template <class Q>
void arithmetic_against_reference(std::uint64_t seed) {
  lcg g{seed};
  int bad = 0;
  mp p(256);
  for (int i = 0; i < 200000; ++i) {
    const Q a = g.q<Q>();
    const Q b = g.q<Q>();
    const std::int64_t ra = a.raw(), rb = b.raw();
    if ((a + b).raw() != clamp<Q>(ra + rb)) ++bad;
    if ((a - b).raw() != clamp<Q>(ra - rb)) ++bad;
    if ((-a).raw() != clamp<Q>(-ra)) ++bad;
    mpfr_set_si(p, ra, MPFR_RNDN);
    mpfr_mul_si(p, p, rb, MPFR_RNDN);  // exact at 256 bits
    if ((a * b).raw() != clamp<Q>(mp_round_shift(p, Q::frac_bits))) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("fixed: q15 arithmetic against exact references", "[REQ-ACC-10]") { arithmetic_against_reference<q15>(2); }
TEST_CASE("fixed: q31 arithmetic against exact references", "[REQ-ACC-10]") { arithmetic_against_reference<q31>(3); }

TEST_CASE("fixed: q15 multiplication, exhaustive over one operand", "[REQ-ACC-10]") {
  // a * b for every a and 64 b values (edges and random): 4.2 million products
  lcg g{4};
  int bad = 0;
  for (int j = 0; j < 64; ++j) {
    const q15 b = (j == 0) ? q15::min() : (j == 1) ? q15::max() : g.q<q15>();
    for (std::int32_t ra = -32768; ra <= 32767; ++ra) {
      const q15 a = q15::from_raw(static_cast<std::int16_t>(ra));
      const double exact = static_cast<double>(ra) * static_cast<double>(b.raw()) * 0x1p-15;  // exact
      if ((a * b).raw() != clamp<q15>(static_cast<std::int64_t>(std::nearbyint(exact)))) ++bad;
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("fixed: fixed_cast", "[REQ-ACC-10]") {
  lcg g{5};
  int bad = 0;
  for (int i = 0; i < 100000; ++i) {
    const q31 w = g.q<q31>();
    const auto e = clamp<q15>(static_cast<std::int64_t>(std::nearbyint(static_cast<double>(w.raw()) * 0x1p-16)));
    if (rotkit::fixed_cast<q15>(w).raw() != e) ++bad;
    const q15 h = g.q<q15>();
    if (rotkit::fixed_cast<q31>(h).raw() != std::int64_t{h.raw()} * 65536) ++bad;
  }
  CHECK(bad == 0);
}

template <class Q>
void clarke_bound(std::uint64_t seed) {
  lcg g{seed};
  mp k(256);
  mpfr_sqrt_ui(k, 3, MPFR_RNDN);
  mpfr_ui_div(k, 1, k, MPFR_RNDN);
  mp t(256);
  mp e(256);
  double worst = 0;
  int not_rn = 0;
  for (int i = 0; i < 300000; ++i) {
    const Q a = g.q<Q>();
    const Q b = g.q<Q>();
    const auto r = rotkit::clarke(a, b);
    if (!(r.alpha == a)) ++not_rn;
    mpfr_set_si(t, std::int64_t{a.raw()} + 2 * std::int64_t{b.raw()}, MPFR_RNDN);
    mpfr_mul(t, t, k, MPFR_RNDN);  // exact beta in raw units, 256 bits
    const double ex = mpfr_get_d(t, MPFR_RNDN);
    if (ex > static_cast<double>(Q::raw_max) || ex < static_cast<double>(Q::raw_min)) {
      if (r.beta.raw() != (ex > 0 ? Q::raw_max : Q::raw_min)) ++not_rn;
      continue;
    }
    mpfr_sub_si(e, t, r.beta.raw(), MPFR_RNDN);
    const double err = std::fabs(mpfr_get_d(e, MPFR_RNDN));
    if (err > worst) worst = err;
    mpfr_rint(e, t, MPFR_RNDN);
    if (mpfr_get_si(e, MPFR_RNDN) != r.beta.raw()) ++not_rn;
  }
  std::printf("clarke q%d: max |beta error| = %.9f LSB, %d results not the correctly rounded one\n", Q::frac_bits,
              worst, not_rn);
  CHECK(worst <= 0.5 + 0x1p-28);
  CHECK(not_rn == 0);
}

TEST_CASE("fixed: Clarke transform error (q15)", "[REQ-ACC-11]") { clarke_bound<q15>(6); }
TEST_CASE("fixed: Clarke transform error (q31)", "[REQ-ACC-11]") { clarke_bound<q31>(7); }

// RN-even and saturated (c x + s y) 2^-F, exactly.
template <class Q>
std::int64_t exact_dot(Q c, Q x, Q s, Q y) {
  mp a(256);
  mp b(256);
  mpfr_set_si(a, c.raw(), MPFR_RNDN);
  mpfr_mul_si(a, a, x.raw(), MPFR_RNDN);
  mpfr_set_si(b, s.raw(), MPFR_RNDN);
  mpfr_mul_si(b, b, y.raw(), MPFR_RNDN);
  mpfr_add(a, a, b, MPFR_RNDN);  // exact
  return clamp<Q>(mp_round_shift(a, Q::frac_bits));
}

template <class Q>
void rotation_given_pair(std::uint64_t seed) {
  lcg g{seed};
  int bad = 0;
  for (int i = 0; i < 100000; ++i) {
    const Q c = g.q<Q>(), s = g.q<Q>(), x = g.q<Q>(), y = g.q<Q>();
    const auto r = rotkit::fixed_rotation2<Q>::from_cos_sin(c, s);
    const auto p = r * rotkit::vec2<Q>{x, y};
    const Q ms = Q::from_raw(0) - s;  // only used where -s does not saturate
    if (p[1].raw() != exact_dot(s, x, c, y)) ++bad;
    if (s != Q::min() && p[0].raw() != exact_dot(c, x, ms, y)) ++bad;
    const auto d = rotkit::park(rotkit::alpha_beta<Q>{x, y}, r);
    if (d.d.raw() != exact_dot(c, x, s, y)) ++bad;
    if (s != Q::min() && d.q.raw() != exact_dot(c, y, ms, x)) ++bad;
    const auto ab = rotkit::inverse_park(rotkit::dq<Q>{x, y}, r);
    if (ab.beta.raw() != exact_dot(s, x, c, y)) ++bad;
    if (s != Q::min() && ab.alpha.raw() != exact_dot(c, x, ms, y)) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("fixed: rotation, Park, inverse Park round the exact dot product once (q15)", "[REQ-ACC-11]") {
  rotation_given_pair<q15>(8);
}
TEST_CASE("fixed: rotation, Park, inverse Park round the exact dot product once (q31)", "[REQ-ACC-11]") {
  rotation_given_pair<q31>(9);
}

// Against the exact rotation by the angle k / 4096 turn (MPFR), with the table's correctly rounded
// (cos, sin): error in LSB compared with 0.5 + dc |x| + ds |y|, dc and ds the entries' own errors
// (<= 0.5 LSB; < 1 LSB for the entries within 0.5 LSB of +1, which saturate to max()).
template <class Q>
void park_against_angle(std::uint64_t seed) {
  const auto table = rotkit::lut::rotation_table<rotkit::fixed_rotation2<Q>, 4096>();
  lcg g{seed};
  mp cs(256), sn(256), t(256), u(256);
  double worst_park = 0, worst_inv = 0, worst_margin = -1;
  for (int i = 0; i < 60000; ++i) {
    const auto k = static_cast<long>(g.next() % 4096);
    const Q x = Q::from_double((static_cast<double>(g.next() % 1000001) / 1000000.0 - 0.5) * 1.4);
    const Q y = Q::from_double((static_cast<double>(g.next() % 1000001) / 1000000.0 - 0.5) * 1.4);
    rotkit_test::exact_cosu(cs, k, 4096);
    rotkit_test::exact_sinu(sn, k, 4096);
    const double X = static_cast<double>(x.raw()), Y = static_cast<double>(y.raw());
    // the table entries' own errors (<= 0.5 LSB, 1 LSB where +1 saturated to max())
    const auto& rot = table[static_cast<std::size_t>(k)];
    mpfr_mul_2si(t, cs, Q::frac_bits, MPFR_RNDN);
    mpfr_sub_si(t, t, rot.cos().raw(), MPFR_RNDN);
    const double dc = std::fabs(mpfr_get_d(t, MPFR_RNDN));
    mpfr_mul_2si(t, sn, Q::frac_bits, MPFR_RNDN);
    mpfr_sub_si(t, t, rot.sin().raw(), MPFR_RNDN);
    const double ds = std::fabs(mpfr_get_d(t, MPFR_RNDN));
    // an entry is off by <= 0.5 LSB, or by < 1 LSB where RN gave +1 and saturated to max()
    const bool sat_c = rot.cos() == Q::max() && dc > 0.5, sat_s = rot.sin() == Q::max() && ds > 0.5;
    if (dc > (sat_c ? 1.0 : 0.5) || ds > (sat_s ? 1.0 : 0.5)) worst_margin = 1;
    const double w = std::ldexp(1.0, -Q::frac_bits);
    const double limit = 0.5 + (dc * std::fabs(X) + ds * std::fabs(Y)) * w;   // c x +- s y
    const double limit2 = 0.5 + (dc * std::fabs(Y) + ds * std::fabs(X)) * w;  // c y +- s x
    // park: d = c x + s y, q = c y - s x (raw units)
    const auto d = rotkit::park(rotkit::alpha_beta<Q>{x, y}, table[static_cast<std::size_t>(k)]);
    const auto ab = rotkit::inverse_park(rotkit::dq<Q>{x, y}, table[static_cast<std::size_t>(k)]);
    const auto err = [&](double a1, bool cos_first, double a2, bool sign_minus, std::int64_t got) {
      mpfr_mul_d(t, cos_first ? cs : sn, a1, MPFR_RNDN);
      mpfr_mul_d(u, cos_first ? sn : cs, a2, MPFR_RNDN);
      if (sign_minus) mpfr_sub(t, t, u, MPFR_RNDN);
      else mpfr_add(t, t, u, MPFR_RNDN);
      const double ex = mpfr_get_d(t, MPFR_RNDN);
      if (ex >= static_cast<double>(Q::raw_max) || ex <= static_cast<double>(Q::raw_min)) return 0.0;  // saturated
      return std::fabs(ex - static_cast<double>(got));
    };
    const double e1 = err(X, true, Y, false, d.d.raw());       // c x + s y
    const double e2 = err(Y, true, X, true, d.q.raw());        // c y - s x
    const double e3 = err(X, true, Y, true, ab.alpha.raw());   // c x - s y
    const double e4 = err(X, false, Y, false, ab.beta.raw());  // s x + c y
    worst_park = std::max({worst_park, e1, e2});
    worst_inv = std::max({worst_inv, e3, e4});
    const double ex_margin = std::max({e1 - limit, e2 - limit2, e3 - limit, e4 - limit2});
    if (ex_margin > 1e-9 && worst_margin <= 1e-9)
      std::printf("  k=%ld x=%.0f y=%.0f dc=%.3f ds=%.3f e=%.3f %.3f %.3f %.3f limit %.3f\n", k, X, Y, dc, ds, e1, e2,
                  e3, e4, limit);
    worst_margin = std::max(worst_margin, ex_margin);
  }
  std::printf(
      "park q%d vs exact angle (4096-entry table, |x|, |y| <= 0.7): max error park %.4f LSB, inverse park %.4f LSB "
      "(bound 0.5 + 0.5(|x|+|y|) = 1.2; 1.55 next to the saturated +1 entries)\n",
      Q::frac_bits, worst_park, worst_inv);
  CHECK(worst_margin <= 1e-9);
}

TEST_CASE("fixed: Park and inverse Park against the exact angle (q15)", "[REQ-ACC-11]") { park_against_angle<q15>(10); }
TEST_CASE("fixed: Park and inverse Park against the exact angle (q31)", "[REQ-ACC-11]") { park_against_angle<q31>(11); }

TEST_CASE("fixed: compile time equals run time", "[REQ-DET-3]") {
  constexpr auto r = rotkit::fixed_rotation2<q15>{rotkit::turns<double>{0.1}};
  constexpr auto c = rotkit::park(rotkit::alpha_beta<q15>{q15::from_double(0.3), q15::from_double(-0.7)}, r);
  volatile double a = 0.3, b = -0.7, t = 0.1;
  const auto rr = rotkit::fixed_rotation2<q15>{rotkit::turns<double>{t}};
  const auto cr = rotkit::park(rotkit::alpha_beta<q15>{q15::from_double(a), q15::from_double(b)}, rr);
  CHECK(r == rr);
  CHECK(c.d == cr.d);
  CHECK(c.q == cr.q);
}

}  // namespace

// ---- run-time outcomes the other cases leave untaken (found with tools/analysis.sh coverage) ----

namespace {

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

TEST_CASE("fixed: fixed_rotation2 == compares cos and sin", "[coverage][fixed][REQ-ACC-11][REQ-ASR-3]") {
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

TEST_CASE("fixed: mul_round_shift equals a 128-bit reference, every shift 1..126",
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

TEST_CASE("fixed: mul_round_shift ties and near-ties in the high word (shift > 64)",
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

TEST_CASE("fixed: round_saturate and fixed-point saturation", "[coverage][fixed][REQ-ACC-10][REQ-BAD-5][REQ-ASR-3]") {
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
