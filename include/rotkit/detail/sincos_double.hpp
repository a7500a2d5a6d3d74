// rotkit/detail/sincos_double.hpp — the double sin/cos kernel: sin and cos of a reduced argument
// (a double-word r, |r| <= pi/4) or of a plain double, one function for sin, cos and sincos.
//
// A table kernel (the method of accurate-table libraries, e.g. S. Gal's tables and the IBM
// Accurate Mathematical Library in glibc; rotkit's own code and table, detail/sincos_table.hpp).
// |r| is rounded to the nearest node x_k = k/128, r = +-(x_k + d), |d| <= 1/256, and
//   sin(x_k + d) = S + S (cos d - 1) + C d + C (sin d - d),
//   cos(x_k + d) = C + C (cos d - 1) - S d - S (sin d - d),
// with S = sin x_k, C = cos x_k stored as hi + lo, hi of 26 significant bits. d is split as
// dh + dl, dh of at most 27 bits, so that the leading correction C_hi * dh (S_hi * dh) is exact and
// is added to S_hi (C_hi) without error (Dekker's FastTwoSum); everything else is a tail far below
// the result's ULP: the only sizeable error is the final rounding. Polynomials in d are Taylor's,
// to d^7 (sin d - d) and d^6 (cos d - 1): truncation below 2^-68 absolute. Error bound below;
// measured (docs/accuracy.md): max 0.5001 ULP.
//
// r = x_k + D, D = dh + dl + t: x_k the node nearest r.hi (k = -101 .. 101; the nodes of negative
// k are those of |k| with the sine negated, trig_signed_nodes), d = r.hi - x_k exact (Sterbenz),
// dh = d rounded to a multiple of 2^-35 for k != 0 (|dh| <= 2^-8, so at most 27 bits:
// C_hi * dh and S_hi * dh are exact, C_hi and S_hi having 26 bits) and dh = d for k = 0 (C_hi = 1,
// S_hi = 0: exact anyway), dl = d - dh exact (|dl| <= 2^-36), t = the low word. The analysis
// below is written for k >= 0; for k < 0 every value is the negation of the one for -r (which
// FastTwoSum's conditions do not depend on). The polynomials take dd = RN(d + t) (their relative
// error, 2^-52, is far below what they feed). Then
//   sin(x_k + D) = [S_hi + C_hi dh] + (S_lo + S (cos D - 1) + C_lo dh + C (dl + t + sin D - D)),
//   cos(x_k + D) = [C_hi - S_hi dh] + (C_lo + C (cos D - 1) - S_lo dh - S (dl + t + sin D - D)),
// with S = RN(sin x_k), C = RN(cos x_k) in the small terms. Each bracket is summed error-free
// (FastTwoSum: |S_hi| >= 2^-8 >= |C_hi dh| for k >= 1 and S_hi = 0 for k = 0; C_hi >= 0.7 >
// |S_hi dh|), its error term added to the parenthesis (below 2^-26 of the result, so each of its
// roundings is below 2^-79 of the result), and the result rounded once. Error bound: 0.5 ULP +
// about 2^-16 ULP (the rounding of cos D - 1, about 2^-17 with relative error 2^-52, times S) +
// the table's 2^-80 relative.
//
// sincos_core<Plain, Out> computes both, so that math::sin, math::cos and math::sincos evaluate
// the same expressions (sincos equals sin and cos bit for bit); Out = 0 (sin) and 1 (cos) return
// only the half that is asked for. Constant evaluation is metered per statement (Clang,
// -fconstexpr-steps) and per operation (GCC, -fconstexpr-ops-limit), and a table of values is one
// constant evaluation: the function is therefore written with few statements (several
// declarators per declaration, no loops, bit tests instead of helper calls, one call per value)
// and its constants as literals (below). docs/performance.md gives the largest tables that fit.
//
// Plain = false: (rh, rl) is a reduced argument r = r.hi + r.lo of quadrant 0 (the dword kernels
// sin_kernel, cos_kernel, sincos_kernel of math/sincos.hpp).
// Precondition: r finite and normalised (|r.lo| <= ulp(r.hi)/2), |r| <= pi/4 plus rounding, and
// |r.hi| >= 2^-61 when r.lo != 0; the node index is clamped to the table, so no input reads
// outside the table. Below |r.hi| = 2^-27 with r.lo = 0 it returns {r.hi, 1} without arithmetic,
// so nothing underflows.
//
// Plain = true: rh = x is the plain argument (rl = 0; math::sin, cos, sincos), reduced here:
// |x| <= pi/4 is r itself (a tiny x returns {x, 1} first), pi/4 < |x| < 2^6 takes reduce_half_pi's
// Cody-Waite branch for that range written out (the same expressions, so the same r and quadrant;
// tests/sincos_table_test.cpp compares the two), larger x cody_waite or payne_hanek as in
// reduce_half_pi, and the result is rotated by the quadrant q: sin and cos of r + q pi/2, with one
// call per value. The reduced r then skips the tiny-argument test: every reduced |r.hi| is at
// least 2^-62, and a tiny r with r.lo = 0 (only |x| <= pi/4, which returned before) would give the
// same bits through node 0 anyway: with a = |r.hi| < 2^-27, sin is +-RN(a + lin),
// |lin| < a^3/6 < ulp(a)/2, so r.hi, and cos is RN(0.75 + cm1) + 0.25 with |cm1| < a^2/2 < 2^-55 <
// ulp(0.75)/2, so 1; every term stays normal (a^3 / 5040 >= 2^-199).
//
// Soft-float double (libgcc's ARM __aeabi_dadd/__aeabi_dsub, arm/ieee754-df.S, GCC 12) truncates
// x - y instead of rounding it when the exponents differ by exactly 33 and the difference falls
// into the binade below x's. The two sums of the kernel whose larger operand is a power of two are
// therefore written with 0.75 or 0.375 as the larger operand and the rest added exactly:
// RN(1 + c) = RN(0.75 + c) + 0.25 for -2^-17 <= c <= 0 (both round on the grid 2^-53 of [0.5, 1)
// and the shift by 2^51 grid steps keeps ties-to-even; cos at node 0) and RN(-0.5 + p) =
// RN(-0.375 + p) - 0.125 for 0 <= p <= 2^-20 (grid 2^-54 of [0.25, 0.5); c2 + d^2 (c4 + ...) in
// cos D - 1). Where addition is correctly rounded these are the bits of the plain sums.
//
// The cosine's FastTwoSum error term enters as ct = R - (mc + (hc - C_hi)) instead of
// (-mc - (hc - C_hi)) + R: RN(-a - b) = -RN(a + b) and R + (-F) = R - F, so the same bits.
#ifndef ROTKIT_DETAIL_SINCOS_DOUBLE_HPP
#define ROTKIT_DETAIL_SINCOS_DOUBLE_HPP

#include <cstdint>
#include <type_traits>

#include "../math/sincos_result.hpp"
#include "constants.hpp"
#include "double_word.hpp"
#include "float_bits.hpp"
#include "reduce.hpp"
#include "sincos_table.hpp"

namespace rotkit::detail {

// trig_coefficients<T>: the constants of the sin/cos kernel of T (double here, float in
// detail/sincos_float.hpp); `tiny` is the bound below which sin(r) rounds to r and cos(r) to 1.
template <class T>
struct trig_coefficients;

template <>
struct trig_coefficients<double> {
  // Taylor coefficients of the table kernel's polynomials in |d| <= 1/256 (+ rounding):
  // sin d - d = d^3 (s3 + d^2 (s5 + d^2 s7)), cos d - 1 = d^2 (c2 + d^2 (c4 + d^2 c6)); each
  // coefficient RN(1/n!) (c2 = -1/2 exact). The first omitted terms, d^9/9! and d^8/8!, are below
  // 2^-90 and 2^-79; the coefficients' own rounding (relative 2^-53) is below 2^-79 absolute.
  static constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0;
  static constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0;
  static constexpr double tiny = 0x1p-27;  // below it sin(r) rounds to r and cos(r) to 1
};

// |x| < 2^-27 <=> (bits(x) << 1) < (bits(2^-27) << 1): the shift drops the sign bit.
inline constexpr std::uint64_t trig_tiny_bits = __builtin_bit_cast(std::uint64_t, trig_coefficients<double>::tiny) << 1;

// The kernel's shifters (see sincos_core, which writes them as literals tied to these):
// a + trig_node_shifter rounds a to a multiple of 2^-7, d + trig_split_shifter d to one of 2^-35.
inline constexpr double trig_node_shifter = 0x1.8p45, trig_split_shifter = 0x1.8p17;
// bits(u) - trig_node_index_bias = bits(u) - bits(trig_node_shifter) + 101: the table index k + 101.
inline constexpr std::uint64_t trig_node_index_bias =
    __builtin_bit_cast(std::uint64_t, trig_node_shifter) - (trig_node_count - 1);

// What sincos_core returns: Out = 0 sin, 1 cos (a double), 2 both (a sincos_result<double>).
template <int Out>
using sincos_out_t = std::conditional_t<Out == 2, sincos_result<double>, double>;

template <int Out>
constexpr sincos_out_t<Out> sincos_pick(double s, double c) noexcept {
  if constexpr (Out == 0) {
    return s;
  } else if constexpr (Out == 1) {
    return c;
  } else {
    return {s, c};
  }
}

// sincos_core writes its constants as literals instead of naming them (GCC's constant evaluation
// reads a named constant anew at every use). Each literal is tied to the constant it stands for,
// bit for bit, here.
constexpr bool same_bits_as(double literal, double named) noexcept {
  return __builtin_bit_cast(std::uint64_t, literal) == __builtin_bit_cast(std::uint64_t, named);
}
static_assert(same_bits_as(0x1.45f306dc9c883p-1, constants<double>::two_over_pi) &&
                  same_bits_as(0x1.8p52, round_shifter<double>) &&
                  same_bits_as(0x1.921fb54442dp+0, cody_waite_small_pi_2[0]) &&
                  same_bits_as(-0x1.8469898cc514p-48, cody_waite_small_neg_pi_2_1) &&
                  same_bits_as(0x1.80dc1cd129025p-95, cody_waite_small_pi_2[2]),
              "sincos_core: the Cody-Waite literals are reduce_half_pi's constants");
static_assert(same_bits_as(-0x1.5555555555555p-3, trig_coefficients<double>::s3) &&
                  same_bits_as(0x1.1111111111111p-7, trig_coefficients<double>::s5) &&
                  same_bits_as(-0x1.a01a01a01a01ap-13, trig_coefficients<double>::s7) &&
                  same_bits_as(0x1.5555555555555p-5, trig_coefficients<double>::c4) &&
                  same_bits_as(-0x1.6c16c16c16c17p-10, trig_coefficients<double>::c6) &&
                  same_bits_as(0x1.8p45, trig_node_shifter) && same_bits_as(0x1.8p17, trig_split_shifter),
              "sincos_core: the kernel literals are trig_coefficients<double>'s and the shifters");
static_assert(0x7fffffffffffffffu == abs_mask<double> && 0x3fe921fb54442d18u == pi_4_bits<double> &&
                  0x3e40000000000000u == (trig_tiny_bits >> 1) && 0x4050000000000000u == cody_waite_small_limit_bits &&
                  0x42c7ffffffffff9bu == trig_node_index_bias && 203u == trig_signed_node_count &&
                  101u == trig_node_count - 1,
              "sincos_core: the bit-pattern and index literals are the named thresholds");

template <bool Plain, int Out>
constexpr sincos_out_t<Out> sincos_core(double rh, double rl) noexcept {
  // The quadrant, set by the reductions of the Plain branch (0 otherwise; the Plain = false
  // instantiation never changes it, hence the NOLINT).
  unsigned q = 0;  // NOLINT(misc-const-correctness)
  if constexpr (Plain) {
    // rh = x, rl = 0. |x| <= pi/4 goes to the kernel as it is (a tiny x is its own sine); below
    // 2^6 x is reduced here by reduce_half_pi's Cody-Waite branch (the same expressions, so the
    // same r and quadrant); above, by cody_waite or payne_hanek as in reduce_half_pi. The
    // thresholds are bit-pattern literals (|x| <= pi/4, 2^-27, 2^6; checked above), so no cast of
    // a constant is evaluated per call.
    const std::uint64_t ax = __builtin_bit_cast(std::uint64_t, rh) & 0x7fffffffffffffffu;
    if (ax <= 0x3fe921fb54442d18u) {
      if (ax < 0x3e40000000000000u) return sincos_pick<Out>(rh, 1.0);
    } else if (ax < 0x4050000000000000u) {  // below 2^6: reduce_half_pi's branch for it, see there
      const double kq = (ROTKIT_MUL(rh, 0x1.45f306dc9c883p-1) + 0x1.8p52) - 0x1.8p52,
                   h0 = rh - ROTKIT_MUL(kq, 0x1.921fb54442dp+0), m1 = ROTKIT_MUL(kq, -0x1.8469898cc514p-48),
                   s1 = h0 + m1, l = (m1 - (s1 - h0)) - ROTKIT_MUL(kq, 0x1.80dc1cd129025p-95), s = s1 + l;
      q = static_cast<unsigned>(static_cast<std::int32_t>(kq) & 3), rl = l - (s - s1), rh = s;
    } else if (ax < exponent_mask<double>) {
      const quadrant_reduced<double> red = ax < cody_waite_limit_bits<double> ? cody_waite(rh) : payne_hanek(rh);
      q = red.quadrant, rl = red.r.lo, rh = red.r.hi;
    } else {  // sin and cos of NaN are that NaN, of +-Inf a quiet NaN
      return ax > exponent_mask<double> ? sincos_pick<Out>(rh, rh)
                                        : sincos_pick<Out>(quiet_nan<double>(), quiet_nan<double>());
    }
  } else {
    // A tiny plain argument (no low word): sin x rounds to x (x^2/6 < 2^-56.5 < half the relative
    // spacing) and cos x to 1. A tiny reduced argument keeps its low word: rh alone would be up to
    // 0.58 ULP off (the low word and r^3/6 together can cross a rounding boundary), so it takes the
    // node k = 0 below, whose terms stay normal for every |r| >= 2^-61 that reductions produce.
    if ((__builtin_bit_cast(std::uint64_t, rh) << 1) < trig_tiny_bits &&
        (__builtin_bit_cast(std::uint64_t, rl) << 1) == 0)
      return sincos_pick<Out>(rh, 1.0);
  }
  // a + 0x1.8p45 (trig_node_shifter) rounds a to a multiple of 2^-7 (the ulp of 1.5 * 2^45; the
  // sum stays in that binade for a < 2^44); d + 0x1.8p17 (trig_split_shifter) likewise rounds d
  // to a multiple of 2^-35. Node 0 (C_hi = 1, S_hi = 0) needs no split: there dh = d and dl = 0,
  // so that nothing of a small r (or of its low word) is rounded before the final sum.
  // u - 0x1.8p45 = x_k (k = round(rh * 128), signed: u stays in the binade of the shifter),
  // and the index j = k + 101 is the difference of the bit patterns (two's complement in the
  // unsigned subtraction) plus 101, one subtraction of trig_node_index_bias.
  const double u = rh + 0x1.8p45;
  const std::uint64_t j = __builtin_bit_cast(std::uint64_t, u) - 0x42c7ffffffffff9bu;
  // j <= 202 for every input within the precondition; the clamp keeps any other input inside the
  // table. The node is copied, not referenced: GCC's constant evaluation reads the members of a
  // local object with fewer operations.
  const trig_node n = trig_signed_nodes.v[j < 203u ? j : 101u];
  const double d = rh - (u - 0x1.8p45), dh = j == 101u ? d : (d + 0x1.8p17) - 0x1.8p17, dd = d + rl,
               d2 = ROTKIT_MUL(dd, dd),
               lin = (d - dh) +
                     (rl + ROTKIT_MUL(
                               dd * d2,
                               -0x1.5555555555555p-3 +
                                   ROTKIT_MUL(d2, 0x1.1111111111111p-7 +
                                                      ROTKIT_MUL(d2, -0x1.a01a01a01a01ap-13)))),  // dl + t + sin D - D
      cm1 = ROTKIT_MUL(d2, (-0.375 + ROTKIT_MUL(d2, 0x1.5555555555555p-5 + ROTKIT_MUL(d2, -0x1.6c16c16c16c17p-10))) -
                               0.125),  // cos D - 1, c2 = -0.375 - 0.125
      ms = ROTKIT_MUL(n.cos_hi, dh), hs = n.sin_hi + ms, mc = ROTKIT_MUL(n.sin_hi, dh), hc = n.cos_hi - mc,
               ct = (n.cos_lo + (ROTKIT_MUL(n.cos, cm1) - (ROTKIT_MUL(n.sin_lo, dh) + ROTKIT_MUL(n.sin, lin)))) -
                    (mc + (hc - n.cos_hi));
  if constexpr (Out == 2) {
    const double sn =
                     hs + ((ms - (hs - n.sin_hi)) +
                           (n.sin_lo + (ROTKIT_MUL(n.sin, cm1) + (ROTKIT_MUL(n.cos_lo, dh) + ROTKIT_MUL(n.cos, lin))))),
                 cs = j == 101u ? (0.75 + ct) + 0.25 : hc + ct;  // node 0: hc = 1, ct < 0 (see above)
    switch (q) {                                                 // rotate_quadrant written out
      case 0: return {sn, cs};
      case 1: return {cs, -sn};
      case 2: return {-sn, -cs};
      default: return {-cs, sn};
    }
  } else {
    // cos(r + q pi/2) = sin(r + (q + 1) pi/2). Only the half that is returned is evaluated (the
    // same expressions as above, so the same bits as sincos).
    const unsigned p = q + Out;
    const double v =
        (p & 1u) != 0
            ? (j == 101u ? (0.75 + ct) + 0.25 : hc + ct)
            : hs + ((ms - (hs - n.sin_hi)) +
                    (n.sin_lo + (ROTKIT_MUL(n.sin, cm1) + (ROTKIT_MUL(n.cos_lo, dh) + ROTKIT_MUL(n.cos, lin)))));
    return (p & 2u) != 0 ? -v : v;
  }
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_SINCOS_DOUBLE_HPP
