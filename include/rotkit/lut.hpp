// rotkit/lut.hpp — compile-time sin / cos / sincos and rotation look-up tables, every entry
// correctly rounded to its type (float, double, q15, q31), and interpolated look-up.
//
//   #include <rotkit/lut.hpp>
//   // in flash (.rodata): computed by the compiler, no run-time initialisation
//   inline constexpr auto sin_q15 = rotkit::lut::sin_table<rotkit::q15, 1024>();      // full turn
//   inline constexpr auto quarter = rotkit::lut::sin_table<float, 256>(rotkit::lut::quarter_wave);
//   inline constexpr auto rots = rotkit::lut::rotation_table<rotkit::rotation2<float>, 64>();
//   static_assert(sin_q15[256] == rotkit::q15::max());   // sin(1/4 turn) = +1 saturates to 32767
//   static_assert(sin_q15[768].raw() == -32768);         // sin(3/4 turn) = -1 is exact
//   float y = rotkit::lut::lookup_linear(table_f, rotkit::turns<float>{0.3f});
//
// Entries. A table of N entries over the range [a, b) turns (a = first/den, b = last/den, exact
// rationals) holds f(a + k (b - a) / N), k = 0 .. N-1: full_turn = [0, 1), quarter_wave = [0, 1/4).
// The angle of every entry is the exact rational (first N + k (last - first)) / (den N) turns;
// nothing is accumulated, nothing is rounded before the function is evaluated.
//
// Correct rounding (each entry is RN of the exact value in its type; q formats: RN to the
// 2^-F grid, ties to even, then saturated at the top, so +1 becomes max()):
//   1. the rational angle is reduced exactly (integers) to a quadrant and a remainder
//      r = n / (4 D) turns, |r| <= 1/8 turn; r in radians is formed as a double-word,
//      n * (pi/2) / D, with a relative error below 2^-100;
//   2. fast path (float, q15, q31): rotkit's double kernel sin_kernel/cos_kernel on that
//      double-word (measured below 0.75 ULP of double, documented below 1 ULP); the entry is
//      accepted only if the whole interval result +- 4 ULP of double (|v| 2^-50) rounds to the same
//      value of the target type, i.e. no rounding boundary of the target lies within 4 ULP;
//   3. otherwise, and always for double: a double-word Taylor evaluation (terms to r^29, the
//      first eight in double-word arithmetic; error below 2^-97 relative, the test below uses a
//      32-fold margin, 2^-92) decides the rounding the same way;
//   4. if even that cannot decide (no case is known: it needs the exact value within 2^-92 of a
//      rounding boundary), constant evaluation stops with the error
//      lut_error_rounding_undecided, never a silently wrong entry. Exact values (0, +-1/2, +-1:
//      multiples of 1/4 and 1/12 turn) are produced exactly.
// tests/lut_test.cpp checks every entry against MPFR (mpfr_sinu, 200 bits, one rounding) for
// many N, four types and three ranges.
//
// Run-time N: try_sin_entry / try_cos_entry give entry k of an n-entry table for n known only at run time
// (tools/rotkit-gen), computed by the same code as the templates, so bit for bit the same values.
//
// Cost in constant evaluation: a full-turn table with N divisible by 4 evaluates only the
// N/4 + 1 sines of a quarter wave and fills the rest by exact symmetry (negation is exact and
// commutes with round-to-nearest-even; saturation is applied last). A 4096-entry q15 sincos
// table compiles within both compilers' default limits (docs/embedded.md has the figures).
//
// Interpolation (float and double full-turn tables, phase in turns<T>, any finite value):
// lookup_nearest, lookup_linear, lookup_cubic (4-point Lagrange). Error bounds are in
// docs/embedded.md and are measured by tests/lut_test.cpp.
#ifndef ROTKIT_LUT_HPP
#define ROTKIT_LUT_HPP

#include "config.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "axis_rotation.hpp"
#include "detail/constants.hpp"
#include "detail/double_word.hpp"
#include "detail/float_bits.hpp"
#include "detail/reduce.hpp"
#include "fixed.hpp"
#include "math/sincos.hpp"
#include "rotation2.hpp"

namespace rotkit {
namespace lut {

/// The range [first/den, last/den) turns of a table. Preconditions (checked in constant
/// evaluation: error lut_error_invalid_range; at run time: is_valid_range): den > 0,
/// first < last, |first|, |last| < 2^20 den, den * N < 2^48, |first| N, |last| N < 2^60 (so
/// that every intermediate of the exact angle arithmetic fits int64, and the denominators of the
/// entry angles, den N for the sine and 4 den N for the cosine, are below 2^50 and therefore
/// exact in double, which the reduction to radians needs: it converts them to double; 2^53 would
/// be the limit, 2^48 leaves a margin of 8). tests/lut_test.cpp checks den N = 2^48 - 2 and
/// 2^48 - 1 against MPFR, and that 2^48 is refused.
struct turn_range {
  std::int64_t first;
  std::int64_t last;
  std::int64_t den;
};
/// [0, 1) turn: N entries sin(k / N turns).
inline constexpr turn_range full_turn{0, 1, 1};
/// [0, 1/4) turn: N entries sin(k / (4 N) turns).
inline constexpr turn_range quarter_wave{0, 1, 4};

}  // namespace lut

namespace detail {

// Reaching one of these in a constant expression is the compile error; their names are the message.
inline void lut_error_invalid_range() noexcept {}
inline void lut_error_rounding_undecided() noexcept {}

// ---- double-word helpers ----
constexpr dword<double> dw_add(dword<double> a, dword<double> b) noexcept {
  dword<double> s = two_sum(a.hi, b.hi);
  s.lo += a.lo + b.lo;
  return fast_two_sum(s.hi, s.lo);
}
constexpr dword<double> dw_div(dword<double> a, double d) noexcept {
  const double q = a.hi / d;
  const dword<double> p = two_prod(q, d);
  const double r = (((a.hi - p.hi) - p.lo) + a.lo) / d;
  return fast_two_sum(q, r);
}
constexpr dword<double> dw_neg(dword<double> a) noexcept { return {-a.hi, -a.lo}; }

// (-1)^n / (2n+1)! and (-1)^n / (2n)!, n = 0 .. 14, as double-words (relative error < 2^-99).
struct taylor_coefficients {
  dword<double> sin[15];
  dword<double> cos[15];
};
constexpr taylor_coefficients make_taylor_coefficients() noexcept {
  taylor_coefficients t{};
  dword<double> f{1.0, 0.0};  // 1/k!
  for (int k = 0; k <= 29; ++k) {
    if (k > 0) f = dw_div(f, static_cast<double>(k));
    const dword<double> sf = ((k / 2) % 2 == 0) ? f : dw_neg(f);
    if (k % 2 == 0) t.cos[k / 2] = sf;
    else t.sin[k / 2] = sf;
  }
  return t;
}
inline constexpr taylor_coefficients taylor = make_taylor_coefficients();

// P(z) = sum c[n] z^n: the tail n >= 8 (terms below 2^-47 relative) in double, the rest in
// double-word.
constexpr dword<double> dw_series(const dword<double> (&c)[15], dword<double> z) noexcept {
  double p = c[14].hi;
  for (int n = 13; n >= 8; --n) p = c[n].hi + ROTKIT_MUL(z.hi, p);
  dword<double> P{p, 0.0};
  for (int n = 7; n >= 0; --n) P = dw_add(c[n], mul(z, P));
  return P;
}
constexpr dword<double> dw_sin(dword<double> r) noexcept { return mul(r, dw_series(taylor.sin, mul(r, r))); }
constexpr dword<double> dw_cos(dword<double> r) noexcept { return dw_series(taylor.cos, mul(r, r)); }

// The angle m / D turns, reduced exactly: m/D = k/4 + n/(4D) (mod 1), |n| <= D/2.
struct turn_reduced {
  unsigned quadrant;
  std::int64_t n;
  std::int64_t d;
};
constexpr turn_reduced reduce_turns(std::int64_t m, std::int64_t d) noexcept {
  std::int64_t m0 = m % d;
  if (m0 < 0) m0 += d;
  const std::int64_t k = (8 * m0 + d) / (2 * d);  // nearest quarter, 0 .. 4
  return {static_cast<unsigned>(k & 3), 4 * m0 - k * d, d};
}
// n/(4D) turns in radians, n (pi/2) / D, as a double-word.
constexpr dword<double> reduced_radians(const turn_reduced& t) noexcept {
  return dw_div(mul(static_cast<double>(t.n), constants<double>::pi_2), static_cast<double>(t.d));
}

// sin of m/D turns with an error bound: |exact - (v.hi + v.lo)| <= err.
struct bounded {
  dword<double> v;
  double err;
};
constexpr bounded sin_turns(std::int64_t m, std::int64_t d, bool precise) noexcept {
  const turn_reduced t = reduce_turns(m, d);
  const bool odd = (t.quadrant & 1u) != 0;  // cos of the remainder
  const bool negate = (t.quadrant & 2u) != 0;
  dword<double> v{0.0, 0.0};
  double err = 0.0;
  if (t.n == 0) {
    v.hi = odd ? 1.0 : 0.0;
  } else if (!odd && 3 * t.n == t.d) {
    v.hi = 0.5;
  } else if (!odd && 3 * t.n == -t.d) {
    v.hi = -0.5;
  } else {
    const dword<double> r = reduced_radians(t);
    if (precise) {
      v = odd ? dw_cos(r) : dw_sin(r);
      err = ROTKIT_MUL(abs(v.hi), 0x1p-92);
    } else {
      v.hi = odd ? cos_kernel(r) : sin_kernel(r);
      err = ROTKIT_MUL(abs(v.hi), 0x1p-50);
    }
  }
  if (negate) v = dw_neg(v);
  v.hi += 0.0;  // -0 -> +0: every exact zero entry is +0
  return {v, err};
}

// ---- the target grids: the value before saturation ("rep") and its neighbours ----
template <class V>
struct grid;

template <class T>
struct float_grid {
  using rep = T;
  static constexpr rep round(double v) noexcept { return static_cast<T>(v); }
  static constexpr double value(rep r) noexcept { return static_cast<double>(r); }
  static constexpr rep next_up(rep r) noexcept {
    if (exactly_equal(r, T(0))) return from_bits<T>(1);
    return sign_bit(r) ? from_bits<T>(to_bits(r) - 1) : from_bits<T>(to_bits(r) + 1);
  }
  static constexpr rep next_down(rep r) noexcept { return -next_up(-r); }
  static constexpr rep negate(rep r) noexcept { return -r; }
  static constexpr T finish(rep r) noexcept { return r; }
};
template <>
struct grid<float> : float_grid<float> {};
template <>
struct grid<double> : float_grid<double> {};

template <class I, int F>
struct grid<fixed<I, F>> {
  using rep = std::int64_t;  // the raw value rounded to nearest-even, not yet saturated
  static constexpr rep round(double v) noexcept { return round_saturate(scale2(v, F), -(rep{1} << 40), rep{1} << 40); }
  static constexpr double value(rep r) noexcept { return scale2(static_cast<double>(r), -F); }
  static constexpr rep next_up(rep r) noexcept { return r + 1; }
  static constexpr rep next_down(rep r) noexcept { return r - 1; }
  static constexpr rep negate(rep r) noexcept { return -r; }
  static constexpr fixed<I, F> finish(rep r) noexcept { return fixed<I, F>::saturate_raw(r); }
};

// RN of the exact value known to lie in [v - err, v + err] on V's grid; false if a rounding
// boundary lies inside that interval.
template <class V>
constexpr bool decide(const bounded& b, typename grid<V>::rep& out) noexcept {
  using G = grid<V>;
  if (exactly_equal(b.err, 0.0)) {  // an exact value (0, +-1/2, +-1): on every grid
    out = G::round(b.v.hi);
    return true;
  }
  const auto c = G::round(b.v.hi);
  const double cv = G::value(c);
  const double d = (b.v.hi - cv) + b.v.lo;  // hi - cv is exact
  const double e = b.err + ROTKIT_MUL(abs(d), 0x1p-52);
  const double up = ROTKIT_MUL(G::value(G::next_up(c)) - cv, 0.5);
  const double dn = ROTKIT_MUL(cv - G::value(G::next_down(c)), 0.5);
  if (d + e < up && d - e > -dn) {
    out = c;
  } else if (d - e > up) {
    out = G::next_up(c);
  } else if (d + e < -dn) {
    out = G::next_down(c);
  } else {
    return false;
  }
  return true;
}

// RN(sin(m / D turns)) on V's grid, before saturation; false if not even the precise path can
// decide the rounding (no case known).
template <class V>
constexpr bool try_rounded_sin(std::int64_t m, std::int64_t d, typename grid<V>::rep& out) noexcept {
  if constexpr (!std::is_same_v<V, double>) {
    if (decide<V>(sin_turns(m, d, false), out)) return true;
  }
  return decide<V>(sin_turns(m, d, true), out);
}

// The preconditions of turn_range, evaluated without overflow for any input (run-time callers
// pass unchecked user input): every product below is bounded before it is formed.
constexpr bool valid_range(lut::turn_range rg, std::size_t n) noexcept {
  constexpr std::int64_t lim = std::int64_t{1} << 48;
  if (n == 0 || rg.den <= 0 || rg.first >= rg.last || rg.den >= lim) return false;
  // den n < 2^48  <=>  den n <= 2^48 - 1  <=>  n <= floor((2^48 - 1) / den). (n >= floor(2^48 / den)
  // rejected den n = 2^48 - 2 for den = 2^47 - 1, n = 2.) In 64 bits: a 32-bit size_t (Cortex-M)
  // would truncate the quotient (up to 2^48 - 1).
  if (static_cast<std::uint64_t>(n) > static_cast<std::uint64_t>((lim - 1) / rg.den)) return false;
  constexpr std::int64_t int64_min = -0x7fffffffffffffff - 1;
  if (rg.first == int64_min) return false;  // |first| below; last > first, so last > int64_min
  const std::int64_t a = rg.first < 0 ? -rg.first : rg.first;
  const std::int64_t b = rg.last < 0 ? -rg.last : rg.last;
  const std::int64_t mx = a > b ? a : b;
  if (mx / rg.den >= (std::int64_t{1} << 20)) return false;            // |x| < 2^20 den <=> floor(|x| / den) < 2^20
  return mx < (std::int64_t{1} << 60) / static_cast<std::int64_t>(n);  // |x| n < 2^60
}

// The exact angle of entry k of an n-entry table over rg, m / d turns (for the cosine, the
// sine's angle plus a quarter turn: cos x = sin(x + 1/4)). With valid_range(rg, n) and k < n:
// |m| <= max(|first|, |last|) n < 2^60 and d < 2^50, so 4 m + d and 8 (m mod d) fit int64.
struct entry_angle {
  std::int64_t m;
  std::int64_t d;
};
constexpr entry_angle table_angle(lut::turn_range rg, std::int64_t n, std::int64_t k, bool cosine) noexcept {
  const std::int64_t m = rg.first * n + k * (rg.last - rg.first);
  const std::int64_t d = rg.den * n;
  if (cosine) return {4 * m + d, 4 * d};
  return {m, d};
}

// The one definition of an entry, before saturation: RN of sin (or cos) of entry k. The
// templates' general path and try_sin_entry/try_cos_entry call it; the full-turn path evaluates the same
// try_rounded_sin at the quarter-wave angles j / N (full_turn_sin) and obtains the others by
// exact symmetry, which gives the same values (sin is odd and 1/2-periodic up to sign, and
// negation commutes with round-to-nearest-even).
template <class V>
constexpr bool try_entry(lut::turn_range rg, std::int64_t n, std::int64_t k, bool cosine,
                         typename grid<V>::rep& out) noexcept {
  const entry_angle a = table_angle(rg, n, k, cosine);
  return try_rounded_sin<V>(a.m, a.d, out);
}
template <class V>
constexpr typename grid<V>::rep entry(lut::turn_range rg, std::int64_t n, std::int64_t k, bool cosine) noexcept {
  typename grid<V>::rep out{};
  if (!try_entry<V>(rg, n, k, cosine, out)) lut_error_rounding_undecided();
  return out;
}
// Entry j of a full-turn sin table: table_angle(full_turn, n, j, false) is j / n, passed directly
// (the full-turn path runs N/4 + 1 of these; the saved steps keep it inside Clang's default
// -fconstexpr-steps for 8192-entry q15 tables).
template <class V>
constexpr typename grid<V>::rep full_turn_sin(std::int64_t n, std::int64_t j) noexcept {
  typename grid<V>::rep out{};
  if (!try_rounded_sin<V>(j, n, out)) lut_error_rounding_undecided();
  return out;
}

enum class which { sin, cos, both };

template <class V, std::size_t N>
struct raw_tables {
  std::array<typename grid<V>::rep, N> s{};
  std::array<typename grid<V>::rep, N> c{};
};

// The unsaturated sin and/or cos of every entry.
template <class V, std::size_t N>
constexpr raw_tables<V, N> make_raw(lut::turn_range rg, which w) noexcept {
  using G = grid<V>;
  raw_tables<V, N> t{};
  if (!valid_range(rg, N)) {
    lut_error_invalid_range();
    return t;
  }
  const bool want_s = w != which::cos;
  const bool want_c = w != which::sin;
  if (rg.first == 0 && rg.last == rg.den && N % 4 == 0) {
    // full turn: a quarter wave q[j] = sin(j / N), j = 0 .. N/4, and exact symmetry
    constexpr std::size_t Q = N / 4;
    std::array<typename G::rep, N / 4 + 1> q{};
    for (std::size_t j = 0; j <= Q; ++j)
      q[j] = full_turn_sin<V>(static_cast<std::int64_t>(N), static_cast<std::int64_t>(j));
    const auto sin_at = [&q](std::size_t k) {
      k %= N;
      if (k <= Q) return q[k];
      if (k <= 2 * Q) return q[2 * Q - k];
      if (k <= 3 * Q) return G::negate(q[k - 2 * Q]);
      return G::negate(q[N - k]);
    };
    for (std::size_t k = 0; k < N; ++k) {
      if (want_s) t.s[k] = sin_at(k);
      if (want_c) t.c[k] = sin_at(k + Q);
    }
    return t;
  }
  const std::int64_t n = static_cast<std::int64_t>(N);
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t i = static_cast<std::int64_t>(k);
    if (want_s) t.s[k] = entry<V>(rg, n, i, false);
    if (want_c) t.c[k] = entry<V>(rg, n, i, true);
  }
  return t;
}

template <class V>
inline constexpr bool is_table_value_v = std::is_same_v<V, float> || std::is_same_v<V, double> || is_fixed_v<V>;

// Build rotation2<T> / axis_rotation<A, T> from the stored (cos, sin) pair.
template <class Rot, class T>
constexpr Rot rotation_from(T c, T s) noexcept {
  return rotkit::detail::access::template from_cos_sin<Rot>(c, s);
}

template <class Rot>
struct lut_rotation_traits {
  static constexpr bool known = false;
};
template <class T>
struct lut_rotation_traits<rotation2<T>> {
  static constexpr bool known = true;
  using value = T;
  static constexpr rotation2<T> make(T c, T s) noexcept { return rotation_from<rotation2<T>>(c, s); }
};
template <class A, class T>
struct lut_rotation_traits<axis_rotation<A, T>> {
  static constexpr bool known = true;
  using value = T;
  static constexpr axis_rotation<A, T> make(T c, T s) noexcept { return rotation_from<axis_rotation<A, T>>(c, s); }
};
template <class Q>
struct lut_rotation_traits<fixed_rotation2<Q>> {
  static constexpr bool known = true;
  using value = Q;
  static constexpr fixed_rotation2<Q> make(Q c, Q s) noexcept { return fixed_rotation2<Q>::from_cos_sin(c, s); }
};

// phase in turns -> (index in [0, N), fraction in [0, 1)); exact reduction of the phase.
template <class T>
struct table_position {
  std::size_t i;
  T f;
};
template <class T>
constexpr table_position<T> position(T t, std::size_t n) noexcept {
  T u = wrap_period(t, 1u);                      // [-1/2, 1/2), exact
  if (u < T(0)) u += T(1);                       // [0, 1]: rounded at most once (1 - tiny may give 1)
  const T p = ROTKIT_MUL(u, static_cast<T>(n));  // exact for power-of-two n
  auto i = static_cast<std::size_t>(p);
  const T f = p - static_cast<T>(i);  // exact
  return {i % n, f};
}

// The sin (w = which::sin) or the cos (which::cos) table of sin_table / cos_table.
template <class V, std::size_t N>
constexpr std::array<V, N> one_table(lut::turn_range rg, which w) noexcept {
  const auto raw = make_raw<V, N>(rg, w);
  std::array<V, N> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = grid<V>::finish(w == which::sin ? raw.s[k] : raw.c[k]);
  return out;
}

}  // namespace detail

namespace lut {

/// N entries sin(a + k (b - a) / N) of the range (default: a full turn), each correctly rounded to
/// V (float, double, q15, q31; q formats saturate +1 to max()). An `inline constexpr` /
/// `static constexpr` table at namespace scope lands in .rodata.
/// Example: `inline constexpr auto s = rotkit::lut::sin_table<rotkit::q15, 512>();`
template <class V, std::size_t N>
[[nodiscard]] constexpr std::array<V, N> sin_table(turn_range rg = full_turn) noexcept {
  static_assert(N > 0, "rotkit: a look-up table needs at least one entry (N > 0)");
  static_assert(detail::is_table_value_v<V>, "rotkit: table entries are float, double, q15 or q31");
  return detail::one_table<V, N>(rg, detail::which::sin);
}

/// N entries cos(a + k (b - a) / N), correctly rounded (see sin_table).
template <class V, std::size_t N>
[[nodiscard]] constexpr std::array<V, N> cos_table(turn_range rg = full_turn) noexcept {
  static_assert(N > 0, "rotkit: a look-up table needs at least one entry (N > 0)");
  static_assert(detail::is_table_value_v<V>, "rotkit: table entries are float, double, q15 or q31");
  return detail::one_table<V, N>(rg, detail::which::cos);
}

/// N pairs {sin, cos}, each member correctly rounded (see sin_table).
template <class V, std::size_t N>
[[nodiscard]] constexpr std::array<sincos_result<V>, N> sincos_table(turn_range rg = full_turn) noexcept {
  static_assert(N > 0, "rotkit: a look-up table needs at least one entry (N > 0)");
  static_assert(detail::is_table_value_v<V>, "rotkit: table entries are float, double, q15 or q31");
  const auto raw = detail::make_raw<V, N>(rg, detail::which::both);
  std::array<sincos_result<V>, N> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = {detail::grid<V>::finish(raw.s[k]), detail::grid<V>::finish(raw.c[k])};
  return out;
}

/// N rotations by the angles of the range: Rot is rotation2<T>, axis_rotation<Axis, T> (T float
/// or double) or fixed_rotation2<q15 / q31>; cos and sin correctly rounded as in sin_table.
/// Example: `static_assert(rotkit::is_rotation(rotation_table<rotation2<double>, 16>()[3].matrix()));`
template <class Rot, std::size_t N>
[[nodiscard]] constexpr std::array<Rot, N> rotation_table(turn_range rg = full_turn) noexcept {
  static_assert(N > 0, "rotkit: a look-up table needs at least one entry (N > 0)");
  using traits = detail::lut_rotation_traits<Rot>;
  static_assert(traits::known,
                "rotkit: rotation_table makes rotation2<T>, axis_rotation<Axis, T> or fixed_rotation2<Q>");
  using V = typename traits::value;
  const auto raw = detail::make_raw<V, N>(rg, detail::which::both);
  std::array<Rot, N> out{};
  for (std::size_t k = 0; k < N; ++k)
    out[k] = traits::make(detail::grid<V>::finish(raw.c[k]), detail::grid<V>::finish(raw.s[k]));
  return out;
}

/// True if an n-entry table over rg meets turn_range's preconditions: what sin_table<V, n>(rg)
/// checks at compile time, for callers that know n only at run time (e.g. tools/rotkit-gen).
/// Never overflows, for any arguments.
/// Example: `static_assert(is_valid_range(quarter_wave, 256) && !is_valid_range({1, 1, 4}, 8));`
[[nodiscard]] constexpr bool is_valid_range(turn_range rg, std::size_t n) noexcept {
  return detail::valid_range(rg, n);
}

/// Entry k of the n-entry sin table over rg, for n known only at run time: bit for bit the value
/// sin_table<V, n>(rg)[k] (the same code computes both). Empty if !is_valid_range(rg, n), if
/// k >= n, or if the rounding could not be decided (no case is known; the table templates stop
/// with lut_error_rounding_undecided there).
/// Example: `static_assert(try_sin_entry<q15>(full_turn, 1024, 256)->raw() == 32767);`
template <class V>
[[nodiscard]] constexpr std::optional<V> try_sin_entry(turn_range rg, std::size_t n, std::size_t k) noexcept {
  static_assert(detail::is_table_value_v<V>, "rotkit: table entries are float, double, q15 or q31");
  typename detail::grid<V>::rep out{};
  if (!detail::valid_range(rg, n) || k >= n ||
      !detail::try_entry<V>(rg, static_cast<std::int64_t>(n), static_cast<std::int64_t>(k), false, out))
    return std::nullopt;
  return detail::grid<V>::finish(out);
}

/// Entry k of the n-entry cos table over rg (see try_sin_entry): cos_table<V, n>(rg)[k].
template <class V>
[[nodiscard]] constexpr std::optional<V> try_cos_entry(turn_range rg, std::size_t n, std::size_t k) noexcept {
  static_assert(detail::is_table_value_v<V>, "rotkit: table entries are float, double, q15 or q31");
  typename detail::grid<V>::rep out{};
  if (!detail::valid_range(rg, n) || k >= n ||
      !detail::try_entry<V>(rg, static_cast<std::int64_t>(n), static_cast<std::int64_t>(k), true, out))
    return std::nullopt;
  return detail::grid<V>::finish(out);
}

/// Deprecated spelling of try_sin_entry (it returns an optional).
template <class V>
[[deprecated("use try_sin_entry")]] [[nodiscard]] constexpr std::optional<V> sin_entry(turn_range rg, std::size_t n,
                                                                                       std::size_t k) noexcept {
  return try_sin_entry<V>(rg, n, k);
}
/// Deprecated spelling of try_cos_entry (it returns an optional).
template <class V>
[[deprecated("use try_cos_entry")]] [[nodiscard]] constexpr std::optional<V> cos_entry(turn_range rg, std::size_t n,
                                                                                       std::size_t k) noexcept {
  return try_cos_entry<V>(rg, n, k);
}

/// The entry nearest to the phase (a full-turn table of N entries; ties to the next entry).
/// Precondition: `table` covers a full turn. Non-finite phase: NaN.
template <class T, std::size_t N>
[[nodiscard]] constexpr T lookup_nearest(const std::array<T, N>& table, turns<T> phase) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: interpolated look-up is for float and double tables");
  if (!detail::is_finite(phase.value())) return detail::quiet_nan<T>();
  const auto p = detail::position(phase.value(), N);
  return p.f < T(0.5) ? table[p.i] : table[(p.i + 1) % N];
}

/// Linear interpolation between the two neighbouring entries: y0 + f (y1 - y0).
template <class T, std::size_t N>
[[nodiscard]] constexpr T lookup_linear(const std::array<T, N>& table, turns<T> phase) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: interpolated look-up is for float and double tables");
  if (!detail::is_finite(phase.value())) return detail::quiet_nan<T>();
  const auto p = detail::position(phase.value(), N);
  const T y0 = table[p.i];
  const T y1 = table[(p.i + 1) % N];
  return y0 + ROTKIT_MUL(p.f, y1 - y0);
}

/// Cubic (4-point Lagrange) interpolation through entries i-1, i, i+1, i+2.
template <class T, std::size_t N>
[[nodiscard]] constexpr T lookup_cubic(const std::array<T, N>& table, turns<T> phase) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: interpolated look-up is for float and double tables");
  if (!detail::is_finite(phase.value())) return detail::quiet_nan<T>();
  const auto p = detail::position(phase.value(), N);
  const T ym = table[(p.i + N - 1) % N];
  const T y0 = table[p.i];
  const T y1 = table[(p.i + 1) % N];
  const T y2 = table[(p.i + 2) % N];
  const T f = p.f;
  const T fm1 = f - T(1);
  const T fm2 = f - T(2);
  const T fp1 = f + T(1);
  const T wm = -f * fm1 * fm2 / T(6);
  const T w0 = fp1 * fm1 * fm2 / T(2);
  const T w1 = -fp1 * f * fm2 / T(2);
  const T w2 = fp1 * f * fm1 / T(6);
  return (ROTKIT_MUL(wm, ym) + ROTKIT_MUL(w0, y0)) + (ROTKIT_MUL(w1, y1) + ROTKIT_MUL(w2, y2));
}

}  // namespace lut
}  // namespace rotkit

#endif  // ROTKIT_LUT_HPP
