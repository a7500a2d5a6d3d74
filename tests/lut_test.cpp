// tests/lut_test.cpp — rotkit/lut.hpp against MPFR.
//
//   * every entry of sin/cos/sincos tables, for many N, three ranges and all four types (float,
//     double, q15, q31), equals MPFR's correctly rounded value (mpfr_sinu / mpfr_cosu at 200 bits,
//     rounded once: round_to<T> for float/double; RN-even to the 2^-F grid and saturated for Q);
//   * tables built at compile time equal the same tables built at run time, bit for bit;
//   * interpolated look-up (nearest, linear, cubic) against rotkit's double sin of the same phase
//     (< 1 ULP of double: negligible next to the bounds) on 2^15 phases per table; the measured
//     maxima are printed and must stay below the bounds documented in docs/embedded.md.
#include <rotkit/lut.hpp>
#include <rotkit/trig.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "catch.hpp"
#include "mpfr_oracle.hpp"

namespace {

using rotkit::q15;
using rotkit::q31;
using rotkit_test::mp;
namespace lut = rotkit::lut;

// RN of (sin or cos)(m / d turns) in V, from MPFR.
template <class V>
V reference(long m, unsigned long d, bool cosine) {
  mp r(rotkit_test::oracle_prec);
  if (cosine) rotkit_test::exact_cosu(r, m, d);
  else rotkit_test::exact_sinu(r, m, d);
  if constexpr (std::is_same_v<V, float> || std::is_same_v<V, double>) {
    return rotkit_test::round_to<V>(r);
  } else {
    mpfr_mul_2si(r, r, V::frac_bits, MPFR_RNDN);
    mpfr_rint(r, r, MPFR_RNDN);  // ties to even
    return V::saturate_raw(mpfr_get_si(r, MPFR_RNDN));
  }
}

template <class V, std::size_t N>
void check_range(lut::turn_range rg) {
  const auto s = lut::sin_table<V, N>(rg);
  const auto c = lut::cos_table<V, N>(rg);
  const auto sc = lut::sincos_table<V, N>(rg);
  std::size_t bad = 0;
  const long n = static_cast<long>(N);
  const auto d = static_cast<unsigned long>(rg.den * n);
  for (std::size_t k = 0; k < N; ++k) {
    const long m = rg.first * n + static_cast<long>(k) * (rg.last - rg.first);
    const V rs = reference<V>(m, d, false);
    const V rc = reference<V>(m, d, true);
    if (!rotkit_test::same_bits(s[k], rs) || !rotkit_test::same_bits(c[k], rc) ||
        !rotkit_test::same_bits(sc[k].sin, rs) || !rotkit_test::same_bits(sc[k].cos, rc))
      ++bad;
  }
  INFO("N = " << N << ", range [" << rg.first << ", " << rg.last << ") / " << rg.den);
  CHECK(bad == 0);
}

template <class V>
void check_all_sizes() {
  check_range<V, 1>(lut::full_turn);
  check_range<V, 3>(lut::full_turn);
  check_range<V, 4>(lut::full_turn);
  check_range<V, 6>(lut::full_turn);
  check_range<V, 12>(lut::full_turn);
  check_range<V, 64>(lut::full_turn);
  check_range<V, 100>(lut::full_turn);
  check_range<V, 360>(lut::full_turn);
  check_range<V, 1000>(lut::full_turn);
  check_range<V, 1024>(lut::full_turn);
  check_range<V, 4096>(lut::full_turn);
  check_range<V, 256>(lut::quarter_wave);
  check_range<V, 1000>(lut::quarter_wave);
  check_range<V, 100>(lut::turn_range{1, 3, 8});
  check_range<V, 37>(lut::turn_range{-3, 5, 7});
}

// The range limit of turn_range, den N < 2^48, exactly (it used to be den (N + 1) <= 2^48, which
// refused den N = 2^48 - 2): entries at the limit, whose angles have the largest denominators
// (den N for the sine, 4 den N < 2^50 for the cosine), are still correctly rounded, in every
// value type.
template <class V>
void check_entries_at(lut::turn_range rg, std::size_t n) {
  const long ln = static_cast<long>(n);
  const auto d = static_cast<unsigned long>(rg.den * ln);
  std::size_t bad = 0, checked = 0;
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, n / 3, n / 2, n - 1}) {
    if (k >= n) continue;
    const long m = rg.first * ln + static_cast<long>(k) * (rg.last - rg.first);
    const auto s = lut::try_sin_entry<V>(rg, n, k);
    const auto c = lut::try_cos_entry<V>(rg, n, k);
    if (!s || !c || !rotkit_test::same_bits(*s, reference<V>(m, d, false)) ||
        !rotkit_test::same_bits(*c, reference<V>(m, d, true)))
      ++bad;
    ++checked;
  }
  INFO("range [" << rg.first << ", " << rg.last << ") / " << rg.den << ", N = " << n << ": " << checked << " entries");
  CHECK(bad == 0);
}

TEST_CASE("lut: the range limit is den N < 2^48, and entries at the limit are correctly rounded",
          "[REQ-BAD-6][REQ-ACC-8]") {
  constexpr std::int64_t l = std::int64_t{1} << 48;
  struct at_limit {
    lut::turn_range rg;
    std::size_t n;
  };
  const at_limit accepted[] = {
      {{0, 1, (std::int64_t{1} << 47) - 1}, 2},                      // den N = 2^48 - 2 (the case)
      {{1 << 20, (1 << 20) + 1, (std::int64_t{1} << 47) - 1}, 2},    // the same, 2^20 / (2^47 - 1) turns
      {{5, 7, 3}, static_cast<std::size_t>((l - 1) / 3)},            // den N = 2^48 - 1
      {{-1, 1, std::int64_t{1} << 24}, (std::size_t{1} << 24) - 1},  // den N = 2^48 - 2^24
      {{0, 1, l - 1}, 1},                                            // den = 2^48 - 1, N = 1
  };
  for (const at_limit& a : accepted) {
    CHECK(lut::is_valid_range(a.rg, a.n));
    check_entries_at<double>(a.rg, a.n);
    check_entries_at<float>(a.rg, a.n);
    check_entries_at<q31>(a.rg, a.n);
    check_entries_at<q15>(a.rg, a.n);
  }
  const at_limit refused[] = {
      {{0, 1, std::int64_t{1} << 24}, std::size_t{1} << 24},   // den N = 2^48
      {{0, 1, (std::int64_t{1} << 47) - 1}, 3},                // den N > 2^48
      {{5, 7, 3}, static_cast<std::size_t>((l - 1) / 3) + 1},  // den N = 2^48 + 2
      {{0, 1, l}, 1},                                          // den = 2^48
  };
  for (const at_limit& r : refused) {
    CHECK_FALSE(lut::is_valid_range(r.rg, r.n));
    CHECK_FALSE(lut::try_sin_entry<double>(r.rg, r.n, 0).has_value());
  }
}

TEST_CASE("lut: every entry is correctly rounded (float)", "[REQ-ACC-8]") { check_all_sizes<float>(); }
TEST_CASE("lut: every entry is correctly rounded (double)", "[REQ-ACC-8]") { check_all_sizes<double>(); }
TEST_CASE("lut: every entry is correctly rounded (q15)", "[REQ-ACC-8]") { check_all_sizes<q15>(); }
TEST_CASE("lut: every entry is correctly rounded (q31)", "[REQ-ACC-8]") { check_all_sizes<q31>(); }

TEST_CASE("lut: compile-time tables equal run-time tables", "[REQ-DET-4]") {
  static constexpr auto cq = lut::sincos_table<q15, 1024>();
  static constexpr auto cd = lut::sin_table<double, 360>();
  static constexpr auto cf = lut::cos_table<float, 100>(lut::turn_range{1, 3, 8});
  static constexpr auto cr = lut::rotation_table<rotkit::fixed_rotation2<q31>, 64>();
  // volatile size selectors keep the run-time calls out of constant evaluation
  volatile int go = 1;
  if (go != 0) {
    const auto rq = lut::sincos_table<q15, 1024>();
    const auto rd = lut::sin_table<double, 360>();
    const auto rf = lut::cos_table<float, 100>(lut::turn_range{1, 3, 8});
    const auto rr = lut::rotation_table<rotkit::fixed_rotation2<q31>, 64>();
    bool equal = true;
    for (std::size_t k = 0; k < 1024; ++k) equal = equal && cq[k].sin == rq[k].sin && cq[k].cos == rq[k].cos;
    for (std::size_t k = 0; k < 360; ++k) equal = equal && rotkit_test::same_bits(cd[k], rd[k]);
    for (std::size_t k = 0; k < 100; ++k) equal = equal && rotkit_test::same_bits(cf[k], rf[k]);
    for (std::size_t k = 0; k < 64; ++k) equal = equal && cr[k] == rr[k];
    CHECK(equal);
  }
}

// ---- interpolation ----

enum class mode { nearest, linear, cubic };

template <class T, std::size_t N>
double max_interpolation_error(mode md) {
  const auto table = lut::sin_table<T, N>();
  double worst = 0;
  constexpr int samples = 1 << 15;
  std::uint64_t state = 0x6c7574u + N;
  for (int i = 0; i < samples; ++i) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    const double u = static_cast<double>(state >> 11) * 0x1p-53;
    // half the samples uniform, half within a step of the entries where sin' or sin'' peak
    const T t = static_cast<T>(i % 2 == 0 ? u : std::floor(u * 4) / 4 + (u - 0.5) * 4.0 / static_cast<double>(N));
    T y{};
    switch (md) {
      case mode::nearest: y = lut::lookup_nearest(table, rotkit::turns<T>{t}); break;
      case mode::linear: y = lut::lookup_linear(table, rotkit::turns<T>{t}); break;
      case mode::cubic: y = lut::lookup_cubic(table, rotkit::turns<T>{t}); break;
    }
    const double ref = rotkit::sin(rotkit::turns<double>{static_cast<double>(t)});
    const double e = std::fabs(static_cast<double>(y) - ref);
    if (e > worst) worst = e;
  }
  return worst;
}

// Bound: the interpolation error of sin with step h = 2 pi / N, plus the entries' rounding (0.5 ULP
// of T at 1, times the sum of |weights|: 1 for nearest and linear, 1.25 for cubic) and the
// evaluation's roundings (a few ULP of T at 1), plus the <1 ULP of double of the reference.
template <class T>
double bound(mode md, std::size_t n) {
  const double h = 2 * 3.14159265358979323846 / static_cast<double>(n);
  const double u = static_cast<double>(std::numeric_limits<T>::epsilon());
  switch (md) {
    case mode::nearest: return std::sin(h / 2) + 1.0 * u;
    case mode::linear: return h * h / 8 + 2.0 * u;
    case mode::cubic:
    default: return h * h * h * h * (9.0 / 16.0) / 24.0 + 4.0 * u;
  }
}

template <class T, std::size_t N>
void interpolation_row(const char* type) {
  const double en = max_interpolation_error<T, N>(mode::nearest);
  const double el = max_interpolation_error<T, N>(mode::linear);
  const double ec = max_interpolation_error<T, N>(mode::cubic);
  std::printf(
      "lut interpolation %-6s N=%5zu  nearest %.3e (bound %.3e)  linear %.3e (bound %.3e)  cubic %.3e (bound %.3e)\n",
      type, N, en, bound<T>(mode::nearest, N), el, bound<T>(mode::linear, N), ec, bound<T>(mode::cubic, N));
  CHECK(en <= bound<T>(mode::nearest, N));
  CHECK(el <= bound<T>(mode::linear, N));
  CHECK(ec <= bound<T>(mode::cubic, N));
}

TEST_CASE("lut: interpolation error per table size (float)", "[REQ-ACC-9]") {
  interpolation_row<float, 64>("float");
  interpolation_row<float, 256>("float");
  interpolation_row<float, 512>("float");
  interpolation_row<float, 1024>("float");
  interpolation_row<float, 4096>("float");
}
TEST_CASE("lut: interpolation error per table size (double)", "[REQ-ACC-9]") {
  interpolation_row<double, 64>("double");
  interpolation_row<double, 256>("double");
  interpolation_row<double, 512>("double");
  interpolation_row<double, 1024>("double");
  interpolation_row<double, 4096>("double");
}

TEST_CASE("lut: interpolation special phases", "[REQ-ACC-9][REQ-BAD-6]") {
  const auto t = lut::sin_table<float, 256>();
  CHECK(std::isnan(lut::lookup_linear(t, rotkit::turns<float>{std::numeric_limits<float>::infinity()})));
  CHECK(lut::lookup_linear(t, rotkit::turns<float>{-1e30f}) == 0.0f);    // an integer number of turns
  CHECK(lut::lookup_cubic(t, rotkit::turns<float>{-0x1p-30f}) == t[0]);  // wraps to 1 turn = entry 0
}

}  // namespace
