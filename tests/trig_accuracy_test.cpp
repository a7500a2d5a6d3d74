// tests/trig_accuracy_test.cpp — rotkit's math functions against MPFR (200-bit reference values).
//
// Bounds enforced (ULP of the target type at the exact value, see tests/mpfr_oracle.hpp):
//   math::sin, math::cos, math::sincos (both members), math::atan, math::hypot,
//   rotkit::sin / rotkit::cos of degrees<T>, turns<T>, gradians<T>:   max error < 1 ULP
//   math::atan2:                                                     max error < 2 ULP
//   math::sqrt, and math::sin, cos, sincos of float:                 correctly rounded (== RN)
// for T = float and double, on fixed-seed random samples in each range below (half uniform, half
// log-uniform in magnitude; a subnormal range; for radian sin/cos also inputs next to multiples of
// pi/2) plus special values (signed zeros, infinities, NaN, C Annex F).
// The full-size measurement is tools/accuracy (docs/accuracy.md); this is its fast subset.
#include <rotkit/rotkit.hpp>
#include <rotkit/trig.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"

namespace {

using rotkit_test::mp;

constexpr int samples_per_range = 4000;
constexpr std::uint64_t seed = 0x726f746b6974u;  // "rotkit"

// ---- sampling (counter-based, fixed seed: tests/sampling.hpp) ----

using rotkit_test::bits_to;
using rotkit_test::describe;
using rotkit_test::hex;
using rotkit_test::is_neg_zero;
using rotkit_test::is_pos_zero;
using rotkit_test::rn_pi;
using rotkit_test::type_name;
using rotkit_test::worst;

using rng = rotkit_test::seeded_rng<seed>;  // this file's streams

enum class range { eighth_turn, half_turn, e5, e22, all_finite, tiny, near_half_pi };
constexpr range all_ranges[] = {range::eighth_turn, range::half_turn,  range::e5,
                                range::e22,         range::all_finite, range::tiny};
// Radian sin/cos also get inputs next to multiples of pi/2, where the reduction is hardest.
constexpr range trig_ranges[] = {range::eighth_turn, range::half_turn, range::e5,          range::e22,
                                 range::all_finite,  range::tiny,      range::near_half_pi};

const char* range_name(range r) {
  switch (r) {
    case range::eighth_turn: return "|x| <= 1/8 turn (pi/4, 45 deg, ...)";
    case range::half_turn: return "|x| <= 1/2 turn (pi, 180 deg, ...)";
    case range::e5: return "|x| <= 1e5";
    case range::e22: return "|x| <= 1e22";
    case range::all_finite: return "all finite (random bits)";
    case range::tiny: return "tiny: subnormal to 2^-1000 (double) / 2^-120 (float)";
    default: return "within 3 ULP of k pi/2, k <= 2^30 (double) / 2^14 (float)";
  }
}

constexpr double two_pi = 6.283185307179586;

// A sample for range r in a unit whose full turn is `period` units.
template <class T>
T draw(rng& g, range r, double period) {
  if (r == range::all_finite) {
    for (;;) {
      const T x = bits_to<T>(g.next());
      if (std::isfinite(x)) return x;
    }
  }
  if (r == range::near_half_pi) {
    const double k = std::floor(std::exp2((std::is_same_v<T, float> ? 14.0 : 30.0) * g.unit()));
    T x = static_cast<T>(k * 0x1.921fb54442d18p+0 + k * 0x1.1a62633145c07p-54);  // ~ k pi/2
    const int steps = static_cast<int>(g.next() % 7) - 3;
    for (int j = 0; j < steps; ++j) x = std::nextafter(x, std::numeric_limits<T>::infinity());
    for (int j = 0; j > steps; --j) x = std::nextafter(x, T(0));
    return (g.next() & 1u) != 0 ? -x : x;
  }
  double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
  double hi = 0;
  bool log_only = false;
  switch (r) {
    case range::eighth_turn: hi = std::log2(period / 8); break;
    case range::half_turn: hi = std::log2(period / 2); break;
    case range::e5: hi = std::log2(1e5); break;
    case range::e22: hi = std::log2(1e22); break;
    default:  // tiny: log-uniform over the subnormal range and just above it
      lo = std::is_same_v<T, float> ? -149.0 : -1074.0;
      hi = std::is_same_v<T, float> ? -120.0 : -1000.0;
      log_only = true;
      break;
  }
  const T bound = static_cast<T>(std::exp2(hi));
  T x = T(0);
  if (!log_only && (g.next() & 1u) != 0) {
    x = static_cast<T>((2.0 * g.unit() - 1.0) * std::exp2(hi));
  } else {
    const double mag = std::exp2(lo + (hi - lo) * g.unit());
    x = static_cast<T>((g.next() & 1u) != 0 ? -mag : mag);
  }
  if (std::fabs(x) > bound) x = std::copysign(bound, x);
  return x;
}

std::uint64_t stream_id(int func, range r, bool is_float) {
  return static_cast<std::uint64_t>(func) * 100u + static_cast<std::uint64_t>(r) * 2u + (is_float ? 1u : 0u);
}

// ---- worst-case tracking ----

template <class T>
std::string describe2(const char* fn, T a, T b, T got, mpfr_srcptr exact) {
  return std::string(fn) + "(" + hex(static_cast<double>(a)) + ", " + hex(static_cast<double>(b)) +
         ") = " + hex(static_cast<double>(got)) +
         ", RN(exact) = " + hex(static_cast<double>(rotkit_test::round_to<T>(exact)));
}

// ---- per-function checks ----

template <class T>
void check_radian_trig() {
  mp s, c;
  for (range r : trig_ranges) {
    rng g(stream_id(1, r, std::is_same_v<T, float>));
    worst ws, wc, wsc;
    int mismatches = 0;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw<T>(g, r, two_pi);
      rotkit_test::exact_sin_cos(s, c, x);
      const T rs = rotkit::math::sin(x);
      const T rc = rotkit::math::cos(x);
      const rotkit::sincos_result<T> sc = rotkit::math::sincos(x);
      ws.update(rotkit_test::ulp_error(rs, s), describe("sin", x, rs, s));
      wc.update(rotkit_test::ulp_error(rc, c), describe("cos", x, rc, c));
      wsc.update(rotkit_test::ulp_error(sc.sin, s), describe("sincos.sin", x, sc.sin, s));
      wsc.update(rotkit_test::ulp_error(sc.cos, c), describe("sincos.cos", x, sc.cos, c));
      if (!rotkit_test::same_bits(sc.sin, rs) || !rotkit_test::same_bits(sc.cos, rc)) ++mismatches;
    }
    INFO(type_name<T>() << ", " << range_name(r));
    {
      INFO("worst: " << ws.where << ", error " << ws.err << " ULP");
      CHECK(ws.err < 1.0);
    }
    {
      INFO("worst: " << wc.where << ", error " << wc.err << " ULP");
      CHECK(wc.err < 1.0);
    }
    {
      INFO("worst: " << wsc.where << ", error " << wsc.err << " ULP");
      CHECK(wsc.err < 1.0);
    }
    CHECK(mismatches == 0);
  }
}

// Float sin, cos and sincos are correctly rounded (detail/sinf_cr.hpp; every float is checked by
// tools/exhaustive): each result equals MPFR's value rounded once, on the samples above.
void check_radian_trig_float_cr() {
  mp s, c;
  for (range r : trig_ranges) {
    rng g(stream_id(1, r, true));
    int wrong = 0;
    std::string first;
    for (int i = 0; i < samples_per_range; ++i) {
      const float x = draw<float>(g, r, two_pi);
      rotkit_test::exact_sin_cos(s, c, x);
      const float ws = rotkit_test::round_to<float>(s), wc = rotkit_test::round_to<float>(c);
      const rotkit::sincos_result<float> sc = rotkit::math::sincos(x);
      const float rs = rotkit::math::sin(x), rc = rotkit::math::cos(x);
      if (!rotkit_test::same_bits(rs, ws) || !rotkit_test::same_bits(rc, wc) || !rotkit_test::same_bits(sc.sin, ws) ||
          !rotkit_test::same_bits(sc.cos, wc)) {
        if (wrong++ == 0) first = describe("sin", x, rs, s) + "; " + describe("cos", x, rc, c);
      }
    }
    INFO("float, " << range_name(r) << ", first: " << first);
    CHECK(wrong == 0);
  }
}

template <class T, class U>
void check_periodic_trig(const char* unit_name) {
  mp s, c;
  const std::string sn = std::string("sin<") + unit_name + ">";
  const std::string cn = std::string("cos<") + unit_name + ">";
  for (range r : all_ranges) {
    rng g(stream_id(1000 + static_cast<int>(U::period), r, std::is_same_v<T, float>));
    worst ws, wc;
    int mismatches = 0;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw<T>(g, r, static_cast<double>(U::period));
      rotkit_test::exact_sin_cos_periodic(s, c, x, U::period);
      const rotkit::angle<T, U> a{x};
      const T rs = rotkit::sin(a);
      const T rc = rotkit::cos(a);
      const rotkit::sincos_result<T> sc = rotkit::sincos(a);
      ws.update(rotkit_test::ulp_error(rs, s), describe(sn.c_str(), x, rs, s));
      wc.update(rotkit_test::ulp_error(rc, c), describe(cn.c_str(), x, rc, c));
      if (!rotkit_test::same_bits(sc.sin, rs) || !rotkit_test::same_bits(sc.cos, rc)) ++mismatches;
    }
    INFO(type_name<T>() << ", " << unit_name << ", " << range_name(r));
    {
      INFO("worst: " << ws.where << ", error " << ws.err << " ULP");
      CHECK(ws.err < 1.0);
    }
    {
      INFO("worst: " << wc.where << ", error " << wc.err << " ULP");
      CHECK(wc.err < 1.0);
    }
    CHECK(mismatches == 0);
  }
}

template <class T>
void check_atan() {
  mp e;
  for (range r : all_ranges) {
    rng g(stream_id(10, r, std::is_same_v<T, float>));
    worst w;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw<T>(g, r, two_pi);
      rotkit_test::exact_atan(e, x);
      const T got = rotkit::math::atan(x);
      w.update(rotkit_test::ulp_error(got, e), describe("atan", x, got, e));
    }
    INFO(type_name<T>() << ", " << range_name(r) << "; worst: " << w.where << ", error " << w.err << " ULP");
    CHECK(w.err < 1.0);
  }
}

template <class T>
void check_atan2() {
  mp e;
  for (range r : all_ranges) {
    rng g(stream_id(11, r, std::is_same_v<T, float>));
    worst w;
    for (int i = 0; i < samples_per_range; ++i) {
      const T y = draw<T>(g, r, two_pi);
      const T x = draw<T>(g, r, two_pi);
      rotkit_test::exact_atan2(e, y, x);
      const T got = rotkit::math::atan2(y, x);
      w.update(rotkit_test::ulp_error(got, e), describe2("atan2", y, x, got, e));
    }
    INFO(type_name<T>() << ", both arguments " << range_name(r) << "; worst: " << w.where << ", error " << w.err
                        << " ULP");
    CHECK(w.err < 2.0);
  }
}

template <class T>
void check_sqrt() {
  mp e;
  for (range r : all_ranges) {
    rng g(stream_id(12, r, std::is_same_v<T, float>));
    int wrong = 0;
    std::string first;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = std::fabs(draw<T>(g, r, two_pi));
      rotkit_test::exact_sqrt(e, x);
      const T got = rotkit::math::sqrt(x);
      if (!rotkit_test::same_bits(got, rotkit_test::round_to<T>(e))) {
        if (wrong++ == 0) first = describe("sqrt", x, got, e);
      }
    }
    INFO(type_name<T>() << ", |" << range_name(r) << "|; first wrong: " << first);
    CHECK(wrong == 0);
  }
}

template <class T>
void check_hypot() {
  mp e;
  for (range r : all_ranges) {
    rng g(stream_id(13, r, std::is_same_v<T, float>));
    worst w;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw<T>(g, r, two_pi);
      const T y = draw<T>(g, r, two_pi);
      rotkit_test::exact_hypot(e, x, y);
      const T got = rotkit::math::hypot(x, y);
      w.update(rotkit_test::ulp_error(got, e), describe2("hypot", x, y, got, e));
    }
    INFO(type_name<T>() << ", both arguments " << range_name(r) << "; worst: " << w.where << ", error " << w.err
                        << " ULP");
    CHECK(w.err < 1.0);
  }
}

// ---- special values ----

template <class T>
void check_trig_specials() {
  constexpr T inf = std::numeric_limits<T>::infinity();
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  using rotkit::math::cos;
  using rotkit::math::sin;
  using rotkit::math::sincos;
  CHECK(is_neg_zero(sin(-T(0))));
  CHECK(is_pos_zero(sin(T(0))));
  CHECK(cos(-T(0)) == T(1));
  CHECK(cos(T(0)) == T(1));
  CHECK(is_neg_zero(sincos(-T(0)).sin));
  CHECK(sincos(-T(0)).cos == T(1));
  const T denorm = std::numeric_limits<T>::denorm_min();
  CHECK(rotkit_test::same_bits(sin(-denorm), -denorm));
  for (T v : {inf, -inf, nan, -nan}) {
    INFO("input " << static_cast<double>(v));
    CHECK(std::isnan(sin(v)));
    CHECK(std::isnan(cos(v)));
    CHECK(std::isnan(sincos(v).sin));
    CHECK(std::isnan(sincos(v).cos));
    CHECK(std::isnan(rotkit::math::atan(v)) == std::isnan(v));
    CHECK(std::isnan(rotkit::sin(rotkit::degrees<T>{v})));
    CHECK(std::isnan(rotkit::cos(rotkit::degrees<T>{v})));
    CHECK(std::isnan(rotkit::sin(rotkit::turns<T>{v})));
    CHECK(std::isnan(rotkit::cos(rotkit::turns<T>{v})));
    CHECK(std::isnan(rotkit::sin(rotkit::gradians<T>{v})));
    CHECK(std::isnan(rotkit::cos(rotkit::gradians<T>{v})));
  }
  CHECK(is_neg_zero(rotkit::sin(rotkit::degrees<T>{-T(0)})));
  CHECK(is_neg_zero(rotkit::sin(rotkit::turns<T>{-T(0)})));
  CHECK(is_neg_zero(rotkit::sin(rotkit::gradians<T>{-T(0)})));
  CHECK(is_pos_zero(rotkit::sin(rotkit::degrees<T>{T(0)})));
  CHECK(rotkit::cos(rotkit::degrees<T>{-T(0)}) == T(1));
  // atan: signed zeros and the limits at infinity.
  CHECK(is_neg_zero(rotkit::math::atan(-T(0))));
  CHECK(is_pos_zero(rotkit::math::atan(T(0))));
  CHECK(rotkit::math::atan(inf) == rn_pi<T>(1, 2));
  CHECK(rotkit::math::atan(-inf) == -rn_pi<T>(1, 2));
}

template <class T>
void check_atan2_specials() {
  // C17 Annex F.10.1.4 (and the NaN rule of F.10).
  constexpr T inf = std::numeric_limits<T>::infinity();
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const T pi = rn_pi<T>(1, 1);
  const T pi_2 = rn_pi<T>(1, 2);
  const T pi_4 = rn_pi<T>(1, 4);
  const T three_pi_4 = rn_pi<T>(3, 4);
  using rotkit::math::atan2;
  // atan2(+-0, -0) = +-pi; atan2(+-0, +0) = +-0.
  CHECK(atan2(T(0), -T(0)) == pi);
  CHECK(atan2(-T(0), -T(0)) == -pi);
  CHECK(is_pos_zero(atan2(T(0), T(0))));
  CHECK(is_neg_zero(atan2(-T(0), T(0))));
  for (T x : {T(-1), T(-1e30), -std::numeric_limits<T>::denorm_min(), -std::numeric_limits<T>::max(), -inf}) {
    INFO("x = " << static_cast<double>(x));
    CHECK(atan2(T(0), x) == pi);  // atan2(+-0, x < 0) = +-pi
    CHECK(atan2(-T(0), x) == -pi);
  }
  for (T x : {T(1), T(1e30), std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::max(), inf}) {
    INFO("x = " << static_cast<double>(x));
    CHECK(is_pos_zero(atan2(T(0), x)));  // atan2(+-0, x > 0) = +-0
    CHECK(is_neg_zero(atan2(-T(0), x)));
  }
  for (T y : {T(1), T(1e-30), std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::max()}) {
    INFO("y = " << static_cast<double>(y));
    CHECK(atan2(y, T(0)) == pi_2);  // atan2(y > 0, +-0) = pi/2
    CHECK(atan2(y, -T(0)) == pi_2);
    CHECK(atan2(-y, T(0)) == -pi_2);  // atan2(y < 0, +-0) = -pi/2
    CHECK(atan2(-y, -T(0)) == -pi_2);
    CHECK(atan2(y, -inf) == pi);  // atan2(+-y, -Inf) = +-pi for finite y > 0
    CHECK(atan2(-y, -inf) == -pi);
    CHECK(is_pos_zero(atan2(y, inf)));  // atan2(+-y, +Inf) = +-0 for finite y > 0
    CHECK(is_neg_zero(atan2(-y, inf)));
  }
  for (T x : {T(0), -T(0), T(1), T(-1), std::numeric_limits<T>::max(), -std::numeric_limits<T>::max()}) {
    INFO("x = " << static_cast<double>(x));
    CHECK(atan2(inf, x) == pi_2);  // atan2(+-Inf, finite x) = +-pi/2
    CHECK(atan2(-inf, x) == -pi_2);
  }
  CHECK(atan2(inf, -inf) == three_pi_4);
  CHECK(atan2(-inf, -inf) == -three_pi_4);
  CHECK(atan2(inf, inf) == pi_4);
  CHECK(atan2(-inf, inf) == -pi_4);
  for (T v : {T(0), T(1), inf, -inf, nan}) {
    INFO("other argument " << static_cast<double>(v));
    CHECK(std::isnan(atan2(nan, v)));
    CHECK(std::isnan(atan2(v, nan)));
  }
  // The radians<T> wrapper returns the same value.
  CHECK(rotkit::atan2(-T(0), -T(0)).value() == -pi);
}

template <class T>
void check_sqrt_hypot_specials() {
  constexpr T inf = std::numeric_limits<T>::infinity();
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  using rotkit::math::hypot;
  using rotkit::math::sqrt;
  CHECK(is_neg_zero(sqrt(-T(0))));
  CHECK(is_pos_zero(sqrt(T(0))));
  CHECK(std::isnan(sqrt(T(-1))));
  CHECK(std::isnan(sqrt(-std::numeric_limits<T>::denorm_min())));
  CHECK(std::isnan(sqrt(-inf)));
  CHECK(std::isnan(sqrt(nan)));
  CHECK(sqrt(inf) == inf);
  CHECK(sqrt(T(4)) == T(2));
  mp e;
  for (T x : {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(), std::numeric_limits<T>::max(), T(2),
              T(0.5)}) {
    rotkit_test::exact_sqrt(e, x);
    INFO("sqrt(" << hex(static_cast<double>(x)) << ")");
    CHECK(rotkit_test::same_bits(sqrt(x), rotkit_test::round_to<T>(e)));
  }
  // hypot: C Annex F.10.4.3: hypot(+-Inf, y) = +Inf even for a NaN y; hypot(x, +-0) = |x|.
  CHECK(hypot(inf, nan) == inf);
  CHECK(hypot(nan, inf) == inf);
  CHECK(hypot(-inf, nan) == inf);
  CHECK(hypot(nan, -inf) == inf);
  CHECK(hypot(-inf, T(1)) == inf);
  CHECK(std::isnan(hypot(nan, T(1))));
  CHECK(std::isnan(hypot(T(1), nan)));
  CHECK(is_pos_zero(hypot(-T(0), -T(0))));
  CHECK(hypot(T(-3), -T(0)) == T(3));
  CHECK(hypot(T(3), T(4)) == T(5));
  CHECK(hypot(std::numeric_limits<T>::max(), std::numeric_limits<T>::max()) == inf);  // RN overflows
  for (const auto& p : {std::pair<T, T>{std::numeric_limits<T>::max(), T(1)},
                        std::pair<T, T>{std::numeric_limits<T>::max() / T(2), std::numeric_limits<T>::max() / T(2)},
                        std::pair<T, T>{std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::denorm_min()},
                        std::pair<T, T>{std::numeric_limits<T>::min(), std::numeric_limits<T>::denorm_min()},
                        std::pair<T, T>{T(1), std::numeric_limits<T>::epsilon()}}) {
    rotkit_test::exact_hypot(e, p.first, p.second);
    const T got = hypot(p.first, p.second);
    INFO(describe2("hypot", p.first, p.second, got, e));
    CHECK(rotkit_test::ulp_error(got, e) < 1.0);
  }
}

}  // namespace

TEST_CASE("accuracy: math::sin cos sincos below 1 ULP", "[accuracy][mpfr][REQ-ACC-1]") {
  check_radian_trig<float>();
  check_radian_trig<double>();
}

TEST_CASE("accuracy: float math::sin cos sincos correctly rounded", "[accuracy][mpfr][REQ-ACC-1]") {
  check_radian_trig_float_cr();
}

TEST_CASE("accuracy: sin cos of degrees turns gradians below 1 ULP", "[accuracy][mpfr][REQ-ACC-2]") {
  check_periodic_trig<float, rotkit::degree>("degrees");
  check_periodic_trig<double, rotkit::degree>("degrees");
  check_periodic_trig<float, rotkit::turn>("turns");
  check_periodic_trig<double, rotkit::turn>("turns");
  check_periodic_trig<float, rotkit::gradian>("gradians");
  check_periodic_trig<double, rotkit::gradian>("gradians");
}

TEST_CASE("accuracy: math::atan below 1 ULP", "[accuracy][mpfr][REQ-ACC-4]") {
  check_atan<float>();
  check_atan<double>();
}

TEST_CASE("accuracy: math::atan2 below 2 ULP", "[accuracy][mpfr][REQ-ACC-4]") {
  check_atan2<float>();
  check_atan2<double>();
}

TEST_CASE("accuracy: math::sqrt correctly rounded", "[accuracy][mpfr][REQ-ACC-5]") {
  check_sqrt<float>();
  check_sqrt<double>();
}

TEST_CASE("accuracy: math::hypot below 1 ULP", "[accuracy][mpfr][REQ-ACC-5]") {
  check_hypot<float>();
  check_hypot<double>();
}

TEST_CASE("special values: sin cos sincos atan", "[accuracy][special][REQ-BAD-1]") {
  check_trig_specials<float>();
  check_trig_specials<double>();
}

TEST_CASE("special values: atan2 C Annex F", "[accuracy][special][REQ-BAD-2]") {
  check_atan2_specials<float>();
  check_atan2_specials<double>();
}

TEST_CASE("special values: sqrt and hypot", "[accuracy][special][REQ-BAD-3]") {
  check_sqrt_hypot_specials<float>();
  check_sqrt_hypot_specials<double>();
}

TEST_CASE("mpfr oracle: ULP definition and rounding", "[accuracy][oracle][REQ-ACC-7]") {
  mp v(300);
  // ulp at and just below a power of two.
  mpfr_set_ui(v, 1, MPFR_RNDN);
  CHECK(rotkit_test::ulp_error(1.0 + 0x1p-52, v) == 1.0);
  CHECK(rotkit_test::ulp_error(1.0f + 0x1p-23f, v) == 1.0);
  mpfr_nextbelow(v);  // 1 - 2^-300: ulp is 2^-53 (double), 2^-24 (float)
  CHECK(rotkit_test::round_to<double>(v) == 1.0);
  CHECK(std::fabs(rotkit_test::ulp_error(1.0 - 0x1p-53, v) - 1.0) < 1e-60);
  CHECK(std::fabs(rotkit_test::ulp_error(1.0f - 0x1p-24f, v) - 1.0) < 1e-60);
  // subnormals: the ulp is the smallest subnormal.
  mpfr_set_ui_2exp(v, 5, -1076, MPFR_RNDN);  // 1.25 * 2^-1074
  CHECK(rotkit_test::round_to<double>(v) == 0x1p-1074);
  CHECK(rotkit_test::ulp_error(0x1p-1074, v) == 0.25);
  CHECK(rotkit_test::ulp_error(0.0, v) == 1.25);
  mpfr_set_ui_2exp(v, 1, -150, MPFR_RNDN);  // half the smallest float subnormal: a tie, to even
  CHECK(is_pos_zero(rotkit_test::round_to<float>(v)));
  mpfr_set_ui_2exp(v, 3, -151, MPFR_RNDN);  // 0.75 * 2^-149
  CHECK(rotkit_test::round_to<float>(v) == 0x1p-149f);
  mpfr_set_ui_2exp(v, 3, -150, MPFR_RNDN);  // 1.5 * 2^-149: tie, to even (2 * 2^-149)
  CHECK(rotkit_test::round_to<float>(v) == 0x1p-148f);
  // overflow: just below 2^1024 rounds to infinity, just above DBL_MAX + half an ulp too.
  mpfr_set_ui_2exp(v, 1, 1024, MPFR_RNDN);
  mpfr_nextbelow(v);
  CHECK(std::isinf(rotkit_test::round_to<double>(v)));
  CHECK(rotkit_test::ulp_error(std::numeric_limits<double>::infinity(), v) == 0.0);
  // the reference<T> summary agrees with the free functions.
  rng g(999);
  mp s, c;
  for (int i = 0; i < 2000; ++i) {
    const double x = draw<double>(g, range::all_finite, two_pi);
    rotkit_test::exact_sin_cos(s, c, x);
    const rotkit_test::reference<double> rs(s);
    for (double got : {rotkit::math::sin(x), std::nextafter(rotkit::math::sin(x), 2.0),
                       std::nextafter(rotkit::math::sin(x), -2.0)}) {
      INFO("x = " << hex(x) << ", got = " << hex(got));
      CHECK(std::fabs(rs.ulp_error(got) - rotkit_test::ulp_error(got, s)) < 1e-12);
      CHECK(rs.correctly_rounded(got) == rotkit_test::correctly_rounded(got, s));
    }
  }
}

#if MPFR_VERSION >= MPFR_VERSION_NUM(4, 2, 0)
TEST_CASE("mpfr oracle: periodic reference agrees with mpfr_sinu and mpfr_cosu", "[accuracy][oracle][REQ-ACC-7]") {
  mp s, c, su, cu;
  mp xm(64);
  for (unsigned long period : {1ul, 360ul, 400ul}) {
    for (range r : all_ranges) {
      rng g(stream_id(50, r, false) + period);
      for (int i = 0; i < 500; ++i) {
        const double x = draw<double>(g, r, static_cast<double>(period));
        rotkit_test::exact_sin_cos_periodic(s, c, x, period);
        rotkit_test::set_exact(xm.get(), x);
        mpfr_sinu(su, xm, period, MPFR_RNDN);
        mpfr_cosu(cu, xm, period, MPFR_RNDN);
        INFO("period " << period << ", x = " << hex(x));
        CHECK(rotkit_test::round_to<double>(s) == rotkit_test::round_to<double>(su));
        CHECK(rotkit_test::round_to<double>(c) == rotkit_test::round_to<double>(cu));
        CHECK(rotkit_test::ulp_error(rotkit_test::round_to<double>(s), su) < 0.5000001);
      }
    }
  }
}
#endif

// ---- run-time outcomes the other cases leave untaken (found with tools/analysis.sh coverage) ----

TEST_CASE("accuracy: huge arguments (Payne-Hanek) and both wraps of the periodic reduction",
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
