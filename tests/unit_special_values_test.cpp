// tests/unit_special_values_test.cpp — the special-value table of sin, cos, sincos and tan
// (docs/accuracy.md, "Special values") at run time: every row's values bit for bit (signs of zero,
// NaN payloads) and its floating-point flags exactly (fetestexcept(FE_ALL_EXCEPT) equal to the
// documented set, FE_INEXACT included), for degrees, turns, gradians and radians, float and double;
// a sweep over every whole and half quarter turn with |k| <= 2^20 and over the top of each type's
// range, with MPFR deciding which inputs are exact multiples. static_tests/unit_special_values.cpp
// has the same rows in constant evaluation.
//
// The flags are read as in tests/special_values_test.cpp: inputs through a volatile after
// feclearexcept, results into a volatile before fetestexcept; Clang builds every test file with
// -ffp-exception-behavior=maytrap (tests/CMakeLists.txt).
#include <rotkit/trig.hpp>

#include <mpfr.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "mix64.hpp"
#include "mpfr_oracle.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::hex;
using rotkit_test::mp;
using rotkit_test::opaque;
using rotkit_test::same_bits;

template <class T>
void keep(T x) {
  volatile T v = x;
  static_cast<void>(v);
}

constexpr int X = FE_INEXACT, UF = FE_UNDERFLOW;

// What one call gave: the four values and the flags of each call (sincos: both members).
template <class T>
struct got {
  T s, c, t, ss, sc;
  int fs, fc, ft, fsc;
};

int flags_after() { return std::fetestexcept(FE_ALL_EXCEPT); }

template <class T, class U>
got<T> call(T x) {
  got<T> g{};
  const T in = opaque(x);
  std::feclearexcept(FE_ALL_EXCEPT);
  keep(g.s = rotkit::sin(rotkit::angle<T, U>{opaque(in)}));
  g.fs = flags_after();
  std::feclearexcept(FE_ALL_EXCEPT);
  keep(g.c = rotkit::cos(rotkit::angle<T, U>{opaque(in)}));
  g.fc = flags_after();
  std::feclearexcept(FE_ALL_EXCEPT);
  keep(g.t = rotkit::tan(rotkit::angle<T, U>{opaque(in)}));
  g.ft = flags_after();
  std::feclearexcept(FE_ALL_EXCEPT);
  {
    const rotkit::sincos_result<T> r = rotkit::sincos(rotkit::angle<T, U>{opaque(in)});
    keep(g.ss = r.sin);
    keep(g.sc = r.cos);
  }
  g.fsc = flags_after();
  return g;
}

// A row: the expected values and flags; sincos must give {sin, cos} with the union of their flags.
// `maybe`: flags of sin, tan and sincos that may or may not be raised (FE_UNDERFLOW on the tiny rows
// with a subnormal or zero result: docs/accuracy.md, "Special values", says why it is not always
// raised there); every other flag must be exactly as listed.
template <class T>
struct row {
  T s, c, t;
  int fs, fc, ft;
  int maybe = 0;
};

template <class T>
bool matches(const got<T>& g, const row<T>& w) {
  const int m = ~w.maybe;
  return same_bits(g.s, w.s) && same_bits(g.c, w.c) && same_bits(g.t, w.t) && same_bits(g.ss, w.s) &&
         same_bits(g.sc, w.c) && (g.fs & m) == (w.fs & m) && g.fc == w.fc && (g.ft & m) == (w.ft & m) &&
         (g.fsc & m) == ((w.fs | w.fc) & m);
}

std::string flag_names(int f) {
  std::string s;
  if ((f & FE_INEXACT) != 0) s += " inexact";
  if ((f & FE_UNDERFLOW) != 0) s += " underflow";
  if ((f & FE_OVERFLOW) != 0) s += " overflow";
  if ((f & FE_INVALID) != 0) s += " invalid";
  if ((f & FE_DIVBYZERO) != 0) s += " divbyzero";
  return s.empty() ? " none" : s;
}

template <class T>
std::string describe(T x, const got<T>& g, const row<T>& w) {
  return "x = " + hex(x) + ": sin " + hex(g.s) + flag_names(g.fs) + " (want " + hex(w.s) + flag_names(w.fs) +
         "), cos " + hex(g.c) + flag_names(g.fc) + " (want " + hex(w.c) + flag_names(w.fc) + "), tan " + hex(g.t) +
         flag_names(g.ft) + " (want " + hex(w.t) + flag_names(w.ft) + "), sincos " + hex(g.ss) + " " + hex(g.sc) +
         flag_names(g.fsc);
}

// RN of the exact values at 45 and 30 degrees, from MPFR.
template <class T>
struct exact_constants {
  T r2, r3, t30, t60;
  exact_constants() {
    mp v(rotkit_test::oracle_prec);
    mpfr_sqrt_ui(v, 2, MPFR_RNDN);
    mpfr_div_2ui(v, v, 1, MPFR_RNDN);
    r2 = rotkit_test::round_to<T>(v);
    mpfr_sqrt_ui(v, 3, MPFR_RNDN);
    t60 = rotkit_test::round_to<T>(v);
    mpfr_div_2ui(v, v, 1, MPFR_RNDN);
    r3 = rotkit_test::round_to<T>(v);
    mpfr_sqrt_ui(v, 3, MPFR_RNDN);
    mpfr_ui_div(v, 1, v, MPFR_RNDN);
    t30 = rotkit_test::round_to<T>(v);
  }
};

// The documented row for an angle that is a whole number of eighth turns: octant j = 8a/period
// mod 8 in 0..7, and the sign of a for the zeros (IEEE 754-2019 9.2.1). No flag at all.
template <class T>
row<T> octant_row(int j, bool negative, const exact_constants<T>& k) {
  const T z = negative ? -T(0) : T(0), inf = std::numeric_limits<T>::infinity(), r = k.r2;
  switch (j) {
    case 0: return {z, T(1), z, 0, 0, 0};
    case 1: return {r, r, T(1), 0, 0, 0};
    case 2: return {T(1), T(0), inf, 0, 0, 0};
    case 3: return {r, -r, T(-1), 0, 0, 0};
    case 4: return {z, T(-1), -z, 0, 0, 0};
    case 5: return {-r, -r, T(1), 0, 0, 0};
    case 6: return {T(-1), T(0), -inf, 0, 0, 0};
    default: return {-r, r, T(-1), 0, 0, 0};
  }
}

// Degrees that are whole multiples of 30 but not of 90: j = a/30 mod 12.
template <class T>
row<T> thirty_row(int j, const exact_constants<T>& k) {
  const T h = T(0.5);
  switch (j) {
    case 1: return {h, k.r3, k.t30, 0, 0, 0};
    case 2: return {k.r3, h, k.t60, 0, 0, 0};
    case 4: return {k.r3, -h, -k.t60, 0, 0, 0};
    case 5: return {h, -k.r3, -k.t30, 0, 0, 0};
    case 7: return {-h, -k.r3, k.t30, 0, 0, 0};
    case 8: return {-k.r3, -h, k.t60, 0, 0, 0};
    case 10: return {-k.r3, h, -k.t60, 0, 0, 0};
    default: return {-h, k.r3, -k.t30, 0, 0, 0};
  }
}

// x mod (period / parts), decided exactly by MPFR: the index j of x / (period / parts) modulo
// `parts`, or -1 when x is not a whole multiple of period / parts.
template <class T>
int exact_part(T x, unsigned long period, unsigned long parts) {
  mp xm(64), p(64), r(64), step(64), m(64), j(64);
  rotkit_test::set_exact(xm, x);
  mpfr_set_ui(p, period, MPFR_RNDN);
  mpfr_fmod(r, xm, p, MPFR_RNDN);  // exact
  mpfr_set_ui(step, period, MPFR_RNDN);
  const int inexact = mpfr_div_ui(step, step, parts, MPFR_RNDN);
  if (inexact != 0) return -1;       // 30 degrees of a turn (1/12) or of a grad (400/12): not a float
  mpfr_fmod(m, r, step, MPFR_RNDN);  // exact
  if (!mpfr_zero_p(m)) return -1;
  mpfr_div(j, r, step, MPFR_RNDN);  // an integer in (-parts, parts): exact
  const long n = mpfr_get_si(j, MPFR_RNDN);
  return static_cast<int>(((n % static_cast<long>(parts)) + static_cast<long>(parts)) % static_cast<long>(parts));
}

template <class T>
constexpr T tiny_bound = rotkit::detail::pow2<T>(rotkit::detail::float_format<T>::min_exponent +
                                                 2 * rotkit::detail::float_format<T>::digits);

// The documented row of a finite angle of a periodic unit, from MPFR: exact values where the
// angle is a whole number of eighth turns (or of 30 degrees), the tiny row, and otherwise the
// values are not checked here (tests/trig_accuracy_test.cpp bounds them) but the flags are:
// FE_INEXACT for every function, nothing else. `exact` tells which it was.
template <class T, class U>
row<T> expected_periodic(T x, const got<T>& g, const exact_constants<T>& k, bool& exact) {
  exact = true;
  const int j = exact_part(x, U::period, 8);
  if (j >= 0) return octant_row<T>(j, std::signbit(x), k);
  if (U::period == 360) {
    const int j30 = exact_part(x, U::period, 12);
    if (j30 >= 0) return thirty_row<T>(j30, k);
  }
  if (std::fabs(x) < tiny_bound<T>) {
    // sin = tan = RN(x * 2 pi / period), the sign of x kept at zero; cos = 1 with no arithmetic.
    // FE_INEXACT always; FE_UNDERFLOW never with a normal result, and with a subnormal or zero
    // result on some inputs only (the known gap of docs/accuracy.md, "Special values").
    mp es, ec;
    rotkit_test::exact_sin_cos_periodic(es, ec, x, U::period);
    T s = rotkit_test::round_to<T>(es);
    if (s == T(0)) s = std::signbit(x) ? -T(0) : T(0);
    const int uf = std::fabs(s) < std::numeric_limits<T>::min() ? UF : 0;
    return {s, T(1), s, X | uf, 0, X | uf, uf};
  }
  exact = false;
  return {g.s, g.c, g.t, X, X, X};  // values: the accuracy tests; flags: exactly inexact
}

template <class T>
T from_bits(std::uint64_t b) {
  if constexpr (sizeof(T) == 4) {
    return __builtin_bit_cast(T, static_cast<std::uint32_t>(b));
  } else {
    return __builtin_bit_cast(T, b);
  }
}

// The non-finite rows: +-Inf gives the default quiet NaN, a quiet NaN itself, a signalling NaN the
// same NaN with its quiet bit set; nothing raised.
template <class T, class U>
int check_non_finite() {
  const bool dbl = sizeof(T) == 8;
  const std::uint64_t qnan = dbl ? 0x7ff8000000000000u : 0x7fc00000u, quiet = dbl ? 0x0008000000000000u : 0x00400000u;
  const std::uint64_t ins[] = {dbl ? 0x7ff0000000000000u : 0x7f800000u,  // +Inf
                               dbl ? 0xfff0000000000000u : 0xff800000u,  // -Inf
                               qnan,
                               dbl ? 0xfff8000000000123u : 0xffc00123u,   // -qNaN with a payload
                               dbl ? 0x7ff0000000000012u : 0x7f800012u,   // sNaN
                               dbl ? 0xfff0000000000001u : 0xff800001u};  // -sNaN
  int bad = 0;
  for (const std::uint64_t b : ins) {
    const T x = from_bits<T>(b);
    const T want = std::isinf(x) ? from_bits<T>(qnan) : from_bits<T>(b | quiet);
    const got<T> g = call<T, U>(x);
    const row<T> w{want, want, want, 0, 0, 0};
    INFO(describe(x, g, w));
    CHECK(matches(g, w));
    bad += matches(g, w) ? 0 : 1;
  }
  return bad;
}

template <class T, class U>
void check_table_rows() {
  const exact_constants<T> k;
  using L = std::numeric_limits<T>;
  const T q = static_cast<T>(U::period) / T(4);
  // Zero, whole and half quarter turns near zero and at the top of the range, the 30-degree
  // family, the tiny rows, neighbours of quarter turns (ordinary rows), the largest values.
  std::vector<T> xs = {T(0),      -T(0),     L::denorm_min(),      -L::denorm_min(), T(3) * L::denorm_min(),
                       L::min(),  -L::min(), tiny_bound<T> / T(2), tiny_bound<T>,    L::max(),
                       -L::max(), T(0.3) * q};
  for (int n = -12; n <= 12; ++n) {
    xs.push_back(static_cast<T>(n) * q);
    xs.push_back((static_cast<T>(n) + T(0.5)) * q);
    xs.push_back(static_cast<T>(n) * q / T(3));
    xs.push_back(std::nextafter(static_cast<T>(n) * q, L::infinity()));
    xs.push_back(std::nextafter(static_cast<T>(n) * q, -L::infinity()));
  }
  int bad = 0, exact_rows = 0;
  for (const T x : xs) {
    const got<T> g = call<T, U>(x);
    bool exact = false;
    const row<T> w = expected_periodic<T, U>(x, g, k, exact);
    INFO(describe(x, g, w));
    CHECK(matches(g, w));
    bad += matches(g, w) ? 0 : 1;
    exact_rows += exact ? 1 : 0;
  }
  CHECK(exact_rows > 50);  // the rows above are mostly exact ones: the oracle must see them
  bad += check_non_finite<T, U>();
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("unit special values: every row of the table, values and flags, degrees turns gradians",
          "[special][REQ-BAD-13][REQ-BAD-14][REQ-ACC-3]") {
  check_table_rows<double, rotkit::degree>();
  check_table_rows<float, rotkit::degree>();
  check_table_rows<double, rotkit::turn>();
  check_table_rows<float, rotkit::turn>();
  check_table_rows<double, rotkit::gradian>();
  check_table_rows<float, rotkit::gradian>();
}

TEST_CASE("unit special values: the literals of the compile-time table are MPFR's", "[special][REQ-BAD-13]") {
  const exact_constants<double> kd;
  const exact_constants<float> kf;
  CHECK(same_bits(kd.r2, 0x1.6a09e667f3bcdp-1));
  CHECK(same_bits(kd.r3, 0x1.bb67ae8584caap-1));
  CHECK(same_bits(kd.t30, 0x1.279a74590331cp-1));
  CHECK(same_bits(kd.t60, 0x1.bb67ae8584caap+0));
  CHECK(same_bits(kf.r2, 0x1.6a09e6p-1f));
  CHECK(same_bits(kf.r3, 0x1.bb67aep-1f));
  CHECK(same_bits(kf.t30, 0x1.279a74p-1f));
  CHECK(same_bits(kf.t60, 0x1.bb67aep+0f));
  // RN(a * radians per unit) of the smallest normal (static_tests/unit_special_values.cpp)
  const auto rn_sin = [](auto x, unsigned long period) {
    mp es, ec;
    rotkit_test::exact_sin_cos_periodic(es, ec, x, period);
    return rotkit_test::round_to<decltype(x)>(es);
  };
  const double dmin = std::numeric_limits<double>::min();
  const float fmin = std::numeric_limits<float>::min();
  CHECK(same_bits(rn_sin(dmin, 360), 0x0.0477d1a894a75p-1022));
  CHECK(same_bits(rn_sin(-dmin, 400), -0x0.04056fe485c9cp-1022));
  CHECK(same_bits(rn_sin(dmin, 1), 0x1.921fb54442d18p-1020));
  CHECK(same_bits(rn_sin(fmin, 360), 0x1.1df48p-132f));
  CHECK(same_bits(rn_sin(-fmin, 400), -0x1.015cp-132f));
  CHECK(same_bits(rn_sin(fmin, 1), 0x1.921fb6p-124f));
  // the largest multiples of a quarter turn with each residue: MPFR's octant (2 j = k mod 4)
  CHECK(exact_part(0x1.fffffffffff59p+53, 360, 8) == 2);
  CHECK(exact_part(0x1.fffffffffffb3p+54, 360, 8) == 4);
  CHECK(exact_part(0x1.fffffffffffb3p+53, 360, 8) == 6);
  CHECK(exact_part(0x1.fffffffffffe0p+1023, 360, 8) == 0);
  CHECK(exact_part(0x1.ffff4ap+24f, 360, 8) == 2);
  CHECK(exact_part(std::numeric_limits<float>::max(), 360, 8) == 0);
  CHECK(exact_part(0x1.ffffffffffffdp+50, 1, 8) == 2);
  CHECK(exact_part(0x1.fffffap+21f, 1, 8) == 2);
  CHECK(exact_part(0x1.fffffffffffbdp+54, 400, 8) == 2);
  CHECK(exact_part(0x1.ffffaep+25f, 400, 8) == 6);
  CHECK(exact_part(0x1.ffffep+127f, 400, 8) == 0);
  CHECK(exact_part(std::numeric_limits<float>::max(), 400, 8) == -1);  // 2^24 - 1 is not a multiple of 25
}

namespace {

// Every whole and half quarter turn k q with |k| <= 2^20 that T represents exactly: the exact
// values from k alone and no flag at all. The flags are sticky: cleared once, tested after all
// rows (any flag raised by any call fails the sweep; a second pass then names the first row).
// At the whole quarter turns with |k| <= 2^12, tan(a) == sin(a) / cos(a) bit for bit (the
// division raises FE_DIVBYZERO at the poles; tan raises nothing).
// xd (a double below 2^60 in magnitude, zero or normal) is a value of T, decided on its bits: a
// conversion to float would raise FE_INEXACT for the others, and the sweep reads the flags.
template <class T>
bool representable_in(double xd) {
  if constexpr (sizeof(T) == 8) {
    return true;
  } else {
    return (__builtin_bit_cast(std::uint64_t, xd) & ((std::uint64_t{1} << 29) - 1)) == 0;  // 52 - 23 low bits
  }
}

template <class T, class U>
void sweep_quarter_turns() {
  const exact_constants<T> k;
  const double q = static_cast<double>(U::period) / 4.0;
  long rows = 0, skipped = 0, bad = 0, quotients = 0;
  std::string first;
  const auto each = [&](const auto& f) {
    for (long n = -(1L << 20); n <= (1L << 20); ++n) {
      f(static_cast<double>(n) * q, static_cast<int>(((2 * n) % 8 + 8) % 8));
      f((static_cast<double>(n) + 0.5) * q, static_cast<int>(((2 * n + 1) % 8 + 8) % 8));
    }
  };
  std::feclearexcept(FE_ALL_EXCEPT);
  each([&](double xd, int j) {
    if (!representable_in<T>(xd)) {  // float beyond 2^24 units
      ++skipped;
      return;
    }
    const T x = static_cast<T>(xd);
    const rotkit::angle<T, U> a{opaque(x)};
    const T s = rotkit::sin(a), c = rotkit::cos(a), t = rotkit::tan(a);
    const rotkit::sincos_result<T> sc = rotkit::sincos(a);
    const row<T> w = octant_row<T>(j, std::signbit(x), k);
    const bool ok =
        same_bits(s, w.s) && same_bits(c, w.c) && same_bits(t, w.t) && same_bits(sc.sin, w.s) && same_bits(sc.cos, w.c);
    if (!ok && bad++ == 0) first = "x = " + hex(x) + ": sin " + hex(s) + " cos " + hex(c) + " tan " + hex(t);
    ++rows;
  });
  const int flags = std::fetestexcept(FE_ALL_EXCEPT);
  if (flags != 0) {  // find the first row that raised something
    each([&](double xd, int j) {
      if (!representable_in<T>(xd) || !first.empty()) return;
      const T x = static_cast<T>(xd);
      const got<T> g = call<T, U>(x);
      const row<T> w = octant_row<T>(j, std::signbit(x), k);
      if (!matches(g, w)) first = describe(x, g, w);
    });
  }
  for (long n = -(1L << 12); n <= (1L << 12); ++n) {
    const T x = static_cast<T>(static_cast<double>(n) * q);
    const rotkit::angle<T, U> a{opaque(x)};
    volatile T vs = rotkit::sin(a), vc = rotkit::cos(a);
    const T s = vs, c = vc;
    // The IEEE quotient s / c. At a pole (c = +-0, s = +-1) it is +-Inf with the sign of s times
    // the sign of c, written without the division: the sanitize preset traps float division by zero.
    const T inf = std::numeric_limits<T>::infinity();
    const T quotient = c == T(0) ? (std::signbit(s) != std::signbit(c) ? -inf : inf) : s / c;
    if (!same_bits(quotient, rotkit::tan(a)) && bad++ == 0) first = "tan != sin/cos at x = " + hex(x);
    ++quotients;
  }
  INFO("first mismatch: " << first << "; rows " << rows << ", not representable " << skipped << ", flags"
                          << flag_names(flags));
  CHECK(bad == 0);
  CHECK(flags == 0);
  CHECK(rows + skipped == 2 * ((2L << 20) + 1));
  CHECK(rows > (1L << 20));  // float keeps at least every |k| <= 2^18 in every unit
  CHECK(quotients == (2L << 12) + 1);
}

// The top of the range: the 2^13 largest values of T (and their negations), and 2^12 values on
// each side of the largest multiples with each residue. MPFR decides which are exact multiples
// of an eighth turn (then: the exact row, no flag); every other value must raise exactly
// FE_INEXACT in each function.
template <class T, class U>
void sweep_top(std::initializer_list<T> centres) {
  const exact_constants<T> k;
  std::vector<T> xs;
  T x = std::numeric_limits<T>::max();
  for (int i = 0; i < (1 << 13); ++i, x = std::nextafter(x, T(0))) {
    xs.push_back(x);
    xs.push_back(-x);
  }
  for (const T c : centres) {
    T lo = c, hi = c;
    for (int i = 0; i < (1 << 12); ++i) {
      lo = std::nextafter(lo, T(0));
      hi = std::nextafter(hi, std::numeric_limits<T>::infinity());
      xs.push_back(lo);
      xs.push_back(hi);
      xs.push_back(-hi);
    }
    xs.push_back(c);
    xs.push_back(-c);
  }
  long exact_rows = 0, bad = 0;
  std::string first;
  for (const T v : xs) {
    const got<T> g = call<T, U>(v);
    bool exact = false;
    const row<T> w = expected_periodic<T, U>(v, g, k, exact);
    const bool ok = matches(g, w) && std::isfinite(g.s) && std::isfinite(g.c) && (exact || g.s != T(0));
    if (!ok && bad++ == 0) first = describe(v, g, w);
    exact_rows += exact ? 1 : 0;
  }
  INFO("first mismatch: " << first << "; exact rows " << exact_rows << " of " << xs.size());
  CHECK(bad == 0);
  CHECK(exact_rows > 0);
}

}  // namespace

TEST_CASE("unit special values: every whole and half quarter turn up to 2^20 quarter turns",
          "[special][REQ-BAD-13][REQ-BAD-14][REQ-ACC-3]") {
  sweep_quarter_turns<double, rotkit::degree>();
  sweep_quarter_turns<float, rotkit::degree>();
  sweep_quarter_turns<double, rotkit::turn>();
  sweep_quarter_turns<float, rotkit::turn>();
  sweep_quarter_turns<double, rotkit::gradian>();
  sweep_quarter_turns<float, rotkit::gradian>();
}

TEST_CASE("unit special values: the top of the range and the largest multiples of each residue",
          "[special][REQ-BAD-13][REQ-BAD-14]") {
  sweep_top<double, rotkit::degree>({0x1.fffffffffff59p+53, 0x1.fffffffffffb3p+54, 0x1.fffffffffffb3p+53});
  sweep_top<float, rotkit::degree>({0x1.ffff4ap+24f, 0x1.fffffep+25f, 0x1.fffffep+24f});
  sweep_top<double, rotkit::turn>({0x1.ffffffffffffdp+50, 0x1.fffffffffffffp+51, 0x1.fffffffffffffp+50});
  sweep_top<float, rotkit::turn>({0x1.fffffap+21f, 0x1.fffffep+22f, 0x1.fffffep+21f});
  sweep_top<double, rotkit::gradian>({0x1.fffffffffffbdp+54, 0x1.fffffffffffefp+55, 0x1.fffffffffffefp+54});
  sweep_top<float, rotkit::gradian>({0x1.ffff4ap+25f, 0x1.ffffaep+26f, 0x1.ffffaep+25f});
}

namespace {

// Ordinary finite angles (random bit patterns and moderate magnitudes, fixed seed): no value of
// the special rows, and exactly FE_INEXACT from each function.
template <class T, class U>
void check_ordinary_flags() {
  const exact_constants<T> k;
  long bad = 0, exact_rows = 0, rows = 0;
  std::string first;
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t r = rotkit_test::mix64(0x5eed0014u + static_cast<std::uint64_t>(i));
    T x = (i % 2 == 0) ? from_bits<T>(sizeof(T) == 4 ? (r >> 32) : r)
                       : static_cast<T>((static_cast<double>(r >> 11) * 0x1p-53 - 0.5) * 2e5);
    if (!std::isfinite(x)) continue;
    const got<T> g = call<T, U>(x);
    bool exact = false;
    const row<T> w = expected_periodic<T, U>(x, g, k, exact);
    if (!matches(g, w) && bad++ == 0) first = describe(x, g, w);
    exact_rows += exact ? 1 : 0;
    ++rows;
  }
  INFO("first mismatch: " << first << "; exact or tiny rows " << exact_rows << " of " << rows);
  CHECK(bad == 0);
  CHECK(rows > 19000);
}

// Radians: the rows of C Annex F and what the kernels do (not a unit function; results are the
// same bits as main's, docs/accuracy.md). tiny: below it sin x and tan x return x itself (double
// 2^-27: no arithmetic, no flag; float tan 2^-13, float sin/cos compute).
template <class T>
void check_radian_rows() {
  using L = std::numeric_limits<T>;
  const bool dbl = sizeof(T) == 8;
  const int cos_zero = dbl ? 0 : X;  // float cos(+-0) = 1 raises FE_INEXACT (detail/sinf_cr.hpp)
  const T tiny = dbl ? T(0x1p-28) : T(0x1p-14);
  const struct {
    T x;
    row<T> w;
  } rows[] = {
      {T(0), {T(0), T(1), T(0), 0, cos_zero, 0}},
      {-T(0), {-T(0), T(1), -T(0), 0, cos_zero, 0}},
      {L::denorm_min(), {L::denorm_min(), T(1), L::denorm_min(), dbl ? 0 : X | UF, dbl ? 0 : X, 0}},
      {-L::min(), {-L::min(), T(1), -L::min(), dbl ? 0 : X, dbl ? 0 : X, 0}},
      {tiny, {tiny, T(1), tiny, dbl ? 0 : X, dbl ? 0 : X, 0}},
  };
  for (const auto& r : rows) {
    const got<T> g = call<T, rotkit::radian>(r.x);
    INFO(describe(r.x, g, r.w));
    CHECK(matches(g, r.w));
  }
  // RN(pi), RN(pi/2): ordinary rows (RN(pi) is not pi): nonzero, finite, exactly FE_INEXACT
  for (const T x : {static_cast<T>(3.141592653589793), static_cast<T>(1.5707963267948966), T(0.5), T(-1e5)}) {
    const got<T> g = call<T, rotkit::radian>(x);
    INFO("x = " << hex(x) << " sin " << hex(g.s) << " cos " << hex(g.c) << " tan " << hex(g.t));
    CHECK((g.s != T(0) && g.c != T(0) && std::isfinite(g.t)));
    CHECK((g.fs == X && g.fc == X && g.ft == X && g.fsc == X));
  }
  // Non-finite: +-Inf the default quiet NaN; a quiet NaN itself; a signalling NaN: double
  // sin/cos/sincos/tan and float tan return it as it is, float sin/cos/sincos set its quiet bit.
  const std::uint64_t qnan = dbl ? 0x7ff8000000000000u : 0x7fc00000u, quiet = dbl ? 0x0008000000000000u : 0x00400000u;
  for (const std::uint64_t b : {dbl ? 0x7ff0000000000000u : 0x7f800000u, dbl ? 0xfff0000000000000u : 0xff800000u, qnan,
                                dbl ? 0xfff8000000000123u : 0xffc00123u, dbl ? 0x7ff0000000000012u : 0x7f800012u}) {
    const T x = from_bits<T>(b);
    const T sc = std::isinf(x) ? from_bits<T>(qnan) : dbl ? x : from_bits<T>(b | quiet);
    const T t = std::isinf(x) ? from_bits<T>(qnan) : x;
    const got<T> g = call<T, rotkit::radian>(x);
    const row<T> w{sc, sc, t, 0, 0, 0};
    INFO(describe(x, g, w));
    CHECK(matches(g, w));
    // math:: is the same call
    CHECK(same_bits(rotkit::math::sin(opaque(x)), sc));
    CHECK(same_bits(rotkit::math::tan(opaque(x)), t));
  }
}

}  // namespace

TEST_CASE("unit special values: ordinary angles raise exactly inexact", "[special][REQ-BAD-14]") {
  check_ordinary_flags<double, rotkit::degree>();
  check_ordinary_flags<float, rotkit::degree>();
  check_ordinary_flags<double, rotkit::turn>();
  check_ordinary_flags<float, rotkit::turn>();
  check_ordinary_flags<double, rotkit::gradian>();
  check_ordinary_flags<float, rotkit::gradian>();
}

TEST_CASE("unit special values: radians, the rows of the table", "[special][REQ-BAD-13][REQ-BAD-14]") {
  check_radian_rows<double>();
  check_radian_rows<float>();
}
