// rotkit/rotation_between.hpp — the shortest-arc rotation between two directions, and the
// rotation whose frame axis points along a direction: rotation_between, align.
//
//   using namespace rotkit::literals;
//   constexpr auto q = rotkit::rotation_between(rotkit::vec3<double>{1, 0, 0}, rotkit::vec3<double>{0, 2, 0});
//   static_assert(q.matrix() == rotkit::rot_z(90_deg).matrix());              // exact
//   constexpr auto f = rotkit::align<rotkit::axis::z>(rotkit::vec3<double>{0, 3, 0});
//   static_assert(f.row(2) == rotkit::vec3<double>{0, 1, 0});                 // z' = v / |v|
//   // rotkit::rotation_between(rotkit::vec3<double>{}, b) in a constant expression does not
//   // compile: "rotation_between_error_first_vector_is_zero"
//
// rotation_between(a, b) is the unit quaternion q of the rotation by the angle between a and b
// about the axis a x b / |a x b| (right-hand rule), so q * (a / |a|) = b / |b| (active,
// p' = q p q*, as PX4's Quatf(src, dst)). a and b need not be unit length; they are normalised
// first (detail::normalize_into: scaled by a power of two, so no overflow or underflow). The
// result is canonical (quaternion::canonical(): w >= 0, zero components +0).
//
// Method, with A = a / |a|, B = b / |b|, h = A + B (twice the bisector), d = A - B: for unit A
// and B, h is orthogonal to d, |h| = 2 cos(t/2), |d| = 2 sin(t/2) (t the angle) and d x h =
// 2 A x B, so q is proportional to (|h|^2, d x h). Where |h| < |d| (angle above a quarter
// turn), h is first made orthogonal to d (h - (h.d / d.d) d; the rounding of A and B leaves a
// component along d of order epsilon, which near a half turn would otherwise dominate |h|).
// Neither 1 + A.B nor a difference of nearly equal cosines is formed: |h|^2 is a sum of squares,
// so w keeps the relative accuracy of the components of h, and the axis d x h stays orthogonal to
// A and B to rounding at every angle.
//
// Antiparallel inputs. When every component of the (orthogonalised) h is at most 4 epsilon, A
// and B are antiparallel to within the rounding of their normalisation, and the result is the half
// turn about the unit vector of A x e_k, where e_k is the coordinate axis least aligned with A:
// k is the index of the smallest |A_k|, ties to the lower index (x, then y, then z). The result is
// canonical (the first non-zero component of the axis positive). So rotation_between(x, -x) is the
// half turn about z, (y, -y) about z, (z, -z) about y.
//
// Error bound (tests/rotation_between_test.cpp, derived there from the operation count): the
// result is unit within 8 epsilon, maps A to B within 16 epsilon per component and its axis is
// orthogonal to A and B within 16 epsilon, at every angle, from parallel to antiparallel
// (measured: docs/accuracy.md, "Rotation between directions"). Near a half turn the axis itself is
// ill-conditioned (a change of B by e turns it by about e / |h|): that is the problem's, not the
// method's.
//
// align<Axis>(v): the rotation R whose row Axis is v / |v|. Rows of a rotkit matrix are the axes
// of the rotated frame (docs/conventions.md, "Active and passive readings"), so this is the frame
// whose Axis axis points along v, from_rows' meaning: R v / |v| = e_Axis. Of the rotations with
// that property (they differ by a rotation about v) it is the one that turns the frame by the
// shortest arc, R = rotation_between(v, e_Axis): its inverse, the active rotation, is
// rotation_between(e_Axis, v) and carries e_Axis onto v / |v| (Drake's MakeFromOneUnitVector
// returns that column form: R_AB with column Axis = v). v = -e_Axis takes the antiparallel rule
// above (align<axis::z>(-e_z) is the half turn about y).
//
// Flags: the normalisation raises no spurious FE_UNDERFLOW or FE_OVERFLOW (scaled), but a
// product of two tiny components of the unit directions (below about 2^-511 (double) / 2^-63
// (float) each, e.g. a = (1, 1e-200, 0)) may raise FE_UNDERFLOW; the result is not affected
// beyond the bounds above.
//
// Bad input: a zero or non-finite vector is a compile error in a constant expression, named
// after the defect (rotation_between_error_first_vector_is_zero, ..._is_not_finite,
// rotation_between_error_second_vector_is_zero, ..._is_not_finite, align_error_vector_is_zero,
// align_error_vector_is_not_finite), and the poisoned (all-NaN) quaternion at run time;
// try_rotation_between and try_align return an empty std::optional instead.
#ifndef ROTKIT_ROTATION_BETWEEN_HPP
#define ROTKIT_ROTATION_BETWEEN_HPP

#include "config.hpp"

#include <cstddef>
#include <limits>
#include <optional>

#include "axis.hpp"
#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "quaternion.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

inline void rotation_between_error_first_vector_is_zero() noexcept {}
inline void rotation_between_error_first_vector_is_not_finite() noexcept {}
inline void rotation_between_error_second_vector_is_zero() noexcept {}
inline void rotation_between_error_second_vector_is_not_finite() noexcept {}
inline void align_error_vector_is_zero() noexcept {}
inline void align_error_vector_is_not_finite() noexcept {}

// v / |v| into out, or the status (zero, non_finite) of v.
template <class T>
constexpr scaled_status unit_direction(const vec3<T>& v, vec3<T>& out) noexcept {
  const T in[3] = {v[0], v[1], v[2]};
  T o[3] = {};
  const scaled_status s = normalize_into(in, o);
  out = vec3<T>{o[0], o[1], o[2]};
  return s;
}

// The half turn about the unit vector of a x e_k, e_k the axis least aligned with the unit
// vector a (smallest |a_k|, ties to the lower index). a x e_k has the components +-a_i or 0: exact.
template <class T>
constexpr quaternion<T> half_turn_orthogonal_to(const vec3<T>& a) noexcept {
  std::size_t k = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (abs(a[i]) < abs(a[k])) k = i;
  vec3<T> e{};
  e[k] = T(1);
  const vec3<T> n = cross(a, e);
  return quaternion<T>::from_unnormalized(T(0), n[0], n[1], n[2]).canonical();
}

// The shortest arc from the unit vector a to the unit vector b (see the header comment).
template <class T>
constexpr quaternion<T> shortest_arc(const vec3<T>& a, const vec3<T>& b) noexcept {
  const vec3<T> h = a + b;
  const vec3<T> d = a - b;
  const T hh = dot(h, h), dd = dot(d, d);
  vec3<T> hp = h;
  if (hh < dd) hp = h - (dot(h, d) / dd) * d;  // dd > 2 here: no overflow
  constexpr T tiny = T(4) * std::numeric_limits<T>::epsilon();
  if (abs(hp[0]) <= tiny && abs(hp[1]) <= tiny && abs(hp[2]) <= tiny) return half_turn_orthogonal_to(a);
  const vec3<T> p = cross(d, hp);
  return quaternion<T>::from_unnormalized(dot(hp, hp), p[0], p[1], p[2]).canonical();  // w > 0; zeros +0
}

}  // namespace detail

/// The shortest-arc rotation taking the direction of a to the direction of b (header comment):
/// q * (a / |a|) = b / |b|, w >= 0; antiparallel a, b give the documented half turn.
/// Preconditions: a and b finite and non-zero; otherwise a compile error in a constant
/// expression naming the defect, and the poisoned quaternion at run time.
/// Example: `rotation_between(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0})` is rot_z(90 deg).
template <class T>
[[nodiscard]] constexpr quaternion<T> rotation_between(const vec3<T>& a, const vec3<T>& b) noexcept {
  vec3<T> ua{}, ub{};
  switch (detail::unit_direction(a, ua)) {
    case detail::scaled_status::ok: break;
    case detail::scaled_status::zero:
      detail::rotation_between_error_first_vector_is_zero();
      return detail::access::poisoned<quaternion<T>>();
    case detail::scaled_status::non_finite:
      detail::rotation_between_error_first_vector_is_not_finite();
      return detail::access::poisoned<quaternion<T>>();
  }
  switch (detail::unit_direction(b, ub)) {
    case detail::scaled_status::ok: break;
    case detail::scaled_status::zero:
      detail::rotation_between_error_second_vector_is_zero();
      return detail::access::poisoned<quaternion<T>>();
    case detail::scaled_status::non_finite:
      detail::rotation_between_error_second_vector_is_not_finite();
      return detail::access::poisoned<quaternion<T>>();
  }
  return detail::shortest_arc(ua, ub);
}

/// rotation_between, or empty when a or b is zero or not finite.
template <class T>
[[nodiscard]] constexpr std::optional<quaternion<T>> try_rotation_between(const vec3<T>& a, const vec3<T>& b) noexcept {
  vec3<T> ua{}, ub{};
  if (detail::unit_direction(a, ua) != detail::scaled_status::ok) return std::nullopt;
  if (detail::unit_direction(b, ub) != detail::scaled_status::ok) return std::nullopt;
  return detail::shortest_arc(ua, ub);
}

/// The rotation whose row Axis (the rotated frame's Axis axis) is v / |v|, reached from the
/// identity by the shortest arc: rotation_between(v, e_Axis) (header comment).
/// Precondition: v finite and non-zero; otherwise a compile error in a constant expression
/// naming the defect, and the poisoned quaternion at run time.
/// Example: `align<axis::z>(vec3<double>{1, 0, 0}).row(2) == vec3<double>{1, 0, 0}`.
template <class Axis, class T>
[[nodiscard]] constexpr quaternion<T> align(const vec3<T>& v) noexcept {
  static_assert(is_axis_v<Axis>, "rotkit: align<Axis>: Axis must be rotkit::axis::x, axis::y or axis::z");
  vec3<T> u{};
  switch (detail::unit_direction(v, u)) {
    case detail::scaled_status::ok: break;
    case detail::scaled_status::zero:
      detail::align_error_vector_is_zero();
      return detail::access::poisoned<quaternion<T>>();
    case detail::scaled_status::non_finite:
      detail::align_error_vector_is_not_finite();
      return detail::access::poisoned<quaternion<T>>();
  }
  vec3<T> e{};
  e[Axis::index] = T(1);
  return detail::shortest_arc(u, e);
}

/// align<Axis>, or empty when v is zero or not finite.
template <class Axis, class T>
[[nodiscard]] constexpr std::optional<quaternion<T>> try_align(const vec3<T>& v) noexcept {
  static_assert(is_axis_v<Axis>, "rotkit: try_align<Axis>: Axis must be rotkit::axis::x, axis::y or axis::z");
  vec3<T> u{};
  if (detail::unit_direction(v, u) != detail::scaled_status::ok) return std::nullopt;
  vec3<T> e{};
  e[Axis::index] = T(1);
  return detail::shortest_arc(u, e);
}

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_BETWEEN_HPP
