// rotkit/detail/plane_product.hpp — the composition of two rotations of one plane, stored as
// (cos, sin) pairs: rotation2 * rotation2 and axis_rotation<A> * axis_rotation<A>.
// Internal: rotkit::detail.
//
//   (c1, s1) then (c2, s2) composed as R1 R2:  c = c1 c2 - s1 s2,  s = s1 c2 + c1 s2
//
// (the 2 x 2 matrix product's arithmetic: each product and each sum rounded once; the angles add).
//
// No spurious FE_UNDERFLOW (docs/safety.md, section 4): a product of two numbers of magnitude
// at most 1 can be non-zero and below the smallest normal m only if one of them is non-zero and
// below sqrt_min (2^-511 double, 2^-63 float), e.g. s1 s2 for two rotations by tiny angles. Only
// then (has_tiny, on the bits) is the careful form taken, which drops each product certain from
// the exponents to be below 2 m (product_unless_tiny, detail/rsqrt.hpp). By (A) of rsqrt.hpp
// (F = 2 m) a component whose other term is at least 2^(P+3) m in magnitude has the plain
// formula's bits; a component where both terms are smaller is itself below 2^(P+3) m + 2 m and
// differs from the plain formula's by at most 2 m. For a pair with c^2 + s^2 = 1 to rounding
// that happens only in a component within 2^(P+4) m of zero. Ordinary pairs take the plain
// formula (the careful form is out of line).
//
// Poison: each component is formed from all four numbers, so a NaN in either pair makes both
// components NaN (product_unless_tiny never drops a product with a NaN factor).
#ifndef ROTKIT_DETAIL_PLANE_PRODUCT_HPP
#define ROTKIT_DETAIL_PLANE_PRODUCT_HPP

#include "fence.hpp"
#include "rsqrt.hpp"

namespace rotkit {
namespace detail {

template <class T>
struct cos_sin_pair {
  T cos;
  T sin;
};

template <class T>
[[gnu::noinline]] constexpr cos_sin_pair<T> plane_product_careful(T c1, T s1, T c2, T s2) noexcept {
  return {product_unless_tiny(c1, c2) - product_unless_tiny(s1, s2),
          product_unless_tiny(s1, c2) + product_unless_tiny(c1, s2)};
}

/// (c1 c2 - s1 s2, s1 c2 + c1 s2), without spurious FE_UNDERFLOW (header comment).
/// Example: plane_product(0.0, 1.0, 0.0, 1.0) gives (-1, 0): two quarter turns.
template <class T>
constexpr cos_sin_pair<T> plane_product(T c1, T s1, T c2, T s2) noexcept {
  if (tiny_flags(c1, s1, c2, s2) == 0u)
    return {ROTKIT_MUL(c1, c2) - ROTKIT_MUL(s1, s2), ROTKIT_MUL(s1, c2) + ROTKIT_MUL(c1, s2)};
  return plane_product_careful(c1, s1, c2, s2);
}

}  // namespace detail
}  // namespace rotkit

#endif  // ROTKIT_DETAIL_PLANE_PRODUCT_HPP
