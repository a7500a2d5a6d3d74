// rotkit/detail/sinf_cr.hpp — correctly rounded float sin, cos and sincos of radians
// (round to nearest-even), constexpr, in two code paths that give the same bits.
//
// sinf_cr<Out, Soft>(x): Out = 0 sin, 1 cos; sincosf_cr<Soft>(x) both. Soft = false is the path for
// targets with double hardware, Soft = true the float-only path (integer and float operations
// only: no double is declared in it, so none can be emitted). Each path is a fast step with a
// rounding test and, where the test fails, the accurate integer step below. sinf_cr_auto / sincosf_cr_auto pick
// Soft = ROTKIT_DETAIL_SOFT_DOUBLE. Constant evaluation gives the same bits on either path, since
// both return the correctly rounded value.
//
// Special values: sin(+-0) = +-0 (exact, no flag), cos(+-0) = 1; NaN gives the same NaN with the
// quiet bit set (a signalling NaN becomes quiet); +-Inf gives the default quiet NaN; no flag is
// raised for NaN or Inf. Exceptions: every finite nonzero input raises FE_INEXACT (all results
// are inexact: sin and cos of a nonzero float are transcendental); FE_UNDERFLOW only for
// subnormal x (sin x = x there, tiny and inexact); nothing else.
//
// ---- Float-only path: fast step ----
// Float operations (with the target's VFMA.F32 where it has one) and 32-bit integer operations.
// Unit roundoff u = 2^-24. Fused multiply-adds (sinf_cr_fma) are rounded once where the target has
// them and twice elsewhere (constant evaluation, x86-64 without FMA); the bound below is for the
// twice-rounded form, the larger. Error-free products (sinf_cr_two_prod) are exact in both forms.
// 1. Reduction: |x| = n pi/128 + t + tl (mod 2 pi), n = 0 .. 255.
//    2^-12 <= |x| < 6: k = round(|x| RN(128/pi)) <= 244 (|x| 128/pi - k| <= 1/2 + 2^-15.2),
//    pi/128 = a1 + a2 + a3 + rho (a1 = RN(pi/128), a2, a3 = RN of the rest, |rho| < 2^-82.4);
//    r1 = |x| - k a1 is exact (a multiple of 2^-30 below 2^-6 in magnitude), k a2 = p2 + p2' exact,
//    r1 - p2 = t + e exact (TwoSum), tl = RN(e - RN(k a3 + p2')). theta = |x| - k pi/128 differs from
//    t + tl by at most 2^-48 |t| + 2^-68.1.
//    |x| >= 6: the integer reduction of the accurate step (below, 1.) gives q and f; n = 64 q + i,
//    i = round(64 f), b = f - i/64 in quarter turns, split into 24-bit pieces c1 2^-24 + c2 2^-48 +
//    c3 2^-72 (exact floats, the bits below 2^-72 dropped), then theta = b (pi/2) with pi/2 = ph +
//    pl + 2^-49.05 and an error-free product: t + tl within 2^-45 |t| + 2^-71.3 of theta.
//    |theta| <= pi/256 (1 + 2^-15.2) =: T. |theta| >= 2^-29.21 when n + 64 Out is a multiple of 64
//    (the closest a float comes to a multiple of pi/2, as in 2. (A) below), so there the reduction
//    error is below 2^-38.9 of the result; elsewhere the result is at least sin(pi/256 - ...) > 2^-6.36
//    and the error is below 2^-45 of it.
// 2. Node: with m = n + 64 Out, quadrant q = m >> 6 and i = m mod 64, sin(m pi/128 + theta) =
//    (-1)^(q>>1) (S cos theta + C sin theta), S = s_js, C = +-s_(64-js), js = i (q even) or 64 - i
//    (q odd, C negated), s_j = sin(j pi/128) tabulated as hi + lo (sinf_cr_fnodes, 2^-48 relative).
//    Y = |result| >= S/2.001 and >= |C theta|/1.0002 for js >= 1; for js = 0, S = 0 and C = +-1.
//    With z = RN(t^2), za = RN(z RN(z/120 - 1/6)) and the coefficients RN(-1/6), RN(1/120), RN(1/24):
//      v  = RN(t za + tl)                      ~ sin(t + tl) - t,
//      cm = RN(z RN(z/24 - 1/2) - RN(t tl))    ~ cos(t + tl) - 1,
//      Ch t = p + p' (exact), Sh + p = s + s' (FastTwoSum, |Sh| >= |p| or Sh = 0),
//      acc = RN(Sh cm + RN(Ch v + RN(Cl t + RN(RN(s' + p') + Sl)))),  (h, l) = FastTwoSum(s, acc),
//    so h + l = s + acc exactly. |t| < 2^-30 (only for js >= 1) takes t = 0 in z, v, cm: the terms
//    dropped are below 2^-59 Y, and the products of the polynomials cannot underflow.
//    Error of h + l, relative to Y (the largest terms; each at most, over all inputs):
//      cm: z's rounding, the inner and the outer one, 2.5 u (t^2/2) S  .......... 2^-35.38
//      acc's last rounding u |acc| (|acc| <= 2^-12.43 Y), and Sh cm's own   ... 2^-36.43 + 2^-36.70
//      Sl cm left out (Sl <= u S), tl t^2/2 left out of v (|tl| <= 2u|t| + 2^-45.7)  2^-36.70 each
//      za (3.3 u of t^3/6), v's and acc's other roundings  ................ 2^-37.6 + 3 x 2^-39.2
//      the reduction (js = 0; 2^-45 elsewhere) ............................ 2^-38.94
//      tables (2^-48), Taylor truncation (theta^6/720, theta^7/5040) ....... below 2^-46
//    in all |h + l - result| < 2^-33.7 Y (with single roundings of the fused operations, 2^-33.9).
//    Measured over every 101st float: 2^-35.0 (twice rounded) and 2^-35.3 (fused).
// 3. Rounding test: h is the correctly rounded result when RN(h + l e) == h, e = 1 + 2^-8 (fused;
//    RN(h + RN(l e)) unfused). With d the distance from h to the float midpoint on l's side
//    (d >= 2^-25 |h|, also where h is a power of 2 and the spacing below it is finer): if the test
//    holds, |l| e (1 - u) <= d, so |result - h| <= d / (e (1 - u)) + 2^-33.7 Y, which is below d
//    because 2^-33.7 Y (1 + 2^-22) < 2^-25 |h| (1 - 1/(e (1 - u))) = 2^-33.006 |h|. Otherwise
//    (1 - 1/e, about 0.39 % of the floats with |x| >= 2^-12; tools/exhaustive --hard-scan) the
//    accurate step below decides.
//
// ---- Float-only path: accurate step (also the double path's) ----
// 1. Reduction, integer (every |x| >= 2^-12). |x| = m 2^e, m < 2^24. With b_i the bits of 2/pi
//    (2/pi = sum b_i 2^-i), W = the 128 bits b_(e-1) .. b_(e+126) as an integer; then
//    |x| 2/pi = m W 2^-126 + tail (mod 4), 0 <= tail < m 2^-126 < 2^-102 (the terms i < e - 1 are
//    multiples of 4). m W is formed from four 24 x 32 -> 56-bit products (UMULL on a Cortex-M4);
//    bits 126, 127 are the quadrant q, bits 30 .. 125 the fraction f of a quarter turn (96 bits),
//    truncated: f_true - f in [0, 2^-96 + 2^-102).
// 2. Node: i = round(32 f) in 0 .. 32, b = f - i/32, |b| <= 1/64. With p = q + Out,
//    sin(pi/2 (p + f)) = (-1)^(p>>1) sin(pi/2 (j/32 + v)), j = i, v = b for p even and
//    j = 32 - i, v = -b for p odd. theta = pi/2 v, |theta| <= pi/128.
//    sin(pi/2 j/32 + theta) = S_j cos theta + C_j sin theta, S_j = sin(pi/2 j/32), C_j = S_(32-j).
//    Three cases, all in unsigned 64-bit fixed point (Qk: units of 2^-k), products through
//    mulhi = floor(a b / 2^64) (exact floor; four 32 x 32 products on a 32-bit core):
//    (C) 1 <= j <= 31: R = S_j - S_j (1 - cos theta) +- C_j |sin theta| in Q64; the result is at
//        least sin(pi/128) > 2^-5.36. Error of R below 1.5 units of 2^-64: S_j, C_j rounded
//        (0.5 each, weighted by cos and |sin|), theta to 3 2^-69 (v's truncation to 2^-70, pi/2
//        to 2^-64 relative, one mulhi), sin theta to 2^-67 (the evaluation and the Taylor term
//        theta^11/11! < 2^-85 left out), 1 - cos theta to 2^-72 (theta^10/10! < 2^-75 left out),
//        the two products and their shifts to Q68 (2^-68 each), the final shift to Q64, rounded
//        (0.5). Bound used: 2 units, i.e. 2^(1 + lz) in the normalised 64-bit significand.
//    (B) j = 32: R = 1 - (1 - cos theta), the rounding of 1 - cos theta from Q74 to Q64 (0.5 unit)
//        and its error (2^-72): bound 2 units.
//    (A) j = 0: sin theta itself, in floating form: |v| normalised from the 96-bit fraction (|v| >=
//        2^-29.86 for every float: the closest a float comes to a multiple of pi/2, J.-M.
//        Muller, "Elementary Functions", ch. 11, and detail/reduce.hpp, so f's truncation is
//        below 2^-66 of v), theta = M pi/2 with M the top 64 bits (2^-63 relative), pi/2 in Q63
//        (2^-64), one mulhi (2^-62 relative); theta to 2^-61.2 relative, 7 units of a significand
//        in [2^63, 2^64); then sin theta = theta (1 - z P(z)), z = theta^2, to 2 more units. Bound
//        used: 12 units, times 2 if the result needs one more normalisation shift.
// 3. Rounding test: the significand normalised to 64 bits keeps 24; the other 40 bits are
//    compared with the midpoint 2^39. If they are within the bound of it the result cannot be
//    rounded from this approximation ("hard"); such inputs would be looked up in sinf_cr_hard.
//    Over all 2^32 floats the test fails for none, for sin and for cos (tools/exhaustive
//    --hard-scan), so the list is empty: every result of this path is decided by its test.
//
// ---- Double path ----
// 1. x 32/pi = n + f, |f| <= 0.50005, in double. 2^-12 <= |x| < 2^10: u1 = x k1 exact (k1 = 32/pi
//    truncated to 29 bits), n = round(u1), f = (u1 - n) + x RN(32/pi - k1): f to 2^-52 relative
//    plus |x| 2^-78 <= 2^-68 absolute. 2^10 <= |x| < 2^20: the same with 32/pi in three pieces (two
//    exact products): 2^-52 relative plus 2^-86. Above: the integer reduction of the float-only
//    path, the fraction converted as (double)(64 signed bits) 2^-60 + (double)(32 bits) 2^-92:
//    2^-52 relative plus 2^-92. Every float has |f| >= 2^-25.85 (|x - k pi/2| >= 2^-29.21 for
//    every float and k, detail/reduce.hpp), so f is within 2^-51.9 of its value, relatively.
// 2. sin((pi/32)(n + f)) = S + (C a1 f + C a3 f^3 + C a5 f^5) + (S b2 f^2 + S b4 f^4), with S, C
//    = RN(sin, cos (k pi/32)), k = n mod 64 (+ 16 for cos), the products tabulated per node
//    (sinf_cr_dtable), a_i = RN((pi/32)^i / i!) with sign (Taylor), b2, b4 minimax for cos((pi/32)f)
//    - 1 on |f| <= 0.50005 (tools/gen_sinf_cr/remez_cos.py: error below 2^-40.28). Truncation: the
//    odd part leaves C (pi/32)^7 f^7 / 7! < 2^-42.7 (at most 2^-38.4 of the result when S = 0), the
//    even part S 2^-40.28, and |S| <= 2 |result| for every node with S != 0, |result| >= 2^-4.35
//    there: 2^-37.8 relative in all. The roundings (f, the tabulated products, the Estrin
//    evaluation, the two final sums) stay below 2^-49 relative. Bound: 2^-37.7 relative.
// 3. Rounding test with 2^-36 relative (factor 3.2 above the bound): if the 29 bits of the double y
//    below float's rounding position are within 2^17 of the midpoint 2^28, the accurate step's
//    result is returned instead (2^-11.9 of all floats: 1152142 for sin, 1147356 for cos, counted
//    by tools/exhaustive --hard-scan). sincos evaluates the same two polynomials once, without the
//    products by S and C tabulated (same truncation, roundings below 2^-49), and the same test.
#ifndef ROTKIT_DETAIL_SINF_CR_HPP
#define ROTKIT_DETAIL_SINF_CR_HPP

#include <cstdint>

#include "constants.hpp"
#include "double_word.hpp"
#include "fence.hpp"

// ROTKIT_DETAIL_SOFT_DOUBLE: double arithmetic is done in software on this target (32-bit Arm
// without a double-precision FPU, RISC-V without the D extension), so float functions take the
// float-only path. Internal; may be predefined to 0 or 1 to choose a path.
#if !defined(ROTKIT_DETAIL_SOFT_DOUBLE)
#if (defined(__arm__) && !defined(__aarch64__) && (!defined(__ARM_FP) || (__ARM_FP & 8) == 0)) || \
    (defined(__riscv) && (!defined(__riscv_flen) || __riscv_flen < 64))
#define ROTKIT_DETAIL_SOFT_DOUBLE 1
#else
#define ROTKIT_DETAIL_SOFT_DOUBLE 0
#endif
#endif

// Internal: forces inlining of the float-only path's helpers, which GCC keeps out of line at -Os.
#if defined(__GNUC__) || defined(__clang__)
#define ROTKIT_DETAIL_SINF_CR_INLINE __attribute__((always_inline)) inline
#else
#define ROTKIT_DETAIL_SINF_CR_INLINE inline
#endif

namespace rotkit::detail {

struct sincosf_cr_result {
  float sin;
  float cos;
};

// ROTKIT_DETAIL_SINF_CR_NO_INT128 (internal, for tests): the 32-bit form of sinf_cr_mulhi on a
// host that has a 128-bit integer type (the form a 32-bit core such as the Cortex-M4 compiles).
#if defined(__SIZEOF_INT128__) && !defined(ROTKIT_DETAIL_SINF_CR_NO_INT128)
#define ROTKIT_DETAIL_SINF_CR_INT128 1
__extension__ typedef unsigned __int128 sinf_cr_u128;
#endif

// floor(a b / 2^64), exact in both forms.
constexpr std::uint64_t sinf_cr_mulhi(std::uint64_t a, std::uint64_t b) noexcept {
#if defined(ROTKIT_DETAIL_SINF_CR_INT128)
  return static_cast<std::uint64_t>((static_cast<sinf_cr_u128>(a) * b) >> 64);
#else
  const std::uint64_t al = a & 0xffffffffu, ah = a >> 32, bl = b & 0xffffffffu, bh = b >> 32;
  const std::uint64_t ll = al * bl, lh = al * bh, hl = ah * bl;
  const std::uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  return ah * bh + (lh >> 32) + (hl >> 32) + (mid >> 32);
#endif
}

// two_over_pi_bits (limb k = bits 32k + 1 .. 32k + 32 of 2/pi) preceded by two zero limbs: bit i
// of 2/pi is bit i + 63 of this array, counted from the top of limb 0, for every i >= -63.
struct sinf_cr_limbs_t {
  std::uint32_t v[12];
};
inline constexpr sinf_cr_limbs_t sinf_cr_limbs = [] {
  sinf_cr_limbs_t t{};
  for (int k = 2; k < 12; ++k) t.v[k] = two_over_pi_bits[k - 2];
  return t;
}();

// sin((pi/2) k/32) 2^64 rounded to nearest, k = 0 .. 31 (tools/gen_sinf_cr/run.sh, MPFR);
// cos((pi/2) j/32) = sin((pi/2) (32 - j)/32) is entry 32 - j.
inline constexpr std::uint64_t sinf_cr_nodes[32] = {
    0x0000000000000000u, 0x0c8fb2f886ec09f3u, 0x1917a6bc29b42be2u, 0x259020dd1cc27445u, 0x31f17078d34c156du,
    0x3e33f2f642be355fu, 0x4a5018bb567c16a3u, 0x563e69d6ac7f73f8u, 0x61f78a9abaa58b47u, 0x6d744027857300aeu,
    0x78ad74e01bd8ec78u, 0x839c3cc917ff6cb5u, 0x8e39d9cd73464365u, 0x987fbfe70b81a708u, 0xa267992848eeb0c0u,
    0xabeb49a46764fd15u, 0xb504f333f9de6484u, 0xbdaef913557d76f1u, 0xc5e40358a8ba05a7u, 0xcd9f023f9c3a059eu,
    0xd4db3148750d181au, 0xdb941a28cb71ec87u, 0xe1c5978c05ed8692u, 0xe76bd7a1e63b9786u, 0xec835e79946a3145u,
    0xf1090827b43725fdu, 0xf4fa0ab6316ed2ecu, 0xf853f7dc9186b953u, 0xfb14be7fbae58156u, 0xfd3aabf84528b50cu,
    0xfec46d1e89292cf0u, 0xffb10f1bcb6bef1du};
// pi/2 2^63 and 1/n! 2^k, rounded to nearest (same tool): the Q formats of the polynomials below.
inline constexpr std::uint64_t sinf_cr_pi_2_q63 = 0xc90fdaa22168c235u;
inline constexpr std::uint64_t sinf_cr_f3_q66 = 0xaaaaaaaaaaaaaaabu, sinf_cr_f5_q56 = 0x0002222222222222u,
                               sinf_cr_f7_q46 = 0x0000000340340340u, sinf_cr_f9_q36 = 0x000000000002e3bcu,
                               sinf_cr_f4_q68 = 0xaaaaaaaaaaaaaaabu, sinf_cr_f6_q58 = 0x00016c16c16c16c1u,
                               sinf_cr_f8_q48 = 0x00000001a01a01a0u;

// The fraction of a quarter turn of |x| 2/pi (96 bits, truncated) and the quadrant.
struct sinf_cr_frac {
  std::uint32_t f2, f1, f0;
  unsigned q;
};

// ax = bits of |x|, 2^-12 <= |x| < Inf (so x is normal, biased exponent E in [115, 254]).
constexpr sinf_cr_frac sinf_cr_reduce(std::uint32_t ax) noexcept {
  const std::uint32_t E = ax >> 23;
  const std::uint64_t m = (ax & 0x7fffffu) | 0x800000u;
  // W starts at bit i0 = e - 1 = E - 151 of 2/pi, bit g0 = E - 88 in [27, 166] of sinf_cr_limbs.
  const std::uint32_t g0 = E - 88u, J = g0 >> 5, sh = g0 & 31u;
  // 32 bits of the array from bit g0 + 32 k (J + k + 1 <= 10); the second limb's part shifted in two
  // steps, so that sh = 0 shifts by at most 31.
  const std::uint32_t* const v = sinf_cr_limbs.v + J;
  const std::uint32_t v0 = v[0], v1 = v[1], v2 = v[2], v3 = v[3], v4 = v[4];
  const std::uint64_t w0 = (v0 << sh) | ((v1 >> 1) >> (31u - sh)), w1 = (v1 << sh) | ((v2 >> 1) >> (31u - sh)),
                      w2 = (v2 << sh) | ((v3 >> 1) >> (31u - sh)), w3 = (v3 << sh) | ((v4 >> 1) >> (31u - sh));
  const std::uint64_t p3 = m * w0, p2 = m * w1, p1 = m * w2, p0 = m * w3;
  const std::uint64_t t1 = (p0 >> 32) + (p1 & 0xffffffffu), t2 = (p1 >> 32) + (p2 & 0xffffffffu) + (t1 >> 32);
  const std::uint32_t l3 = static_cast<std::uint32_t>((p2 >> 32) + p3 + (t2 >> 32)),
                      l2 = static_cast<std::uint32_t>(t2), l1 = static_cast<std::uint32_t>(t1),
                      l0 = static_cast<std::uint32_t>(p0);
  return {(l3 << 2) | (l2 >> 30), (l2 << 2) | (l1 >> 30), (l1 << 2) | (l0 >> 30), l3 >> 30};
}

// 1/6 - z/120 + z^2/5040 - z^3/362880 in Q66, z in Q74 (z <= 2^-10.7).
constexpr std::uint64_t sinf_cr_sin_poly(std::uint64_t z) noexcept {
  return sinf_cr_f3_q66 -
         sinf_cr_mulhi(z, sinf_cr_f5_q56 - sinf_cr_mulhi(z, sinf_cr_f7_q46 - sinf_cr_mulhi(z, sinf_cr_f9_q36)));
}
// 1 - cos theta = z/2 - z^2/24 + z^3/720 - z^4/40320 in Q74, z = theta^2 in Q74.
constexpr std::uint64_t sinf_cr_cos_m1(std::uint64_t z) noexcept {
  const std::uint64_t g =
      sinf_cr_mulhi(z, sinf_cr_f4_q68 - sinf_cr_mulhi(z, sinf_cr_f6_q58 - sinf_cr_mulhi(z, sinf_cr_f8_q48)));  // Q78
  return (z >> 1) - (sinf_cr_mulhi(z, g) >> 14);
}

// Float bits from a significand mn normalised to [2^63, 2^64): base = biased exponent - 1. Sets
// hard when the 40 dropped bits are within e of their midpoint.
constexpr std::uint32_t sinf_cr_round(std::uint64_t mn, std::uint32_t base, std::uint64_t e, bool& hard) noexcept {
  const std::uint64_t rest = mn & 0xffffffffffu;
  hard = rest + e - 0x8000000000u <= 2 * e;
  return (base << 23) + static_cast<std::uint32_t>(mn >> 40) + static_cast<std::uint32_t>(rest >> 39);
}

// Bits of sin(pi/2 (q + Out + f)) (sign included), f and q from sinf_cr_reduce; hard as above.
template <int Out>
constexpr std::uint32_t sinf_cr_kernel(const sinf_cr_frac& r, bool& hard) noexcept {
  const std::uint32_t i = ((r.f2 >> 26) + 1u) >> 1;  // round(32 f), 0 .. 32
  const std::uint32_t d2 = r.f2 - (i << 27);         // b's top limb, two's complement (mod 2^32)
  const std::uint32_t p = r.q + static_cast<std::uint32_t>(Out), odd = p & 1u;
  const std::uint32_t j = odd != 0 ? 32u - i : i;
  const std::uint32_t bneg = d2 >> 31, vneg = bneg ^ odd;
  std::uint32_t sign = (p & 2u) << 30;
  // |b| 2^96 = a2:a1:a0.
  const std::uint64_t lo = (std::uint64_t{r.f1} << 32) | r.f0, alo = bneg != 0 ? 0u - lo : lo;
  const std::uint32_t a2 = bneg != 0 ? ~d2 + (lo == 0 ? 1u : 0u) : d2, a1 = static_cast<std::uint32_t>(alo >> 32),
                      a0 = static_cast<std::uint32_t>(alo);
  if (j == 0) {                        // (A): sin theta in floating form; a2 >= 4 for every float (|v| >= 2^-29.86)
    const int lz = __builtin_clz(a2);  // 6 .. 29
    const std::uint64_t mm = ((((std::uint64_t{a2} << 32) | a1) << lz) | (a0 >> (32 - lz)));
    const std::uint64_t ta = sinf_cr_mulhi(mm, sinf_cr_pi_2_q63);  // theta 2^(63 + lz), in [2^62, 2^64)
    const int s = static_cast<int>(1u - static_cast<std::uint32_t>(ta >> 63));
    const std::uint64_t tn = ta << s;
    const int ea = lz + s;  // theta = tn 2^-(63 + ea)
    const std::uint64_t z = sinf_cr_mulhi(tn, tn) >> (2 * ea - 12);
    const std::uint64_t rr = tn - (sinf_cr_mulhi(tn, sinf_cr_mulhi(z, sinf_cr_sin_poly(z))) >> 12);
    const int l = static_cast<int>(1u - static_cast<std::uint32_t>(rr >> 63));
    sign ^= vneg << 31;
    return sign | sinf_cr_round(rr << l, static_cast<std::uint32_t>(126 - ea - l), std::uint64_t{12} << l, hard);
  }
  const std::uint64_t vn = ((((std::uint64_t{a2} << 32) | a1) << 6) | (a0 >> 26));  // |v| in Q70
  const std::uint64_t th = sinf_cr_mulhi(vn, sinf_cr_pi_2_q63);                     // |theta| in Q69
  const std::uint64_t z = sinf_cr_mulhi(th, th);                                    // theta^2 in Q74
  const std::uint64_t dm = sinf_cr_cos_m1(z);                                       // 1 - cos theta, Q74
  if (j == 32) {                                                                    // (B): cos theta
    return sign | sinf_cr_round(0u - ((dm + 512u) >> 10), 125u, 2u, hard);
  }
  // (C)
  const std::uint64_t st = th - (sinf_cr_mulhi(sinf_cr_mulhi(th, z), sinf_cr_sin_poly(z)) >> 12);  // |sin theta|, Q69
  const std::uint64_t sj = sinf_cr_nodes[j], cj = sinf_cr_nodes[32 - j];
  const std::int64_t cs = static_cast<std::int64_t>(sinf_cr_mulhi(cj, st) >> 1);  // Q68
  const std::int64_t sd = static_cast<std::int64_t>(sinf_cr_mulhi(sj, dm) >> 6);  // Q68
  const std::int64_t corr = (vneg != 0 ? -cs : cs) - sd;
  const std::uint64_t rr = sj + static_cast<std::uint64_t>((corr + 8) >> 4);
  const int lz = __builtin_clzll(rr);  // 0 .. 5
  return sign | sinf_cr_round(rr << lz, static_cast<std::uint32_t>(125 - lz), std::uint64_t{2} << lz, hard);
}

// Inputs where the accurate step's rounding test fails, with their correctly rounded results:
// {bits of |x|, bits of the result for |x|} (sin: odd, so the sign of x is applied after). There
// are none (tools/exhaustive --hard-scan over every float); the entry {0, 0} (x = 0 never gets
// here) keeps the arrays non-empty, and the lookup in place for a kernel change that needs it.
struct sinf_cr_exception {
  std::uint32_t x, r;
};
inline constexpr sinf_cr_exception sinf_cr_hard[2][1] = {{{0u, 0u}}, {{0u, 0u}}};

template <int Out>
constexpr std::uint32_t sinf_cr_lookup(std::uint32_t ax, std::uint32_t guess) noexcept {
  for (const sinf_cr_exception& e : sinf_cr_hard[Out]) {
    if (e.x == ax) return e.r;
  }
  return guess;
}

// Below 2^-12: RN(sin x) = x and RN(cos x) = 1 (|sin x - x| < |x|^3/6 and 1 - cos x < x^2/2 are
// below half the spacing next to the result), returned with FE_INEXACT raised and nothing else
// for a normal x: x 2^64 + 2^-100 rounds back to x 2^64 (2^-100 is below half its ULP), and the
// product by 2^-64 is exact. A subnormal x raises underflow and inexact (x 2^-30 rounds to 0).
template <int Out>
constexpr float sinf_cr_tiny(float x, std::uint32_t ax) noexcept {
  if constexpr (Out == 1) {
    return 1.0f - __builtin_bit_cast(float, 0x30800000u | (ax & 1u));  // 1 - 2^-30 (1 + ...) rounds to 1
  } else {
    if (ax >= 0x00800000u) return ROTKIT_MUL(ROTKIT_MUL(x, 0x1p64f) + 0x1p-100f, 0x1p-64f);
    if (ax == 0) return x;
    return x - ROTKIT_MUL(x, 0x1p-30f);
  }
}

constexpr float sinf_cr_nan(std::uint32_t ux, std::uint32_t ax) noexcept {
  return __builtin_bit_cast(float, ax > 0x7f800000u ? ux | 0x00400000u : 0x7fc00000u);
}

// The float-only evaluation of a finite x with |x| >= 2^-12: bits of the result, and whether the
// rounding test failed (before the exception list).
template <int Out>
constexpr std::uint32_t sinf_cr_soft_bits(std::uint32_t ux, bool& hard) noexcept {
  const std::uint32_t ax = ux & 0x7fffffffu;
  std::uint32_t b = sinf_cr_kernel<Out>(sinf_cr_reduce(ax), hard);
  if (hard) b = sinf_cr_lookup<Out>(ax, b);
  return Out == 0 ? b ^ (ux & 0x80000000u) : b;
}

// ---- the double path ----
struct sinf_cr_dbl {
  // 32/pi = k1 + k2 + k3: k1 on the grid 2^-25 and k2 on 2^-54, each of at most 29 bits, k3 = RN of
  // the rest; k2r = RN(32/pi - k1); RN(pi/2) (tools/gen_sinf_cr/run.sh, MPFR).
  static constexpr double k1 = 0x1.45f306dp+3, k2 = 0x1.9391054p-26, k3 = 0x1.4fe13abe8fa9ap-55,
                          k2r = 0x1.9391054a7f09dp-26;
  static constexpr double pi_2 = 0x1.921fb54442d18p+0;
  // sin((pi/32) f) = a1 f + a3 f^3 + a5 f^5 + ...: RN((pi/32)^k / k!) with its sign (same tool);
  // the first term left out, (pi/32)^7 f^7 / 7!, is below 2^-42.7 and 2^-38.4 of sin((pi/32) f).
  // cos((pi/32) f) - 1 ~ b2 f^2 + b4 f^4: minimax for the absolute error on |f| <= 0.50005, below
  // 2^-40.28 with these coefficients (tools/gen_sinf_cr/remez_cos.py).
  static constexpr double a1 = 0x1.921fb54442d18p-4, a3 = -0x1.4abbce625be53p-13, a5 = 0x1.466bc6775aae2p-24;
  static constexpr double b2 = -0x1.3bd3cc7711148p-8, b4 = 0x1.03ba80828289ap-18;
  static constexpr double n32_over_pi = 0x1.45f306dc9c883p+3;  // RN(32/pi)
};
// RN(sin(k pi/32)), k = 0 .. 63 (sin 0 = sin pi = 0 exactly; tools/gen_sinf_cr/run.sh, MPFR).
inline constexpr double sinf_cr_dnodes[64] = {0x0p+0,
                                              0x1.917a6bc29b42cp-4,
                                              0x1.8f8b83c69a60bp-3,
                                              0x1.294062ed59f06p-2,
                                              0x1.87de2a6aea963p-2,
                                              0x1.e2b5d3806f63bp-2,
                                              0x1.1c73b39ae68c8p-1,
                                              0x1.44cf325091dd6p-1,
                                              0x1.6a09e667f3bcdp-1,
                                              0x1.8bc806b151741p-1,
                                              0x1.a9b66290ea1a3p-1,
                                              0x1.c38b2f180bdb1p-1,
                                              0x1.d906bcf328d46p-1,
                                              0x1.e9f4156c62ddap-1,
                                              0x1.f6297cff75cbp-1,
                                              0x1.fd88da3d12526p-1,
                                              0x1p+0,
                                              0x1.fd88da3d12526p-1,
                                              0x1.f6297cff75cbp-1,
                                              0x1.e9f4156c62ddap-1,
                                              0x1.d906bcf328d46p-1,
                                              0x1.c38b2f180bdb1p-1,
                                              0x1.a9b66290ea1a3p-1,
                                              0x1.8bc806b151741p-1,
                                              0x1.6a09e667f3bcdp-1,
                                              0x1.44cf325091dd6p-1,
                                              0x1.1c73b39ae68c8p-1,
                                              0x1.e2b5d3806f63bp-2,
                                              0x1.87de2a6aea963p-2,
                                              0x1.294062ed59f06p-2,
                                              0x1.8f8b83c69a60bp-3,
                                              0x1.917a6bc29b42cp-4,
                                              0x0p+0,
                                              -0x1.917a6bc29b42cp-4,
                                              -0x1.8f8b83c69a60bp-3,
                                              -0x1.294062ed59f06p-2,
                                              -0x1.87de2a6aea963p-2,
                                              -0x1.e2b5d3806f63bp-2,
                                              -0x1.1c73b39ae68c8p-1,
                                              -0x1.44cf325091dd6p-1,
                                              -0x1.6a09e667f3bcdp-1,
                                              -0x1.8bc806b151741p-1,
                                              -0x1.a9b66290ea1a3p-1,
                                              -0x1.c38b2f180bdb1p-1,
                                              -0x1.d906bcf328d46p-1,
                                              -0x1.e9f4156c62ddap-1,
                                              -0x1.f6297cff75cbp-1,
                                              -0x1.fd88da3d12526p-1,
                                              -0x1p+0,
                                              -0x1.fd88da3d12526p-1,
                                              -0x1.f6297cff75cbp-1,
                                              -0x1.e9f4156c62ddap-1,
                                              -0x1.d906bcf328d46p-1,
                                              -0x1.c38b2f180bdb1p-1,
                                              -0x1.a9b66290ea1a3p-1,
                                              -0x1.8bc806b151741p-1,
                                              -0x1.6a09e667f3bcdp-1,
                                              -0x1.44cf325091dd6p-1,
                                              -0x1.1c73b39ae68c8p-1,
                                              -0x1.e2b5d3806f63bp-2,
                                              -0x1.87de2a6aea963p-2,
                                              -0x1.294062ed59f06p-2,
                                              -0x1.8f8b83c69a60bp-3,
                                              -0x1.917a6bc29b42cp-4};

// Per node k, sin((pi/32)(k + f)) ~ S + C a1 f + S b2 f^2 + C a3 f^3 + S b4 f^4 + C a5 f^5,
// S = sin(k pi/32), C = cos(k pi/32) = sin((k + 16) pi/32): the products, each rounded.
struct sinf_cr_dnode {
  double s, t1, t2, t3, t4, t5;
};
struct sinf_cr_dnode_table {
  sinf_cr_dnode v[64];
};
inline constexpr sinf_cr_dnode_table sinf_cr_dtable = [] {
  using k = sinf_cr_dbl;
  sinf_cr_dnode_table t{};
  for (unsigned i = 0; i < 64; ++i) {
    const double sn = sinf_cr_dnodes[i], cn = sinf_cr_dnodes[(i + 16u) & 63u];
    t.v[i] = {sn, cn * k::a1, sn * k::b2, cn * k::a3, sn * k::b4, cn * k::a5};
  }
  return t;
}();

// x (32/pi) = n + f, |f| <= 1/2 (plus rounding), for finite |x| >= 2^-12: f in double (see the top),
// n mod 64.
struct sinf_cr_dred {
  double f;
  unsigned n;
};
// 2^-12 <= |x| < 2^10: u1 = x k1 exact (24 + 29 bits), n = round(u1) (the shifter), u1 - n exact,
// x k2r rounded: f to 2^-52 relative plus |x| 2^-78 absolute; |f| <= 1/2 + |x| (32/pi - k1) <
// 0.500025.
constexpr sinf_cr_dred sinf_cr_dreduce_small(float x) noexcept {
  using k = sinf_cr_dbl;
  const double xd = static_cast<double>(x), u1 = ROTKIT_MUL(xd, k::k1), sh = u1 + 0x1.8p52, n = sh - 0x1.8p52;
  return {(u1 - n) + ROTKIT_MUL(xd, k::k2r), static_cast<unsigned>(__builtin_bit_cast(std::uint64_t, sh)) & 63u};
}
// 2^10 <= |x| < Inf.
constexpr sinf_cr_dred sinf_cr_dreduce_large(float x, std::uint32_t ax) noexcept {
  using k = sinf_cr_dbl;
  if (ax < 0x49800000u) {
    // Below 2^20: x k2 is exact too; f to 2^-52 relative plus 2^-86 absolute. n is rounded from
    // x RN(32/pi), so that |f| <= 1/2 + 2^-29 (u1 alone would leave |x| (32/pi - k1) < 2^-5.3
    // more); u1 - n is still exact (|u1 - n| < 1, u1 >= 1).
    const double xd = static_cast<double>(x), sh = ROTKIT_MUL(xd, k::n32_over_pi) + 0x1.8p52, n = sh - 0x1.8p52;
    return {((ROTKIT_MUL(xd, k::k1) - n) + ROTKIT_MUL(xd, k::k2)) + ROTKIT_MUL(xd, k::k3),
            static_cast<unsigned>(__builtin_bit_cast(std::uint64_t, sh)) & 63u};
  }
  const sinf_cr_frac fr = sinf_cr_reduce(ax);
  // i = round(16 fr) (fr in quarter turns); 16 fr - i as the signed 64 bits top 2^-60 plus f0 2^-92.
  const std::uint32_t i = ((fr.f2 >> 27) + 1u) >> 1;
  const std::uint64_t top = ((std::uint64_t{fr.f2} << 32) | fr.f1) - (std::uint64_t{i} << 60);
  const double f = ROTKIT_MUL(static_cast<double>(static_cast<std::int64_t>(top)), 0x1p-60) +
                   ROTKIT_MUL(static_cast<double>(fr.f0), 0x1p-92);
  const unsigned n = (16u * fr.q + i) & 63u;
  return x < 0 ? sinf_cr_dred{-f, (64u - n) & 63u} : sinf_cr_dred{f, n};
}

// sin((pi/32)(n + f)) for Out = 0, cos for Out = 1 (node n + 16): the node's polynomial in f,
// odd and even parts (Estrin).
template <int Out>
constexpr double sinf_cr_dpoly(double f, double z, unsigned n) noexcept {
  const sinf_cr_dnode& t = sinf_cr_dtable.v[(n + 16u * static_cast<unsigned>(Out)) & 63u];
  const double o = t.t1 + ROTKIT_MUL(z, t.t3 + ROTKIT_MUL(z, t.t5)), e = t.t2 + ROTKIT_MUL(z, t.t4);
  return t.s + (ROTKIT_MUL(f, o) + ROTKIT_MUL(z, e));
}

// True when y is within 2^17 ULP (2^-36 relative) of a float midpoint: the 29 bits of y below
// float's rounding position within 2^17 of 2^28.
constexpr bool sinf_cr_dhard(double y) noexcept {
  return ((__builtin_bit_cast(std::uint64_t, y) + (0x20000u - 0x10000000u)) & 0x1fffffffu) <= 0x40000u;
}

// The accurate step (integer) behind the rounding tests of the double path (about 2^-12 of the
// inputs) and of the float-only fast step (about 2^-8): out of line at run time, so that the fast
// paths keep their registers.
template <int Out>
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline, cold))
#endif
constexpr float
sinf_cr_soft_slow(std::uint32_t ux) noexcept {
  bool hard = false;
  return __builtin_bit_cast(float, sinf_cr_soft_bits<Out>(ux, hard)) + 0x1p-100f;
}

// |x| < 2^-12, |x| >= 2^10, NaN and Inf: out of line at run time, so that the common range is one
// compare and keeps its registers.
template <int Out>
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
constexpr float
sinf_cr_host_rare(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if (ax < 0x39800000u) return sinf_cr_tiny<Out>(x, ax);
  if (ax >= 0x7f800000u) return sinf_cr_nan(ux, ax);
  const sinf_cr_dred red = sinf_cr_dreduce_large(x, ax);
  const double y = sinf_cr_dpoly<Out>(red.f, ROTKIT_MUL(red.f, red.f), red.n);
  return sinf_cr_dhard(y) ? sinf_cr_soft_slow<Out>(ux) : static_cast<float>(y);
}

template <int Out>
constexpr float sinf_cr_host(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x);
  // 2^-12 <= |x| < 2^10 in one unsigned compare.
  if ((ux & 0x7fffffffu) - 0x39800000u >= 0x44800000u - 0x39800000u) return sinf_cr_host_rare<Out>(x);
  const sinf_cr_dred red = sinf_cr_dreduce_small(x);
  const double y = sinf_cr_dpoly<Out>(red.f, ROTKIT_MUL(red.f, red.f), red.n);
  return sinf_cr_dhard(y) ? sinf_cr_soft_slow<Out>(ux) : static_cast<float>(y);
}

// ---- the float-only fast path (see the top) ----
// RN(a b + c), fused where the target has a float FMA in hardware and rounded twice elsewhere
// (constant evaluation included): the bounds of the fast path hold for both forms.
ROTKIT_DETAIL_SINF_CR_INLINE constexpr float sinf_cr_fma(float a, float b, float c) noexcept {
#if defined(ROTKIT_DETAIL_FAST_FMAF)
  if (!__builtin_is_constant_evaluated()) return __builtin_fmaf(a, b, c);
#endif
  return ROTKIT_MUL(a, b) + c;
}
// a b = hi + lo exactly (no underflow in the operands used here): the fused error term, or
// Dekker's product; the same two floats either way.
ROTKIT_DETAIL_SINF_CR_INLINE constexpr dword<float> sinf_cr_two_prod(float a, float b) noexcept {
#if defined(ROTKIT_DETAIL_FAST_FMAF)
  if (!__builtin_is_constant_evaluated()) {
    const float p = ROTKIT_MUL(a, b);
    return {p, __builtin_fmaf(a, b, -p)};
  }
#endif
  return two_prod(a, b);
}
// a - b c for a value that is representable (so exact): fused, or a - RN(b c) (exact, see
// sinf_cr_freduce) minus the product's error term.
ROTKIT_DETAIL_SINF_CR_INLINE constexpr float sinf_cr_exact_fms(float a, float b, float c) noexcept {
#if defined(ROTKIT_DETAIL_FAST_FMAF)
  if (!__builtin_is_constant_evaluated()) return __builtin_fmaf(-b, c, a);
#endif
  const dword<float> p = two_prod(b, c);
  return (a - p.hi) - p.lo;
}

struct sinf_cr_flt {
  // pi/128 = a1 + a2 + a3 + 2^-82.4 (a1 = RN(pi/128), a2, a3 = RN of the rest); RN(128/pi); pi/2 =
  // ph + pl + 2^-49.05 (tools/gen_sinf_cr/run.sh, MPFR).
  static constexpr float a1 = 0x1.921fb6p-6f, a2 = -0x1.777a5cp-31f, a3 = -0x1.ee59dap-56f, k128_pi = 0x1.45f306p+5f;
  static constexpr float ph = 0x1.921fb6p+0f, pl = -0x1.777a5cp-25f;
  // RN(-1/6), RN(1/120), RN(1/24).
  static constexpr float s3 = -0x1.555556p-3f, s5 = 0x1.111112p-7f, c4 = 0x1.555556p-5f;
  // The rounding test's factor (see the top).
  static constexpr float e = 0x1.01p+0f;
};
// {RN(v), RN(v - RN(v))}, v = sin(j pi/128), j = 0 .. 64 (tools/gen_sinf_cr/run.sh, MPFR).
struct sinf_cr_fnode {
  float hi, lo;
};
inline constexpr sinf_cr_fnode sinf_cr_fnodes[65] = {{0x0p+0f, 0x0p+0f},
                                                     {0x1.92156p-6f, -0x1.0b933p-31f},
                                                     {0x1.91f66p-5f, -0x1.de44fep-30f},
                                                     {0x1.2d520ap-4f, -0x1.a63cc2p-29f},
                                                     {0x1.917a6cp-4f, -0x1.eb25eap-31f},
                                                     {0x1.f564e6p-4f, -0x1.2ad19ep-29f},
                                                     {0x1.2c8106p-3f, 0x1.d1cc28p-28f},
                                                     {0x1.5e2144p-3f, 0x1.22cff2p-29f},
                                                     {0x1.8f8b84p-3f, -0x1.cb2cfap-30f},
                                                     {0x1.c0b826p-3f, 0x1.4fc9ecp-28f},
                                                     {0x1.f19f98p-3f, -0x1.37a83ap-29f},
                                                     {0x1.111d26p-2f, 0x1.58fb3cp-29f},
                                                     {0x1.294062p-2f, 0x1.dab3ep-27f},
                                                     {0x1.4135cap-2f, -0x1.7d134p-27f},
                                                     {0x1.58f9a8p-2f, -0x1.4a9c04p-27f},
                                                     {0x1.708854p-2f, -0x1.e0b74cp-27f},
                                                     {0x1.87de2ap-2f, 0x1.abaa58p-28f},
                                                     {0x1.9ef794p-2f, 0x1.d476c6p-29f},
                                                     {0x1.b5d1p-2f, 0x1.3c2b98p-27f},
                                                     {0x1.cc66eap-2f, -0x1.b38ee8p-28f},
                                                     {0x1.e2b5d4p-2f, -0x1.fe4272p-28f},
                                                     {0x1.f8ba4ep-2f, -0x1.01d952p-28f},
                                                     {0x1.07387ap-1f, -0x1.b74004p-27f},
                                                     {0x1.11eb36p-1f, -0x1.7c969cp-26f},
                                                     {0x1.1c73b4p-1f, -0x1.9465cep-27f},
                                                     {0x1.26d054p-1f, 0x1.9ba25cp-26f},
                                                     {0x1.30ff8p-1f, -0x1.8f47e6p-28f},
                                                     {0x1.3affa2p-1f, 0x1.240a18p-26f},
                                                     {0x1.44cf32p-1f, 0x1.424776p-27f},
                                                     {0x1.4e6cacp-1f, -0x1.070686p-27f},
                                                     {0x1.57d694p-1f, -0x1.6e626cp-26f},
                                                     {0x1.610b76p-1f, -0x1.5c5a64p-26f},
                                                     {0x1.6a09e6p-1f, 0x1.9fcef4p-27f},
                                                     {0x1.72d084p-1f, -0x1.02000ep-26f},
                                                     {0x1.7b5df2p-1f, 0x1.3557d8p-28f},
                                                     {0x1.83b0ep-1f, 0x1.7ff2eep-26f},
                                                     {0x1.8bc806p-1f, 0x1.62a2e8p-26f},
                                                     {0x1.93a224p-1f, 0x1.324c8p-26f},
                                                     {0x1.9b3e04p-1f, 0x1.fce1dp-27f},
                                                     {0x1.a29a7ap-1f, 0x1.189e08p-31f},
                                                     {0x1.a9b662p-1f, 0x1.21d434p-26f},
                                                     {0x1.b090a6p-1f, -0x1.fabf8p-27f},
                                                     {0x1.b72834p-1f, 0x1.465b9p-27f},
                                                     {0x1.bd7c0ap-1f, 0x1.8df2a6p-26f},
                                                     {0x1.c38b3p-1f, -0x1.cfe84ap-26f},
                                                     {0x1.c954b2p-1f, 0x1.3411f4p-29f},
                                                     {0x1.ced7bp-1f, -0x1.786712p-26f},
                                                     {0x1.d4134ep-1f, -0x1.d646d8p-26f},
                                                     {0x1.d906bcp-1f, 0x1.e651a8p-26f},
                                                     {0x1.ddb13cp-1f, -0x1.2667b8p-26f},
                                                     {0x1.e2121p-1f, 0x1.3da1bap-27f},
                                                     {0x1.e6288ep-1f, 0x1.891c22p-26f},
                                                     {0x1.e9f416p-1f, -0x1.273a44p-26f},
                                                     {0x1.ed740ep-1f, 0x1.da1258p-27f},
                                                     {0x1.f0a7fp-1f, -0x1.1b73cap-27f},
                                                     {0x1.f38f3ap-1f, 0x1.8c9cb2p-26f},
                                                     {0x1.f6297cp-1f, 0x1.feeb96p-26f},
                                                     {0x1.f8765p-1f, -0x1.63ad16p-27f},
                                                     {0x1.fa7558p-1f, -0x1.eeb5d2p-30f},
                                                     {0x1.fc2648p-1f, -0x1.e3cc06p-26f},
                                                     {0x1.fd88dap-1f, 0x1.e89292p-28f},
                                                     {0x1.fe9cdap-1f, 0x1.a03108p-26f},
                                                     {0x1.ff621ep-1f, 0x1.bcb6bep-28f},
                                                     {0x1.ffd886p-1f, 0x1.099a1ap-30f},
                                                     {0x1p+0f, 0x0p+0f}};

// |x| = n pi/128 + t + tl (mod 2 pi), |t + tl| <= pi/256 (1 + 2^-20), n in 0 .. 255.
struct sinf_cr_fred {
  float t, tl;
  unsigned n;
};
// 6 <= |x| < Inf: Payne-Hanek (sinf_cr_reduce), quarter turns q + f; n = 64 q + i, i = round(64 f),
// b = f - i/64. Out of line at run time (the common range keeps its registers).
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
constexpr sinf_cr_fred
sinf_cr_freduce_large(std::uint32_t ax) noexcept {
  using k = sinf_cr_flt;
  const sinf_cr_frac fr = sinf_cr_reduce(ax);
  const std::uint32_t i = ((fr.f2 >> 25) + 1u) >> 1;
  const std::int64_t b64 = static_cast<std::int64_t>(((std::uint64_t{fr.f2 - (i << 26)} << 32) | fr.f1));  // b 2^64
  // b = c1 2^-24 + c2 2^-48 + c3 2^-72 + (below 2^-72): three 24-bit pieces, each exact in float.
  const float c1 = static_cast<float>(static_cast<std::int32_t>(b64 >> 40)),
              c2 = static_cast<float>(static_cast<std::uint32_t>(b64 >> 16) & 0xffffffu),
              c3 = static_cast<float>(((static_cast<std::uint32_t>(b64) & 0xffffu) << 8) | (fr.f0 >> 24));
  const dword<float> bh = fast_two_sum(ROTKIT_MUL(c1, 0x1p-24f), ROTKIT_MUL(c2, 0x1p-48f));  // exact
  const float bl = bh.lo + ROTKIT_MUL(c3, 0x1p-72f);
  const dword<float> p = sinf_cr_two_prod(bh.hi, k::ph);
  return {p.hi, sinf_cr_fma(bl, k::ph, sinf_cr_fma(bh.hi, k::pl, p.lo)), (64u * fr.q + i) & 255u};
}
// 2^-12 <= |x| < 6 (ax = bits of |x|): Cody-Waite, k = round(|x| 128/pi) <= 244.
ROTKIT_DETAIL_SINF_CR_INLINE constexpr sinf_cr_fred sinf_cr_freduce_small(std::uint32_t ax) noexcept {
  using k = sinf_cr_flt;
  const float a = __builtin_bit_cast(float, ax), u = sinf_cr_fma(a, k::k128_pi, 0x1.8p23f), kf = u - 0x1.8p23f;
  const float r1 = sinf_cr_exact_fms(a, kf, k::a1);  // exact
  const dword<float> p2 = sinf_cr_two_prod(kf, k::a2);
  // r1 - p2.hi = d + e exactly (Knuth's TwoSum written for a difference).
  const float d = r1 - p2.hi, bb = d - r1, e = (r1 - (d - bb)) - (p2.hi + bb);
  return {d, e - sinf_cr_fma(kf, k::a3, p2.lo), __builtin_bit_cast(std::uint32_t, u) & 255u};
}
// 2^-12 <= |x| < Inf.
constexpr sinf_cr_fred sinf_cr_freduce(std::uint32_t ax) noexcept {
  return ax < 0x40c00000u ? sinf_cr_freduce_small(ax) : sinf_cr_freduce_large(ax);
}

// sin(n pi/128 + t + tl + Out pi/2) = (-1)^sign (h.hi + h.lo) (1 + err), |h.lo| <= ulp(h.hi)/2.
struct sinf_cr_fapprox_t {
  dword<float> h;
  std::uint32_t sign;  // 0 or 0x80000000
};
template <int Out>
ROTKIT_DETAIL_SINF_CR_INLINE constexpr sinf_cr_fapprox_t sinf_cr_fapprox(const sinf_cr_fred& r) noexcept {
  using k = sinf_cr_flt;
  const unsigned n = (r.n + 64u * static_cast<unsigned>(Out)) & 255u, i = n & 63u, odd = (n >> 6) & 1u;
  const unsigned js = odd != 0 ? 64u - i : i;
  const sinf_cr_fnode sn = sinf_cr_fnodes[js], cn0 = sinf_cr_fnodes[64u - js];
  const sinf_cr_fnode cn = odd != 0 ? sinf_cr_fnode{-cn0.hi, -cn0.lo} : cn0;
  const float t = r.t, tl = r.tl;
  // The polynomials' argument: t, or 0 when |t| < 2^-30 (there their terms are below 2^-59 of the
  // result, and without it their products could underflow).
  const float tp = (__builtin_bit_cast(std::uint32_t, t) & 0x7fffffffu) < 0x30800000u ? 0.0f : t;
  const float z = ROTKIT_MUL(tp, tp);
  const float za = ROTKIT_MUL(z, sinf_cr_fma(z, k::s5, k::s3));                        // (sin t - t) / t
  const float v = sinf_cr_fma(tp, za, tl);                                             // sin(t + tl) - t
  const float cm = sinf_cr_fma(z, sinf_cr_fma(z, k::c4, -0.5f), ROTKIT_MUL(-tp, tl));  // cos(t + tl) - 1
  const dword<float> p = sinf_cr_two_prod(cn.hi, t);
  const dword<float> s = fast_two_sum(sn.hi, p.hi);
  float acc = (s.lo + p.lo) + sn.lo;
  acc = sinf_cr_fma(cn.lo, t, acc);
  acc = sinf_cr_fma(cn.hi, v, acc);
  acc = sinf_cr_fma(sn.hi, cm, acc);
  return {fast_two_sum(s.hi, acc), (n & 128u) << 24};
}
// Bits of sin(n pi/128 + t + tl + Out pi/2) (sign included); false when the rounding test fails.
template <int Out>
ROTKIT_DETAIL_SINF_CR_INLINE constexpr bool sinf_cr_fkernel(const sinf_cr_fred& r, std::uint32_t& bits) noexcept {
  const sinf_cr_fapprox_t a = sinf_cr_fapprox<Out>(r);
  bits = __builtin_bit_cast(std::uint32_t, a.h.hi) ^ a.sign;
  return exactly_equal(sinf_cr_fma(a.h.lo, sinf_cr_flt::e, a.h.hi), a.h.hi);
}

template <int Out>
constexpr float sinf_cr_soft(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  sinf_cr_fred r{0.0f, 0.0f, 0u};
  if (ax - 0x39800000u < 0x40c00000u - 0x39800000u) {  // 2^-12 <= |x| < 6 in one compare
    r = sinf_cr_freduce_small(ax);
  } else {
    if (ax < 0x39800000u) return sinf_cr_tiny<Out>(x, ax);
    if (ax >= 0x7f800000u) return sinf_cr_nan(ux, ax);
    r = sinf_cr_freduce_large(ax);
  }
  std::uint32_t b = 0;
  if (!sinf_cr_fkernel<Out>(r, b)) return sinf_cr_soft_slow<Out>(ux);
  // + 2^-100 raises FE_INEXACT and changes nothing (|result| >= 2^-30).
  return __builtin_bit_cast(float, b ^ (Out == 0 ? ux & 0x80000000u : 0u)) + 0x1p-100f;
}

template <int Out, bool Soft>
constexpr float sinf_cr(float x) noexcept {
  if constexpr (Soft) {
    return sinf_cr_soft<Out>(x);
  } else {
    return sinf_cr_host<Out>(x);
  }
}

// Both results of the double path from a reduced argument, with the polynomials shared:
// sin = S + (S (cos theta - 1) + C sin theta), cos = C + (C (cos theta - 1) - S sin theta), theta =
// (pi/32) f, the same polynomials as sinf_cr_dtable's (their coefficients not multiplied by S and
// C), so the same truncation errors; the roundings stay below 2^-50 relative. The doubles differ
// from sinf_cr_host's in the last bits, the floats do not (both are correctly rounded).
constexpr sincosf_cr_result sincosf_cr_host_from(std::uint32_t ux, sinf_cr_dred red) noexcept {
  using k = sinf_cr_dbl;
  const double f = red.f, z = ROTKIT_MUL(f, f), sn = sinf_cr_dnodes[red.n], cn = sinf_cr_dnodes[(red.n + 16u) & 63u],
               st = ROTKIT_MUL(f, k::a1 + ROTKIT_MUL(z, k::a3 + ROTKIT_MUL(z, k::a5))),
               cm = ROTKIT_MUL(z, k::b2 + ROTKIT_MUL(z, k::b4)), ys = sn + (ROTKIT_MUL(sn, cm) + ROTKIT_MUL(cn, st)),
               yc = cn + (ROTKIT_MUL(cn, cm) - ROTKIT_MUL(sn, st));
  return {sinf_cr_dhard(ys) ? sinf_cr_soft_slow<0>(ux) : static_cast<float>(ys),
          sinf_cr_dhard(yc) ? sinf_cr_soft_slow<1>(ux) : static_cast<float>(yc)};
}

#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
constexpr sincosf_cr_result
sincosf_cr_host_rare(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if (ax < 0x39800000u) return {sinf_cr_tiny<0>(x, ax), sinf_cr_tiny<1>(x, ax)};
  if (ax >= 0x7f800000u) return {sinf_cr_nan(ux, ax), sinf_cr_nan(ux, ax)};
  return sincosf_cr_host_from(ux, sinf_cr_dreduce_large(x, ax));
}

template <bool Soft>
constexpr sincosf_cr_result sincosf_cr(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if constexpr (Soft) {
    if (ax < 0x39800000u) return {sinf_cr_tiny<0>(x, ax), sinf_cr_tiny<1>(x, ax)};
    if (ax >= 0x7f800000u) return {sinf_cr_nan(ux, ax), sinf_cr_nan(ux, ax)};
    const sinf_cr_fred r = sinf_cr_freduce(ax);
    std::uint32_t s = 0, c = 0;
    const float fs =
        sinf_cr_fkernel<0>(r, s) ? __builtin_bit_cast(float, s ^ (ux & 0x80000000u)) : sinf_cr_soft_slow<0>(ux);
    const float fc = sinf_cr_fkernel<1>(r, c) ? __builtin_bit_cast(float, c) : sinf_cr_soft_slow<1>(ux);
    return {fs + 0x1p-100f, fc + 0x1p-100f};
  } else {
    if (ax - 0x39800000u >= 0x44800000u - 0x39800000u) return sincosf_cr_host_rare(x);
    return sincosf_cr_host_from(ux, sinf_cr_dreduce_small(x));
  }
}

template <int Out>
constexpr float sinf_cr_auto(float x) noexcept {
  return sinf_cr < Out, ROTKIT_DETAIL_SOFT_DOUBLE != 0 > (x);
}
constexpr sincosf_cr_result sincosf_cr_auto(float x) noexcept {
  return sincosf_cr < ROTKIT_DETAIL_SOFT_DOUBLE != 0 > (x);
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_SINF_CR_HPP
