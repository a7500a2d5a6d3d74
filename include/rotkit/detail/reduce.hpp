// rotkit/detail/reduce.hpp — argument reduction, exact or to twice the working precision.
//
// Two reductions, both integer-based so that they give the same bits at compile time and at run
// time and need no wider floating type (a float-only FPU never touches double here):
//
// * reduce_half_pi(x): x = q * pi/2 + r with |r| <= pi/4 (plus rounding), r carried as a
//   double-word, for every finite x. Payne-Hanek: x = m * 2^e is multiplied, in 32-bit integer
//   limbs, by the window of 2/pi's bits that can still affect x*2/pi mod 4. The window is 256 bits
//   for double (the closest a double comes to a multiple of pi/2 is about 2^-61 (J.-M. Muller,
//   "Elementary Functions", ch. 11), so 2 + 53 + 61 + 64 guard bits are needed). Float has its
//   own reductions (Cody-Waite below 2^6, a 96-bit Payne-Hanek above; both below), in float and
//   32-bit integer operations, written for speed on a float-only FPU.
//
// * mod_period(x, P): x mod P for an integer period P (360 degrees, 400 gradians, 1 turn), exact
//   for every finite x: the result is a representable number and is computed exactly in integers.
#ifndef ROTKIT_DETAIL_REDUCE_HPP
#define ROTKIT_DETAIL_REDUCE_HPP

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "constants.hpp"
#include "double_word.hpp"
#include "float_bits.hpp"

namespace rotkit::detail {

// floor(a / b) for b > 0.
constexpr int floor_div(int a, int b) noexcept {
  const int q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

template <class T>
struct quadrant_reduced {
  unsigned quadrant;  // q mod 4
  dword<T> r;         // x - q*pi/2, |r| <= pi/4 (to rounding)
};

template <class T>
inline constexpr std::size_t payne_hanek_limbs = std::is_same_v<T, double> ? 8 : 4;

// 64 bits of a little-endian array of 32-bit limbs starting at bit `lo` (may be negative or run
// past the end: missing bits read as 0).
template <std::size_t N>
constexpr std::uint64_t bits64(const std::uint32_t (&p)[N], int lo) noexcept {
  const int idx = floor_div(lo, 32);
  const int sh = lo - 32 * idx;
  const auto limb = [&p](int k) -> std::uint64_t {
    return (k < 0 || static_cast<std::size_t>(k) >= N) ? 0u : std::uint64_t{p[static_cast<std::size_t>(k)]};
  };
  const std::uint64_t a = limb(idx) | (limb(idx + 1) << 32);
  const std::uint64_t b = limb(idx + 2);
  return sh == 0 ? a : ((a >> sh) | (b << (64 - sh)));
}

// Payne-Hanek reduction of a finite x with |x| > pi/4.
template <class T>
constexpr quadrant_reduced<T> payne_hanek(T x) noexcept {
  constexpr std::size_t L = payne_hanek_limbs<T>;
  constexpr int P = float_format<T>::digits;
  const decomposed<T> d = decompose(abs(x));  // |x| = m * 2^e

  // Limbs of 2/pi whose products with m reach below 2^2 (higher ones only add multiples of 4).
  const int j0 = floor_div(d.e - 2, 32);
  const int q = d.e - 32 * j0;  // in [2, 33]
  std::uint32_t w[L] = {};      // the window, little-endian
  for (std::size_t i = 0; i < L; ++i) {
    const int j = j0 + static_cast<int>(L - 1 - i);
    // j < the table's length for every finite x (d.e <= emax); the test keeps every index in range
    // on its face, for readers and analysers.
    constexpr std::size_t n = std::extent_v<decltype(two_over_pi_bits)>;
    w[i] = (j < 0 || static_cast<std::size_t>(j) >= n) ? 0u : two_over_pi_bits[static_cast<std::size_t>(j)];
  }
  const std::uint32_t m[2] = {static_cast<std::uint32_t>(d.m), static_cast<std::uint32_t>(d.m >> 32)};

  std::uint32_t prod[L + 2] = {};
  for (std::size_t i = 0; i < 2; ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < L; ++j) {
      const std::uint64_t t = std::uint64_t{prod[i + j]} + std::uint64_t{m[i]} * w[j] + carry;
      prod[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    prod[i + L] = static_cast<std::uint32_t>(carry);
  }

  // |x| * 2/pi = prod * 2^(q - 32L) (mod 4): the binary point sits at bit 32L - q.
  const int point = 32 * static_cast<int>(L) - q;
  unsigned quadrant = static_cast<unsigned>(bits64(prod, point) & 3u);
  std::uint64_t fh = bits64(prod, point - 64);
  std::uint64_t fl = bits64(prod, point - 128);
  bool negative = false;
  if ((fh >> 63) != 0) {  // fraction >= 1/2: take the next quadrant and a negative remainder
    quadrant = (quadrant + 1) & 3u;
    negative = true;
    fl = ~fl + 1;
    fh = ~fh + (fl == 0 ? 1u : 0u);
  }

  dword<T> r{T(0), T(0)};
  if (fh != 0 || fl != 0) {
    int lz = 0;
    if (fh == 0) {
      fh = fl;
      fl = 0;
      lz = 64;
    }
    const int s = clz64(fh);
    if (s != 0) {
      fh = (fh << s) | (fl >> (64 - s));
      fl <<= s;
    }
    lz += s;
    const T hi = scale2(static_cast<T>(fh >> (64 - P)), -P - lz);
    const std::uint64_t rest = (fh << P) | (fl >> (64 - P));
    const T lo = scale2(static_cast<T>(rest), -64 - P - lz);
    r = mul(fast_two_sum(hi, lo), constants<T>::pi_2);
  }
  if (negative) r = {-r.hi, -r.lo};
  if (sign_bit(x)) {
    quadrant = (4u - quadrant) & 3u;
    r = {-r.hi, -r.lo};
  }
  return {quadrant, r};
}

// Cody-Waite reduction for |x| < cody_waite_limit: k = nearest integer to x*2/pi, then
// x - k*pi/2 with pi/2 split into pieces whose products with k are exact, summed error-free.
// The closest a double below 2^20 comes to a multiple of pi/2 is about 2^-54 (spacing 2^-33 over
// 2^20 multiples), so the ~2^-150 absolute error left keeps r to far better than working precision;
// likewise for float (2^-25 against ~2^-66).
//
// Written out without a loop and with few declarations, because constant evaluation is metered:
// Clang counts statements executed (-fconstexpr-steps) and GCC expression evaluations
// (-fconstexpr-ops-limit), and a table of sines is one evaluation. The sums are Knuth's TwoSum:
// s = a + m, b = s - a, error (a - (s - b)) + (m - b).
// x + round_shifter - round_shifter rounds |x| < 2^(digits-2) to an integer (nearest, ties even).
template <class T>
inline constexpr T round_shifter = T(1.5) * pow2<T>(float_format<T>::digits - 1);

template <class T>
constexpr quadrant_reduced<T> cody_waite(T x) noexcept {
  using c = constants<T>;
  constexpr std::size_t n = std::extent_v<decltype(c::cody_waite_pi_2)>;
  static_assert(n == 4 || n == 5, "cody_waite sums 3 (double) or 4 (float) pieces, then the last one");
  // k rounds x*2/pi to the nearest integer (adding and subtracting 1.5 * 2^(digits-1));
  // x - k*piece0 is exact (Sterbenz), each k*piece is exact.
  const T k = (ROTKIT_MUL(x, c::two_over_pi) + round_shifter<T>)-round_shifter<T>,
          h0 = x - ROTKIT_MUL(k, c::cody_waite_pi_2[0]),
          m1 = ROTKIT_MUL(k, -c::cody_waite_pi_2[1]);  // = -(k p1) bit for bit (symmetric rounding)
  if constexpr (n == 4) {
    // Double, 2^6 <= |x| < 2^20: the three sums are FastTwoSum (error b - (s - a)), which is exact
    // for each, so the results equal Knuth's TwoSum bit for bit (TwoSum's extra term
    // a - (s - (s - a)) is then exactly 0; checked on 16 M inputs):
    // * h0 + m1: h0 is a multiple of ulp(x) >= 2^-46, m1 = -k p1 of 2^-65 (p1 = 0x1.0b4611a6p-34,
    //   31 fraction bits), |m1| <= 667544 p1 < 2^-14.5. Either |h0| >= |m1| (Dekker's condition) or
    //   |h0 + m1| < 2^-13.5 = 2^51.5 * 2^-65: the sum is exact, s1 - h0 = m1, error 0.
    // * s1 + m2: |m2| = k p2 < 2^-49.4 on the grid 2^-96 (p2 = 0x1.3198a2ep-69); if |s1| < |m2|, s1
    //   was exact (a multiple of 2^-65) and |s1 + m2| < 2^-48.4 = 2^47.6 * 2^-96: exact again.
    // * s2 + l: |l| <= ulp(s1)/2 + ulp(s2)/2 + k p3 < |s2|, since |s2| ~ |r| >= 2^-60 below 2^20.
    const T s1 = h0 + m1, m2 = ROTKIT_MUL(k, -c::cody_waite_pi_2[2]), s2 = s1 + m2,
            l = ((m1 - (s1 - h0)) + (m2 - (s2 - s1))) - ROTKIT_MUL(k, c::cody_waite_pi_2[3]), s = s2 + l;
    return {static_cast<unsigned>(static_cast<std::int32_t>(k) & 3), {s, l - (s - s2)}};
  } else {
    const T s1 = h0 + m1, b1 = s1 - h0, m2 = -ROTKIT_MUL(k, c::cody_waite_pi_2[2]), s2 = s1 + m2, b2 = s2 - s1,
            e12 = ((h0 - (s1 - b1)) + (m1 - b1)) + ((s1 - (s2 - b2)) + (m2 - b2));
    const T m3 = -ROTKIT_MUL(k, c::cody_waite_pi_2[3]), s3 = s2 + m3, b3 = s3 - s2,
            l = (e12 + ((s2 - (s3 - b3)) + (m3 - b3))) - ROTKIT_MUL(k, c::cody_waite_pi_2[n - 1]), s = s3 + l,
            b = s - s3;
    return {static_cast<unsigned>(static_cast<std::int32_t>(k) & 3), {s, (s3 - (s - b)) + (l - b)}};
  }
}

// Double, |x| < 2^6 (so k <= 41 < 2^6): pi/2 in three pieces, two of 47 bits (truncated) and
// RN of the rest (MPFR, tools/gen_constants/run.sh; re-derived by tests/sincos_table_test.cpp),
// so that k * piece is exact for the first two and pi/2 is carried to about 2^-148: one
// error-free sum fewer than cody_waite. This is the range of most arguments (and of every table
// over a turn); reduce_half_pi evaluates it inline, and math::sin/cos/sincos<double> evaluate the
// same expressions inside their kernel (detail::sincos_core in detail/sincos_double.hpp, compared with
// reduce_half_pi bit for bit by tests/sincos_table_test.cpp): a change here must be made there too.
inline constexpr double cody_waite_small_limit = 0x1p6;
inline constexpr double cody_waite_small_pi_2[3] = {0x1.921fb54442dp+0, 0x1.8469898cc514p-48, 0x1.80dc1cd129025p-95};
// -cody_waite_small_pi_2[1]: k * (-p1) = -(k * p1) bit for bit (rounding to nearest is symmetric;
// the product is exact anyway), one negation fewer per reduction at run time and in constant
// evaluation.
inline constexpr double cody_waite_small_neg_pi_2_1 = -cody_waite_small_pi_2[1];

// The bit patterns of reduce_half_pi's thresholds, computed once: written inside the function,
// __builtin_bit_cast(bits_t<T>, constant) is evaluated again in every call during constant
// evaluation (GCC evaluates the unfolded body: the cast and the member read each count towards
// -fconstexpr-ops-limit and cost time in a table of N values).
template <class T>
inline constexpr bits_t<T> pi_4_bits = __builtin_bit_cast(bits_t<T>, constants<T>::pi_4.hi);
template <class T>
inline constexpr bits_t<T> cody_waite_limit_bits = __builtin_bit_cast(bits_t<T>, constants<T>::cody_waite_limit);
inline constexpr std::uint64_t cody_waite_small_limit_bits = __builtin_bit_cast(std::uint64_t, cody_waite_small_limit);

// Float, pi/4 < |x| < 2^6 (so k <= 41 < 2^6): pi/2 = p0 + p1 + p2 + p3 + (below 2^-68), where
// p0 + p1 is pi/2 rounded to a multiple of 2^-24 (p0 its leading 18 bits, p1 the other 5), p2
// the leading 17 bits of the rest and p3 = RN of what remains (MPFR, tools/gen_constants/run.sh;
// re-derived by tests/sincos_table_test.cpp). Every k * p_i is exact for i <= 2 (at most 6 + 18
// bits), and the pieces are placed so that one error-free step suffices:
//   h0 = x - k p0       exact (Sterbenz; k = 0 leaves x),
//   h1 = h0 - k p1      exact: x (|x| >= 1/2) and both products are multiples of 2^-24, and
//                       |h1| < 1, so h1 has at most 24 significant bits,
//   s = h1 - k p2       FastTwoSum, error e exact: either |h1| >= |k p2|, or |h1| < |k p2| <
//                       2^-20.5 and the difference, a multiple of 2^-42 below 2^-19.5, is exact,
//   l = e - k p3        rounded: |l| <= ulp(s)/2 + 2^-38.6,
// and r = (s, l) (renormalised by FastTwoSum where needed: |s| >= 2^-26.6 > |l|). Error: at most 2^-49 |r| +
// 2^-61.5 (the roundings of k p3 and of l, and k times the 2^-68.7 left out), while the closest a
// float below 2^6 comes to a nonzero multiple of pi/2 is |r| = 2^-26.32 (x = 0x1.2d97c8p+2,
// the minimum over every float below 2^6): r is carried to 2^-35 relative. 12 operations after
// k, and one error-free step instead of TwoSum's six operations.
inline constexpr float cody_waite_small_limit_float = 0x1p6f;
inline constexpr float cody_waite_small_pi_2_float[4] = {0x1.921f8p+0f, 0x1.a8p-19f, 0x1.110bp-26f, 0x1.184698p-44f};

// Float, 2^6 <= |x| < Inf: Payne-Hanek specialised to float's 24-bit significand, in 32-bit
// integer multiplications only (a Cortex-M4 has them in hardware; no 64-bit division, no
// 128-bit type): a 96-bit window of 2/pi aligned to x's exponent, two products (64 and 32 bits
// of the window by the 24-bit significand, mod 2^64),
// the quadrant and a 64-bit fraction at fixed bit positions (derivation in the function).
// The fraction is kept to 64 bits (2^-64 quarter turns, truncated), and the closest a float at
// or above 2^6 comes to a nonzero multiple of pi/2 is |r| = 2^-29.21 (x = 0x1.f37c8ap+95, by
// trying every float with the double reduction), 2^-29.86 quarter turns: the truncation is below
// 2^-34.1 of r, and with the conversion and the product by pi/2 below (2^-35 + 2^-36 + 2^-36 +
// 2^-37) r is carried to 2^-33 relative: below 2^-9 ULP of r (tests/sincos_table_test.cpp).
// The fraction is converted with 32-bit integer-to-float conversions only (hardware on a
// float-only FPU; a 64-bit one is a library call there), and multiplied by pi/2 in double-word
// through a 12-bit head.
// pi/2 = P1 + P2 for payne_hanek_float: P1 = pi/2 rounded to 12 bits, P2 = RN(pi/2 - P1) (MPFR,
// tools/gen_constants/run.sh; re-derived by tests/sincos_table_test.cpp).
inline constexpr float payne_hanek_pi_2_float[2] = {0x1.922p+0f, -0x1.2aeef4p-18f};

// two_over_pi_bits as 64-bit words at 32-bit steps after one zero limb: word j holds limbs j - 1
// and j (limb -1 = 0), so that payne_hanek_float_into reads a window with two loads and no test.
struct two_over_pi_words_t {
  std::uint64_t v[7];
};
inline constexpr two_over_pi_words_t two_over_pi_words = [] {
  two_over_pi_words_t w{};
  for (std::size_t j = 0; j < 7; ++j)
    w.v[j] = (j == 0 ? 0u : std::uint64_t{two_over_pi_bits[j - 1]} << 32) | two_over_pi_bits[j];
  return w;
}();

// Returns the quadrant and stores r (see payne_hanek_float below).
constexpr unsigned payne_hanek_float_into(float x, dword<float>& r) noexcept {
  const std::uint32_t b = __builtin_bit_cast(std::uint32_t, x);
  // |x| = m 2^e, m < 2^24: x is normal (|x| >= 2^6), e = biased exponent - 150 in [-17, 104].
  const std::uint64_t m = (b & 0x7fffffu) | 0x800000u;
  // W = floor(2/pi 2^(e + 94)) mod 2^96, i.e. the 96 bits b_(e-1) .. b_(e+94) of 2/pi =
  // sum b_i 2^-i (b_i = 0 for i <= 0): then x 2/pi = m W 2^-94 + m frac(2/pi 2^(e+94)) 2^-94
  // (mod 4), and the second term is below 2^(24-94) = 2^-70 quarter turns. Bit i of 2/pi is bit
  // g = i + 31 of the 32-bit limbs preceded by one zero limb (g counted from the top); the window
  // starts at g0 = e + 30 in [13, 134]: word J = g0 / 32 in [0, 4] of two_over_pi_words, shift
  // sh = g0 % 32. W = w21 2^32 + w0: w21 the 64 bits from g0 (across words J and J + 2), w0 the
  // 32 after them (inside word J + 2, since sh <= 31).
  const int g0 = static_cast<int>((b >> 23) & 0xffu) - 120;
  const int J = g0 >> 5, sh = g0 & 31;  // g0 >= 13: no negative shift
  const std::uint64_t u01 = two_over_pi_words.v[J], u23 = two_over_pi_words.v[J + 2];
  // (x >> 1) >> (63 - sh) is x >> (64 - sh), defined for sh = 0 too.
  const std::uint64_t w21 = (u01 << sh) | ((u23 >> 1) >> (63 - sh)), w0 = (u23 << sh) >> 32;
  // m W mod 2^96 = (m w21 mod 2^64) 2^32 + m w0: the binary point is at bit 94, so the quadrant
  // is bits 94..95 and the fraction bits 30..93. Bits 32..95 are m w21 + (m w0 >> 32) mod 2^64
  // (m w0 < 2^56; on a 32-bit core m w21 mod 2^64 is one 32 x 32 -> 64 product and one
  // multiply-accumulate, as m < 2^24).
  const std::uint64_t p0 = m * w0, top = m * w21 + (p0 >> 32);  // bits 32..95 of m W
  unsigned quadrant = static_cast<unsigned>(top >> 62);
  std::uint64_t f = (top << 2) | ((p0 & 0xffffffffu) >> 30);  // fraction of a quarter turn, 2^-64 units
  // A fraction >= 1/2 is taken as the next quadrant minus (1 - fraction), so |r| <= pi/4; then
  // a negative x mirrors the quadrant and negates r. Written with masks, not branches: both
  // conditions are data-dependent and unpredictable on random arguments.
  const std::uint64_t above_half = f >> 63, above_mask = 0u - above_half;
  const std::uint32_t x_negative = b >> 31;
  quadrant = (quadrant + static_cast<unsigned>(above_half)) & 3u;
  quadrant = ((quadrant ^ (0u - x_negative)) + x_negative) & 3u;
  f = (f ^ above_mask) - above_mask;  // 2^64 - f above 1/2
  // f > 0 for every float (|r| >= 2^-29.86 quarter turns, above); `| 1` only keeps clz defined
  // for a zero that cannot occur, and changes nothing above bit 0 (2^-64, within the truncation).
  const int lz = __builtin_clzll(f | 1u);
  f <<= lz;
  // r = f 2^(-64-lz) pi/2 as a double-word: a = the top 12 bits of f (exact), b = the next 32
  // (rounded to float: relative 2^-24 of a term below 2^-11 of the sum, 2^-36), the rest (below
  // 2^-44 relative) dropped; pi/2 = P1 + P2 with P1 of 12 bits, so a P1 is exact, and
  //   r = a P1 + (a P2 + b RN(pi/2))        (FastTwoSum: the parenthesis is below 2^-10 a P1),
  // where the parenthesis is below 2^-11 of r and rounded twice (2^-35 of r), RN(pi/2) in b's
  // term costs 2^-25 of a 2^-11 term (2^-36) and P2's rounding 2^-42.
  // r's sign (negative above half, negated again for negative x) goes into the two scale
  // factors, powers of two built from bits: every later step is a correctly rounded operation on
  // negated operands, so this gives exactly the negation of the positive result, and r is not
  // moved through integer registers after the arithmetic.
  constexpr const float(&P)[2] = payne_hanek_pi_2_float;
  const std::uint32_t flip = (static_cast<std::uint32_t>(above_half) ^ x_negative) << 31,
                      scale_a = (static_cast<std::uint32_t>(127 - 12 - lz) << 23) | flip,  // +-2^(-12-lz)
      scale_b = (static_cast<std::uint32_t>(127 - 44 - lz) << 23) | flip;                  // +-2^(-44-lz)
  const float a = ROTKIT_MUL(static_cast<float>(static_cast<std::uint32_t>(f >> 52)),
                             __builtin_bit_cast(float, scale_a)),
              bb = ROTKIT_MUL(static_cast<float>(static_cast<std::uint32_t>(f >> 20)),
                              __builtin_bit_cast(float, scale_b)),
              lo_r = ROTKIT_MUL(a, P[1]) + ROTKIT_MUL(bb, constants<float>::pi_2.hi),
              s_r = fma_exact_product(a, P[0], lo_r);
  r = {s_r, lo_r - fma_exact_product(-a, P[0], s_r)};  // a P[0] is exact (12 x 12 bits)
  return quadrant;
}

// payne_hanek_float_into as a quadrant_reduced (the tests' form).
constexpr quadrant_reduced<float> payne_hanek_float(float x) noexcept {
  dword<float> r{0.0f, 0.0f};
  const unsigned quadrant = payne_hanek_float_into(x, r);
  return {quadrant, r};
}

// Float, finite x with |x| > pi/4: x = q pi/2 + r.hi + r.lo where the pair is NOT renormalised
// below 2^6 (|r.lo| <= 2^-25 |r.hi| + 2^-38.6 <= 2^-11.9 |r.hi|, since |r.hi| >= 2^-26.6 there):
// the float sin and cos polynomials accept such a pair (detail/sincos_float.hpp) and save the three
// operations; reduce_half_pi below renormalises it for every other caller.
// Returns q mod 4 and stores r, as payne_hanek_float_into does, rather than returning a
// quadrant_reduced<float> ({unsigned, float, float}): when the call is not inlined (GCC -O2), GCC
// passes that struct through the stack on x86-64 (its first eightbyte mixes an integer and a
// float) and reloads it piecewise. The quadrant comes back in a register, r in two plain stores.
constexpr unsigned reduce_beyond_pi_4(float x, dword<float>& r) noexcept {
  if ((__builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu) <
      __builtin_bit_cast(std::uint32_t, cody_waite_small_limit_float)) {
    constexpr const float(&p)[4] = cody_waite_small_pi_2_float;
    // The products by the first three pieces are exact (above), so each sum may be fused.
    const float k = (ROTKIT_MUL(x, constants<float>::two_over_pi) + round_shifter<float>)-round_shifter<float>, nk = -k,
                h1 = fma_exact_product(nk, p[1], fma_exact_product(nk, p[0], x)), s = fma_exact_product(nk, p[2], h1);
    r = {s, fma_exact_product(nk, p[2], -(s - h1)) - ROTKIT_MUL(k, p[3])};
    return static_cast<unsigned>(static_cast<std::int32_t>(k) & 3);
  }
  return payne_hanek_float_into(x, r);
}

// x = q * pi/2 + r for finite x. Inputs already within [-pi/4, pi/4] pass through unchanged;
// moderate ones take Cody-Waite, the rest Payne-Hanek. The magnitude tests compare bit patterns
// (for finite values the same order as |x|), which costs no helper calls in constant evaluation.
template <class T>
constexpr quadrant_reduced<T> reduce_half_pi(T x) noexcept {
  const bits_t<T> ax = __builtin_bit_cast(bits_t<T>, x) & abs_mask<T>;
  if (ax <= pi_4_bits<T>) return {0u, {x, T(0)}};
  if constexpr (std::is_same_v<T, double>) {
    if (ax < cody_waite_small_limit_bits) {
      // As cody_waite with the small pieces; x - k * piece0 is exact (Sterbenz, k >= 1). Both sums
      // are Dekker's FastTwoSum (s = a + b, error b - (s - a)) instead of Knuth's TwoSum, which
      // gives the same bits here, because FastTwoSum is exact for both:
      // * h0 + m1: h0 = x - k p0 is a multiple of 2^-53 (x >= pi/4 has ulp >= 2^-53, k p0 is a
      //   multiple of ulp(p0) = 2^-46) and m1 = -k p1 of ulp(p1) = 2^-94, |m1| <= 41 p1 < 2^-42.
      //   Either |h0| >= |m1| (Dekker's condition) or |h0 + m1| <= 2 |m1| < 2^-41 = 2^53 * 2^-94,
      //   so the sum is exact: then s1 - h0 = m1 and the error is m1 - m1 = 0, also exact.
      // * s1 + l: |l| <= ulp(s1)/2 + 41 p2 < |s1|, as |s1| ~ |r| >= 2^-62 for every double below
      //   2^6 (none comes closer to a multiple of pi/2) while 41 p2 < 2^-89.
      // Where FastTwoSum is exact, TwoSum's extra term a - (s - (s - a)) is exactly 0, so the
      // results equal the TwoSum version bit for bit (checked on 16 M inputs, GCC and Clang).
      const double k = (ROTKIT_MUL(x, constants<double>::two_over_pi) + round_shifter<double>)-round_shifter<double>,
                   h0 = x - ROTKIT_MUL(k, cody_waite_small_pi_2[0]), m1 = ROTKIT_MUL(k, cody_waite_small_neg_pi_2_1),
                   s1 = h0 + m1, l = (m1 - (s1 - h0)) - ROTKIT_MUL(k, cody_waite_small_pi_2[2]), s = s1 + l;
      return {static_cast<unsigned>(static_cast<std::int32_t>(k) & 3), {s, l - (s - s1)}};
    }
  }
  if constexpr (std::is_same_v<T, float>) {
    dword<float> r{0.0f, 0.0f};
    const unsigned quadrant = reduce_beyond_pi_4(x, r);
    return {quadrant, fast_two_sum(r.hi, r.lo)};  // |r.hi| >= |r.lo|, see above
  } else {
    if (ax < cody_waite_limit_bits<T>) return cody_waite(x);
    return payne_hanek(x);
  }
}

// (b^e) mod p for p < 2^32, by square-and-multiply.
constexpr std::uint64_t pow_mod(std::uint64_t b, int e, std::uint64_t p) noexcept {
  std::uint64_t result = 1 % p;
  b %= p;
  while (e > 0) {
    if ((e & 1) != 0) result = (result * b) % p;
    b = (b * b) % p;
    e >>= 1;
  }
  return result;
}

// x mod period with the sign of x (like fmod), exact, for finite x and an integer period >= 1.
template <class T>
constexpr T mod_period(T x, std::uint32_t period) noexcept {
  const T ax = abs(x);
  if (ax < static_cast<T>(period) || exactly_equal(ax, T(0))) return x;
  const decomposed<T> d = decompose(ax);
  T r = T(0);
  if (d.e >= 0) {  // an integer: m * 2^e mod P = (m mod P) * (2^e mod P) mod P
    const std::uint64_t v = ((d.m % period) * pow_mod(2, d.e, period)) % period;
    r = static_cast<T>(v);
  } else {  // ax >= P so P * 2^-e <= m < 2^53: reduce m modulo P * 2^-e
    // ax >= period >= 1 is normal and m < 2^53, so 1 <= -d.e <= 52: the shift is in range.
    const std::uint64_t big = std::uint64_t{period} << (-d.e);  // NOLINT(clang-analyzer-core.BitwiseShift)
    r = scale2(static_cast<T>(d.m % big), d.e);
  }
  return sign_bit(x) ? -r : r;
}

// x mod period into [-period/2, period/2), exact.
template <class T>
constexpr T wrap_period(T x, std::uint32_t period) noexcept {
  T r = mod_period(x, period);
  const T p = static_cast<T>(period);
  const T half = p / T(2);
  if (r >= half) r -= p;
  if (r < -half) r += p;
  return r;
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_REDUCE_HPP
