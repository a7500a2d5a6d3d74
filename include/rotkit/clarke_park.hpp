// rotkit/clarke_park.hpp — the motor-control transforms of field-oriented control in Q15 and Q31:
// Clarke (phase currents a, b to alpha, beta), Park (alpha, beta to d, q) and inverse Park, on the
// fixed-point numbers and plane rotation of rotkit/fixed.hpp.
//
//   const rotkit::alpha_beta<rotkit::q15> ab = rotkit::clarke(rotkit::q15::from_double(0.5),
//                                                             rotkit::q15::from_double(-0.25));
//   const rotkit::fixed_rotation2<rotkit::q15> r{rotkit::turns<double>{0.125}};
//   const rotkit::dq<rotkit::q15> x = rotkit::park(ab, r);            // inverse_park(x, r) ~ ab
#ifndef ROTKIT_CLARKE_PARK_HPP
#define ROTKIT_CLARKE_PARK_HPP

#include "config.hpp"

#include <cstdint>

#include "fixed.hpp"
#include "vec.hpp"

namespace rotkit {

/// Motor-control transforms (the amplitude-invariant convention of CMSIS-DSP's arm_clarke_*,
/// arm_park_*, arm_inv_park_*, as documented there):
///   Clarke:        alpha = a,  beta = (a + 2 b) / sqrt(3)              (phase c = -a - b implied)
///   Park:          d =  alpha cos t + beta sin t,  q = -alpha sin t + beta cos t   (R(-t))
///   inverse Park:  alpha = d cos t - q sin t,      beta = d sin t + q cos t        (R(t))
/// Error bounds (LSB of Q, against the exact real-number transform of the same fixed inputs):
///   Clarke alpha exact; beta <= 0.5 + 2^-28 LSB (1/sqrt(3) carried to 62 bits) unless saturated.
///   Park / inverse Park <= 0.5 LSB given the (cos, sin) pair (one rounding of an exact dot
///   product); against the exact angle with correctly rounded (cos, sin) as for fixed_rotation2
///   (rotkit/fixed.hpp: <= 0.5 + 0.5(|x| + |y|) LSB; <= 0.5 + |x| + 0.5|y| where cos or sin saturated at +1).
///   Saturation: results outside [-1, 1 - LSB] are clamped.
template <class Q>
struct alpha_beta {
  Q alpha;
  Q beta;
};
template <class Q>
struct dq {
  Q d;
  Q q;
};

namespace detail {
// RN(2^62 / sqrt(3)) = 2662558164157085850, from exact integer square roots (re-derived with
// MPFR by tests/fixed_test.cpp).
inline constexpr std::uint64_t inv_sqrt3_q62 = 0x24F34E8B2066389Au;

// RN((p1 + p2) 2^-F) saturated into Q: the rounded exact dot product.
template <class Q>
constexpr Q rounded_sum(std::int64_t p1, std::int64_t p2) noexcept {
  return Q::saturate_raw(round_shift_sum(p1, p2, Q::frac_bits));
}
template <class Q>
constexpr std::int64_t wide_mul(Q a, Q b) noexcept {
  return std::int64_t{a.raw()} * std::int64_t{b.raw()};
}
}  // namespace detail

/// Clarke transform of phase currents (a, b): alpha = a, beta = (a + 2b)/sqrt(3), saturated.
/// Example: `rotkit::clarke(rotkit::q15::from_double(0.5), rotkit::q15::from_double(-0.25))`.
template <class Q>
[[nodiscard]] constexpr alpha_beta<Q> clarke(Q a, Q b) noexcept {
  static_assert(is_fixed_v<Q>, "rotkit: clarke needs q15 or q31");
  const std::int64_t sum = std::int64_t{a.raw()} + 2 * std::int64_t{b.raw()};  // |sum| < 2^33
  return {a, Q::saturate_raw(detail::mul_round_shift(sum, detail::inv_sqrt3_q62, 62))};
}

/// Park transform: (alpha, beta) -> (d, q) for the rotor angle whose (cos, sin) r holds.
/// Computed on the exact products (no negated, saturated sin): each output rounded once.
template <class Q>
[[nodiscard]] constexpr dq<Q> park(alpha_beta<Q> ab, const fixed_rotation2<Q>& r) noexcept {
  using detail::wide_mul;
  return {detail::rounded_sum<Q>(wide_mul(r.cos(), ab.alpha), wide_mul(r.sin(), ab.beta)),
          detail::rounded_sum<Q>(wide_mul(r.cos(), ab.beta), -wide_mul(r.sin(), ab.alpha))};
}
/// Inverse Park: (d, q) -> (alpha, beta).
template <class Q>
[[nodiscard]] constexpr alpha_beta<Q> inverse_park(dq<Q> x, const fixed_rotation2<Q>& r) noexcept {
  const vec2<Q> v = r * vec2<Q>{x.d, x.q};
  return {v[0], v[1]};
}

}  // namespace rotkit

#endif  // ROTKIT_CLARKE_PARK_HPP
