// tests/special_values_test.cpp — every public rotkit function that takes floating-point input,
// fed the special-value table at run time: the documented result, and no floating-point
// exception other than FE_INEXACT (checked with feclearexcept / fetestexcept).
//
// The table, for T = float and double: +-0, +-smallest subnormal, +-smallest normal, +-largest,
// +-Inf, NaN, and both neighbours (nextafter up and down) of the quarter turns k * pi/2,
// k * 90 deg, k * 100 grad, k/4 turn for k = -4..4 (in radians RN(k * pi/2), the nearest T).
//
// Exception policy (docs/static-analysis.md, "Special values"):
//   * FE_INEXACT is always allowed (rounding is what floating point does).
//   * FE_UNDERFLOW only where the result itself is tiny (0 < |r| < smallest normal, or 0 from a
//     non-zero exact value) and inexact: IEEE 754 section 7.5 requires it there. For the rows whose
//     result is a tiny product by an irrational constant (sin of subnormal degrees, turns,
//     gradians; unit conversions of subnormals), it is required, not merely allowed.
//   * FE_OVERFLOW only where the result itself overflows (e.g. degrees(max radians)).
//   * FE_INVALID only for ordinary arithmetic on an infinite vector component (R * p with
//     p = (Inf, ..): c * Inf - s * Inf), which rotkit does not check.
//   * FE_DIVBYZERO never.
// No row is exempt: the spurious flags this suite found in the unit-norm and orthonormality
// checks and in detail::normalize_into are fixed (docs/static-analysis.md, "Special values").
//
// Why volatile and no FENV_ACCESS pragma: GCC has no #pragma STDC FENV_ACCESS. Every input is read
// through a volatile after feclearexcept and every result written to a volatile before
// fetestexcept, so the operations cannot be folded at compile time nor moved across the two calls
// (they depend on the volatile read and feed the volatile write). GCC's default -ftrapping-math
// keeps it from introducing exceptions by speculation. Clang's default (-ffp-exception-behavior=
// ignore) allows speculating floating-point operations out of branches, so this file is compiled
// with -ffp-exception-behavior=maytrap under Clang (tests/CMakeLists.txt): it tests rotkit's
// operations, not Clang's if-conversion. Users who read the flags need the same option.
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotkit.hpp>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;
using rotkit_test::same_bits;

using rotkit_test::hex;
using rotkit_test::mp;

template <class T>
void keep(T x) {
  volatile T v = x;
  static_cast<void>(v);
}

constexpr int spurious_mask = FE_ALL_EXCEPT & ~FE_INEXACT;

// The flags other than FE_INEXACT that f() raises.
template <class F>
int raised(F&& f) {
  std::feclearexcept(FE_ALL_EXCEPT);
  f();
  return std::fetestexcept(spurious_mask);
}

std::string names(int f) {
  std::string s;
  if ((f & FE_INVALID) != 0) s += " invalid";
  if ((f & FE_DIVBYZERO) != 0) s += " divbyzero";
  if ((f & FE_OVERFLOW) != 0) s += " overflow";
  if ((f & FE_UNDERFLOW) != 0) s += " underflow";
  return s.empty() ? " none" : s;
}

template <class T>
bool tiny(T r) {
  return r != T(0) && std::fabs(r) < std::numeric_limits<T>::min();
}

// The special values, then the quarter-turn neighbours for a unit with `quarter` units per quarter
// turn (0 for radians: RN(k pi/2)).
template <class T>
std::vector<T> specials() {
  using L = std::numeric_limits<T>;
  return {T(0),     -T(0),     L::denorm_min(), -L::denorm_min(), L::min(),      -L::min(),
          L::max(), -L::max(), L::infinity(),   -L::infinity(),   L::quiet_NaN()};
}
template <class T>
std::vector<T> quarter_neighbours(T quarter) {
  std::vector<T> v;
  for (int k = -4; k <= 4; ++k) {
    const T q = quarter == T(0) ? static_cast<T>(k * 1.5707963267948966) : static_cast<T>(k) * quarter;
    v.push_back(std::nextafter(q, std::numeric_limits<T>::infinity()));
    v.push_back(std::nextafter(q, -std::numeric_limits<T>::infinity()));
  }
  return v;
}
template <class T>
std::vector<T> table(T quarter) {
  std::vector<T> v = specials<T>();
  for (T q : quarter_neighbours(quarter)) v.push_back(q);
  return v;
}

// Allowed flags for a result r of a function of finite or non-finite inputs (see the policy).
template <class T>
int allowed_for(T r, bool inputs_finite) {
  int a = 0;
  if (tiny(r) || r == T(0)) a |= FE_UNDERFLOW;  // r == 0 may be an underflow to zero
  if (std::isinf(r) && inputs_finite) a |= FE_OVERFLOW;
  return a;
}

// ---------------------------------------------------------------------------------------------
// sin, cos, sincos in every unit: value against MPFR (< 1 ULP, rotkit's documented bound, exact
// at the specials) and the exception policy.

template <class T, class U>
void check_trig(T quarter, unsigned long period, const char* unit) {
  std::size_t rows = 0;
  for (T x : table<T>(quarter)) {
    T s = T(0), c = T(0), ss = T(0), sc = T(0);
    const int fs = raised([&] { keep(s = rotkit::sin(rotkit::angle<T, U>{opaque(x)})); });
    const int fc = raised([&] { keep(c = rotkit::cos(rotkit::angle<T, U>{opaque(x)})); });
    const int fsc = raised([&] {
      const auto r = rotkit::sincos(rotkit::angle<T, U>{opaque(x)});
      keep(ss = r.sin);
      keep(sc = r.cos);
    });
    INFO(unit << " x = " << hex(x) << " sin = " << hex(s) << " cos = " << hex(c));
    // sincos gives what sin and cos give, bit for bit.
    CHECK(same_bits(ss, s));
    CHECK(same_bits(sc, c));
    if (std::isnan(x) || std::isinf(x)) {  // Annex F: sin/cos(+-Inf) = NaN, NaN -> NaN
      CHECK(std::isnan(s));
      CHECK(std::isnan(c));
    } else {
      mp es, ec;
      if (period == 0) {
        rotkit_test::exact_sin_cos(es, ec, x);
      } else {
        rotkit_test::exact_sin_cos_periodic(es, ec, x, period);
      }
      CHECK(rotkit_test::ulp_error(s, es) < 1.0);
      CHECK(rotkit_test::ulp_error(c, ec) < 1.0);
      if (x == T(0)) {  // sin(+-0) = +-0, cos(+-0) = 1, exactly
        CHECK(same_bits(s, x));
        CHECK(c == T(1));
      }
    }
    // cos is never tiny here (|cos| >= 1/2 or a neighbour of a quarter turn, far above min):
    // no underflow, ever (this row caught the unused-sine underflow of the periodic tiny path).
    INFO("flags sin:" << names(fs) << " cos:" << names(fc) << " sincos:" << names(fsc));
    CHECK((fc & ~allowed_for(c, true)) == 0);
    CHECK((fs & ~allowed_for(s, std::isfinite(x))) == 0);
    CHECK((fsc & ~(allowed_for(ss, true) | allowed_for(sc, true))) == 0);
    CHECK((fs & ~FE_UNDERFLOW) == 0);  // sin and cos never overflow and never raise invalid
    CHECK(fc == 0);
    // Periodic units: a tiny x gives a tiny, inexact product x * (radians per unit), and IEEE
    // requires the underflow there. Radians, double: math::sin returns a tiny x itself (no
    // arithmetic), so nothing at all is raised. Radians, float: the correctly rounded kernel
    // raises FE_UNDERFLOW exactly for a subnormal x (sin x rounds to x, tiny and inexact).
    if (period != 0 && tiny(s)) CHECK(fs == FE_UNDERFLOW);
    if (period == 0 && std::is_same_v<T, double>) CHECK(fs == 0);
    if (period == 0 && std::is_same_v<T, float>) CHECK(fs == (tiny(s) ? FE_UNDERFLOW : 0));
    ++rows;
  }
  CHECK(rows == 11 + 18);
}

TEST_CASE("special values: sin, cos, sincos of radians, degrees, turns, gradians", "[special][REQ-BAD-7]") {
  check_trig<double, rotkit::radian>(0.0, 0, "rad<double>");
  check_trig<float, rotkit::radian>(0.0f, 0, "rad<float>");
  check_trig<double, rotkit::degree>(90.0, 360, "deg<double>");
  check_trig<float, rotkit::degree>(90.0f, 360, "deg<float>");
  check_trig<double, rotkit::turn>(0.25, 1, "turn<double>");
  check_trig<float, rotkit::turn>(0.25f, 1, "turn<float>");
  check_trig<double, rotkit::gradian>(100.0, 400, "grad<double>");
  check_trig<float, rotkit::gradian>(100.0f, 400, "grad<float>");
  // math::sin/cos/sincos are what rotkit::sin/cos of radians call: same bits, checked directly.
  for (double x : table<double>(0.0)) {
    INFO("x = " << hex(x));
    double s = 0, c = 0;
    CHECK(raised([&] { keep(s = rotkit::math::sin(opaque(x))); }) == 0);
    CHECK(raised([&] { keep(c = rotkit::math::cos(opaque(x))); }) == 0);
    const auto sc = rotkit::math::sincos(x);
    CHECK(same_bits(sc.sin, s));
    CHECK(same_bits(sc.cos, c));
  }
  // Float NaN: the same NaN with its quiet bit set (a signalling NaN becomes quiet, the payload
  // stays), nothing raised; +-Inf: the default quiet NaN.
  for (const std::uint32_t u : {0x7fc00000u, 0xffc12345u, 0x7f800001u, 0xff812345u, 0x7f800000u, 0xff800000u}) {
    const auto bits = [](float f) { return __builtin_bit_cast(std::uint32_t, f); };
    const float x = __builtin_bit_cast(float, u);
    const std::uint32_t want = (u & 0x7fffffffu) == 0x7f800000u ? 0x7fc00000u : u | 0x00400000u;
    float s = 0, c = 0;
    INFO("x bits " << std::to_string(u));
    CHECK(raised([&] { keep(s = rotkit::math::sin(opaque(x))); }) == 0);
    CHECK(raised([&] { keep(c = rotkit::math::cos(opaque(x))); }) == 0);
    const auto sc = rotkit::math::sincos(x);
    CHECK(bits(s) == want);
    CHECK(bits(c) == want);
    CHECK(bits(sc.sin) == want);
    CHECK(bits(sc.cos) == want);
  }
}

// ---------------------------------------------------------------------------------------------
// tan in every unit (Annex F F.10.1.7; periodic units: C23 tanpi's values), asin and acos
// (F.10.1.1, F.10.1.2), math:: and the typed functions: value against MPFR (< 1 ULP, the
// documented bound; mpfr_tanu for the periodic units) and the exception policy.

template <class T, class U>
void check_tan(T quarter, const char* unit) {
  for (T x : table<T>(quarter)) {
    T t = T(0);
    const int f = raised([&] { keep(t = rotkit::tan(rotkit::angle<T, U>{opaque(x)})); });
    INFO(unit << " tan(" << hex(x) << ") = " << hex(t) << ", flags" << names(f));
    if (std::isnan(x) || std::isinf(x)) {
      CHECK(std::isnan(t));  // tan(+-Inf) = NaN, made from bits: no invalid
    } else {
      mp e;
      if constexpr (std::is_same_v<U, rotkit::radian>) {
        rotkit_test::exact_tan(e, x);
        CHECK(rotkit_test::ulp_error(t, e) < 1.0);
      } else {
#if MPFR_VERSION >= MPFR_VERSION_NUM(4, 2, 0)
        rotkit_test::exact_tanu(e, x, U::period);
        CHECK(rotkit_test::ulp_error(t, e) < 1.0);
#endif
      }
      if (x == T(0)) CHECK(same_bits(t, x));  // tan(+-0) = +-0
    }
    // No overflow (the poles of the periodic units are exact infinities made from bits, and none
    // is in the table), no invalid or divide-by-zero; underflow only for a tiny inexact result.
    CHECK((f & ~allowed_for(t, true)) == 0);
    CHECK((f & ~FE_UNDERFLOW) == 0);
    if (std::is_same_v<U, rotkit::radian>) CHECK(f == 0);  // a tiny x is returned itself
  }
}

template <class T>
void check_asin_acos() {
  using L = std::numeric_limits<T>;
  const T pi = static_cast<T>(3.141592653589793), pi_2 = static_cast<T>(1.5707963267948966);
  std::vector<T> v = table<T>(T(0));
  for (T x : {T(1), T(-1), std::nextafter(T(1), T(0)), std::nextafter(T(-1), T(0)), std::nextafter(T(1), T(2)),
              std::nextafter(T(-1), T(-2)), T(0.5), T(-0.5)})
    v.push_back(x);
  for (T x : v) {
    T a = T(0), c = T(0), ta = T(0), tc = T(0);
    const int fa = raised([&] { keep(a = rotkit::math::asin(opaque(x))); });
    const int fc = raised([&] { keep(c = rotkit::math::acos(opaque(x))); });
    const int ft = raised([&] {
      keep(ta = rotkit::asin(opaque(x)).value());
      keep(tc = rotkit::acos(opaque(x)).value());
    });
    INFO("asin(" << hex(x) << ") = " << hex(a) << " acos = " << hex(c) << ", flags" << names(fa) << " /" << names(fc));
    CHECK(same_bits(ta, a));  // the typed functions are the kernels
    CHECK(same_bits(tc, c));
    if (std::isnan(x) || std::fabs(x) > T(1)) {
      CHECK(std::isnan(a));  // NaN outside [-1, 1], made from bits: no invalid
      CHECK(std::isnan(c));
    } else {
      mp ea, ec;
      rotkit_test::exact_asin(ea, x);
      rotkit_test::exact_acos(ec, x);
      CHECK(rotkit_test::ulp_error(a, ea.get()) < 1.0);
      CHECK(rotkit_test::ulp_error(c, ec.get()) < 1.0);
      if (x == T(0)) CHECK(same_bits(a, x));     // asin(+-0) = +-0
      if (x == T(1)) CHECK(same_bits(c, T(0)));  // acos(1) = +0
      if (x == T(1)) CHECK(a == pi_2);
      if (x == T(-1)) CHECK(c == pi);
      if (x != T(0) && std::fabs(x) < L::epsilon()) CHECK(c == pi_2);
    }
    // asin of a tiny x is x itself (no arithmetic); acos is never tiny; nothing overflows.
    CHECK(fa == 0);
    CHECK(fc == 0);
    CHECK(ft == 0);
  }
}

TEST_CASE("special values: tan in every unit, asin, acos", "[special][REQ-BAD-7][REQ-BAD-10]") {
  check_tan<double, rotkit::radian>(0.0, "rad<double>");
  check_tan<float, rotkit::radian>(0.0f, "rad<float>");
  check_tan<double, rotkit::degree>(90.0, "deg<double>");
  check_tan<float, rotkit::degree>(90.0f, "deg<float>");
  check_tan<double, rotkit::turn>(0.25, "turn<double>");
  check_tan<float, rotkit::turn>(0.25f, "turn<float>");
  check_tan<double, rotkit::gradian>(100.0, "grad<double>");
  check_tan<float, rotkit::gradian>(100.0f, "grad<float>");
  check_asin_acos<double>();
  check_asin_acos<float>();
}

// ---------------------------------------------------------------------------------------------
// atan2 (C Annex F, F.10.1.4), sqrt (F.10.4.5), hypot (F.10.4.3), atan.

template <class T>
void check_atan2() {
  using L = std::numeric_limits<T>;
  const T pi = static_cast<T>(3.141592653589793), pi_2 = static_cast<T>(1.5707963267948966);
  const T pi_4 = static_cast<T>(0.7853981633974483), pi3_4 = static_cast<T>(2.356194490192345);
  const std::vector<T> v = table<T>(T(0));
  for (T y : v)
    for (T x : v) {
      T r = T(0);
      const int f = raised([&] { keep(r = rotkit::atan2(opaque(y), opaque(x)).value()); });
      INFO("atan2(" << hex(y) << ", " << hex(x) << ") = " << hex(r) << ", flags" << names(f));
      const bool yn = std::signbit(y), xn = std::signbit(x);
      const auto sgn = [yn](T a) { return yn ? -a : a; };
      if (std::isnan(x) || std::isnan(y)) {
        CHECK(std::isnan(r));
      } else if (y == T(0)) {  // atan2(+-0, +-0 or x) = +-0 for x > 0 or +0, +-pi for x < 0 or -0
        CHECK(same_bits(r, xn ? sgn(pi) : sgn(T(0))));
      } else if (x == T(0)) {
        CHECK(r == sgn(pi_2));
      } else if (std::isinf(y) && std::isinf(x)) {
        CHECK(r == sgn(xn ? pi3_4 : pi_4));
      } else if (std::isinf(x)) {  // finite y: +-0 toward +Inf, +-pi toward -Inf
        CHECK(same_bits(r, xn ? sgn(pi) : sgn(T(0))));
      } else if (std::isinf(y)) {
        CHECK(r == sgn(pi_2));
      } else {
        mp e;
        rotkit_test::exact_atan2(e, y, x);
        CHECK(rotkit_test::ulp_error(r, e) < 2.0);  // rotkit's documented atan2 bound
      }
      CHECK((f & ~allowed_for(r, true)) == 0);
      CHECK((f & ~FE_UNDERFLOW) == 0);  // atan2 is in [-pi, pi]: never overflows
    }
  // A tiny quotient is the result and is inexact: underflow is required there.
  CHECK(raised([] { keep(rotkit::math::atan2(opaque(L::denorm_min()), opaque(T(3)))); }) == FE_UNDERFLOW);
  // An exact tiny quotient (2^-k) raises nothing.
  CHECK(raised([] { keep(rotkit::math::atan2(opaque(L::denorm_min()), opaque(T(1)))); }) == 0);
}

template <class T>
void check_sqrt_hypot_atan() {
  using L = std::numeric_limits<T>;
  const std::vector<T> v = table<T>(T(0));
  for (T x : v) {
    T r = T(0), a = T(0);
    const int f = raised([&] { keep(r = rotkit::math::sqrt(opaque(x))); });
    const int fa = raised([&] { keep(a = rotkit::math::atan(opaque(x))); });
    INFO("sqrt(" << hex(x) << ") = " << hex(r) << " atan = " << hex(a));
    if (std::isnan(x) || (x < T(0) && x != T(0))) {
      CHECK(std::isnan(r));  // sqrt(x < 0) = NaN; rotkit makes it from bits: no invalid
    } else {
      mp e;
      rotkit_test::exact_sqrt(e, x);
      CHECK(rotkit_test::correctly_rounded(r, e));  // sqrt(+Inf) = +Inf, sqrt(+-0) = +-0 too
      if (x == T(0)) CHECK(same_bits(r, x));
    }
    if (std::isnan(x)) {
      CHECK(std::isnan(a));
    } else {
      mp e;
      rotkit_test::exact_atan(e, x);
      CHECK(rotkit_test::ulp_error(a, e) < 1.0);  // atan(+-Inf) = RN(+-pi/2), atan(+-0) = +-0
      if (x == T(0)) CHECK(same_bits(a, x));
    }
    CHECK(f == 0);   // sqrt: never tiny, never overflows, invalid is not raised (NaN from bits)
    CHECK(fa == 0);  // atan: a tiny x is returned itself
    for (T y : v) {
      T h = T(0);
      const int fh = raised([&] { keep(h = rotkit::math::hypot(opaque(x), opaque(y))); });
      INFO("hypot(" << hex(x) << ", " << hex(y) << ") = " << hex(h) << ", flags" << names(fh));
      if (std::isinf(x) || std::isinf(y)) {
        CHECK(h == L::infinity());  // even with a NaN partner
      } else if (std::isnan(x) || std::isnan(y)) {
        CHECK(std::isnan(h));
      } else {
        mp e;
        rotkit_test::exact_hypot(e, x, y);
        CHECK(rotkit_test::ulp_error(h, e) < 1.0);
        if (y == T(0)) CHECK(same_bits(h, std::fabs(x)));  // hypot(x, +-0) = |x|
      }
      CHECK((fh & ~allowed_for(h, std::isfinite(x) && std::isfinite(y))) == 0);
      CHECK((fh & ~(FE_UNDERFLOW | FE_OVERFLOW)) == 0);
    }
  }
  // hypot(max, max) overflows (the result does); hypot of two subnormals is tiny and inexact.
  CHECK(raised([] { keep(rotkit::math::hypot(opaque(L::max()), opaque(L::max()))); }) == FE_OVERFLOW);
  CHECK(raised([] { keep(rotkit::math::hypot(opaque(L::denorm_min()), opaque(L::denorm_min()))); }) == FE_UNDERFLOW);
}

TEST_CASE("special values: atan2 (Annex F), sqrt, hypot, atan", "[special][REQ-BAD-7]") {
  check_atan2<double>();
  check_atan2<float>();
  check_sqrt_hypot_atan<double>();
  check_sqrt_hypot_atan<float>();
}

// ---------------------------------------------------------------------------------------------
// Angle conversions, angle_cast, wrapped(), comparisons.

template <class To, class From, class T>
void check_conversion(T quarter, const char* what) {
  for (T x : table<T>(quarter)) {
    T r = T(0);
    const int f = raised([&] { keep(r = rotkit::angle<T, To>(rotkit::angle<T, From>{opaque(x)}).value()); });
    INFO(what << " x = " << hex(x) << " -> " << hex(r) << ", flags" << names(f));
    if (std::isnan(x)) {
      CHECK(std::isnan(r));
    } else if (std::isinf(x) || x == T(0)) {
      CHECK(same_bits(r, x));  // non-finite and zeros pass through unchanged, sign included
    } else {
      CHECK(std::signbit(r) == std::signbit(x));
    }
    CHECK((f & ~allowed_for(r, std::isfinite(x))) == 0);
    CHECK((f & ~(FE_UNDERFLOW | FE_OVERFLOW)) == 0);
    // A tiny product by an irrational ratio (radians on either side) is inexact: required.
    constexpr bool irrational = std::is_same_v<To, rotkit::radian> != std::is_same_v<From, rotkit::radian>;
    if (irrational && tiny(r)) CHECK(f == FE_UNDERFLOW);
  }
}

TEST_CASE("special values: unit conversions, angle_cast, normalized, comparisons", "[special][REQ-BAD-7]") {
  using namespace rotkit;
  check_conversion<radian, degree>(90.0, "deg->rad");
  check_conversion<degree, radian>(0.0, "rad->deg");
  check_conversion<turn, degree>(90.0, "deg->turn");
  check_conversion<gradian, degree>(90.0, "deg->grad");
  check_conversion<degree, turn>(0.25, "turn->deg");
  check_conversion<radian, turn>(0.25f, "turn->rad<float>");
  check_conversion<gradian, radian>(0.0f, "rad->grad<float>");
  for (double x : table<double>(90.0)) {
    INFO("x = " << hex(x));
    float r = 0;
    const int f = raised([&] { keep(r = angle_cast<degrees<float>>(degrees<double>{opaque(x)}).value()); });
    CHECK((f & ~allowed_for(r, std::isfinite(x))) == 0);  // overflow/underflow of the double->float rounding
    // wrapped(): exact for periodic units, in [-half, half); non-finite gives NaN, no flags.
    double n = 0, nr = 0;
    CHECK(raised([&] { keep(n = degrees<double>{opaque(x)}.wrapped().value()); }) == 0);
    const int fr = raised([&] { keep(nr = radians<double>{opaque(x)}.wrapped().value()); });
    CHECK((fr & ~allowed_for(nr, true)) == 0);
    if (std::isfinite(x)) {
      CHECK((n >= -180.0 && n < 180.0));
      CHECK((nr >= -3.1415926535897936 && nr < 3.1415926535897936));
    } else {
      CHECK(std::isnan(n));
      CHECK(std::isnan(nr));
    }
    // == and != are quiet comparisons (IEEE: no invalid for a quiet NaN); NaN is unequal to all.
    bool eq = true;
    CHECK(raised([&] { keep(eq = degrees<double>{opaque(x)} == degrees<double>{opaque(x)}); }) == 0);
    CHECK(eq == !std::isnan(x));
  }
}

// ---------------------------------------------------------------------------------------------
// Rotations: construction from every special angle, and application to special vectors.

template <class T>
void check_rotations() {
  using namespace rotkit;
  for (T x : table<T>(T(90))) {
    INFO("angle x = " << hex(x) << " deg");
    T r2 = T(0), rx = T(0), ry = T(0);
    const int f2 = raised([&] { keep(r2 = rotation2<T>(degrees<T>{opaque(x)}).sin()); });
    const int fx = raised([&] { keep(rx = rot_x(degrees<T>{opaque(x)}).cos()); });
    const int fy = raised([&] { keep(ry = rot_y(turns<T>{opaque(x)}).sin()); });
    CHECK(same_bits(r2, sin(degrees<T>{x})));  // the stored pair is sincos of the angle
    CHECK(same_bits(rx, cos(degrees<T>{x})));
    CHECK(same_bits(ry, sin(turns<T>{x})));
    CHECK((f2 & ~allowed_for(r2, true)) == 0);
    CHECK((fx & ~allowed_for(sin(degrees<T>{x}), true)) == 0);  // the sine is stored too
    CHECK((fy & ~allowed_for(ry, true)) == 0);
    // Applying to special vectors: the products are the result, so tiny/overflow follow it; an
    // infinite component gives c * Inf - s * Inf = NaN and FE_INVALID (plain IEEE arithmetic).
    const auto R = rot_z(degrees<T>{T(30)});
    const rotation3<T> R3 = R;
    vec3<T> p{}, p3{};
    const int fp = raised([&] {
      p = R * vec3<T>{opaque(x), opaque(x), opaque(x)};
      keep(p[0]);
      keep(p[1]);
      keep(p[2]);
    });
    const int fp3 = raised([&] {
      p3 = R3 * vec3<T>{opaque(x), opaque(x), opaque(x)};
      keep(p3[0]);
      keep(p3[1]);
      keep(p3[2]);
    });
    const int vector_allowed =
        allowed_for(p[0], std::isfinite(x)) | allowed_for(p[1], std::isfinite(x)) | (std::isinf(x) ? FE_INVALID : 0);
    CHECK((fp & ~vector_allowed) == 0);
    CHECK((fp3 & ~(allowed_for(p3[0], std::isfinite(x)) | allowed_for(p3[1], std::isfinite(x)) |
                   (std::isinf(x) ? FE_INVALID : 0))) == 0);
    if (std::isnan(x) || std::isinf(x)) CHECK(std::isnan(p[0]));
  }
}

// rotation3::try_make, rotation3(m), is_orthonormal, is_rotation (3x3 and 2x2) with the special value
// in each of the nine places of the identity: the answer from the definition (an off-diagonal x
// is accepted iff |x| <= tol, since then M M^T = I + x e_i e_j^T + x e_j e_i^T + O(x^2) and det
// = 1 to rounding; a diagonal x is accepted for x = 1 only, which is not in the table) and no
// flag at all: the products the answer does not depend on are never formed (checks.hpp).
template <class T>
void check_matrix_checks() {
  using namespace rotkit;
  const T tol = default_tolerance<T>;
  for (T x : table<T>(T(0))) {
    for (std::size_t place = 0; place < 9; ++place) {
      mat3<T> m = identity<T, 3>();
      m(place / 3, place % 3) = x;
      INFO("m(" << place / 3 << ", " << place % 3 << ") = " << hex(x));
      const bool diagonal = place % 4 == 0;
      const bool expect = std::isfinite(x) && !diagonal && std::fabs(x) <= tol;
      mat3<T> mo{};
      bool t = !expect, o = !expect, r = !expect, r2 = !expect;
      rotation3<T> fm{};
      const int f = raised([&] {
        for (std::size_t i = 0; i < 3; ++i)
          for (std::size_t j = 0; j < 3; ++j) mo(i, j) = opaque(m(i, j));
        keep(t = rotation3<T>::try_make(mo).has_value());
        keep(o = is_orthonormal(mo));
        keep(r = is_rotation(mo));
        keep(r2 = is_rotation(mat2<T>{mo(0, 0), mo(0, 1), mo(1, 0), mo(1, 1)}));
        fm = rotation3<T>{mo};
        keep(fm.matrix()(0, 0));
      });
      CHECK(t == expect);
      CHECK(o == expect);
      CHECK(r == expect);
      CHECK(r2 == (place == 1 || place == 3 ? expect : place == 0 || place == 4 ? false : true));
      CHECK(std::isnan(fm.matrix()(0, 0)) == !expect);  // rotation3(m) at run time: poisoned
      CHECK(f == 0);
    }
  }
}

TEST_CASE("special values: rotation2, axis_rotation, rotation3 construction and apply", "[special][REQ-BAD-7]") {
  check_rotations<double>();
  check_rotations<float>();
  // rotation3::try_make refuses every special entry (only 1 in the (0,0) place is a rotation).
  for (double x : table<double>(0.0)) {
    INFO("m(0,0) = " << hex(x));
    bool ok = true;
    const int f = raised([&] {
      keep(
          ok =
              rotkit::rotation3<double>::try_make(rotkit::mat3<double>{opaque(x), 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
    });
    CHECK_FALSE(ok);
    // The check decides |entry| > 2 before forming a product (no overflow) and drops the
    // products below twice the smallest normal, which cannot change the answer (no underflow).
    CHECK(f == 0);
  }
  check_matrix_checks<double>();
  check_matrix_checks<float>();
}

// ---------------------------------------------------------------------------------------------
// quaternion, axis_angle, euler try_ constructors.

TEST_CASE("special values: quaternion, axis_angle and euler try_ constructors", "[special][REQ-BAD-7]") {
  using namespace rotkit;
  using L = std::numeric_limits<double>;
  for (double x : table<double>(90.0)) {
    INFO("x = " << hex(x));
    const bool fin = std::isfinite(x), huge = std::fabs(x) == L::max();
    const bool small = x != 0 && std::fabs(x) <= L::min();
    bool has = true;
    // try_make(x, 0, 0, 0): unit only for x = +-1 (not in the table). |x| > 2 is decided before
    // squaring (no overflow), squares below the smallest normal are not formed (no underflow).
    int f = raised([&] { keep(has = quaternion<double>::try_make(opaque(x), 0, 0, 0).has_value()); });
    CHECK_FALSE(has);
    CHECK(f == 0);
    // try_make(1, x, 0, 0) and (0, 0, x, 1): unit exactly when x^2 <= 64 eps, i.e. for the zeros
    // and the tiny x of the table; the checked constructor agrees (NaN when not unit).
    const bool unit = fin && std::fabs(x) <= L::min();
    bool has2 = !unit;
    double cw = 0;
    f = raised([&] {
      keep(has = quaternion<double>::try_make(1, opaque(x), 0, 0).has_value());
      keep(has2 = quaternion<double>::try_make(0, 0, opaque(x), 1).has_value());
      keep(cw = quaternion<double>{1, opaque(x), 0, 0}.w());
    });
    CHECK(has == unit);
    CHECK(has2 == unit);
    CHECK(std::isnan(cw) == !unit);
    CHECK(f == 0);
    // normalized() of (1, tiny, 0, 0) is the same quaternion, exactly, with no flag.
    if (unit) {
      const quaternion<double> u = *quaternion<double>::try_make(1, x, 0, 0);
      quaternion<double> n;
      CHECK(raised([&] { keep((n = opaque(u).normalized()).x()); }) == 0);
      CHECK(n == u);
    }
    // try_from_unnormalized: any finite non-zero components; scaled first, no flags at all.
    std::optional<quaternion<double>> q;
    f = raised([&] {
      q = quaternion<double>::try_from_unnormalized(opaque(x), 0, 0, 0);
      if (q) keep(q->w());  // a volatile write: the computation cannot sink past fetestexcept
    });
    CHECK(q.has_value() == (fin && x != 0));
    // A single component x comes back as sign(x) * (1 - d): |x| scaled to [1, 2), squared (one
    // rounding), rsqrt (< 1 ulp) and the product (one rounding) stay within 2 epsilon of 1.
    if (q) CHECK(std::fabs(std::fabs(q->w()) - 1.0) <= 2 * L::epsilon());
    if (q) CHECK(std::signbit(q->w()) == std::signbit(x));
    CHECK(f == 0);
    f = raised([&] {
      q = quaternion<double>::try_from_unnormalized(1, opaque(x), 0, 0);
      if (q) keep(q->x());
    });
    CHECK(q.has_value() == fin);
    // (1, max, 0, 0) / |.|: w = 2^-1024 exactly (RN of 1/max in the subnormal range: 1 scaled
    // to 2^-1023, times rsqrt(RN((2 - 2^-52)^2)) = 1/2), so no flag; the underflow this row used
    // to raise came from the square of 2^-1023, which is no longer formed. (1, tiny, 0, 0): the
    // result is exact, and the tiny square is not formed either: no flag.
    CHECK(f == 0);
    if (q && huge) CHECK(std::fabs(q->w()) == 0x1p-1024);
    if (q && small) CHECK(same_bits(q->x(), x));
    // axis_angle: axis (x, 0, 0) and (0, 0, 1) with angle x.
    std::optional<axis_angle<double, degree>> aa;
    f = raised([&] {
      aa = axis_angle<double, degree>::try_make(vec3<double>{opaque(x), 0, 0}, degrees<double>{30});
      if (aa) keep(aa->axis()[0]);
    });
    CHECK(aa.has_value() == (fin && x != 0));
    if (aa) CHECK(std::fabs(std::fabs(aa->axis()[0]) - 1.0) <= 2 * L::epsilon());  // as above
    CHECK(f == 0);
    f = raised([&] {
      aa = axis_angle<double, degree>::try_make(vec3<double>{0, 0, 1}, degrees<double>{opaque(x)});
      if (aa) keep(aa->axis()[2]);
    });
    CHECK(aa.has_value() == fin);
    CHECK(f == 0);
    // Axis (1, x, 0): a tiny x is kept exactly; x = +-max gives the first axis component
    // 2^-1024 exactly, as above. No flag either way.
    f = raised([&] {
      aa = axis_angle<double, degree>::try_make(vec3<double>{1, opaque(x), 0}, degrees<double>{30});
      if (aa) keep(aa->axis()[0]);
    });
    CHECK(f == 0);
    if (aa && huge) CHECK(aa->axis()[0] == 0x1p-1024);
    if (aa && small) CHECK(same_bits(aa->axis()[1], x));
    f = raised([&] {
      aa = axis_angle<double, degree>::try_make(vec3<double>{0, 0, 1}, degrees<double>{opaque(x)});
      if (aa) keep(aa->axis()[2]);
    });
    CHECK(aa.has_value() == fin);
    CHECK(f == 0);
    // euler: finite angles only; no arithmetic in the check.
    bool e = false;
    f = raised([&] {
      keep(e = yaw_pitch_roll<double, degree>::try_make(degrees<double>{opaque(x)}, degrees<double>{0},
                                                        degrees<double>{opaque(x)})
                   .has_value());
    });
    CHECK(e == fin);
    CHECK(f == 0);
  }
}

// ---------------------------------------------------------------------------------------------
// lut look-ups and fixed-point conversions from float and double.

template <class T>
void check_lut_fixed() {
  using namespace rotkit;
  static constexpr auto tab = lut::sin_table<T, 64>();
  for (T x : table<T>(T(0.25))) {
    INFO("phase = " << hex(x) << " turn");
    T n = T(0), l = T(0), c = T(0);
    const int fn = raised([&] { keep(n = lut::lookup_nearest(tab, turns<T>{opaque(x)})); });
    const int fl = raised([&] { keep(l = lut::lookup_linear(tab, turns<T>{opaque(x)})); });
    const int fc = raised([&] { keep(c = lut::lookup_cubic(tab, turns<T>{opaque(x)})); });
    if (!std::isfinite(x)) {  // documented: non-finite phase gives NaN
      CHECK(std::isnan(n));
      CHECK(std::isnan(l));
      CHECK(std::isnan(c));
    } else {
      CHECK(std::fabs(n) <= T(1));
      CHECK(std::fabs(l) <= T(1));
    }
    CHECK(fn == 0);
    // A subnormal phase interpolates to a tiny result next to sin(0) = 0 (underflow correct).
    CHECK((fl & ~allowed_for(l, true)) == 0);
    CHECK((fc & ~allowed_for(c, true)) == 0);
    // Fixed point: rounded and saturated, NaN gives 0; never a flag (huge x used to overflow
    // in the scaling before the saturation).
    std::int32_t q15 = 1, q31 = 1;
    int ff = 0;
    if constexpr (std::is_same_v<T, float>) {
      ff = raised([&] { keep(q15 = rotkit::q15::from_float(opaque(x)).raw()); });
      ff |= raised([&] { keep(q31 = rotkit::q31::from_float(opaque(x)).raw()); });
    } else {
      ff = raised([&] { keep(q15 = rotkit::q15::from_double(opaque(x)).raw()); });
      ff |= raised([&] { keep(q31 = rotkit::q31::from_double(opaque(x)).raw()); });
    }
    CHECK(ff == 0);
    if (std::isnan(x)) {
      CHECK(q15 == 0);
      CHECK(q31 == 0);
    } else if (x >= T(1)) {
      CHECK(q15 == 32767);
      CHECK(q31 == 2147483647);
    } else if (x <= T(-1)) {
      CHECK(q15 == -32768);
      CHECK(q31 == -2147483647 - 1);
    } else if (std::fabs(x) < T(0x1p-32)) {
      CHECK(q15 == 0);
      CHECK(q31 == 0);
    }
  }
}

TEST_CASE("special values: lut look-ups and fixed-point conversions", "[special][REQ-BAD-7]") {
  check_lut_fixed<double>();
  check_lut_fixed<float>();
}

}  // namespace
