// fuzz/math.cpp — libFuzzer target rotkit_fuzz_math: every public math function, float and
// double, against MPFR, with the bounds of docs/accuracy.md ("Bounds enforced by the tests"):
//
//   math::sin, cos, sincos; rotkit::sin, cos, sincos of radians<T>, degrees<T>, turns<T>,
//   gradians<T>; math::atan, math::hypot                             below 1 ULP
//   math::atan2 (and rotkit::atan2, which returns radians<T>)       below 2 ULP
//   math::sqrt                                                       correctly rounded (bit-equal)
//
// and, bit for bit: sincos == {sin, cos} (math:: and typed); rotkit::sin/cos/sincos/atan2 of
// radians == math::; math::sqrt (the square-root instruction at run time) == detail::sqrt_integer
// (the algorithm constant evaluation uses: sqrt.hpp's `__builtin_is_constant_evaluated` branch).
// math::tan, rotkit::tan of every unit, math::asin, math::acos (math/tan.hpp, math/asin.hpp):
// below 1 ULP; tan(+-0) = +-0, tan odd bit for bit, finite for finite radians; in degrees, turns,
// gradians at multiples of an eighth turn (and 30 deg) the value of MPFR's mpfr_tanu correctly
// rounded, signed zeros and C23 tanpi's infinities at the poles included; asin(+-0) = +-0,
// asin(+-1) = +-RN(pi/2), acos(1) = +0, acos(0) = RN(pi/2), acos(-1) = RN(pi), NaN outside [-1, 1].
// Special values as documented in docs/accuracy.md and the headers: NaN in gives NaN out, sin/cos
// of +-Inf give NaN, sin(+-0) = +-0 (also in degrees, turns, gradians), cos(+-0) = 1, atan(+-0) =
// +-0, atan(+-Inf) = +-RN(pi/2), every C Annex F case of atan2 equal to the correctly rounded
// constant (signed zeros included), sqrt(-0) = -0, sqrt(x < 0) = NaN, hypot(+-Inf, y) = +Inf even
// for y NaN, hypot >= +0. For degrees, turns and gradians: a result whose exact value is
// representable (0, +-1, +-1/2) is returned exactly, and at multiples of an eighth turn (45 deg)
// and, in degrees, of 30 deg, both results are correctly rounded (trig.hpp's header comment).
//
// Input: byte 0 selects the function (bits 3..7), float or double (bit 0) and the decoding of
// the arguments (bits 1..2, see common.hpp: raw bits, moderate magnitudes, near k * quarter turn);
// the rest are the arguments' bytes.
// covers: REQ-BAD-8
#include <rotkit/math/asin.hpp>
#include <rotkit/math/atan.hpp>
#include <rotkit/math/sincos.hpp>
#include <rotkit/math/sqrt.hpp>
#include <rotkit/math/tan.hpp>
#include <rotkit/trig.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "common.hpp"
#include "mpfr_oracle.hpp"  // tests/: the ULP definitions shared with the tests and the accuracy tool

namespace {

using rotkit_fuzz::bits_of;
using rotkit_fuzz::hex_width;
using rotkit_fuzz::same_or_both_nan;
using rotkit_fuzz::type_name;
using rotkit_test::mp;

// The function under test and its arguments, for the message.
template <class T>
struct call {
  const char* fn;
  T x;
  T y;
  bool binary;
};

template <class T>
[[noreturn]] void violation(const call<T>& c, const char* what, T got, T expected, double err) {
  std::fprintf(stderr, "\nrotkit_fuzz_math: VIOLATION in %s<%s>: %s\n", c.fn, type_name<T>(), what);
  std::fprintf(stderr, "  x = %a (bits 0x%0*llx)\n", static_cast<double>(c.x), hex_width<T>(), bits_of(c.x));
  if (c.binary)
    std::fprintf(stderr, "  y = %a (bits 0x%0*llx)\n", static_cast<double>(c.y), hex_width<T>(), bits_of(c.y));
  std::fprintf(stderr, "  got      %a (bits 0x%0*llx)\n", static_cast<double>(got), hex_width<T>(), bits_of(got));
  std::fprintf(stderr, "  expected %a (bits 0x%0*llx)", static_cast<double>(expected), hex_width<T>(),
               bits_of(expected));
  if (err >= 0) std::fprintf(stderr, ", error %.4f ULP", err);
  std::fprintf(stderr, "\n");
  __builtin_trap();
}

template <class T>
void require(bool ok, const call<T>& c, const char* what, T got, T expected) {
  if (!ok) violation(c, what, got, expected, -1.0);
}

// Largest error seen per (function, type); printed when it grows in verbose mode.
template <class T>
void note_error(const char* fn, double err, double& worst) {
  if (err > worst) {
    worst = err;
    if (rotkit_fuzz::verbose())
      std::fprintf(stderr, "rotkit_fuzz_math: max %s<%s> %.4f ULP\n", fn, type_name<T>(), err);
  }
}

template <class T>
void require_ulp(const call<T>& c, const char* what, T got, mpfr_srcptr exact, double bound, double& worst) {
  const double err = rotkit_test::ulp_error(got, exact);
  if (!(err < bound)) violation(c, what, got, rotkit_test::round_to<T>(exact), err);
  note_error<T>(c.fn, err, worst);
}

// Bit-equal to RN(exact) (NaN: both NaN). Distinguishes -0 from +0.
template <class T>
void require_correctly_rounded(const call<T>& c, const char* what, T got, mpfr_srcptr exact) {
  const T rn = rotkit_test::round_to<T>(exact);
  require(same_or_both_nan(got, rn), c, what, got, rn);
}

// The exact value is a value of T (e.g. 0, 1, 1/2).
template <class T>
bool representable(mpfr_srcptr exact) {
  if (!mpfr_number_p(exact)) return false;
  const T rn = rotkit_test::round_to<T>(exact);
  return std::isfinite(rn) && mpfr_cmp_d(exact, static_cast<double>(rn)) == 0;
}

template <class T>
struct worst_errors {
  double sin = 0, cos = 0, deg = 0, turn = 0, grad = 0, atan = 0, atan2 = 0, hypot = 0, tan = 0, tanu = 0, asin = 0,
         acos = 0;
};
template <class T>
worst_errors<T>& worst() {
  static worst_errors<T> w;
  return w;
}

// ---- radians: math::sin/cos/sincos and the typed overloads ---------------------------------

template <class T>
void check_radians(T x) {
  const call<T> c{"math::sin/cos/sincos(radians)", x, T(0), false};
  const T s = rotkit::math::sin(x);
  const T co = rotkit::math::cos(x);
  const rotkit::sincos_result<T> sc = rotkit::math::sincos(x);
  const rotkit::radians<T> a{x};
  const rotkit::sincos_result<T> tsc = rotkit::sincos(a);
  require(same_or_both_nan(sc.sin, s), c, "math::sincos(x).sin != math::sin(x)", sc.sin, s);
  require(same_or_both_nan(sc.cos, co), c, "math::sincos(x).cos != math::cos(x)", sc.cos, co);
  require(same_or_both_nan(rotkit::sin(a), s), c, "rotkit::sin(radians) != math::sin", rotkit::sin(a), s);
  require(same_or_both_nan(rotkit::cos(a), co), c, "rotkit::cos(radians) != math::cos", rotkit::cos(a), co);
  require(same_or_both_nan(tsc.sin, s), c, "rotkit::sincos(radians).sin != math::sin", tsc.sin, s);
  require(same_or_both_nan(tsc.cos, co), c, "rotkit::sincos(radians).cos != math::cos", tsc.cos, co);
  if (!std::isfinite(x)) {
    require(std::isnan(s), c, "sin of Inf/NaN is not NaN", s, T(NAN));
    require(std::isnan(co), c, "cos of Inf/NaN is not NaN", co, T(NAN));
    return;
  }
  mp es, ec;
  rotkit_test::exact_sin_cos(es, ec, x);
  require_ulp(c, "math::sin error >= 1 ULP", s, es, 1.0, worst<T>().sin);
  require_ulp(c, "math::cos error >= 1 ULP", co, ec, 1.0, worst<T>().cos);
  if (x == T(0)) {
    require(bits_of(s) == bits_of(x), c, "sin(+-0) must be +-0 (sign bit)", s, x);
    require(co == T(1), c, "cos(+-0) must be 1", co, T(1));
  }
}

// ---- degrees, turns, gradians: exact reduction in the unit --------------------------------

// The result r of a unit function of a non-finite x: for a NaN x, x with its quiet bit set (sign
// and payload kept); for +-Inf, the default quiet NaN.
template <class T>
bool quiet_nan_of(T r, T x) {
  const unsigned long long quiet = 1ull << (std::numeric_limits<T>::digits - 2);  // the top fraction bit
  return std::isnan(x) ? bits_of(r) == (bits_of(x) | quiet)
                       : bits_of(r) == bits_of(std::numeric_limits<T>::quiet_NaN());
}

template <class T, class U>
void check_periodic(T x, const char* fn, double& worst_err) {
  const call<T> c{fn, x, T(0), false};
  const rotkit::angle<T, U> a{x};
  const T s = rotkit::sin(a);
  const T co = rotkit::cos(a);
  const rotkit::sincos_result<T> sc = rotkit::sincos(a);
  require(same_or_both_nan(sc.sin, s), c, "sincos(a).sin != sin(a)", sc.sin, s);
  require(same_or_both_nan(sc.cos, co), c, "sincos(a).cos != cos(a)", sc.cos, co);
  if (!std::isfinite(x)) {
    require(std::isnan(s), c, "sin of Inf/NaN is not NaN", s, T(NAN));
    require(std::isnan(co), c, "cos of Inf/NaN is not NaN", co, T(NAN));
    require(quiet_nan_of(s, x) && quiet_nan_of(co, x), c, "a NaN angle must give that NaN, quiet", s, x);
    return;
  }
  // IEEE 754-2019 9.2.1 (docs/accuracy.md, "Special values"): a zero sine has the sign of the
  // angle, a zero cosine is +0.
  if (s == T(0)) require(std::signbit(s) == std::signbit(x), c, "a zero sine must have the sign of the angle", s, x);
  if (co == T(0)) require(!std::signbit(co), c, "a zero cosine must be +0", co, T(0));
  const unsigned long period = U::period;
  mp es, ec;
  rotkit_test::exact_sin_cos_periodic(es, ec, x, period);
  require_ulp(c, "sin error >= 1 ULP", s, es, 1.0, worst_err);
  require_ulp(c, "cos error >= 1 ULP", co, ec, 1.0, worst_err);
  // Exact where the exact value is a number of T: multiples of a quarter turn give 0, +-1 and,
  // in degrees, multiples of 30 deg give +-1/2 (trig.hpp).
  if (representable<T>(es))
    require(s == rotkit_test::round_to<T>(es), c, "sin not exact where the exact value is representable", s,
            rotkit_test::round_to<T>(es));
  if (representable<T>(ec))
    require(co == rotkit_test::round_to<T>(ec), c, "cos not exact where the exact value is representable", co,
            rotkit_test::round_to<T>(ec));
  if (x == T(0)) require(bits_of(s) == bits_of(x), c, "sin(+-0 unit) must be +-0 (sign bit)", s, x);
  // Multiples of an eighth turn (sqrt(1/2)) and, where a twelfth is a whole number of units
  // (degrees: 30), multiples of it (1/2, sqrt(3)/2): correctly rounded.
  mp xm(64), rem(64), step(64);
  rotkit_test::set_exact(xm, x);
  mpfr_set_ui(step, period, MPFR_RNDN);
  mpfr_div_ui(step, step, 8, MPFR_RNDN);  // exact for 1, 360, 400
  mpfr_fmod(rem, xm, step, MPFR_RNDN);    // exact
  bool special = mpfr_zero_p(rem) != 0;
  if (period % 12 == 0) {
    mpfr_set_ui(step, period / 12, MPFR_RNDN);
    mpfr_fmod(rem, xm, step, MPFR_RNDN);
    special = special || mpfr_zero_p(rem) != 0;
  }
  if (special) {
    const T rs = rotkit_test::round_to<T>(es);
    const T rc = rotkit_test::round_to<T>(ec);
    require(s == rs, c, "sin not correctly rounded at a multiple of 45 or 30 degrees", s, rs);
    require(co == rc, c, "cos not correctly rounded at a multiple of 45 or 30 degrees", co, rc);
  }
}

// ---- atan, atan2 ---------------------------------------------------------------------------

template <class T>
void check_atan(T x) {
  const call<T> c{"math::atan", x, T(0), false};
  const T r = rotkit::math::atan(x);
  if (std::isnan(x)) {
    require(std::isnan(r), c, "atan(NaN) is not NaN", r, x);
    return;
  }
  mp e;
  rotkit_test::exact_atan(e, x);
  require_ulp(c, "atan error >= 1 ULP", r, e, 1.0, worst<T>().atan);
  if (x == T(0) || std::isinf(x)) require_correctly_rounded(c, "atan(+-0) = +-0, atan(+-Inf) = +-RN(pi/2)", r, e);
}

template <class T>
void check_atan2(T y, T x) {
  // y first, as atan2's signature: the message's "x" is atan2's first argument.
  const call<T> c{"math::atan2(y = x, x = y)", y, x, true};
  const T r = rotkit::math::atan2(y, x);
  const T typed = rotkit::atan2(y, x).value();
  require(same_or_both_nan(typed, r), c, "rotkit::atan2 != math::atan2", typed, r);
  if (std::isnan(x) || std::isnan(y)) {
    require(std::isnan(r), c, "atan2 with a NaN argument is not NaN", r, T(NAN));
    return;
  }
  mp e;
  rotkit_test::exact_atan2(e, y, x);  // MPFR follows C Annex F for the special cases
  require_ulp(c, "atan2 error >= 2 ULP", r, e, 2.0, worst<T>().atan2);
  if (x == T(0) || y == T(0) || std::isinf(x) || std::isinf(y))
    require_correctly_rounded(c, "atan2 Annex F case not the correctly rounded constant", r, e);
}

// ---- sqrt, hypot ---------------------------------------------------------------------------

template <class T>
void check_sqrt(T x) {
  const call<T> c{"math::sqrt", x, T(0), false};
  const T r = rotkit::math::sqrt(x);
  mp e;
  rotkit_test::exact_sqrt(e, x);  // NaN for x < 0 and NaN; -0 for -0; +Inf for +Inf
  require_correctly_rounded(c, "sqrt not correctly rounded (or special value wrong)", r, e);
  if (std::isfinite(x) && x > T(0)) {
    // The constant-evaluation algorithm, called at run time: the same bits (sqrt.hpp).
    const T soft = rotkit::detail::sqrt_integer(x);
    require(bits_of(soft) == bits_of(r), c, "detail::sqrt_integer (compile-time path) != run-time sqrt", soft, r);
  }
}

template <class T>
void check_hypot(T x, T y) {
  const call<T> c{"math::hypot", x, y, true};
  const T r = rotkit::math::hypot(x, y);
  if (std::isinf(x) || std::isinf(y)) {
    require(std::isinf(r) && r > T(0), c, "hypot(+-Inf, y) must be +Inf, even for y NaN", r,
            std::numeric_limits<T>::infinity());
    return;
  }
  if (std::isnan(x) || std::isnan(y)) {
    require(std::isnan(r), c, "hypot with a NaN (and no Inf) argument is not NaN", r, T(NAN));
    return;
  }
  require(!std::signbit(r), c, "hypot result has its sign bit set", r, T(0));
  mp e;
  rotkit_test::exact_hypot(e, x, y);
  require_ulp(c, "hypot error >= 1 ULP", r, e, 1.0, worst<T>().hypot);
}

// ---- tan, asin, acos -----------------------------------------------------------------------

template <class T>
void check_tan(T x) {
  const call<T> c{"math::tan", x, T(0), false};
  const T r = rotkit::math::tan(x);
  const T typed = rotkit::tan(rotkit::radians<T>{x});
  require(same_or_both_nan(typed, r), c, "rotkit::tan(radians) != math::tan", typed, r);
  require(same_or_both_nan(rotkit::math::tan(-x), -r), c, "tan(-x) != -tan(x) bit for bit", rotkit::math::tan(-x), -r);
  if (!std::isfinite(x)) {
    require(std::isnan(r), c, "tan of Inf/NaN is not NaN", r, T(NAN));
    return;
  }
  require(std::isfinite(r), c, "tan of a finite radian value is not finite", r, T(0));
  mp e;
  mp xm(64);
  rotkit_test::set_exact(xm, x);
  mpfr_tan(e, xm, MPFR_RNDN);
  require_ulp(c, "tan error >= 1 ULP", r, e, 1.0, worst<T>().tan);
  if (x == T(0)) require(bits_of(r) == bits_of(x), c, "tan(+-0) must be +-0 (sign bit)", r, x);
}

template <class T, class U>
void check_tan_periodic(T x, const char* fn) {
  const call<T> c{fn, x, T(0), false};
  const T r = rotkit::tan(rotkit::angle<T, U>{x});
  if (!std::isfinite(x)) {
    require(std::isnan(r), c, "tan of Inf/NaN is not NaN", r, T(NAN));
    require(quiet_nan_of(r, x), c, "a NaN angle must give that NaN, quiet", r, x);
    return;
  }
  const unsigned long period = U::period;
  mp e;
  mp xm(64);
  rotkit_test::set_exact(xm, x);
  mpfr_tanu(e, xm, period, MPFR_RNDN);  // tan(2 pi x / period), C23 tanpi's signs at 0 and poles
  require_ulp(c, "tan error >= 1 ULP", r, e, 1.0, worst<T>().tanu);
  mp rem(64), step(64);
  mpfr_set_ui(step, period, MPFR_RNDN);
  mpfr_div_ui(step, step, 8, MPFR_RNDN);
  mpfr_fmod(rem, xm, step, MPFR_RNDN);
  bool special = mpfr_zero_p(rem) != 0;
  if (period % 12 == 0) {
    mpfr_set_ui(step, period / 12, MPFR_RNDN);
    mpfr_fmod(rem, xm, step, MPFR_RNDN);
    special = special || mpfr_zero_p(rem) != 0;
  }
  if (special)
    require_correctly_rounded(c, "tan at a multiple of 45 or 30 degrees: not RN(mpfr_tanu), sign included", r, e);
}

template <class T>
void check_asin_acos(T x) {
  const call<T> c{"math::asin/acos", x, T(0), false};
  const T s = rotkit::math::asin(x);
  const T co = rotkit::math::acos(x);
  require(same_or_both_nan(rotkit::asin(x).value(), s), c, "rotkit::asin != math::asin", rotkit::asin(x).value(), s);
  require(same_or_both_nan(rotkit::acos(x).value(), co), c, "rotkit::acos != math::acos", rotkit::acos(x).value(), co);
  mp es, ec;
  mp xm(64);
  rotkit_test::set_exact(xm, x);
  mpfr_asin(es, xm, MPFR_RNDN);  // NaN outside [-1, 1], for Inf and NaN
  mpfr_acos(ec, xm, MPFR_RNDN);
  require_ulp(c, "asin error >= 1 ULP (or NaN wrong)", s, es, 1.0, worst<T>().asin);
  require_ulp(c, "acos error >= 1 ULP (or NaN wrong)", co, ec, 1.0, worst<T>().acos);
  if (x == T(0) || std::abs(x) == T(1)) {
    require_correctly_rounded(c, "asin(+-0) = +-0, asin(+-1) = +-RN(pi/2)", s, es);
    require_correctly_rounded(c, "acos(1) = +0, acos(0) = RN(pi/2), acos(-1) = RN(pi)", co, ec);
  }
}

// ---- dispatch ------------------------------------------------------------------------------

enum class fn : unsigned {
  radians,
  degrees,
  turns,
  gradians,
  atan,
  atan2,
  sqrt,
  hypot,
  tan,
  tan_periodic,
  asin_acos,
  count
};

template <class T>
void run(rotkit_fuzz::reader& in, fn f, rotkit_fuzz::decode_mode mode) {
  using rotkit_fuzz::decode;
  const T half_pi = static_cast<T>(1.57079632679489661923);  // the step of near_multiple in radians
  switch (f) {
    case fn::radians: check_radians(decode<T>(in, mode, half_pi)); break;
    case fn::degrees:
      check_periodic<T, rotkit::degree>(decode<T>(in, mode, T(90)), "sin/cos(degrees)", worst<T>().deg);
      break;
    case fn::turns:
      check_periodic<T, rotkit::turn>(decode<T>(in, mode, T(0.25)), "sin/cos(turns)", worst<T>().turn);
      break;
    case fn::gradians:
      check_periodic<T, rotkit::gradian>(decode<T>(in, mode, T(100)), "sin/cos(gradians)", worst<T>().grad);
      break;
    case fn::atan: check_atan(decode<T>(in, mode, T(1))); break;
    case fn::atan2: {
      const T y = decode<T>(in, mode, T(1));
      const T x = decode<T>(in, mode, T(1));
      check_atan2(y, x);
      break;
    }
    case fn::sqrt: check_sqrt(decode<T>(in, mode, T(1))); break;
    case fn::hypot: {
      const T x = decode<T>(in, mode, T(1));
      const T y = decode<T>(in, mode, T(1));
      check_hypot(x, y);
      break;
    }
    case fn::tan: check_tan(decode<T>(in, mode, half_pi)); break;
    case fn::tan_periodic: {
      const unsigned unit = in.byte() % 3u;
      if (unit == 0) check_tan_periodic<T, rotkit::degree>(decode<T>(in, mode, T(45)), "tan(degrees)");
      if (unit == 1) check_tan_periodic<T, rotkit::turn>(decode<T>(in, mode, T(0.125)), "tan(turns)");
      if (unit == 2) check_tan_periodic<T, rotkit::gradian>(decode<T>(in, mode, T(50)), "tan(gradians)");
      break;
    }
    case fn::asin_acos: {
      // moderate mode covers [-1, 1] poorly; near_multiple with step 2^-10 lands near +-1 and 0.
      check_asin_acos(decode<T>(in, mode, T(0.0009765625)));
      break;
    }
    case fn::count: break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rotkit_fuzz::reader in(data, size);
  const unsigned sel = in.byte();
  const auto f = static_cast<fn>((sel >> 3) % static_cast<unsigned>(fn::count));
  const auto mode = static_cast<rotkit_fuzz::decode_mode>(((sel >> 1) & 3u) % rotkit_fuzz::decode_modes);
  if ((sel & 1u) != 0) {
    run<double>(in, f, mode);
  } else {
    run<float>(in, f, mode);
  }
  return 0;
}
