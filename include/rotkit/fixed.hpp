// rotkit/fixed.hpp — Q15 and Q31 fixed-point numbers and a fixed-point plane rotation. The
// motor-control transforms built on them (Clarke, Park, inverse Park) are in rotkit/clarke_park.hpp.
//
//   constexpr rotkit::q15 a = rotkit::q15::from_double(0.5);       // raw 16384
//   static_assert(a.raw() == 16384);
//   static_assert(rotkit::q15::from_double(1.0).raw() == 32767);    // +1 saturates
//   static_assert((rotkit::q15::min() * rotkit::q15::min()).raw() == 32767);  // -1 * -1 saturates
//   constexpr auto r = rotkit::fixed_rotation2<rotkit::q15>::from_cos_sin(rotkit::q15::from_raw(0),
//                                                                        rotkit::q15::max());
//   // r * (x, y) turns a quarter turn counter-clockwise (to within the saturated 32767 of +1)
//
// Formats. fixed<Int, FracBits> holds one raw integer v and means v * 2^-FracBits. Only the pure
// fractional formats are provided: q15 = fixed<int16_t, 15> (range [-1, 1 - 2^-15]) and
// q31 = fixed<int32_t, 31> (range [-1, 1 - 2^-31]). One LSB is 2^-15 resp. 2^-31.
//
// Rounding and saturation rules (every operation, at compile time and at run time alike):
//   * every result is the exact result rounded once to the nearest representable value, ties to
//     even (the IEEE-754 default; symmetric: round(-x) = -round(x)), then saturated to
//     [min, max]. +1.0 therefore becomes max() (32767 for Q15), -1.0 is exact (min()).
//   * from_double/from_float: as above; NaN gives 0 (documented choice, never UB).
//   * +, -, unary -: exact in a wider integer, then saturated (-min() = max()).
//   * *: the exact product a*b*2^-2F rounded to nearest-even, then saturated; only
//     (-1) * (-1) saturates (to max()).
//   * no operation relies on >> of a negative number or on signed overflow: the arithmetic is
//     done in int64 with division-based rounding (defined in C++17), narrowed after saturation.
// Mixing q15 and q31 in one expression does not compile (a static_assert says to use
// fixed_cast); there is no conversion to or from plain numbers other than the named functions.
#ifndef ROTKIT_FIXED_HPP
#define ROTKIT_FIXED_HPP

#include "config.hpp"

#include <cstdint>
#include <limits>
#include <type_traits>

#include "angle.hpp"
#include "detail/float_bits.hpp"
#include "trig.hpp"
#include "vec.hpp"

namespace rotkit {

template <class Int, int FracBits>
class fixed;

/// Is Q a fixed-point type (q15, q31)?
template <class Q>
struct is_fixed : std::false_type {};
template <class Int, int F>
struct is_fixed<fixed<Int, F>> : std::true_type {};
template <class Q>
inline constexpr bool is_fixed_v = is_fixed<Q>::value;

namespace detail {

// floor(x / 2^s) and x - 2^s * floor(x / 2^s) for 0 <= s <= 62, without shifting a negative.
struct floor_divmod {
  std::int64_t quot;
  std::int64_t rem;  // in [0, 2^s)
};
constexpr floor_divmod floor_div_pow2(std::int64_t x, int s) noexcept {
  const std::int64_t d = std::int64_t{1} << s;
  std::int64_t q = x / d;  // truncates toward zero: defined for negatives
  std::int64_t r = x % d;
  if (r < 0) {
    q -= 1;
    r += d;
  }
  return {q, r};
}

// round(x / 2^s), ties to even, 1 <= s <= 62.
constexpr std::int64_t round_shift(std::int64_t x, int s) noexcept {
  const floor_divmod qr = floor_div_pow2(x, s);
  const std::int64_t half = std::int64_t{1} << (s - 1);
  std::int64_t q = qr.quot;
  if (qr.rem > half || (qr.rem == half && (q % 2) != 0)) q += 1;
  return q;
}

// round((p1 + p2) / 2^s), ties to even, for |p1|, |p2| <= 2^62 (their sum may not fit in int64):
// each product is split into floor(p / 2^s) and a remainder in [0, 2^s) first.
constexpr std::int64_t round_shift_sum(std::int64_t p1, std::int64_t p2, int s) noexcept {
  const floor_divmod a = floor_div_pow2(p1, s);
  const floor_divmod b = floor_div_pow2(p2, s);
  const floor_divmod c = floor_div_pow2(a.rem + b.rem, s);  // a.rem + b.rem < 2^(s+1)
  std::int64_t q = a.quot + b.quot + c.quot;
  const std::int64_t half = std::int64_t{1} << (s - 1);
  if (c.rem > half || (c.rem == half && (q % 2) != 0)) q += 1;
  return q;
}

// round(x * k / 2^s), ties to even, for |x| < 2^40, 0 <= k < 2^63, 1 <= s <= 126: the product is
// formed exactly in 128 bits (four 32-bit limbs) and rounded on its magnitude (symmetric).
constexpr std::int64_t mul_round_shift(std::int64_t x, std::uint64_t k, int s) noexcept {
  const bool neg = x < 0;
  const std::uint64_t u = neg ? std::uint64_t(0) - static_cast<std::uint64_t>(x) : static_cast<std::uint64_t>(x);
  const std::uint64_t ul = u & 0xffffffffu, uh = u >> 32;
  const std::uint64_t kl = k & 0xffffffffu, kh = k >> 32;
  // 128-bit product as lo + hi * 2^64
  const std::uint64_t ll = ul * kl, lh = ul * kh, hl = uh * kl, hh = uh * kh;
  const std::uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  const std::uint64_t lo = (ll & 0xffffffffu) | (mid << 32);
  const std::uint64_t hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
  // q = floor(P / 2^s), rem = P mod 2^s compared with 2^(s-1)
  std::uint64_t q = 0;
  bool above = false, tie = false;
  if (s < 64) {
    q = (lo >> s) | (s == 0 ? 0 : (hi << (64 - s)));
    const std::uint64_t rem = lo & ((std::uint64_t{1} << s) - 1);
    const std::uint64_t half = std::uint64_t{1} << (s - 1);
    above = rem > half;
    tie = rem == half;
  } else {
    const int t = s - 64;
    q = t == 0 ? hi : (hi >> t);
    const std::uint64_t rem_hi = t == 0 ? 0 : (hi & ((std::uint64_t{1} << t) - 1));
    if (t == 0) {
      above = lo > (std::uint64_t{1} << 63);
      tie = lo == (std::uint64_t{1} << 63);
    } else {
      const std::uint64_t half_hi = std::uint64_t{1} << (t - 1);
      above = rem_hi > half_hi || (rem_hi == half_hi && lo != 0);
      tie = rem_hi == half_hi && lo == 0;
    }
  }
  if (above || (tie && (q & 1u) != 0)) q += 1;
  const auto m = static_cast<std::int64_t>(q);  // the callers keep it below 2^62
  return neg ? -m : m;
}

// Round-to-nearest-even of a double already scaled to raw units, saturated to [lo, hi].
constexpr std::int64_t round_saturate(double v, std::int64_t lo, std::int64_t hi) noexcept {
  if (is_nan(v)) return 0;
  if (v >= static_cast<double>(hi)) return hi;
  if (v <= static_cast<double>(lo)) return lo;
  auto t = static_cast<std::int64_t>(v);        // in range: truncation is defined
  if (v < static_cast<double>(t)) t -= 1;       // floor
  const double f = v - static_cast<double>(t);  // exact: |v| < 2^32, f in [0, 1)
  if (f > 0.5 || (detail::exactly_equal(f, 0.5) && (t % 2) != 0)) t += 1;
  return t < lo ? lo : (t > hi ? hi : t);
}

constexpr std::int64_t saturate(std::int64_t v, std::int64_t lo, std::int64_t hi) noexcept {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace detail

/// fixed<Int, FracBits>: the number raw * 2^-FracBits held in Int. Only q15 and q31 (pure
/// fractional, FracBits = bits of Int - 1). Trivially copyable, one Int wide.
/// Invariant: none beyond the raw value (every Int is a valid number).
template <class Int, int FracBits>
class fixed {
  static_assert((std::is_same_v<Int, std::int16_t> && FracBits == 15) ||
                    (std::is_same_v<Int, std::int32_t> && FracBits == 31),
                "rotkit: fixed<Int, FracBits> supports q15 = fixed<int16_t, 15> and q31 = fixed<int32_t, 31>");

 public:
  using raw_type = Int;
  static constexpr int frac_bits = FracBits;
  static constexpr std::int64_t raw_max = std::numeric_limits<Int>::max();
  static constexpr std::int64_t raw_min = std::numeric_limits<Int>::min();
  /// 2^FracBits: the raw value that +1.0 would need (saturates to raw_max).
  static constexpr std::int64_t one = std::int64_t{1} << FracBits;

  /// Zero.
  constexpr fixed() noexcept = default;

  /// The number with this raw integer (exact).
  [[nodiscard]] static constexpr fixed from_raw(Int r) noexcept { return fixed(r); }
  /// x rounded to nearest (ties to even) and saturated: from_double(1.0) == max(); NaN gives 0.
  [[nodiscard]] static constexpr fixed from_double(double x) noexcept {
    if (detail::is_nan(x)) return fixed{};
    // |x| >= 1 saturates either way; clamping first keeps scale2 from overflowing (FE_OVERFLOW)
    // for huge x (tests/special_values_test.cpp). Same result for every x.
    const double c = x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
    return narrow(detail::round_saturate(detail::scale2(c, FracBits), raw_min, raw_max));
  }
  /// The same for a float (widened exactly to double first, then rounded once).
  [[nodiscard]] static constexpr fixed from_float(float x) noexcept { return from_double(static_cast<double>(x)); }
  [[nodiscard]] static constexpr fixed max() noexcept { return fixed(std::numeric_limits<Int>::max()); }
  [[nodiscard]] static constexpr fixed min() noexcept { return fixed(std::numeric_limits<Int>::min()); }
  /// The smallest positive value, 2^-FracBits (one LSB).
  [[nodiscard]] static constexpr fixed lsb() noexcept { return fixed(Int{1}); }

  [[nodiscard]] constexpr Int raw() const noexcept { return v_; }
  /// Exact (every q15 and q31 is a double).
  [[nodiscard]] constexpr double to_double() const noexcept {
    return detail::scale2(static_cast<double>(v_), -FracBits);
  }
  /// Exact for q15; for q31 rounded once to nearest-even (float has 24 significand bits).
  [[nodiscard]] constexpr float to_float() const noexcept { return detail::scale2(static_cast<float>(v_), -FracBits); }

  /// Saturating: -min() == max().
  constexpr fixed operator-() const noexcept { return narrow(-std::int64_t{v_}); }
  constexpr fixed operator+() const noexcept { return *this; }
  friend constexpr fixed operator+(fixed a, fixed b) noexcept { return narrow(std::int64_t{a.v_} + b.v_); }
  friend constexpr fixed operator-(fixed a, fixed b) noexcept { return narrow(std::int64_t{a.v_} - b.v_); }
  /// The exact product rounded to nearest-even, saturated (only -1 * -1 saturates).
  friend constexpr fixed operator*(fixed a, fixed b) noexcept {
    return narrow(detail::round_shift(std::int64_t{a.v_} * std::int64_t{b.v_}, FracBits));
  }
  constexpr fixed& operator+=(fixed b) noexcept { return *this = *this + b; }
  constexpr fixed& operator-=(fixed b) noexcept { return *this = *this - b; }
  constexpr fixed& operator*=(fixed b) noexcept { return *this = *this * b; }

  friend constexpr bool operator==(fixed a, fixed b) noexcept { return a.v_ == b.v_; }
  friend constexpr bool operator!=(fixed a, fixed b) noexcept { return a.v_ != b.v_; }
  friend constexpr bool operator<(fixed a, fixed b) noexcept { return a.v_ < b.v_; }
  friend constexpr bool operator>(fixed a, fixed b) noexcept { return a.v_ > b.v_; }
  friend constexpr bool operator<=(fixed a, fixed b) noexcept { return a.v_ <= b.v_; }
  friend constexpr bool operator>=(fixed a, fixed b) noexcept { return a.v_ >= b.v_; }

  /// A wide raw value saturated into the format (internal building block, public for tables).
  [[nodiscard]] static constexpr fixed saturate_raw(std::int64_t wide) noexcept { return narrow(wide); }

 private:
  constexpr explicit fixed(Int r) noexcept : v_(r) {}
  static constexpr fixed narrow(std::int64_t wide) noexcept {
    return fixed(static_cast<Int>(detail::saturate(wide, raw_min, raw_max)));
  }
  Int v_{0};
};

using q15 = fixed<std::int16_t, 15>;
using q31 = fixed<std::int32_t, 31>;

// Mixing formats is refused with a message instead of "no match for operator+".
#define ROTKIT_DETAIL_FIXED_MIX(op)                                                                   \
  template <class I1, int F1, class I2, int F2,                                                       \
            class = std::enable_if_t<!std::is_same_v<fixed<I1, F1>, fixed<I2, F2>>>>                  \
  constexpr void operator op(fixed<I1, F1>, fixed<I2, F2>) noexcept {                                 \
    static_assert(detail::dependent_false<I1>::value,                                                 \
                  "rotkit: mixing q15 and q31 in one operation; convert one with fixed_cast<q31>(x) " \
                  "or fixed_cast<q15>(x) first");                                                     \
  }
ROTKIT_DETAIL_FIXED_MIX(+)
ROTKIT_DETAIL_FIXED_MIX(-)
ROTKIT_DETAIL_FIXED_MIX(*)
#undef ROTKIT_DETAIL_FIXED_MIX

/// fixed_cast<To>(x): q15 -> q31 is exact (raw * 2^16); q31 -> q15 rounds to nearest-even and
/// saturates (0x7FFF8000 and above become 32767).
template <class To, class I, int F>
[[nodiscard]] constexpr To fixed_cast(fixed<I, F> x) noexcept {
  static_assert(is_fixed_v<To>, "rotkit: fixed_cast<To> needs q15 or q31");
  constexpr int d = To::frac_bits - F;
  if constexpr (d >= 0) {
    return To::saturate_raw(std::int64_t{x.raw()} * (std::int64_t{1} << d));
  } else {
    return To::saturate_raw(detail::round_shift(std::int64_t{x.raw()}, -d));
  }
}

/// fixed_rotation2<Q>: a plane rotation held as a (cos, sin) pair in Q (q15 or q31).
///
/// p' = R p = (c x - s y, s x + c y), each component the exact dot product of the stored values
/// rounded once (nearest-even) and saturated: error <= 0.5 LSB against the exact product of the
/// stored c, s and the input. Against the exact rotation by the intended angle, with c and s
/// correctly rounded (rotkit/lut.hpp) the error is at most 0.5 + dc |x| + ds |y| LSB, where the
/// entries' own errors dc, ds are <= 0.5 LSB, except that an entry within 0.5 LSB of +1 is
/// saturated to max() (error < 1 LSB): so <= 0.5 + 0.5 (|x| + |y|) LSB (1.21 for |p| <= 1) away
/// from the saturated entries and <= 0.5 + |x| + 0.5 |y| next to them; components beyond the
/// range saturate (measured in tests/fixed_test.cpp).
/// Precondition (not checked): c^2 + s^2 ~ 1; any pair is accepted and gives no UB.
///
///   constexpr rotkit::fixed_rotation2<rotkit::q15> r{rotkit::turns<double>{0.125}};
///   constexpr auto p = r * rotkit::vec2<rotkit::q15>{rotkit::q15::from_double(0.5), rotkit::q15{}};
template <class Q>
class fixed_rotation2 {
  static_assert(is_fixed_v<Q>, "rotkit: fixed_rotation2<Q> needs q15 or q31");

 public:
  using value_type = Q;

  /// The identity (cos saturated to max()).
  constexpr fixed_rotation2() noexcept = default;

  /// From a cos/sin pair (the table entries of rotkit/lut.hpp, or a CORDIC's output).
  [[nodiscard]] static constexpr fixed_rotation2 from_cos_sin(Q c, Q s) noexcept { return fixed_rotation2(c, s); }

  /// Rotation by `a`, as rotation2's constructor: rotkit's double sincos (< 1 ULP of double)
  /// rounded once to Q and saturated. Not always the correctly rounded pair (a double result
  /// within 1 ULP of a Q midpoint may round the wrong way); use rotkit/lut.hpp's generators for
  /// correctly rounded entries. Unchecked: a non-finite angle gives (0, 0) (from_double of NaN).
  template <class U>
  constexpr explicit fixed_rotation2(angle<double, U> rotation_angle) noexcept
      : fixed_rotation2(sincos(rotation_angle)) {}

  /// Deprecated spelling of the constructor fixed_rotation2(a).
  template <class U>
  [[deprecated("use the constructor fixed_rotation2<Q>{angle}")]] [[nodiscard]] static constexpr fixed_rotation2
  from_angle(angle<double, U> a) noexcept {
    return fixed_rotation2{a};
  }

  [[nodiscard]] constexpr Q cos() const noexcept { return c_; }
  [[nodiscard]] constexpr Q sin() const noexcept { return s_; }

  /// The opposite rotation (cos, -sin); -sin saturates when sin == min() (use park() for R(-t)
  /// without that saturation).
  [[nodiscard]] constexpr fixed_rotation2 inverse() const noexcept { return fixed_rotation2(c_, -s_); }

  /// p' = R p: (c x - s y, s x + c y), each rounded once, saturated.
  constexpr vec2<Q> operator*(const vec2<Q>& p) const noexcept {
    return {dot2(c_, p[0], s_, p[1], true), dot2(s_, p[0], c_, p[1], false)};
  }

  friend constexpr bool operator==(const fixed_rotation2& a, const fixed_rotation2& b) noexcept {
    return a.c_ == b.c_ && a.s_ == b.s_;
  }
  friend constexpr bool operator!=(const fixed_rotation2& a, const fixed_rotation2& b) noexcept { return !(a == b); }

 private:
  constexpr fixed_rotation2(Q c, Q s) noexcept : c_(c), s_(s) {}
  constexpr explicit fixed_rotation2(sincos_result<double> sin_cos) noexcept
      : c_(Q::from_double(sin_cos.cos)), s_(Q::from_double(sin_cos.sin)) {}
  // RN(a*x + b*y) or RN(a*x - b*y), on the exact products (negating b itself would saturate at
  // b == min()). |products| <= 2^62: round_shift_sum never overflows.
  static constexpr Q dot2(Q a, Q x, Q b, Q y, bool subtract) noexcept {
    const std::int64_t p1 = std::int64_t{a.raw()} * std::int64_t{x.raw()};
    const std::int64_t p2 = std::int64_t{b.raw()} * std::int64_t{y.raw()};
    return Q::saturate_raw(detail::round_shift_sum(p1, subtract ? -p2 : p2, Q::frac_bits));
  }

  Q c_ = Q::max();
  Q s_{};
};

}  // namespace rotkit

#endif  // ROTKIT_FIXED_HPP
