// rotkit/detail/sinf_cr.hpp — correctly rounded float sin, cos and sincos of radians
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
//    below float's rounding position are within 2^17 of the midpoint 2^28, the float-only path's
//    result is returned instead (2^-11.9 of all floats: 1152142 for sin, 1147356 for cos, counted
//    by tools/exhaustive --hard-scan). sincos evaluates the same two polynomials once, without the
//    products by S and C tabulated (same truncation, roundings below 2^-49), and the same test.
#ifndef ROTKIT_DETAIL_SINF_CR_HPP
#define ROTKIT_DETAIL_SINF_CR_HPP

#include <cstdint>

#include "constants.hpp"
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
  // 32 bits of the array from bit g0 + 32 k (J + k + 1 <= 10).
  const auto w = [J, sh](std::uint32_t k) -> std::uint64_t {
    return ((((std::uint64_t{sinf_cr_limbs.v[J + k]} << 32) | sinf_cr_limbs.v[J + k + 1]) << sh) >> 32) & 0xffffffffu;
  };
  const std::uint64_t p3 = m * w(0), p2 = m * w(1), p1 = m * w(2), p0 = m * w(3);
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

// Inputs where the float-only path's rounding test fails, with their correctly rounded results:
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

// The float-only path behind the double path's rounding test (about 2^-12 of the inputs): out
// of line at run time, so that the fast path keeps its registers.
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
    const sinf_cr_frac f = sinf_cr_reduce(ax);
    bool hs = false, hc = false;
    std::uint32_t s = sinf_cr_kernel<0>(f, hs), c = sinf_cr_kernel<1>(f, hc);
    if (hs) s = sinf_cr_lookup<0>(ax, s);
    if (hc) c = sinf_cr_lookup<1>(ax, c);
    return {__builtin_bit_cast(float, s ^ (ux & 0x80000000u)) + 0x1p-100f, __builtin_bit_cast(float, c) + 0x1p-100f};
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
