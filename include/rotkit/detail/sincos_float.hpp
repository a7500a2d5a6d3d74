// rotkit/detail/sincos_float.hpp — the float sin/cos kernel on a reduced argument (a double-word
// r, |r| <= pi/4): the dword kernels of math/sincos.hpp (trig.hpp's periodic units, lut.hpp). A
// plain float goes to the correctly rounded kernel, detail/sinf_cr.hpp.
//
// Float arithmetic and 32-bit integer operations only (a float-only FPU never runs software
// double). Taylor coefficients 1/n! rounded to float, to r^9 (sin) and r^10 (cos), whose
// truncation is below the coefficients' own rounding; cos forms r^2 exactly (split by a bit mask)
// so that 1 - r^2/2 loses nothing. Sums after exact products are fused where the target has FMA
// (detail::fma_exact_product), which changes no bit. Below 1 ULP (docs/accuracy.md, the typed
// units).
#ifndef ROTKIT_DETAIL_SINCOS_FLOAT_HPP
#define ROTKIT_DETAIL_SINCOS_FLOAT_HPP

#include <cstdint>

#include "../math/sincos_result.hpp"
#include "constants.hpp"
#include "double_word.hpp"
#include "float_bits.hpp"
#include "reduce.hpp"

namespace rotkit::detail {

// trig_coefficients<T>: the constants of the sin/cos kernel of T (float here, double in
// detail/sincos_double.hpp).
template <class T>
struct trig_coefficients;

template <>
struct trig_coefficients<float> {
  static constexpr float tiny = 0x1p-13f;  // below it sin(r) rounds to r and cos(r) to 1
};

// Float polynomials for |r| <= pi/4 (+ 2^-17, the reductions' rounding of k): Taylor's
// coefficients rounded to float, to r^9 for sin and r^10 for cos. The next terms, r^11/11! and
// r^12/12!, are below 2^-28.6 and 2^-32.8 of the result, while rounding 1/6 and 1/24 to float
// already leaves 2^-28.2 and 2^-30.5 (the maximum relative error of each polynomial with these
// float coefficients, evaluated exactly: 2^-29.0 for sin, 2^-30.9 for cos; mpmath at 200 bits
// on 3000 points): one more term would not make either more accurate. Float arithmetic only.
struct trig_poly_float {
  static constexpr float s1 = -1.0f / 6.0f, s2 = 1.0f / 120.0f, s3 = -1.0f / 5040.0f, s4 = 1.0f / 362880.0f;
  static constexpr float c1 = 1.0f / 24.0f, c2 = -1.0f / 720.0f, c3 = 1.0f / 40320.0f, c4 = -1.0f / 3628800.0f;
};

// sin(r.hi + r.lo), float, without the tiny-argument test of sin_kernel: for |r.hi| >= 2^-42
// nothing here underflows, and every reduced float argument is above 2^-29.3 (detail/reduce.hpp).
// Precondition: r finite, |r| <= pi/4 plus rounding, |r.lo| <= 2^-24 |r.hi| + 2^-38 (normalised,
// or as detail/reduce.hpp's reductions leave it). The low word enters to first order, r.lo (1 - z/2); what
// that leaves out, r.lo (cos r.hi - 1 + z/2) <= r.lo r.hi^4 / 24 and r.lo^2 r.hi / 2, is below
// 2^-29 of the result for such an r.lo (the first is at most 2^-24 * 2^-6 relative, or 2^-38
// times r.hi^3 / 24 absolute).
//
// LowWord = false (sin_poly and cos_poly of a plain float, r.lo = 0, 2^-13 <= |r.hi| <= pi/4):
// the same expressions without the low word's terms, and the same bits. With r.lo = 0 those
// terms are +-0 (sin: 0 - (0.5 z) * 0 = +0, z being positive; cos: r.hi * 0), and adding a zero
// to a nonzero value changes nothing: v (z p) is at least 2^-39 * 2^-33 and z z p at least
// 2^-52 * 2^-22 in magnitude, both normal, for |r.hi| >= 2^-13.
template <bool LowWord = true>
constexpr float sin_poly(dword<float> r) noexcept {
  using k = trig_poly_float;
  const float z = ROTKIT_MUL(r.hi, r.hi), v = ROTKIT_MUL(z, r.hi),
              p = k::s2 + ROTKIT_MUL(z, k::s3 + ROTKIT_MUL(z, k::s4)), t = ROTKIT_MUL(v, z * p);
  // sin(r + e) = sin r + e cos r; with cos r ~ 1 - z/2 the low word contributes e - e*z/2.
  if constexpr (LowWord) {
    return r.hi + (ROTKIT_MUL(k::s1, v) + (t + (r.lo - ROTKIT_MUL(0.5f * z, r.lo))));
  } else {
    return r.hi + (ROTKIT_MUL(k::s1, v) + t);
  }
}

// cos(r.hi + r.lo), float; same precondition, the same absence of a tiny test and the same
// LowWord. r.hi^2 = a + b: h is r.hi with the low 12 bits of its significand cleared (a bit mask,
// not Veltkamp's split), l = r.hi - h exact, a = h^2 exact (at most 24 significant
// bits), b = l (h + r.hi) = 2hl + l^2 with one rounding of h + r.hi (relative 2^-24 of b, and
// |b| <= 2^-11 a: below 2^-34 of the result). w = RN(1 - a/2) and its error (1 - w) - a/2 is
// exact (Sterbenz: w >= 1/2), so the leading term loses nothing.
template <bool LowWord = true>
constexpr float cos_poly(dword<float> r) noexcept {
  using k = trig_poly_float;
  const float h = __builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, r.hi) & 0xfffff000u), l = r.hi - h,
              a = ROTKIT_MUL(h, h), b = ROTKIT_MUL(l, h + r.hi), z = a + b, w = fma_exact_product(-0.5f, a, 1.0f),
              p = k::c1 + ROTKIT_MUL(z, k::c2 + ROTKIT_MUL(z, k::c3 + ROTKIT_MUL(z, k::c4))),
              // (1 - w) - a/2 and its difference with b/2: products by 1/2 are exact (a and b are normal).
      e = fma_exact_product(-0.5f, b, fma_exact_product(-0.5f, a, 1.0f - w)), t = ROTKIT_MUL(z * z, p);
  if constexpr (LowWord) {
    return w + (e + (t - ROTKIT_MUL(r.hi, r.lo)));
  } else {
    return w + (e + t);
  }
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_SINCOS_FLOAT_HPP
