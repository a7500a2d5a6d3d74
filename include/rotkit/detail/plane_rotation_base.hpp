// rotkit/detail/plane_rotation_base.hpp — the members that rotation2<T> and axis_rotation<Axis, T>
// share, written once: both store a plane rotation as the pair (c, s) = (cos t, sin t).
// Internal: rotkit::detail.
//
// D derives from plane_rotation_base<D, T> (beside rotation_base<D>), befriends it and inherits
// its constructors (`using base::base`: from a sincos_result, and (unchecked_t, c, s)). The base then gives D
// angle(), cos(), sin(), normalized(), inverse() and try_make(a), and, for D's own members and
// for detail::access, composed(b), poisoned() and stored_equal(b). D keeps its constructor from an
// angle (whose compile error names D), matrix(), and its operator* on vectors and on D.
#ifndef ROTKIT_DETAIL_PLANE_ROTATION_BASE_HPP
#define ROTKIT_DETAIL_PLANE_ROTATION_BASE_HPP

#include <optional>

#include "../angle.hpp"
#include "../math/sincos_result.hpp"
#include "../rotation_base.hpp"
#include "../trig.hpp"
#include "float_bits.hpp"
#include "plane_product.hpp"

namespace rotkit {
namespace detail {

template <class D, class T>
class plane_rotation_base {
 public:
  /// The rotation angle in [-RN(pi), RN(pi)], from atan2(sin, cos) (a half turn of -180_deg
  /// gives -RN(pi), of 180_deg +RN(pi); docs/conventions.md).
  [[nodiscard]] constexpr radians<T> angle() const noexcept { return atan2(s_, c_); }
  [[nodiscard]] constexpr T cos() const noexcept { return c_; }
  [[nodiscard]] constexpr T sin() const noexcept { return s_; }

  /// (c, s) / |(c, s)|: restores c^2 + s^2 = 1 to rounding (within 4 epsilon) after long chains of
  /// same-plane products, which drift off the unit circle (about 0.36 epsilon per product for
  /// a repeated step, docs/representations.md, "Drift"); the angle is kept to rounding. Scaled
  /// first (detail::normalize_into): no overflow, no spurious underflow; (1, 0), (0, 1) and the
  /// other exact quarter turns come back unchanged. A non-finite or zero pair gives (NaN, NaN).
  [[nodiscard]] constexpr D normalized() const noexcept {
    const auto r = plane_normalized(c_, s_);
    return make(r.cos, r.sin);
  }

  /// The opposite rotation (cos, -sin), exact; transpose() returns the same.
  [[nodiscard]] constexpr D inverse() const noexcept { return make(c_, -s_); }

  /// The run-time form of D's checked constructor: empty for a non-finite angle, otherwise D(a).
  template <class U>
  [[nodiscard]] static constexpr std::optional<D> try_make(rotkit::angle<T, U> a) noexcept {
    const sincos_result<T> r = sincos(a);
    if (is_nan(r.cos)) return std::nullopt;
    return make(r.cos, r.sin);
  }

 private:
  // Private, reached by D (a friend: its constructors, its members, its using-declarations) and by
  // detail::access (rotkit's own unchecked constructions of D, poisoned(), stored_equal).
  friend D;
  friend struct access;
  constexpr plane_rotation_base() noexcept = default;
  /// (cos, sin) of an angle: the poisoned (NaN, NaN) for a non-finite one.
  constexpr explicit plane_rotation_base(sincos_result<T> sin_cos) noexcept : c_(sin_cos.cos), s_(sin_cos.sin) {}
  /// The pair (c, s) stored unchecked (rotkit's own constructions, through detail::access).
  constexpr plane_rotation_base(unchecked_t, T c, T s) noexcept : c_(c), s_(s) {}

  /// Composition, (A * B) p = A (B p): the angles add (detail::plane_product).
  constexpr D composed(const D& b) const noexcept {
    const plane_rotation_base& o = b;
    const auto r = plane_product(c_, s_, o.c_, o.s_);
    return make(r.cos, r.sin);
  }
  static constexpr D poisoned() noexcept { return make(quiet_nan<T>(), quiet_nan<T>()); }
  // == (rotation_base): exact equality of the stored (cos, sin), compared as the matrices.
  constexpr bool stored_equal(const D& b) const noexcept { return static_cast<const D&>(*this).matrix() == b.matrix(); }

  T c_{1};
  T s_{0};

  static constexpr D make(T c, T s) noexcept { return D{unchecked_t{}, c, s}; }
};

}  // namespace detail
}  // namespace rotkit

#endif  // ROTKIT_DETAIL_PLANE_ROTATION_BASE_HPP
