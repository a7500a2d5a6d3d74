// rotkit/axis_rotation.hpp — rotations about a principal axis: axis_rotation<Axis, T>, made by
// rot_x, rot_y, rot_z.
//
//   using namespace rotkit::literals;
//   static_assert(rotkit::rot_z(90_deg).matrix() == rotkit::mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
//   constexpr auto a = rotkit::rot_x(30_deg) * rotkit::rot_x(60_deg);  // still an axis_rotation
//   constexpr auto b = rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg);  // a rotation3<double>
//
// The derivation's three matrices (docs/derivation.md, eqs. Z, X, Y), right-hand rule:
//   about z: [c -s 0; s c 0; 0 0 1]   x toward y
//   about x: [1 0 0; 0 c -s; 0 s c]   y toward z
//   about y: [c 0 s; 0 1 0; -s 0 c]   z toward x
// i.e. with (i, j) the axes after Axis cyclically: R(i,i) = R(j,j) = c, R(j,i) = s, R(i,j) = -s.
// Stored as (cos, sin): applying one costs 4 multiplications, not 9.
#ifndef ROTKIT_AXIS_ROTATION_HPP
#define ROTKIT_AXIS_ROTATION_HPP

#include "config.hpp"

#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "axis.hpp"
#include "detail/float_bits.hpp"
#include "detail/not_an_angle.hpp"
#include "detail/plane_product.hpp"
#include "detail/plane_rotation_base.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "trig.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {
inline void axis_rotation_error_angle_is_not_finite() noexcept {}
}  // namespace detail

/// axis_rotation<Axis, T>: rotation about the principal axis Axis (axis::x, axis::y, axis::z).
template <class Axis, class T>
class axis_rotation : public rotation_base<axis_rotation<Axis, T>>,
                      public detail::plane_rotation_base<axis_rotation<Axis, T>, T> {
  static_assert(is_axis_v<Axis>, "rotkit: axis_rotation<Axis, T> needs axis::x, axis::y or axis::z");
  static_assert(detail::is_supported_float_v<T>, "rotkit: axis_rotation<Axis, T> needs float or double");
  using plane = detail::axis_plane<Axis>;

 public:
  using axis_type = Axis;
  using value_type = T;

  /// The identity.
  constexpr axis_rotation() noexcept = default;

  /// Rotation by `a` about Axis (any unit). A non-finite angle is a compile error in a constant
  /// expression (axis_rotation_error_angle_is_not_finite) and the poisoned value (NaN, NaN) at
  /// run time, which every check refuses and every operation propagates (all NaN out).
  template <class U>
  constexpr explicit axis_rotation(rotkit::angle<T, U> a) noexcept : axis_rotation(sincos(a)) {
    if (detail::is_nan(c_)) detail::axis_rotation_error_angle_is_not_finite();
  }

  // angle(), cos(), sin(), normalized(), inverse(), try_make(a): plane_rotation_base.

  /// The derivation's matrix for this axis; all NaN for the poisoned (NaN, NaN).
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept {
    const T k = poison_carrier();
    mat3<T> m;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = k;
    m(plane::fixed, plane::fixed) = T(1) + k;
    m(plane::first, plane::first) = c_;
    m(plane::first, plane::second) = -s_;
    m(plane::second, plane::first) = s_;
    m(plane::second, plane::second) = c_;
    return m;
  }
  // row(i), col(i), transpose(), ==, !=: rotation_base.

  /// p' = R p, touching only the two coordinates of the rotation's plane (i, j as in the header
  /// comment): p'_i = c p_i - s p_j, p'_j = s p_i + c p_j (each product and sum rounded once),
  /// p'_Axis = p_Axis - k with k = c - c (+0, so p'_Axis = p_Axis bit for bit, -0 included; NaN for
  /// the poisoned rotation, whose image of every vector is then all NaN).
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept {
    const T u = p[plane::first], v = p[plane::second];
    const T ru = ROTKIT_MUL(c_, u) - ROTKIT_MUL(s_, v);
    const T rv = ROTKIT_MUL(s_, u) + ROTKIT_MUL(c_, v);
    const T w = p[plane::fixed] - poison_carrier();
    // One initialiser for all three coordinates (not a copy of p with two coordinates
    // overwritten), so that loops over many vectors stay one pass.
    return {pick(0, w, ru, rv), pick(1, w, ru, rv), pick(2, w, ru, rv)};
  }

  /// Same-axis composition stays an axis rotation; the angles add.
  constexpr axis_rotation operator*(const axis_rotation& b) const noexcept { return this->composed(b); }

  /// As a general rotation (exact: the same matrix).
  constexpr operator rotation3<T>() const noexcept {  // NOLINT(google-explicit-constructor)
    return detail::access::unchecked(matrix());
  }

 private:
  using base = detail::plane_rotation_base<axis_rotation<Axis, T>, T>;
  friend struct detail::access;
  friend base;
  using base::base;  // (cos, sin) of an angle; (unchecked_t, c, s)
  using base::c_;
  using base::s_;
  // c - c: +0 for every finite c (x - x is +0 in round to nearest, IEEE 754-2019 6.3), NaN for the
  // poisoned pair. Added to the constant entries of matrix() and subtracted from the fixed
  // coordinate in operator*, it leaves their bits unchanged and carries the poison into them.
  [[nodiscard]] constexpr T poison_carrier() const noexcept { return c_ - c_; }
  // Coordinate k of a vector whose Axis coordinate is `fixed` and whose plane coordinates are
  // (first, second).
  static constexpr T pick(std::size_t k, T fixed, T first, T second) noexcept {
    return k == plane::fixed ? fixed : (k == plane::first ? first : second);
  }
};

/// Rotation about x by a (y toward z), about y (z toward x), about z (x toward y): the checked
/// constructor axis_rotation<axis::x, T>{a} (etc.), whose run-time form is its try_make(a).
template <class T, class U>
[[nodiscard]] constexpr axis_rotation<axis::x, T> rot_x(angle<T, U> a) noexcept {
  return axis_rotation<axis::x, T>{a};
}
template <class T, class U>
[[nodiscard]] constexpr axis_rotation<axis::y, T> rot_y(angle<T, U> a) noexcept {
  return axis_rotation<axis::y, T>{a};
}
template <class T, class U>
[[nodiscard]] constexpr axis_rotation<axis::z, T> rot_z(angle<T, U> a) noexcept {
  return axis_rotation<axis::z, T>{a};
}

// A plain number is not an angle: a deleted overload whose diagnostic names the fix, invisible to
// a detection idiom (detail/not_an_angle.hpp).
#define ROTKIT_DETAIL_NOT_AN_ANGLE(fn)                                                                          \
  template <class N, class = detail::if_plain_number<N>>                                                        \
  detail::fn##_takes_an_angle_not_a_plain_number_write_##fn##_30_deg_or_##fn##_radians_x fn(N) =                \
      ROTKIT_DETAIL_DELETED("rotkit: " #fn " takes an angle, not a plain number; write " #fn "(30_deg) or " #fn \
                            "(radians<double>{x})");
ROTKIT_DETAIL_DELETED_BEGIN
ROTKIT_DETAIL_NOT_AN_ANGLE(rot_x)
ROTKIT_DETAIL_NOT_AN_ANGLE(rot_y)
ROTKIT_DETAIL_NOT_AN_ANGLE(rot_z)
ROTKIT_DETAIL_DELETED_END
#undef ROTKIT_DETAIL_NOT_AN_ANGLE

/// Rotations about different axes compose to a general rotation.
template <class A, class B, class T, class = std::enable_if_t<!std::is_same_v<A, B>>>
constexpr rotation3<T> operator*(const axis_rotation<A, T>& a, const axis_rotation<B, T>& b) noexcept {
  return detail::access::unchecked(detail::rotation_matrix_product(a.matrix(), b.matrix()));
}
template <class A, class T>
constexpr rotation3<T> operator*(const rotation3<T>& a, const axis_rotation<A, T>& b) noexcept {
  return detail::access::unchecked(detail::rotation_matrix_product(a.matrix(), b.matrix()));
}
template <class A, class T>
constexpr rotation3<T> operator*(const axis_rotation<A, T>& a, const rotation3<T>& b) noexcept {
  return detail::access::unchecked(detail::rotation_matrix_product(a.matrix(), b.matrix()));
}

}  // namespace rotkit

#endif  // ROTKIT_AXIS_ROTATION_HPP
