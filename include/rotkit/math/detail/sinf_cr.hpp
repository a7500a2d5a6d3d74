// rotkit/math/detail/sinf_cr.hpp — correctly rounded float sin, cos and sincos of radians
// (round to nearest-even), constexpr, in two code paths that give the same bits.
//
// sinf_cr<Out, Soft>(x): Out = 0 sin, 1 cos; sincosf_cr<Soft>(x) both. Soft = false is the path for
// targets with double hardware, Soft = true the float-only path (integer and float operations
// only: no double is declared in it, so none can be emitted). sinf_cr_auto / sincosf_cr_auto pick
// Soft = ROTKIT_DETAIL_SOFT_DOUBLE. Constant evaluation gives the same bits on either path, since
// both return the correctly rounded value.
//
// Special values: sin(+-0) = +-0 (exact, no flag), cos(+-0) = 1; NaN gives the same NaN with the
// quiet bit set (a signalling NaN becomes quiet); +-Inf gives the default quiet NaN; no flag is
// raised for NaN or Inf. Exceptions: every finite nonzero input raises FE_INEXACT (all results
// are inexact: sin and cos of a nonzero float are transcendental); FE_UNDERFLOW only for
// subnormal x (sin x = x there, tiny and inexact); nothing else.
//
// ---- Float-only path (also the double path's accurate step) ----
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
//    rounded from this approximation ("hard"); such inputs are looked up in sinf_cr_hard (found by
//    trying every float with tools/exhaustive; see there for how many).
//
// ---- Double path ----
// r = x for |x| <= RN(pi/4); Cody-Waite for |x| < 2^20: n = round(x 2/pi), r = ((x - n P1) - n P2)
// - n P3 with P1, P2 of 33 bits (n < 2^20: n P1, n P2 exact; x - n P1 exact), P3 = RN(the rest)
// (tools/gen_sinf_cr/run.sh): r to 2^-52 relative (|r| >= 2^-29.2); above, the integer reduction
// of step 1, the fraction converted as (double)(64 signed bits) 2^-64 + (double)(32 bits) 2^-96
// and multiplied by RN(pi/2): r to 2^-51 relative. Then Sun fdlibm 5.3's kernels (k_sin.c S1..S6:
// |sin r / r - (1 + S1 r^2 + ... + S6 r^12)| <= 2^-58; k_cos.c C1..C6: |cos r - (1 - r^2/2 + r^4
// (C1 + ... + C6 r^10))| <= 2^-58, for |r| <= pi/4), evaluated in double: sin to 2^-50.8
// relative, cos to 2^-50.5 (the rounding of r, r^2, the Horner steps and the final sums). The
// rounding test takes 2^-47 relative, i.e. 64 units in the last place of the double y: if the 29
// bits of y below float's rounding position are within 64 of the midpoint 2^28, the float-only
// path's result is returned instead (about 2^-22 of the inputs).
#ifndef ROTKIT_MATH_DETAIL_SINF_CR_HPP
#define ROTKIT_MATH_DETAIL_SINF_CR_HPP

#include <cstdint>

#include "../../detail/constants.hpp"
#include "../../detail/fence.hpp"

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

namespace rotkit::detail {

struct sincosf_cr_result {
  float sin;
  float cos;
};

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 sinf_cr_u128;
#endif

// floor(a b / 2^64).
constexpr std::uint64_t sinf_cr_mulhi(std::uint64_t a, std::uint64_t b) noexcept {
#if defined(__SIZEOF_INT128__)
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
    0x0000000000000000u, 0x0c8fb2f886ec09f3u, 0x1917a6bc29b42be2u, 0x259020dd1cc27445u,
    0x31f17078d34c156du, 0x3e33f2f642be355fu, 0x4a5018bb567c16a3u, 0x563e69d6ac7f73f8u,
    0x61f78a9abaa58b47u, 0x6d744027857300aeu, 0x78ad74e01bd8ec78u, 0x839c3cc917ff6cb5u,
    0x8e39d9cd73464365u, 0x987fbfe70b81a708u, 0xa267992848eeb0c0u, 0xabeb49a46764fd15u,
    0xb504f333f9de6484u, 0xbdaef913557d76f1u, 0xc5e40358a8ba05a7u, 0xcd9f023f9c3a059eu,
    0xd4db3148750d181au, 0xdb941a28cb71ec87u, 0xe1c5978c05ed8692u, 0xe76bd7a1e63b9786u,
    0xec835e79946a3145u, 0xf1090827b43725fdu, 0xf4fa0ab6316ed2ecu, 0xf853f7dc9186b953u,
    0xfb14be7fbae58156u, 0xfd3aabf84528b50cu, 0xfec46d1e89292cf0u, 0xffb10f1bcb6bef1du};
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
  const std::uint32_t(&L)[12] = sinf_cr_limbs.v;
  // 32 bits of the array from bit g0 + 32 k (J + k + 1 <= 10).
  const auto w = [&L, J, sh](std::uint32_t k) -> std::uint64_t {
    return ((((std::uint64_t{L[J + k]} << 32) | L[J + k + 1]) << sh) >> 32) & 0xffffffffu;
  };
  const std::uint64_t p3 = m * w(0), p2 = m * w(1), p1 = m * w(2), p0 = m * w(3);
  const std::uint64_t t1 = (p0 >> 32) + (p1 & 0xffffffffu), t2 = (p1 >> 32) + (p2 & 0xffffffffu) + (t1 >> 32);
  const std::uint32_t l3 = static_cast<std::uint32_t>((p2 >> 32) + p3 + (t2 >> 32)), l2 = static_cast<std::uint32_t>(t2),
                      l1 = static_cast<std::uint32_t>(t1), l0 = static_cast<std::uint32_t>(p0);
  return {(l3 << 2) | (l2 >> 30), (l2 << 2) | (l1 >> 30), (l1 << 2) | (l0 >> 30), l3 >> 30};
}

// 1/6 - z/120 + z^2/5040 - z^3/362880 in Q66, z in Q74 (z <= 2^-10.7).
constexpr std::uint64_t sinf_cr_sin_poly(std::uint64_t z) noexcept {
  return sinf_cr_f3_q66 - sinf_cr_mulhi(z, sinf_cr_f5_q56 - sinf_cr_mulhi(z, sinf_cr_f7_q46 - sinf_cr_mulhi(z, sinf_cr_f9_q36)));
}
// 1 - cos theta = z/2 - z^2/24 + z^3/720 - z^4/40320 in Q74, z = theta^2 in Q74.
constexpr std::uint64_t sinf_cr_cos_m1(std::uint64_t z) noexcept {
  const std::uint64_t g = sinf_cr_mulhi(z, sinf_cr_f4_q68 - sinf_cr_mulhi(z, sinf_cr_f6_q58 - sinf_cr_mulhi(z, sinf_cr_f8_q48)));  // Q78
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
  if (j == 0) {  // (A): sin theta in floating form; a2 >= 4 for every float (|v| >= 2^-29.86)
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
  const std::uint64_t th = sinf_cr_mulhi(vn, sinf_cr_pi_2_q63);                      // |theta| in Q69
  const std::uint64_t z = sinf_cr_mulhi(th, th);                                      // theta^2 in Q74
  const std::uint64_t dm = sinf_cr_cos_m1(z);                                         // 1 - cos theta, Q74
  if (j == 32) {  // (B): cos theta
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

// Inputs where the float-only path's rounding test fails, with their correctly rounded results:
// {bits of |x|, bits of the result for |x|} (sin: odd, so the sign of x is applied after). Found
// by tools/exhaustive over every float. The entry {0, 0} ends the list (x = 0 never gets here).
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
  // Sun fdlibm 5.3, k_sin.c S1..S6 and k_cos.c C1..C6 (hexadecimal spellings of its constants).
  static constexpr double s1 = -0x1.5555555555549p-3, s2 = 0x1.111111110f8a6p-7, s3 = -0x1.a01a019c161d5p-13,
                          s4 = 0x1.71de357b1fe7dp-19, s5 = -0x1.ae5e68a2b9cebp-26, s6 = 0x1.5d93a5acfd57cp-33;
  static constexpr double c1 = 0x1.555555555554cp-5, c2 = -0x1.6c16c16c15177p-10, c3 = 0x1.a01a019cb1590p-16,
                          c4 = -0x1.27e4f809c52adp-22, c5 = 0x1.1ee9ebdb4b1c4p-29, c6 = -0x1.8fae9be8838d4p-37;
  // Cody-Waite pieces of pi/2 (tools/gen_sinf_cr/run.sh), RN(pi/2), RN(2/pi).
  static constexpr double p1 = 0x1.921fb544p+0, p2 = 0x1.0b4611a6p-34, p3 = 0x1.3198a2e037073p-69;
  static constexpr double pi_2 = 0x1.921fb54442d18p+0, two_over_pi = 0x1.45f306dc9c883p-1;
};

constexpr double sinf_cr_dsin(double r, double z) noexcept {
  using k = sinf_cr_dbl;
  const double p = k::s1 + ROTKIT_MUL(z, k::s2 + ROTKIT_MUL(z, k::s3 + ROTKIT_MUL(z, k::s4 + ROTKIT_MUL(z, k::s5 + ROTKIT_MUL(z, k::s6)))));
  return r + ROTKIT_MUL(ROTKIT_MUL(r, z), p);
}
constexpr double sinf_cr_dcos(double z) noexcept {
  using k = sinf_cr_dbl;
  const double p = k::c1 + ROTKIT_MUL(z, k::c2 + ROTKIT_MUL(z, k::c3 + ROTKIT_MUL(z, k::c4 + ROTKIT_MUL(z, k::c5 + ROTKIT_MUL(z, k::c6)))));
  return (1.0 - ROTKIT_MUL(0.5, z)) + ROTKIT_MUL(ROTKIT_MUL(z, z), p);
}

// x = q pi/2 + r for finite |x| > RN(pi/4); r in double (see the top), q mod 4. Negative x:
// Cody-Waite reduces x itself; the integer reduction reduces |x| and negates r and q.
struct sinf_cr_dred {
  double r;
  unsigned q;
};
constexpr sinf_cr_dred sinf_cr_dreduce(float x, std::uint32_t ax) noexcept {
  using k = sinf_cr_dbl;
  const double xd = x;
  if (ax < 0x49800000u) {  // |x| < 2^20
    const double sh = ROTKIT_MUL(xd, k::two_over_pi) + 0x1.8p52, n = sh - 0x1.8p52;
    const double r = ((xd - ROTKIT_MUL(n, k::p1)) - ROTKIT_MUL(n, k::p2)) - ROTKIT_MUL(n, k::p3);
    return {r, static_cast<unsigned>(__builtin_bit_cast(std::uint64_t, sh)) & 3u};
  }
  const sinf_cr_frac f = sinf_cr_reduce(ax);
  const std::uint64_t top = (std::uint64_t{f.f2} << 32) | f.f1;
  // t = f (or f - 1 above one half, with the next quadrant): the signed reading of top.
  const double t = ROTKIT_MUL(static_cast<double>(static_cast<std::int64_t>(top)), 0x1p-64) + ROTKIT_MUL(static_cast<double>(f.f0), 0x1p-96);
  const double r = ROTKIT_MUL(t, k::pi_2);
  const unsigned q = (f.q + static_cast<unsigned>(top >> 63)) & 3u;
  return x < 0 ? sinf_cr_dred{-r, (0u - q) & 3u} : sinf_cr_dred{r, q};
}

// The double path's result for a finite x with |x| >= 2^-12 as a double y = +-sin or +-cos of
// r; hard when y is within 64 ULP of a float midpoint.
constexpr bool sinf_cr_dhard(double y) noexcept {
  return ((__builtin_bit_cast(std::uint64_t, y) + (64u - 0x10000000u)) & 0x1fffffffu) <= 128u;
}
constexpr double sinf_cr_dpick(double r, double z, unsigned p) noexcept {
  const double v = (p & 1u) != 0 ? sinf_cr_dcos(z) : sinf_cr_dsin(r, z);
  return (p & 2u) != 0 ? -v : v;
}

template <int Out>
constexpr float sinf_cr_host(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if (ax < 0x39800000u) return sinf_cr_tiny<Out>(x, ax);
  if (ax >= 0x7f800000u) return sinf_cr_nan(ux, ax);
  const sinf_cr_dred red = ax <= 0x3f490fdbu ? sinf_cr_dred{static_cast<double>(x), 0u} : sinf_cr_dreduce(x, ax);
  const double y = sinf_cr_dpick(red.r, ROTKIT_MUL(red.r, red.r), red.q + static_cast<unsigned>(Out));
  if (sinf_cr_dhard(y)) {
    bool hard = false;
    return __builtin_bit_cast(float, sinf_cr_soft_bits<Out>(ux, hard)) + 0x1p-100f;
  }
  return static_cast<float>(y);
}

template <int Out>
constexpr float sinf_cr_soft(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if (ax < 0x39800000u) return sinf_cr_tiny<Out>(x, ax);
  if (ax >= 0x7f800000u) return sinf_cr_nan(ux, ax);
  bool hard = false;
  // + 2^-100 raises FE_INEXACT and changes nothing (|result| >= 2^-30).
  return __builtin_bit_cast(float, sinf_cr_soft_bits<Out>(ux, hard)) + 0x1p-100f;
}

template <int Out, bool Soft>
constexpr float sinf_cr(float x) noexcept {
  if constexpr (Soft) {
    return sinf_cr_soft<Out>(x);
  } else {
    return sinf_cr_host<Out>(x);
  }
}

template <bool Soft>
constexpr sincosf_cr_result sincosf_cr(float x) noexcept {
  const std::uint32_t ux = __builtin_bit_cast(std::uint32_t, x), ax = ux & 0x7fffffffu;
  if (ax < 0x39800000u) return {sinf_cr_tiny<0>(x, ax), sinf_cr_tiny<1>(x, ax)};
  if (ax >= 0x7f800000u) return {sinf_cr_nan(ux, ax), sinf_cr_nan(ux, ax)};
  if constexpr (Soft) {
    const sinf_cr_frac f = sinf_cr_reduce(ax);
    bool hs = false, hc = false;
    std::uint32_t s = sinf_cr_kernel<0>(f, hs), c = sinf_cr_kernel<1>(f, hc);
    if (hs) s = sinf_cr_lookup<0>(ax, s);
    if (hc) c = sinf_cr_lookup<1>(ax, c);
    return {__builtin_bit_cast(float, s ^ (ux & 0x80000000u)) + 0x1p-100f, __builtin_bit_cast(float, c) + 0x1p-100f};
  } else {
    const sinf_cr_dred red = ax <= 0x3f490fdbu ? sinf_cr_dred{static_cast<double>(x), 0u} : sinf_cr_dreduce(x, ax);
    const double z = ROTKIT_MUL(red.r, red.r), ys = sinf_cr_dpick(red.r, z, red.q), yc = sinf_cr_dpick(red.r, z, red.q + 1u);
    bool hard = false;
    const float s = sinf_cr_dhard(ys) ? __builtin_bit_cast(float, sinf_cr_soft_bits<0>(ux, hard)) + 0x1p-100f : static_cast<float>(ys);
    const float c = sinf_cr_dhard(yc) ? __builtin_bit_cast(float, sinf_cr_soft_bits<1>(ux, hard)) + 0x1p-100f : static_cast<float>(yc);
    return {s, c};
  }
}

template <int Out>
constexpr float sinf_cr_auto(float x) noexcept {
  return sinf_cr<Out, ROTKIT_DETAIL_SOFT_DOUBLE != 0>(x);
}
constexpr sincosf_cr_result sincosf_cr_auto(float x) noexcept {
  return sincosf_cr<ROTKIT_DETAIL_SOFT_DOUBLE != 0>(x);
}

}  // namespace rotkit::detail

#endif  // ROTKIT_MATH_DETAIL_SINF_CR_HPP
