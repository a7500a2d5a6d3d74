// tests/mpfr_oracle.hpp — MPFR reference values and ULP errors for rotkit's tests and tools.
//
// Test-only (needs <mpfr.h>, link -lmpfr -lgmp). The one MPFR oracle of the run-time tests
// (tests/*_test.cpp), the fuzzers (fuzz/) and tools/accuracy/: every correctly rounded reference
// value they compare with comes from a function below or from round_to of an MPFR value.
//
// Definitions (T = float or double, p = 24 or 53 significand bits):
//   * ulp(v) for a real v != 0 is the ULP of T in v's binade: if 2^(e-1) <= |v| < 2^e then
//     ulp(v) = 2^max(e - p, emin_ulp) with emin_ulp = -149 (float) or -1074 (double), i.e. the
//     spacing of T's numbers next to v, subnormals included. At a power of two v = 2^k it is the
//     spacing above (2^(k+1-p)); just below 2^k it is half that. ulp(0) = 2^emin_ulp.
//   * ulp_error(computed, exact) = |computed - exact| / ulp(exact), computed in MPFR from an
//     exact value carried to oracle_prec >= 200 bits.
//   * round_to<T>(v) = v rounded once to nearest-even in T, subnormals and overflow included
//     (done here with integer rounding in MPFR, not with mpfr_get_d / mpfr_get_flt).
//   * correctly_rounded(computed, exact) = computed == round_to<T>(exact) (NaN == NaN).
//
// Every function takes and returns plain values; the RAII `mp` owns one mpfr_t.
#ifndef ROTKIT_TESTS_MPFR_ORACLE_HPP
#define ROTKIT_TESTS_MPFR_ORACLE_HPP

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "test_tools.hpp"  // same_bits

namespace rotkit_test {

/// Working precision of every reference value (bits).
inline constexpr mpfr_prec_t oracle_prec = 200;

template <class T>
struct target_format;
template <>
struct target_format<float> {
  static constexpr long digits = 24;
  static constexpr long emin_ulp = -149;  // ulp of the subnormals
  static constexpr long emax = 128;       // |v| >= 2^emax overflows
};
template <>
struct target_format<double> {
  static constexpr long digits = 53;
  static constexpr long emin_ulp = -1074;
  static constexpr long emax = 1024;
};

/// One mpfr_t, initialised to NaN at the given precision and cleared on destruction.
class mp {
 public:
  explicit mp(mpfr_prec_t prec = oracle_prec) { mpfr_init2(v_, prec); }
  ~mp() { mpfr_clear(v_); }
  mp(const mp&) = delete;
  mp& operator=(const mp&) = delete;
  mpfr_ptr get() noexcept { return v_; }
  mpfr_srcptr get() const noexcept { return v_; }
  operator mpfr_ptr() noexcept { return v_; }           // NOLINT(google-explicit-constructor)
  operator mpfr_srcptr() const noexcept { return v_; }  // NOLINT(google-explicit-constructor)

 private:
  mpfr_t v_;
};

/// rop = x exactly (rop's precision must be >= 53; every float and double is a double).
template <class T>
inline void set_exact(mpfr_ptr rop, T x) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  mpfr_set_d(rop, static_cast<double>(x), MPFR_RNDN);
}

/// The exponent u with ulp(v) = 2^u (see the definition at the top), for finite v.
template <class T>
inline long ulp_exponent(mpfr_srcptr v) {
  using f = target_format<T>;
  if (mpfr_zero_p(v)) return f::emin_ulp;
  const long e = static_cast<long>(mpfr_get_exp(v));  // 2^(e-1) <= |v| < 2^e
  const long u = e - f::digits;
  return u < f::emin_ulp ? f::emin_ulp : u;
}

namespace detail {
// A per-thread scratch variable (avoids an allocation per call); `which` selects one of a few.
inline mpfr_ptr scratch(int which, mpfr_prec_t prec) {
  thread_local mp vars[3];
  mpfr_ptr v = vars[which].get();
  if (mpfr_get_prec(v) != prec) mpfr_set_prec(v, prec);
  return v;
}
}  // namespace detail

/// v rounded once to nearest, ties to even, in T; subnormals and overflow as in IEEE 754.
template <class T>
inline T round_to(mpfr_srcptr v) {
  using f = target_format<T>;
  if (mpfr_nan_p(v)) return std::numeric_limits<T>::quiet_NaN();
  const bool neg = mpfr_signbit(v) != 0;
  if (mpfr_inf_p(v)) return neg ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
  if (mpfr_zero_p(v)) return neg ? -T(0) : T(0);
  const long u = ulp_exponent<T>(v);
  mpfr_ptr n = detail::scratch(0, mpfr_get_prec(v) > 64 ? mpfr_get_prec(v) : 64);
  mpfr_mul_2si(n, v, -u, MPFR_RNDN);  // exact: n has at least v's precision
  mpfr_roundeven(n, n);               // an integer of at most digits + 1 bits: exact
  mpfr_mul_2si(n, n, u, MPFR_RNDN);   // exact
  if (!mpfr_zero_p(n) && mpfr_get_exp(n) > f::emax)
    return neg ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
  // n is now a value of T (float values are doubles too), so the conversions are exact.
  const double d = mpfr_get_d(n, MPFR_RNDN);
  const T r = static_cast<T>(d);
  return (r == T(0) && neg) ? -T(0) : r;
}

/// computed == RN(exact) in T (NaN matches NaN; +0 matches -0).
template <class T>
inline bool correctly_rounded(T computed, mpfr_srcptr exact) {
  const T rn = round_to<T>(exact);
  if (std::isnan(rn)) return std::isnan(computed);
  return computed == rn;
}

/// |computed - exact| / ulp(exact), with ulp the ULP of T in exact's binade. 0 when both are NaN
/// or both round to the same infinity; +Inf when computed is NaN or infinite and exact is not.
template <class T>
inline double ulp_error(T computed, mpfr_srcptr exact) {
  if (mpfr_nan_p(exact)) return std::isnan(computed) ? 0.0 : std::numeric_limits<double>::infinity();
  if (!std::isfinite(computed)) {
    const T rn = round_to<T>(exact);
    return (std::isinf(rn) && rn == computed) ? 0.0 : std::numeric_limits<double>::infinity();
  }
  if (mpfr_inf_p(exact)) return std::numeric_limits<double>::infinity();
  mpfr_ptr c = detail::scratch(1, 64);
  set_exact(c, computed);
  mpfr_ptr d = detail::scratch(2, 128);  // |computed - exact| to 128 bits: plenty for a double
  mpfr_sub(d, c, exact, MPFR_RNDN);
  mpfr_abs(d, d, MPFR_RNDN);
  mpfr_mul_2si(d, d, -ulp_exponent<T>(exact), MPFR_RNDN);
  return mpfr_get_d(d, MPFR_RNDN);
}

/// The same measurements, for many computed values against one exact value: the exact value is
/// summarised once as an anchor a of T (RN(exact), or the largest finite T of its sign when RN
/// overflows) and delta = (exact - a) / ulp(exact), so that for a finite computed value c near
/// the exact one, ulp_error(c) = |(c - a) / ulp - delta| needs only double arithmetic (c - a is
/// exact for c within a factor 2 of a, and far-off values have huge errors anyway). Agrees with
/// the free functions above (checked by tests/trig_accuracy_test.cpp).
template <class T>
class reference {
 public:
  explicit reference(mpfr_srcptr exact) {
    rn_ = round_to<T>(exact);
    if (mpfr_nan_p(exact) || mpfr_inf_p(exact)) {
      special_ = true;
      return;
    }
    u_ = ulp_exponent<T>(exact);
    anchor_ = std::isinf(rn_) ? std::copysign(std::numeric_limits<T>::max(), rn_) : rn_;
    mpfr_ptr d = detail::scratch(2, 64);
    mpfr_sub_d(d, exact, static_cast<double>(anchor_), MPFR_RNDN);
    mpfr_mul_2si(d, d, -u_, MPFR_RNDN);
    delta_ = mpfr_get_d(d, MPFR_RNDN);
  }
  /// RN(exact) in T.
  T rn() const noexcept { return rn_; }
  bool correctly_rounded(T computed) const noexcept { return std::isnan(rn_) ? std::isnan(computed) : computed == rn_; }
  double ulp_error(T computed) const noexcept {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (std::isnan(rn_)) return std::isnan(computed) ? 0.0 : inf;
    if (!std::isfinite(computed)) return (std::isinf(rn_) && computed == rn_) ? 0.0 : inf;
    if (special_) return inf;  // exact value infinite (not produced by the functions tested)
    const double k = std::ldexp(static_cast<double>(computed) - static_cast<double>(anchor_), static_cast<int>(-u_));
    return std::fabs(k - delta_);
  }

 private:
  T rn_{};
  T anchor_{};
  long u_ = 0;
  double delta_ = 0;
  bool special_ = false;
};

// ---- reference functions (results at the precision of the output variables, >= 200 bits) ----

/// s = sin(x), c = cos(x), x in radians.
template <class T>
inline void exact_sin_cos(mpfr_ptr s, mpfr_ptr c, T x) {
  mp xm(64);
  set_exact(xm, x);
  mpfr_sin_cos(s, c, xm, MPFR_RNDN);
}

/// s = sin(2 pi x / period), c = cos(2 pi x / period), for an angle x in a unit with an integer
/// period (360 degrees, 400 gradians, 1 turn). x is reduced exactly (fmod of a binary number by
/// an integer is exact), multiples of a quarter period give exactly 0 and +-1, the rest is
/// converted to radians at oracle_prec + 32 bits.
template <class T>
inline void exact_sin_cos_periodic(mpfr_ptr s, mpfr_ptr c, T x, unsigned long period) {
  mp xm(64);
  set_exact(xm, x);
  mp p(64);
  mpfr_set_ui(p, period, MPFR_RNDN);
  mp r(64);
  mpfr_fmod(r, xm, p, MPFR_RNDN);  // exact: |r| < period, r has x's lowest bit or coarser
  mp quarter(64);
  mpfr_div_ui(quarter, p, 4, MPFR_RNDN);  // exact for 1, 360, 400
  mp m(64);
  mpfr_fmod(m, r, quarter, MPFR_RNDN);
  if (mpfr_zero_p(m)) {
    mp k(64);
    mpfr_div(k, r, quarter, MPFR_RNDN);  // an integer in [-3, 3]: exact
    const long q = ((mpfr_get_si(k, MPFR_RNDN) % 4) + 4) % 4;
    const long sv[4] = {0, 1, 0, -1};
    const long cv[4] = {1, 0, -1, 0};
    mpfr_set_si(s, sv[q], MPFR_RNDN);
    mpfr_set_si(c, cv[q], MPFR_RNDN);
    if (q == 0 && mpfr_signbit(r) != 0) mpfr_neg(s, s, MPFR_RNDN);  // sin(-0) = -0 (sign only)
    return;
  }
  mp t(oracle_prec + 32);
  mpfr_const_pi(t, MPFR_RNDN);
  mpfr_mul(t, t, r, MPFR_RNDN);
  mpfr_mul_2ui(t, t, 1, MPFR_RNDN);
  mpfr_div(t, t, p, MPFR_RNDN);
  mpfr_sin_cos(s, c, t, MPFR_RNDN);
}

/// An MPFR function of one argument, f(rop, x, rounding), as mpfr_tan.
using mpfr_unary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

/// rop = F(x), x of T taken exactly, correctly rounded to rop's precision.
template <mpfr_unary F, class T>
inline void exact_unary(mpfr_ptr rop, T x) {
  mp xm(64);
  set_exact(xm, x);
  F(rop, xm, MPFR_RNDN);
}

/// An MPFR function of two arguments, f(rop, a, b, rounding), as mpfr_atan2.
using mpfr_binary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

/// rop = F(a, b), a and b of T taken exactly, correctly rounded to rop's precision.
template <mpfr_binary F, class T>
inline void exact_binary(mpfr_ptr rop, T a, T b) {
  mp am(64);
  mp bm(64);
  set_exact(am, a);
  set_exact(bm, b);
  F(rop, am, bm, MPFR_RNDN);
}

/// rop = atan(x).
template <class T>
inline void exact_atan(mpfr_ptr rop, T x) {
  exact_unary<mpfr_atan>(rop, x);
}

/// rop = atan2(y, x).
template <class T>
inline void exact_atan2(mpfr_ptr rop, T y, T x) {
  exact_binary<mpfr_atan2>(rop, y, x);
}

/// rop = sqrt(x).
template <class T>
inline void exact_sqrt(mpfr_ptr rop, T x) {
  exact_unary<mpfr_sqrt>(rop, x);
}

/// rop = hypot(x, y).
template <class T>
inline void exact_hypot(mpfr_ptr rop, T x, T y) {
  exact_binary<mpfr_hypot>(rop, x, y);
}

/// rop = tan(x).
template <class T>
inline void exact_tan(mpfr_ptr rop, T x) {
  exact_unary<mpfr_tan>(rop, x);
}

/// rop = asin(x).
template <class T>
inline void exact_asin(mpfr_ptr rop, T x) {
  exact_unary<mpfr_asin>(rop, x);
}

/// rop = acos(x).
template <class T>
inline void exact_acos(mpfr_ptr rop, T x) {
  exact_unary<mpfr_acos>(rop, x);
}

/// rop = 1 / sqrt(x).
template <class T>
inline void exact_rsqrt(mpfr_ptr rop, T x) {
  exact_unary<mpfr_rec_sqrt>(rop, x);
}

#if MPFR_VERSION >= MPFR_VERSION_NUM(4, 2, 0)  // mpfr_sinu, mpfr_cosu, mpfr_tanu
/// The unit forms, for an integer count m of 1/u turns (MPFR's sinu, cosu, tanu: sin(2 pi m / u)
/// etc.), correctly rounded to rop's precision; exact 0 and +-1 at the multiples of a quarter turn,
/// +-Inf at tan's poles.
inline void exact_sinu(mpfr_ptr rop, long m, unsigned long u) {
  mp xm(64);
  mpfr_set_si(xm, m, MPFR_RNDN);
  mpfr_sinu(rop, xm, u, MPFR_RNDN);
}
inline void exact_cosu(mpfr_ptr rop, long m, unsigned long u) {
  mp xm(64);
  mpfr_set_si(xm, m, MPFR_RNDN);
  mpfr_cosu(rop, xm, u, MPFR_RNDN);
}

/// rop = tan(2 pi x / u) for an angle x of T in a unit with u per turn (MPFR's tanu).
template <class T>
inline void exact_tanu(mpfr_ptr rop, T x, unsigned long u) {
  mp xm(64);
  set_exact(xm, x);
  mpfr_tanu(rop, xm, u, MPFR_RNDN);
}

#endif

/// RN(k pi / d) in T (pi to oracle_prec bits, then rounded once).
template <class T>
inline T rn_pi(long k, unsigned long d) {
  mp v;
  mpfr_const_pi(v, MPFR_RNDN);
  mpfr_mul_si(v, v, k, MPFR_RNDN);
  mpfr_div_ui(v, v, d, MPFR_RNDN);
  return round_to<T>(v);
}

}  // namespace rotkit_test

#endif  // ROTKIT_TESTS_MPFR_ORACLE_HPP
