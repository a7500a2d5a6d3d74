// rotkit/detail/plane_product.hpp — the composition and the renormalisation of rotations of one
// plane stored as (cos, sin) pairs: rotation2 and axis_rotation<A> (same-axis products).
// Internal: rotkit::detail.
//
//   (c1, s1) then (c2, s2) composed as R1 R2:  c = c1 c2 - s1 s2,  s = s1 c2 + c1 s2
//
// (the 2 x 2 matrix product's arithmetic: each product and each sum rounded once; the angles add).
//
// Poison: each component is formed from all four numbers, so a NaN in either pair makes both
// components NaN.
//
// Floating-point flags (docs/safety.md, section 4): the four products are formed plainly. For two
// rotations by angles below sqrt(min) (2^-511 double, 2^-63 float) s1 s2 is below the smallest
// normal and raises FE_UNDERFLOW, although it is absorbed in c1 c2 — a product of two input
// numbers below 2^(P+8) min, which the policy allows. Not guarded: a test for such numbers (on the
// bits, with an out-of-line careful form) keeps compilers from vectorising loops of compositions,
// which then took 4.6 times as long (GCC 12 -O2, x86-64, rotation2<float> applied to 4096 pairs).
#ifndef ROTKIT_DETAIL_PLANE_PRODUCT_HPP
#define ROTKIT_DETAIL_PLANE_PRODUCT_HPP

#include "fence.hpp"
#include "float_bits.hpp"
#include "rsqrt.hpp"

namespace rotkit {
namespace detail {

template <class T>
struct cos_sin_pair {
  T cos;
  T sin;
};

/// (c1 c2 - s1 s2, s1 c2 + c1 s2). Example: plane_product(0.0, 1.0, 0.0, 1.0) gives (-1, 0), two
/// quarter turns.
template <class T>
[[nodiscard]] constexpr cos_sin_pair<T> plane_product(T c1, T s1, T c2, T s2) noexcept {
  return {ROTKIT_MUL(c1, c2) - ROTKIT_MUL(s1, s2), ROTKIT_MUL(s1, c2) + ROTKIT_MUL(c1, s2)};
}

/// (c, s) / |(c, s)|, scaled first (normalize_into): no overflow, no spurious underflow; exact
/// quarter turns come back unchanged. A non-finite or zero pair gives (NaN, NaN).
template <class T>
[[nodiscard]] constexpr cos_sin_pair<T> plane_normalized(T c, T s) noexcept {
  const T in[2] = {c, s};
  T out[2] = {};
  if (normalize_into(in, out) != scaled_status::ok) return {quiet_nan<T>(), quiet_nan<T>()};
  return {out[0], out[1]};
}

}  // namespace detail
}  // namespace rotkit

#endif  // ROTKIT_DETAIL_PLANE_PRODUCT_HPP
