// tests/inverse_trig_test.cpp — math::tan, rotkit::tan of degrees/turns/gradians, math::asin and
// math::acos against MPFR (200-bit reference values), their special values, and compile time ==
// run time for them.
//
// Bound enforced: max error < 1 ULP (ULP of the target type at the exact value, see
// tests/mpfr_oracle.hpp), for T = float and double, on 4000 fixed-seed samples per function,
// type and range:
//   tan (radians):  |x| <= pi/4; |x| <= pi/2 (log-uniform towards the poles too); within 3 ULP of
//                   k pi/2 for odd and even k <= 2^30 (float 2^14); |x| <= 1e5; |x| <= 1e22; all
//                   finite; tiny (subnormal up to 2^-1000 / 2^-120);
//   tan (degrees, turns, gradians): |x| <= 1/8 turn, 1/2 turn, 1e5, 1e22, all finite, tiny;
//                   exact poles compared with mpfr_tanu's infinities;
//   asin, acos:     [-1, 1] uniform; |x| <= 1/2 log-uniform (near 0); 1 - |x| log-uniform down to
//                   one ULP (near +-1); |x| within 2^-10 of 1/2 (the switch of formula); tiny.
// The full-size measurement is tools/accuracy (docs/accuracy.md); this is its fast subset.
#include <rotkit/trig.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"

namespace {

using rotkit_test::mp;

constexpr int samples_per_range = 4000;
constexpr std::uint64_t seed = 0x696e7674726967u;  // "invtrig"

using rotkit_test::bits_to;
using rotkit_test::describe;
using rotkit_test::hex;
using rotkit_test::is_neg_zero;
using rotkit_test::is_pos_zero;
using rotkit_test::rn_pi;
using rotkit_test::type_name;
using rotkit_test::worst;

using rng = rotkit_test::seeded_rng<seed>;  // this file's streams

template <class T>
T random_sign(rng& g, T v) {
  return (g.next() & 1u) != 0 ? -v : v;
}

// Half uniform on [-b, b], half log-uniform in magnitude from 2^lo to b.
template <class T>
T uniform_or_log(rng& g, double b, double lo) {
  T x = T(0);
  if ((g.next() & 1u) != 0) {
    x = static_cast<T>((2.0 * g.unit() - 1.0) * b);
  } else {
    x = random_sign(g, static_cast<T>(std::exp2(lo + (std::log2(b) - lo) * g.unit())));
  }
  const T bt = static_cast<T>(b);
  if (std::fabs(x) > bt) x = std::copysign(bt, x);
  return x;
}

template <class T>
T finite_bits(rng& g) {
  for (;;) {
    const T x = bits_to<T>(g.next());
    if (std::isfinite(x)) return x;
  }
}

template <class T>
T tiny(rng& g) {
  const double lo = std::is_same_v<T, float> ? -149.0 : -1074.0;
  const double hi = std::is_same_v<T, float> ? -120.0 : -1000.0;
  return random_sign(g, static_cast<T>(std::exp2(lo + (hi - lo) * g.unit())));
}

constexpr double pi_2_hi = 0x1.921fb54442d18p+0;
constexpr double pi_2_lo = 0x1.1a62633145c07p-54;

// ---- tan, radians ----

enum class tan_range { eighth, half, near_poles, e5, e22, all_finite, tiny };
constexpr tan_range tan_ranges[] = {tan_range::eighth, tan_range::half,       tan_range::near_poles, tan_range::e5,
                                    tan_range::e22,    tan_range::all_finite, tan_range::tiny};

const char* name(tan_range r) {
  switch (r) {
    case tan_range::eighth: return "|x| <= pi/4";
    case tan_range::half: return "|x| <= pi/2 (half log-uniform towards pi/2)";
    case tan_range::near_poles: return "within 3 ULP of k pi/2, k <= 2^30 (double) / 2^14 (float)";
    case tan_range::e5: return "|x| <= 1e5";
    case tan_range::e22: return "|x| <= 1e22";
    case tan_range::all_finite: return "all finite (random bits)";
    default: return "tiny: subnormal to 2^-1000 (double) / 2^-120 (float)";
  }
}

template <class T>
T draw_tan(rng& g, tan_range r) {
  const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
  switch (r) {
    case tan_range::eighth: return uniform_or_log<T>(g, pi_2_hi / 2, lo);
    case tan_range::half: {
      if ((g.next() & 1u) != 0) return uniform_or_log<T>(g, pi_2_hi, lo);
      // pi/2 - d with d log-uniform from 2^lo to 1/2: approaching the pole
      const double d = std::exp2(lo + (-1.0 - lo) * g.unit());
      return random_sign(g, static_cast<T>(pi_2_hi - d));
    }
    case tan_range::near_poles: {
      const double k = std::floor(std::exp2((std::is_same_v<T, float> ? 14.0 : 30.0) * g.unit()));
      T x = static_cast<T>(k * pi_2_hi + k * pi_2_lo);
      const int steps = static_cast<int>(g.next() % 7) - 3;
      for (int j = 0; j < steps; ++j) x = std::nextafter(x, std::numeric_limits<T>::infinity());
      for (int j = 0; j > steps; --j) x = std::nextafter(x, T(0));
      return random_sign(g, x);
    }
    case tan_range::e5: return uniform_or_log<T>(g, 1e5, lo);
    case tan_range::e22: return uniform_or_log<T>(g, 1e22, lo);
    case tan_range::all_finite: return finite_bits<T>(g);
    default: return tiny<T>(g);
  }
}

template <class T>
void check_tan() {
  mp e;
  for (tan_range r : tan_ranges) {
    rng g(100 + 2 * static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 1u : 0u));
    worst w;
    int asymmetric = 0;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw_tan<T>(g, r);
      rotkit_test::exact_tan(e, x);
      const T got = rotkit::math::tan(x);
      w.update(rotkit_test::ulp_error(got, e), describe("tan", x, got, e));
      if (!rotkit_test::same_bits(rotkit::math::tan(-x), -got)) ++asymmetric;
    }
    INFO(type_name<T>() << ", " << name(r) << "; worst: " << w.where << ", error " << w.err << " ULP");
    CHECK(w.err < 1.0);
    CHECK(asymmetric == 0);  // tan is odd, bit for bit
  }
}

// ---- tan, periodic units ----

enum class unit_range { eighth, half, e5, e22, all_finite, tiny };
constexpr unit_range unit_ranges[] = {unit_range::eighth, unit_range::half,       unit_range::e5,
                                      unit_range::e22,    unit_range::all_finite, unit_range::tiny};

const char* name(unit_range r) {
  switch (r) {
    case unit_range::eighth: return "|x| <= 1/8 turn";
    case unit_range::half: return "|x| <= 1/2 turn";
    case unit_range::e5: return "|x| <= 1e5";
    case unit_range::e22: return "|x| <= 1e22";
    case unit_range::all_finite: return "all finite (random bits)";
    default: return "tiny";
  }
}

template <class T>
T draw_unit(rng& g, unit_range r, double period) {
  const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
  switch (r) {
    case unit_range::eighth: return uniform_or_log<T>(g, period / 8, lo);
    case unit_range::half: {
      // a third of the samples on whole multiples of an eighth turn (exact cases, poles included)
      if (g.next() % 3 == 0)
        return static_cast<T>(static_cast<double>(static_cast<int>(g.next() % 9) - 4) * period / 8);
      return uniform_or_log<T>(g, period / 2, lo);
    }
    case unit_range::e5: return uniform_or_log<T>(g, 1e5, lo);
    case unit_range::e22: return uniform_or_log<T>(g, 1e22, lo);
    case unit_range::all_finite: return finite_bits<T>(g);
    default: return tiny<T>(g);
  }
}

// tan(2 pi x / period) from the exact periodic sin and cos of tests/mpfr_oracle.hpp (themselves
// checked against mpfr_sinu / mpfr_cosu); returns false at an exact pole (cos = 0).
template <class T>
bool exact_tan_periodic(mpfr_ptr t, mpfr_ptr s, mpfr_ptr c, T x, unsigned long period) {
  rotkit_test::exact_sin_cos_periodic(s, c, x, period);
  if (mpfr_zero_p(c)) return false;
  mpfr_div(t, s, c, MPFR_RNDN);  // s, c carry 200 bits: t to about 199
  return true;
}

template <class T, class U>
void check_tan_periodic(const char* unit_name) {
  mp t, s, c;
  const std::string fn = std::string("tan<") + unit_name + ">";
  for (unit_range r : unit_ranges) {
    rng g(1000 + U::period * 16 + 2 * static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 1u : 0u));
    worst w;
    int bad_poles = 0;
    int bad_zero_signs = 0;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw_unit<T>(g, r, static_cast<double>(U::period));
      const T got = rotkit::tan(rotkit::angle<T, U>{x});
      if (!exact_tan_periodic(t, s, c, x, U::period)) {
        // the pole: C23 tanpi's sign, +Inf when sin = +1 (a quarter turn + 2n half turns)
        const bool want_positive = mpfr_cmp_ui(s, 1) == 0;
        if (!(std::isinf(got) && (got > 0) == want_positive)) ++bad_poles;
        continue;
      }
      if (got == T(0) && mpfr_zero_p(t)) {
        // tanpi's zero: +0 for an even number of half turns and x >= +0, mirrored for x <= -0;
        // s/c at 200 bits carries exactly that sign (s = +-0 with x's sign at even counts).
        mp xm(64);
        rotkit_test::set_exact(xm.get(), x);
        mp m(64);
        mpfr_fmod_ui(m, xm, U::period, MPFR_RNDN);  // exact; an odd count of half turns leaves +-p/2
        mpfr_abs(m, m, MPFR_RNDN);
        mpfr_mul_2ui(m, m, 1, MPFR_RNDN);
        const bool odd = mpfr_cmp_ui(m, U::period) == 0;
        const bool want_negative = std::signbit(x) != odd;
        if (std::signbit(got) != want_negative) ++bad_zero_signs;
        continue;
      }
      w.update(rotkit_test::ulp_error(got, t), describe(fn.c_str(), x, got, t));
    }
    INFO(type_name<T>() << ", " << unit_name << ", " << name(r) << "; worst: " << w.where << ", error " << w.err
                        << " ULP");
    CHECK(w.err < 1.0);
    CHECK(bad_poles == 0);
    CHECK(bad_zero_signs == 0);
  }
}

// ---- asin, acos ----

enum class inv_range { unit, near_zero, near_one, near_half, tiny };
constexpr inv_range inv_ranges[] = {inv_range::unit, inv_range::near_zero, inv_range::near_one, inv_range::near_half,
                                    inv_range::tiny};

const char* name(inv_range r) {
  switch (r) {
    case inv_range::unit: return "[-1, 1] uniform";
    case inv_range::near_zero: return "|x| <= 1/2, log-uniform from 2^-40 (double) / 2^-20 (float)";
    case inv_range::near_one: return "1 - |x| log-uniform from 1 ULP to 1/2";
    case inv_range::near_half: return "|x| within 2^-10 of 1/2";
    default: return "tiny: subnormal to 2^-1000 (double) / 2^-120 (float)";
  }
}

template <class T>
T draw_inv(rng& g, inv_range r) {
  constexpr int p = std::numeric_limits<T>::digits;
  switch (r) {
    case inv_range::unit: return static_cast<T>(2.0 * g.unit() - 1.0);
    case inv_range::near_zero: {
      const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
      return random_sign(g, static_cast<T>(std::exp2(lo + (-1.0 - lo) * g.unit())));
    }
    case inv_range::near_one: {
      // 1 - d, d = k * 2^-p with k log-uniform in [1, 2^(p-1)]: every such value is a T
      const double k = std::floor(std::exp2(static_cast<double>(p - 1) * g.unit()));
      return random_sign(g, static_cast<T>(1.0 - std::ldexp(k, -p)));
    }
    case inv_range::near_half: return random_sign(g, static_cast<T>(0.5 + (2.0 * g.unit() - 1.0) * 0x1p-10));
    default: return tiny<T>(g);
  }
}

template <class T>
void check_asin_acos() {
  mp e;
  for (inv_range r : inv_ranges) {
    rng g(5000 + 2 * static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 1u : 0u));
    worst ws, wc;
    int asymmetric = 0;
    for (int i = 0; i < samples_per_range; ++i) {
      const T x = draw_inv<T>(g, r);
      const T s = rotkit::math::asin(x);
      const T c = rotkit::math::acos(x);
      rotkit_test::exact_asin(e, x);
      ws.update(rotkit_test::ulp_error(s, e), describe("asin", x, s, e));
      rotkit_test::exact_acos(e, x);
      wc.update(rotkit_test::ulp_error(c, e), describe("acos", x, c, e));
      if (!rotkit_test::same_bits(rotkit::math::asin(-x), -s)) ++asymmetric;
    }
    INFO(type_name<T>() << ", " << name(r));
    {
      INFO("worst: " << ws.where << ", error " << ws.err << " ULP");
      CHECK(ws.err < 1.0);
    }
    {
      INFO("worst: " << wc.where << ", error " << wc.err << " ULP");
      CHECK(wc.err < 1.0);
    }
    CHECK(asymmetric == 0);  // asin is odd, bit for bit
  }
}

// ---- special values ----

template <class T>
void check_specials() {
  constexpr T inf = std::numeric_limits<T>::infinity();
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const T denorm = std::numeric_limits<T>::denorm_min();
  using rotkit::math::acos;
  using rotkit::math::asin;
  using rotkit::math::tan;
  // C Annex F.10.1.7: tan(+-0) = +-0, tan(+-Inf) NaN; NaN propagates.
  CHECK(is_pos_zero(tan(T(0))));
  CHECK(is_neg_zero(tan(-T(0))));
  CHECK(rotkit_test::same_bits(tan(-denorm), -denorm));
  for (T v : {inf, -inf, nan, -nan}) {
    INFO("input " << static_cast<double>(v));
    CHECK(std::isnan(tan(v)));
    CHECK(std::isnan(rotkit::tan(rotkit::degrees<T>{v})));
    CHECK(std::isnan(rotkit::tan(rotkit::turns<T>{v})));
    CHECK(std::isnan(rotkit::tan(rotkit::gradians<T>{v})));
    CHECK(std::isnan(rotkit::tan(rotkit::radians<T>{v})));
    CHECK(std::isnan(asin(v)));  // F.10.1.2: asin(x) NaN for |x| > 1 (Inf included)
    CHECK(std::isnan(acos(v)));
  }
  // F.10.1.1 / F.10.1.2: acos(1) = +0, asin(+-0) = +-0, |x| > 1 gives NaN.
  CHECK(is_pos_zero(acos(T(1))));
  CHECK(is_pos_zero(asin(T(0))));
  CHECK(is_neg_zero(asin(-T(0))));
  CHECK(rotkit_test::same_bits(asin(-denorm), -denorm));
  for (T v : {std::nextafter(T(1), T(2)), std::nextafter(T(-1), T(-2)), T(2), -std::numeric_limits<T>::max()}) {
    INFO("input " << static_cast<double>(v));
    CHECK(std::isnan(asin(v)));
    CHECK(std::isnan(acos(v)));
  }
  // the correctly rounded constants at the ends and at +-1/2
  CHECK(asin(T(1)) == rn_pi<T>(1, 2));
  CHECK(asin(T(-1)) == -rn_pi<T>(1, 2));
  CHECK(acos(T(-1)) == rn_pi<T>(1, 1));
  CHECK(acos(T(0)) == rn_pi<T>(1, 2));
  CHECK(acos(-T(0)) == rn_pi<T>(1, 2));
  CHECK(acos(denorm) == rn_pi<T>(1, 2));
  CHECK(asin(T(0.5)) == rn_pi<T>(1, 6));
  CHECK(asin(T(-0.5)) == -rn_pi<T>(1, 6));
  CHECK(acos(T(0.5)) == rn_pi<T>(1, 3));
  CHECK(acos(T(-0.5)) == rn_pi<T>(2, 3));
  // the radians<T> wrappers
  CHECK(rotkit::asin(T(1)).value() == rn_pi<T>(1, 2));
  CHECK(rotkit::acos(T(-1)).value() == rn_pi<T>(1, 1));
}

// Exact angles of the periodic units: each against mpfr_tanu where it is finite, and the signs of
// the zeros and infinities against mpfr_tanu's (MPFR 4.2 follows C23 tanpi).
template <class T, class U>
void check_tan_exact_angles() {
  mp t(rotkit_test::oracle_prec);
  const double eighth = static_cast<double>(U::period) / 8;
  for (int n = -24; n <= 24; ++n) {
    for (double extra : {0.0, 1e15, -1e15}) {  // far multiples too (1e15 is a multiple of 8 * 400)
      const T x = static_cast<T>(n * eighth + extra * U::period);
      const T got = rotkit::tan(rotkit::angle<T, U>{x});
#if MPFR_VERSION >= MPFR_VERSION_NUM(4, 2, 0)
      rotkit_test::exact_tanu(t, x, U::period);
      INFO(type_name<T>() << " period " << U::period << ", x = " << hex(static_cast<double>(x)) << ", got "
                          << hex(static_cast<double>(got)));
      CHECK(rotkit_test::same_bits(got, rotkit_test::round_to<T>(t)));
#else
      INFO("x = " << hex(static_cast<double>(x)));
      CHECK((std::isinf(got) || std::fabs(got) <= T(1)));
#endif
    }
  }
  // 30 and 60 degrees (and congruent angles): RN(1/sqrt 3), RN(sqrt 3)
  if constexpr (U::period == 360) {
    for (int n = -12; n <= 12; ++n) {
      const T x = static_cast<T>(30 * n);
      const T got = rotkit::tan(rotkit::angle<T, U>{x});
#if MPFR_VERSION >= MPFR_VERSION_NUM(4, 2, 0)
      rotkit_test::exact_tanu(t, x, 360);
      INFO(type_name<T>() << " x = " << static_cast<double>(x) << " deg, got " << hex(static_cast<double>(got)));
      CHECK(rotkit_test::same_bits(got, rotkit_test::round_to<T>(t)));
#endif
    }
  }
}

// ---- determinism: constexpr tables == run time ----

constexpr std::size_t table_size = 512;

enum class det { tan_rad, tan_bits, tan_deg, asin_acos };

// The i-th input of table d, the same at compile time and at run time.
template <class T>
constexpr T det_input(det d, std::size_t i) noexcept {
  const std::uint64_t u = rotkit_test::mix64(0xabcdu + 7919u * i + 104729u * static_cast<std::uint64_t>(d));
  const T unit = static_cast<T>(u >> 11) * static_cast<T>(0x1p-53);  // [0, 1)
  switch (d) {
    case det::tan_rad: return (unit * T(2) - T(1)) * T(1e5);
    case det::tan_deg: return (unit * T(2) - T(1)) * T(1e6);
    case det::asin_acos: return unit * T(2) - T(1);
    case det::tan_bits:
    default: {
      const T x = rotkit::detail::from_bits<T>(static_cast<rotkit::detail::bits_t<T>>(u));
      return rotkit::detail::is_finite(x) ? x : T(0.5);
    }
  }
}

template <class T>
constexpr std::array<T, 2> det_eval(det d, std::size_t i) noexcept {
  const T x = det_input<T>(d, i);
  switch (d) {
    case det::tan_deg: return {rotkit::tan(rotkit::degrees<T>{x}), rotkit::tan(rotkit::gradians<T>{x})};
    case det::asin_acos: return {rotkit::math::asin(x), rotkit::math::acos(x)};
    default: return {rotkit::math::tan(x), rotkit::tan(rotkit::turns<T>{x})};
  }
}

template <class T, det D>
constexpr std::array<std::array<T, 2>, table_size> make_table() noexcept {
  std::array<std::array<T, 2>, table_size> t{};
  for (std::size_t i = 0; i < table_size; ++i) t[i] = det_eval<T>(D, i);
  return t;
}

template <class T>
std::size_t mismatches(const std::array<std::array<T, 2>, table_size>& table, det d) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < table_size; ++i) {
    volatile std::size_t vi = i;  // keep the run-time path a run-time path
    const std::array<T, 2> rt = det_eval<T>(d, vi);
    if (!rotkit_test::same_bits(rt[0], table[i][0]) || !rotkit_test::same_bits(rt[1], table[i][1])) ++bad;
  }
  return bad;
}

constexpr auto d_tan_rad = make_table<double, det::tan_rad>();
constexpr auto d_tan_bits = make_table<double, det::tan_bits>();
constexpr auto d_tan_deg = make_table<double, det::tan_deg>();
constexpr auto d_asin = make_table<double, det::asin_acos>();
constexpr auto f_tan_rad = make_table<float, det::tan_rad>();
constexpr auto f_tan_bits = make_table<float, det::tan_bits>();
constexpr auto f_tan_deg = make_table<float, det::tan_deg>();
constexpr auto f_asin = make_table<float, det::asin_acos>();

}  // namespace

TEST_CASE("accuracy: math::tan below 1 ULP", "[accuracy][mpfr][inverse_trig][REQ-ACC-14]") {
  check_tan<float>();
  check_tan<double>();
}

TEST_CASE("accuracy: tan of degrees turns gradians below 1 ULP", "[accuracy][mpfr][inverse_trig][REQ-ACC-14]") {
  check_tan_periodic<float, rotkit::degree>("degrees");
  check_tan_periodic<double, rotkit::degree>("degrees");
  check_tan_periodic<float, rotkit::turn>("turns");
  check_tan_periodic<double, rotkit::turn>("turns");
  check_tan_periodic<float, rotkit::gradian>("gradians");
  check_tan_periodic<double, rotkit::gradian>("gradians");
}

TEST_CASE("accuracy: math::asin and math::acos below 1 ULP", "[accuracy][mpfr][inverse_trig][REQ-ACC-15]") {
  check_asin_acos<float>();
  check_asin_acos<double>();
}

TEST_CASE("special values: tan asin acos", "[accuracy][special][inverse_trig][REQ-BAD-10]") {
  check_specials<float>();
  check_specials<double>();
}

TEST_CASE("special values: tan at exact angles of degrees turns gradians",
          "[accuracy][special][inverse_trig][REQ-ACC-14]") {
  check_tan_exact_angles<float, rotkit::degree>();
  check_tan_exact_angles<double, rotkit::degree>();
  check_tan_exact_angles<float, rotkit::turn>();
  check_tan_exact_angles<double, rotkit::turn>();
  check_tan_exact_angles<float, rotkit::gradian>();
  check_tan_exact_angles<double, rotkit::gradian>();
}

TEST_CASE("constants: tan and asin constants against MPFR",
          "[accuracy][constants][inverse_trig][REQ-ACC-15][REQ-ACC-6]") {
  mp v(2048);
  mp w(2048);
  // RN(sqrt 3), RN(1/sqrt 3)
  mpfr_set_ui(v, 3, MPFR_RNDN);
  mpfr_sqrt(v, v, MPFR_RNDN);
  CHECK(rotkit::detail::tan_constants<double>::sqrt3 == rotkit_test::round_to<double>(v));
  CHECK(rotkit::detail::tan_constants<float>::sqrt3 == rotkit_test::round_to<float>(v));
  mpfr_ui_div(w, 1, v, MPFR_RNDN);
  CHECK(rotkit::detail::tan_constants<double>::inv_sqrt3 == rotkit_test::round_to<double>(w));
  CHECK(rotkit::detail::tan_constants<float>::inv_sqrt3 == rotkit_test::round_to<float>(w));
  // float -1/6 as hi = RN(-1/6), lo = RN(-1/6 - hi)
  constexpr rotkit::detail::dword<float> s1 = rotkit::detail::tan_constants<float>::s1;
  mpfr_set_si(v, -1, MPFR_RNDN);
  mpfr_div_ui(v, v, 6, MPFR_RNDN);
  CHECK(s1.hi == rotkit_test::round_to<float>(v));
  mpfr_sub_d(v, v, static_cast<double>(s1.hi), MPFR_RNDN);
  CHECK(s1.lo == rotkit_test::round_to<float>(v));
  // the double's cubic coefficient is fdlibm's S1 itself (the polynomial was fitted with it)
  CHECK(rotkit::detail::tan_constants<double>::s1.hi == rotkit::detail::tan_constants<double>::sin[0]);
  CHECK(rotkit::detail::tan_constants<double>::s1.lo == 0.0);
  // the references of static_tests/tan_asin.cpp marked MPFR
  rotkit_test::exact_tan(v, 0.5);
  CHECK(rotkit_test::round_to<double>(v) == 0x1.17b4f5bf3474ap-1);
  rotkit_test::exact_tan(v, 1.0);
  CHECK(rotkit_test::round_to<double>(v) == 0x1.8eb245cbee3a6p+0);
  CHECK(rotkit_test::round_to<float>(v) == 0x1.8eb246p+0f);
  rotkit_test::exact_tan(v, 0x1.921fb54442d18p+0);
  CHECK(rotkit_test::round_to<double>(v) == 0x1.d02967c31cdb5p+53);
  rotkit_test::exact_tan(v, 0x1.921fb6p+0f);
  CHECK(rotkit_test::round_to<float>(v) == -0x1.5d1494p+24f);
  CHECK(rn_pi<double>(1, 6) == 0x1.0c152382d7366p-1);
  CHECK(rn_pi<double>(1, 3) == 0x1.0c152382d7366p+0);
  CHECK(rn_pi<double>(2, 3) == 0x1.0c152382d7366p+1);
  CHECK(rn_pi<float>(1, 6) == 0x1.0c1524p-1f);
}

TEST_CASE("determinism: constexpr tan asin acos tables equal run-time results bit for bit",
          "[determinism][REQ-DET-1]") {
  CHECK(mismatches(d_tan_rad, det::tan_rad) == 0);
  CHECK(mismatches(d_tan_bits, det::tan_bits) == 0);
  CHECK(mismatches(d_tan_deg, det::tan_deg) == 0);
  CHECK(mismatches(d_asin, det::asin_acos) == 0);
  CHECK(mismatches(f_tan_rad, det::tan_rad) == 0);
  CHECK(mismatches(f_tan_bits, det::tan_bits) == 0);
  CHECK(mismatches(f_tan_deg, det::tan_deg) == 0);
  CHECK(mismatches(f_asin, det::asin_acos) == 0);
}
