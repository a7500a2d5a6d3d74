// rotkit/axis_angle.hpp — a rotation by an angle about a unit axis: axis_angle<T, Unit>.
//
//   using namespace rotkit::literals;
//   constexpr rotkit::axis_angle r{rotkit::vec3<double>{0, 0, 2}, 90_deg};   // CTAD: <double, degree>
//   static_assert(r.axis() == rotkit::vec3<double>{0, 0, 1});              // normalised
//   static_assert(r.matrix() == rotkit::rot_z(90_deg).matrix());           // Rodrigues, exact here
//   // rotkit::axis_angle{rotkit::vec3<double>{0, 0, 0}, 90_deg} in a constant expression does not
//   // compile: "axis_angle_error_axis_is_zero"
//
// Conventions: right-hand rule about the axis (a positive angle about e_z turns x toward y, as
// rot_z), active rotation p' = R p with R = cos(a) I + sin(a) [n]x + (1 - cos(a)) n n^T
// (Rodrigues). The angle keeps its unit (degrees stay degrees, so quarter turns stay exact);
// axis_angle<T> alone means radians, and axis_angle<double>{axis, 90_deg} converts 90 degrees to
// radians (rounded once) like any radians<double> would.
//
// Invariant: axis() is a unit vector (normalised on construction; a unit vector with one non-zero
// component is kept exactly) and angle() is finite — or, only when made at RUN TIME from a zero
// or non-finite axis or a non-finite angle, the poisoned state whose axis and angle are NaN (in a
// constant expression that input is a compile error naming the problem; use try_make at run time).
//
// (n, a), (-n, -a) and (n, a + full turn) are the same rotation and different axis_angle values:
// operator== compares the stored values, same_rotation (rotation_base.hpp) compares rotations.
// Conversions to and from the other representations: rotation_cast (rotation_cast.hpp). From a
// rotation, the axis-angle comes back with the angle in [0, half turn] and, for the identity,
// the axis (1, 0, 0) (as Eigen's AngleAxis); it goes through Shepperd's quaternion, so it is
// accurate near the identity (angle ~ 2|v|) and near half turns alike.
#ifndef ROTKIT_AXIS_ANGLE_HPP
#define ROTKIT_AXIS_ANGLE_HPP

#include "config.hpp"

#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "math/atan.hpp"
#include "math/sqrt.hpp"
#include "quaternion.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "trig.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

inline void axis_angle_error_axis_is_zero() noexcept {}
inline void axis_angle_error_axis_is_not_finite() noexcept {}
inline void axis_angle_error_angle_is_not_finite() noexcept {}

enum class axis_angle_defect { none, axis_zero, axis_non_finite, angle_non_finite };

}  // namespace detail

/// axis_angle<T, Unit>: rotation by angle() (an angle<T, Unit>) about the unit vector axis().
template <class T, class Unit = radian>
class axis_angle : public rotation_base<axis_angle<T, Unit>> {
  static_assert(detail::is_supported_float_v<T>, "rotkit: axis_angle<T, Unit> needs float or double");

 public:
  using value_type = T;
  using unit = Unit;
  using angle_type = rotkit::angle<T, Unit>;

  /// The identity: angle 0 about (1, 0, 0).
  constexpr axis_angle() noexcept = default;

  /// Rotation by `a` about `axis` (any finite non-zero vector: it is normalised). Checked: a zero
  /// or non-finite axis or a non-finite angle is a compile error in a constant expression
  /// (axis_angle_error_axis_is_zero / _axis_is_not_finite / _angle_is_not_finite) and the
  /// poisoned value at run time.
  constexpr axis_angle(const vec3<T>& axis, angle_type a) noexcept : a_(a) {
    switch (init(axis, a)) {
      case detail::axis_angle_defect::none: return;
      case detail::axis_angle_defect::axis_zero: detail::axis_angle_error_axis_is_zero(); break;
      case detail::axis_angle_defect::axis_non_finite: detail::axis_angle_error_axis_is_not_finite(); break;
      case detail::axis_angle_defect::angle_non_finite: detail::axis_angle_error_angle_is_not_finite(); break;
    }
    poison();
  }

  /// The run-time form: empty for a zero or non-finite axis or a non-finite angle.
  [[nodiscard]] static constexpr std::optional<axis_angle> try_make(const vec3<T>& axis, angle_type a) noexcept {
    axis_angle r;
    if (r.init(axis, a) != detail::axis_angle_defect::none) return std::nullopt;
    return r;
  }

  [[nodiscard]] constexpr const vec3<T>& axis() const noexcept { return n_; }
  [[nodiscard]] constexpr angle_type angle() const noexcept { return a_; }

  /// Rodrigues' matrix, R = c I + s [n]x + v n n^T with (s, c) = sincos(angle) (exact reduction
  /// in the angle's unit) and v = 1 - c, computed as s^2 / (1 + c) when c > 1/2 (no cancellation
  /// for small angles). Diagonal entries as 1 - v (1 - n_i^2) when n_i^2 >= 1/2, else c + v n_i^2,
  /// so that a principal axis gives exactly the axis_rotation matrix (e.g. rot_z's).
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept {
    const sincos_result<T> sc = sincos(a_);
    const T c = sc.cos, s = sc.sin;
    // Every product goes through detail::product_unless_tiny (dropped below twice the smallest
    // normal m): a tiny angle (s ~ 1e-160, v ~ s^2) raises no spurious FE_UNDERFLOW. The factors
    // are bounded by 1, so only an entry within 2^(P+5) m of zero can change, by at most 4 m.
    const auto m = [](T a, T b) { return detail::product_unless_tiny(a, b); };
    const T v = c > T(0.5) ? m(s, s) / (T(1) + c) : T(1) - c;
    const T x = n_[0], y = n_[1], z = n_[2];
    const T xx = m(x, x), yy = m(y, y), zz = m(z, z);
    const auto diag = [v, c, m](T ii, T other) { return ii >= T(0.5) ? T(1) - m(v, other) : c + m(v, ii); };
    const T vxy = m(m(v, x), y), vxz = m(m(v, x), z), vyz = m(m(v, y), z);
    return {diag(xx, yy + zz), vxy - m(s, z), vxz + m(s, y), vxy + m(s, z),    diag(yy, xx + zz),
            vyz - m(s, x),     vxz - m(s, y), vyz + m(s, x), diag(zz, xx + yy)};
  }
  // row(i), col(i), transpose(), ==, !=: rotation_base.

  /// The inverse: the same axis, the opposite angle (exact); transpose() returns the same.
  [[nodiscard]] constexpr axis_angle inverse() const noexcept { return axis_angle{detail::unchecked_t{}, n_, -a_}; }

  /// p' = R p, equal to matrix() * p (the trigonometry is evaluated on each call: convert to
  /// rotation3 or quaternion once when rotating many vectors).
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept { return matrix() * p; }

  /// Composition is not closed in axis-angle form: the product is the rotation3 of the matrix
  /// product (rotkit's rule for every pair that has no exact closed form, see rotation_cast.hpp).
  constexpr rotation3<T> operator*(const axis_angle& b) const noexcept {
    return detail::access::unchecked(detail::rotation_matrix_product(matrix(), b.matrix()));
  }

 private:
  friend struct detail::access;
  constexpr axis_angle(detail::unchecked_t, const vec3<T>& unit_axis, angle_type finite_angle) noexcept
      : n_(unit_axis), a_(finite_angle) {}
  static constexpr axis_angle poisoned() noexcept {
    const T n = detail::quiet_nan<T>();
    return axis_angle{detail::unchecked_t{}, vec3<T>{n, n, n}, angle_type{n}};
  }
  // == (rotation_base): exact equality of the stored axis and angle (not of the rotations: see
  // same_rotation).
  constexpr bool stored_equal(const axis_angle& b) const noexcept { return n_ == b.n_ && a_ == b.a_; }

  constexpr detail::axis_angle_defect init(const vec3<T>& axis, angle_type a) noexcept {
    a_ = a;
    const T in[3] = {axis[0], axis[1], axis[2]};
    T out[3] = {};
    switch (detail::normalize_into(in, out)) {
      case detail::scaled_status::zero: return detail::axis_angle_defect::axis_zero;
      case detail::scaled_status::non_finite: return detail::axis_angle_defect::axis_non_finite;
      case detail::scaled_status::ok: break;
    }
    if (!detail::is_finite(a.value())) return detail::axis_angle_defect::angle_non_finite;
    n_ = vec3<T>{out[0], out[1], out[2]};
    return detail::axis_angle_defect::none;
  }
  constexpr void poison() noexcept {
    const T n = detail::quiet_nan<T>();
    n_ = vec3<T>{n, n, n};
    a_ = angle_type{n};
  }

  vec3<T> n_{T(1), T(0), T(0)};
  angle_type a_{};
};

template <class T, class U>
axis_angle(vec3<T>, angle<T, U>) -> axis_angle<T, U>;

namespace detail {

template <class T, class U>
constexpr bool is_poisoned(const axis_angle<T, U>& r) noexcept {
  return !is_finite(r.angle().value()) || !is_finite(r.axis()[0]) || !is_finite(r.axis()[1]) || !is_finite(r.axis()[2]);
}

// (cos(a/2), sin(a/2) n), canonical (w >= 0). a/2 is exact in every unit (a power of two), so a
// quarter turn in degrees gives exactly the 45-degree sine and cosine.
template <class T, class U>
constexpr quaternion<T> quaternion_from_axis_angle(const axis_angle<T, U>& r) noexcept {
  const sincos_result<T> h = sincos(r.angle() / 2);
  const vec3<T>& n = r.axis();
  return access::unchecked(h.cos, ROTKIT_MUL(h.sin, n[0]), ROTKIT_MUL(h.sin, n[1]), ROTKIT_MUL(h.sin, n[2]))
      .canonical();
}

// The inverse map on the canonical quaternion (w >= 0): angle = 2 atan2(|v|, w) in [0, pi] and
// axis = v / |v|. |v| is taken as m sqrt(sum (v_i/m)^2) with m = max |v_i|, so a vector part with
// one non-zero component gives exactly that axis and atan2(|v|, w) sees |v| exactly (squares below
// the smallest normal are dropped: the same bits, no spurious FE_UNDERFLOW). For v = 0
// (the identity) the axis is (1, 0, 0). Result in radians. A quaternion with a non-finite
// component gives the poisoned axis_angle (all NaN), never the identity: the test is on the
// bits, before any comparison (a NaN compares false with everything, so a `abs(c) > m` search
// alone would leave m = 0 and report the identity).
template <class T>
constexpr axis_angle<T, radian> axis_angle_from_quaternion(const quaternion<T>& q_in) noexcept {
  if (is_poisoned(q_in)) {
    const T nan = quiet_nan<T>();
    return access::unchecked(vec3<T>{nan, nan, nan}, radians<T>{nan});
  }
  const quaternion<T> q = q_in.canonical();
  const T v[3] = {q.x(), q.y(), q.z()};
  T m = T(0);
  for (T c : v)
    if (abs(c) > m) m = abs(c);
  if (detail::exactly_equal(m, T(0))) return access::unchecked(vec3<T>{T(1), T(0), T(0)}, radians<T>{T(0)});
  const T r0 = v[0] / m, r1 = v[1] / m, r2 = v[2] / m;
  // One r_i is 1, so the sum is at least 1 and a square below the smallest normal (|r_i| <
  // sqrt_min) cannot change it ((A) and (C) of detail/rsqrt.hpp): dropped, no FE_UNDERFLOW.
  const T n = math::sqrt((square_unless_negligible(r0) + square_unless_negligible(r1)) +
                         square_unless_negligible(r2));  // in [1, sqrt 3]
  const T angle = ROTKIT_MUL(T(2), math::atan2(m * n, q.w()));
  return access::unchecked(vec3<T>{r0 / n, r1 / n, r2 / n}, radians<T>{angle});
}

}  // namespace detail

}  // namespace rotkit

#endif  // ROTKIT_AXIS_ANGLE_HPP
