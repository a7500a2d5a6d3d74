// rotkit/rotation2.hpp — rotations of the plane about the origin.
//
//   using namespace rotkit::literals;
//   constexpr rotkit::rotation2 r(90_deg);               // CTAD: rotation2<double>
//   static_assert(r.matrix() == rotkit::mat2<double>{0, -1, 1, 0});
//   static_assert(r * rotkit::vec2<double>{1, 0} == rotkit::vec2<double>{0, 1});  // x toward y
//
// The derivation's 2D rotation (docs/derivation.md, eq. 2D): positive angles turn
// counter-clockwise, p' = R p with
//     R = [cos t  -sin t]      rows: x' = (cos t, -sin t), y' = (sin t, cos t)
//         [sin t   cos t]
// Stored as (cos t, sin t), computed once from the angle; inverse = transpose = (cos t, -sin t).
#ifndef ROTKIT_ROTATION2_HPP
#define ROTKIT_ROTATION2_HPP

#include "config.hpp"

#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "detail/float_bits.hpp"
#include "detail/not_an_angle.hpp"
#include "detail/plane_product.hpp"
#include "detail/plane_rotation_base.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "rotation_base.hpp"
#include "trig.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {
inline void rotation2_error_angle_is_not_finite() noexcept {}
}  // namespace detail

/// rotation2<T>: a rotation of the plane. Invariant: (c, s) come from sincos of an angle, or
/// from products of such pairs, so c^2 + s^2 = 1 to rounding.
template <class T>
class rotation2 : public rotation_base<rotation2<T>>, public detail::plane_rotation_base<rotation2<T>, T> {
  static_assert(detail::is_supported_float_v<T>, "rotkit: rotation2<T> needs float or double");

 public:
  using value_type = T;

  /// The identity.
  constexpr rotation2() noexcept = default;

  /// Rotation by `a` (any unit; degrees, turns and gradians use the exact reduction). A non-finite
  /// angle is a compile error in a constant expression (rotation2_error_angle_is_not_finite) and
  /// the poisoned value (NaN, NaN) at run time, which every check refuses and products propagate.
  template <class U>
  constexpr explicit rotation2(rotkit::angle<T, U> a) noexcept : rotation2(sincos(a)) {
    if (detail::is_nan(c_)) detail::rotation2_error_angle_is_not_finite();
  }

  // angle(), cos(), sin(), normalized(), inverse(), try_make(a): plane_rotation_base.

  /// A plain number is not an angle: deleted, with a diagnostic that names the fix
  /// (detail/not_an_angle.hpp).
  ROTKIT_DETAIL_DELETED_BEGIN
  template <class N,
            class = detail::if_plain_number<
                N, detail::rotation2_takes_an_angle_not_a_plain_number_write_rotation2_30_deg_or_rotation2_radians_x>>
  explicit rotation2(N) = ROTKIT_DETAIL_DELETED(
      "rotkit: rotation2 takes an angle, not a plain number; write rotation2(30_deg) or "
      "rotation2(radians<double>{x})");
  ROTKIT_DETAIL_DELETED_END

  /// [[cos, -sin], [sin, cos]].
  [[nodiscard]] constexpr mat2<T> matrix() const noexcept { return {c_, -s_, s_, c_}; }

  // row(i), col(i), transpose(), ==, !=: rotation_base (row 0 is x', row 1 is y').

  /// p' = R p: (c x - s y, s x + c y).
  constexpr vec2<T> operator*(const vec2<T>& p) const noexcept {
    return {ROTKIT_MUL(c_, p[0]) - ROTKIT_MUL(s_, p[1]), ROTKIT_MUL(s_, p[0]) + ROTKIT_MUL(c_, p[1])};
  }

  /// Composition: (A * B) p = A (B p); the angles add. Same arithmetic as the matrix product.
  constexpr rotation2 operator*(const rotation2& b) const noexcept { return this->composed(b); }

  /// A 3D vector cannot be rotated by a plane rotation: say so.
  template <class V, class = std::enable_if_t<std::is_same_v<V, vec3<T>>>>
  constexpr void operator*(const V&) const noexcept {
    static_assert(detail::dependent_false<V>::value,
                  "rotkit: a 2D rotation (rotation2) cannot be applied to a 3D vector; use rot_z(angle) for a rotation "
                  "in the xy-plane of 3D space");
  }

 private:
  using base = detail::plane_rotation_base<rotation2<T>, T>;
  friend struct detail::access;
  friend base;
  using base::base;  // (cos, sin) of an angle; (unchecked_t, c, s)
  using base::c_;
  using base::s_;
};

template <class T, class U>
rotation2(angle<T, U>) -> rotation2<T>;
// rotation2(0.5) deduces rotation2<double> (rotation2<float> from a float), so that the deleted
// constructor, with its message, is what the call finds.
template <class N, class = detail::if_plain_number<N>>
explicit rotation2(N) -> rotation2<std::conditional_t<std::is_same_v<N, float>, float, double>>;

}  // namespace rotkit

#endif  // ROTKIT_ROTATION2_HPP
