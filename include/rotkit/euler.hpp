// rotkit/euler.hpp — Euler and Tait-Bryan angles, every axis sequence, intrinsic or extrinsic,
// as types: euler<A1, A2, A3, Order, T, Unit>.
//
//   using namespace rotkit::literals;
//   using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;  // z-y'-x'' intrinsic (aerospace)
//   constexpr ypr e{90_deg, 0_deg, 0_deg};
//   static_assert(e.matrix() == rotkit::rot_z(90_deg).matrix());
//   static_assert(e.matrix() == (rotkit::rot_z(90_deg) * rotkit::rot_y(0_deg) * rotkit::rot_x(0_deg)).matrix());
//   // euler<axis::z, axis::z, axis::x, intrinsic, double> does not compile: consecutive axes equal
//
// Meaning (docs/conventions.md, "Rotation representations"): with R_a(t) the axis rotation of
// rot_x / rot_y / rot_z and the angles (a1, a2, a3) in the order of the axes,
//   intrinsic: rotate about A1 by a1, then about the moved A2 by a2, then the moved A3 by a3:
//              R = R_A1(a1) R_A2(a2) R_A3(a3)
//   extrinsic: rotate about the fixed A1 by a1, then the fixed A2 by a2, then the fixed A3 by a3:
//              R = R_A3(a3) R_A2(a2) R_A1(a1)
// so intrinsic <A1, A2, A3> (a1, a2, a3) is the same rotation as extrinsic <A3, A2, A1> (a3, a2, a1),
// e.g. yaw_pitch_roll (intrinsic z-y-x) equals roll_pitch_yaw (extrinsic x-y-z, ROS's "RPY",
// WPILib's Rotation3d(roll, pitch, yaw)) with the angles listed the other way round. The 12
// sequences: Tait-Bryan xyz xzy yxz yzx zxy zyx (three different axes) and proper Euler xyx xzx
// yxy yzy zxz zyz (A1 == A3); A1 == A2 or A2 == A3 is a compile error.
//
// From a rotation (rotation_cast<euler<...>>(R)), output ranges, in radians then converted once to
// Unit:  a1, a3 in [-pi, pi] (an exact half turn gives +pi);  a2 in [-pi/2, pi/2] (Tait-Bryan) or
// [0, pi] (proper Euler). Gimbal lock (|cos a2| <= 2 epsilon for Tait-Bryan, |sin a2| <= 2 epsilon
// for proper Euler): the angle of the rightmost factor of the product above — the rotation applied
// first to a vector: a3 for intrinsic, a1 for extrinsic — is set to exactly 0 and the other outer
// angle carries the whole rotation about the locked axis. (So yaw_pitch_roll and roll_pitch_yaw
// agree at lock: roll = 0, yaw takes it all.) The outer angle next to the lock is computed from the
// other one (Day's method), so the reconstructed rotation stays accurate even near the lock, where
// the individual angles are ill-conditioned.
//
// Invariant: the three angles are finite, or — only when made at RUN TIME from a non-finite angle
// — all NaN (the poisoned state; a compile error in a constant expression, empty from try_make).
#ifndef ROTKIT_EULER_HPP
#define ROTKIT_EULER_HPP

#include "config.hpp"

#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "axis.hpp"
#include "axis_rotation.hpp"
#include "detail/float_bits.hpp"
#include "mat.hpp"
#include "math/atan.hpp"
#include "math/sqrt.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "trig.hpp"
#include "vec.hpp"

namespace rotkit {

/// Order tags for euler<>: rotations about the moving (body) axes, or about the fixed axes.
struct intrinsic {};
struct extrinsic {};

/// Is O one of the order tags intrinsic, extrinsic?
template <class O>
struct is_euler_order : std::bool_constant<std::is_same_v<O, intrinsic> || std::is_same_v<O, extrinsic>> {};
template <class O>
inline constexpr bool is_euler_order_v = is_euler_order<O>::value;

namespace detail {

inline void euler_error_angle_is_not_finite() noexcept {}

// The second parameter of euler's deleted cross-convention constructor: never constructed by
// anyone, it exists so that its name is the message of "use of deleted function".
struct no_implicit_conversion_between_euler_conventions_write_rotation_cast_to_convert {};

// The parity of (i, j, k) for three different axes: +1 for the cyclic x-y-z orders, -1 otherwise.
constexpr int axis_parity(std::size_t i, std::size_t j) noexcept { return (j == (i + 1) % 3) ? 1 : -1; }

// The remaining axis of a proper Euler sequence (i, j, i): neither i nor j.
constexpr std::size_t remaining_axis(std::size_t i, std::size_t j) noexcept { return 3 - i - j; }

template <class T>
inline constexpr T euler_lock_tolerance = T(2) * std::numeric_limits<T>::epsilon();

// atan2 with y = -0 read as +0, so that exact half turns come out as +pi rather than -pi.
template <class T>
constexpr T atan2_pos_zero(T y, T x) noexcept {
  return math::atan2(y + T(0), x) + T(0);  // and the result -0 becomes +0
}

template <class T>
struct angles3 {
  T a, b, c;
};

// Intrinsic (i, j, k) angles (a, b, c) with R = R_i(a) R_j(b) R_k(c), in radians, from a rotation
// matrix. k == i is a proper Euler sequence. c is taken from row i (or 0 at gimbal lock), then a
// from the columns j of R R_k(-c) (Day's method: consistent with the c actually returned).
// sqrt(a^2 + b^2) through scaled_norm (detail/rsqrt.hpp): the same bits where the plain sum
// neither underflows nor overflows, and no spurious FE_UNDERFLOW for tiny entries.
template <class T>
constexpr T scaled_norm2(T a, T b) noexcept {
  const T v[2] = {a, b};
  return scaled_norm(v);
}

template <class T>
constexpr angles3<T> intrinsic_angles_from_matrix(const mat3<T>& R, std::size_t i, std::size_t j,
                                                  std::size_t k) noexcept {
  angles3<T> r{T(0), T(0), T(0)};
  if (k != i) {  // Tait-Bryan
    const T s = T(axis_parity(i, j));
    // row i = (cos b cos c) e_i - s (cos b sin c) e_j + s (sin b) e_k
    const T rii = R(i, i), rij = R(i, j);
    // scaled_norm: the bits of sqrt(rii^2 + rij^2) unless that underflows (no spurious FE_UNDERFLOW)
    const T cb = scaled_norm2(rii, rij);
    r.b = atan2_pos_zero(ROTKIT_MUL(s, R(i, k)), cb);
    T cc = T(1), sc = T(0);
    if (cb > euler_lock_tolerance<T>) {
      r.c = atan2_pos_zero(ROTKIT_MUL(-s, rij), rii);
      cc = rii / cb;
      sc = -s * rij / cb;
    }
    // column j of R R_k(-c) = cos c R e_j + s sin c R e_i = R_i(a) e_j = cos a e_j + s sin a e_k
    // products below 2 m dropped (product_unless_tiny): entries are bounded by 1, no spurious FE_UNDERFLOW
    r.a = atan2_pos_zero(product_unless_tiny(s * cc, R(k, j)) + product_unless_tiny(sc, R(k, i)),
                         product_unless_tiny(cc, R(j, j)) + product_unless_tiny(s * sc, R(j, i)));
  } else {  // proper Euler (i, j, i); m is the remaining axis
    const std::size_t m = remaining_axis(i, j);
    const T s = T(axis_parity(i, j));
    // row i = (cos b) e_i + (sin b sin c) e_j + s (sin b cos c) e_m
    const T rij = R(i, j), rim = R(i, m);
    const T sb = scaled_norm2(rij, rim);
    r.b = atan2_pos_zero(sb, R(i, i));
    T cc = T(1), sc = T(0);
    if (sb > euler_lock_tolerance<T>) {
      r.c = atan2_pos_zero(rij, s * rim);
      cc = s * rim / sb;
      sc = rij / sb;
    }
    // column j of R R_i(-c) = cos c R e_j - s sin c R e_m = R_i(a) e_j = cos a e_j + s sin a e_m
    r.a = atan2_pos_zero(product_unless_tiny(s * cc, R(m, j)) - product_unless_tiny(sc, R(m, m)),
                         product_unless_tiny(cc, R(j, j)) - product_unless_tiny(s * sc, R(j, m)));
  }
  return r;
}

}  // namespace detail

/// euler<A1, A2, A3, Order, T, Unit>: three angles (of unit Unit, default radians) about the axes
/// A1, A2, A3 (rotkit::axis::x / y / z), intrinsic or extrinsic (see the header comment).
template <class A1, class A2, class A3, class Order, class T, class Unit = radian>
class euler : public rotation_base<euler<A1, A2, A3, Order, T, Unit>> {
  static_assert(is_axis_v<A1> && is_axis_v<A2> && is_axis_v<A3>,
                "rotkit: euler<A1, A2, A3, Order, T>: A1, A2, A3 must be rotkit::axis::x, axis::y or axis::z");
  static_assert(!std::is_same_v<A1, A2> && !std::is_same_v<A2, A3>,
                "rotkit: euler<A1, A2, A3, Order, T>: consecutive axes must differ (A1 == A2 or A2 == A3 "
                "rotates twice about one axis, which is not an Euler sequence); the 12 sequences are "
                "xyz xzy yxz yzx zxy zyx and xyx xzx yxy yzy zxz zyz");
  static_assert(is_euler_order_v<Order>,
                "rotkit: euler<A1, A2, A3, Order, T>: Order must be rotkit::intrinsic or rotkit::extrinsic");
  static_assert(detail::is_supported_float_v<T>, "rotkit: euler<A1, A2, A3, Order, T>: T must be float or double");

 public:
  using first_axis = A1;
  using second_axis = A2;
  using third_axis = A3;
  using order = Order;
  using value_type = T;
  using unit = Unit;
  using angle_type = angle<T, Unit>;
  /// Three different axes (Tait-Bryan), or A1 == A3 (proper Euler).
  static constexpr bool is_tait_bryan = !std::is_same_v<A1, A3>;

  /// All angles zero: the identity.
  constexpr euler() noexcept = default;

  /// The angles in the order of the axes. Checked: a non-finite angle is a compile error in a
  /// constant expression (euler_error_angle_is_not_finite) and the poisoned value at run time.
  constexpr euler(angle_type a1, angle_type a2, angle_type a3) noexcept : a_{a1, a2, a3} {
    if (finite()) return;
    detail::euler_error_angle_is_not_finite();
    poison();
  }

  /// The same convention in another unit of the same T: implicit, each angle rounded once (as
  /// angle's own unit conversion; the angles keep their values, in range or not: rotation_cast
  /// returns them in the target's ranges).
  template <class U2, class = std::enable_if_t<!std::is_same_v<U2, Unit>>>
  constexpr euler(const euler<A1, A2, A3, Order, T, U2>& o) noexcept  // NOLINT(google-explicit-constructor)
      : a_{angle_type{o.first()}, angle_type{o.second()}, angle_type{o.third()}} {}

  /// Another convention (axis sequence or intrinsic/extrinsic) or value type: not a conversion
  /// that may happen silently, so this constructor is deleted. Deleted rather than a static_assert
  /// in a body: overload resolution then fails in the immediate context, so detection idioms see
  /// the truth (std::is_convertible_v and std::is_constructible_v are false, SFINAE drops the
  /// overload), while direct use is still an error whose text names the remedy through the second
  /// parameter's type (never passed; it only appears in "use of deleted function ..."):
  ///   rotkit::euler<axis::x, axis::y, axis::z, intrinsic, double> f = ypr_value;  // error:
  ///     ... euler(const euler<...>&, detail::no_implicit_conversion_between_euler_conventions_
  ///         write_rotation_cast_to_convert) ... deleted
  ///   auto g = rotkit::rotation_cast<euler<axis::x, axis::y, axis::z, intrinsic, double>>(ypr_value);  // ok
  /// (Intrinsic <A1, A2, A3> (a1, a2, a3) is the same rotation as extrinsic <A3, A2, A1> (a3, a2, a1).)
  template <class B1, class B2, class B3, class O2, class T2, class U2,
            class = std::enable_if_t<!(std::is_same_v<B1, A1> && std::is_same_v<B2, A2> && std::is_same_v<B3, A3> &&
                                       std::is_same_v<O2, Order> && std::is_same_v<T2, T>)>>
  // Clang quotes this line in its "marked deleted here" note and GCC in "declared here": the
  // comment on it is part of the diagnostic.
  // NOLINTNEXTLINE(google-explicit-constructor)
  euler(const euler<B1, B2, B3, O2, T2, U2>&,  // rotkit: no implicit conversion; rotation_cast<To>(e)
        detail::no_implicit_conversion_between_euler_conventions_write_rotation_cast_to_convert = {}) = delete;

  /// The run-time form: empty if an angle is not finite.
  [[nodiscard]] static constexpr std::optional<euler> try_make(angle_type a1, angle_type a2, angle_type a3) noexcept {
    euler e;
    e.a_[0] = a1;
    e.a_[1] = a2;
    e.a_[2] = a3;
    if (!e.finite()) return std::nullopt;
    return e;
  }

  /// The angle about A1, A2, A3 respectively.
  [[nodiscard]] constexpr angle_type first() const noexcept { return a_[0]; }
  [[nodiscard]] constexpr angle_type second() const noexcept { return a_[1]; }
  [[nodiscard]] constexpr angle_type third() const noexcept { return a_[2]; }

  /// The product of the three axis rotations in the order of the header comment (exact for
  /// quarter turns in degrees, turns or gradians: every factor is then 0/+-1).
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept {
    const axis_rotation<A1, T> r1{a_[0]};
    const axis_rotation<A2, T> r2{a_[1]};
    const axis_rotation<A3, T> r3{a_[2]};
    if constexpr (std::is_same_v<Order, intrinsic>) {
      return rotation_matrix_product(rotation_matrix_product(r1.matrix(), r2.matrix()), r3.matrix());
    } else {
      return rotation_matrix_product(rotation_matrix_product(r3.matrix(), r2.matrix()), r1.matrix());
    }
  }
  // row(i), col(i), transpose(), ==, !=: rotation_base.

  /// The inverse rotation, exactly: the reversed axis sequence with the angles negated and
  /// reversed (intrinsic R1 R2 R3 inverts to R3^-1 R2^-1 R1^-1, which is again intrinsic);
  /// transpose() returns the same.
  [[nodiscard]] constexpr euler<A3, A2, A1, Order, T, Unit> inverse() const noexcept {
    return detail::access::unchecked<euler<A3, A2, A1, Order, T, Unit>>(-a_[2], -a_[1], -a_[0]);
  }

  /// p' = R p, by the three axis rotations in turn (4 multiplications each); equal to
  /// matrix() * p to rounding. Evaluates the trigonometry on each call.
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept {
    const axis_rotation<A1, T> r1{a_[0]};
    const axis_rotation<A2, T> r2{a_[1]};
    const axis_rotation<A3, T> r3{a_[2]};
    if constexpr (std::is_same_v<Order, intrinsic>) {
      return r1 * (r2 * (r3 * p));
    } else {
      return r3 * (r2 * (r1 * p));
    }
  }

  /// Composition is not closed in Euler angles: the product is the rotation3 of the matrix
  /// product (the rule for every pair without an exact closed form, see rotation_cast.hpp).
  constexpr rotation3<T> operator*(const euler& b) const noexcept {
    return detail::access::unchecked(detail::rotation_matrix_product(matrix(), b.matrix()));
  }

 private:
  friend struct detail::access;
  constexpr euler(detail::unchecked_t, angle_type first_angle, angle_type second_angle, angle_type third_angle) noexcept
      : a_{first_angle, second_angle, third_angle} {}
  static constexpr euler poisoned() noexcept {
    const angle_type n{detail::quiet_nan<T>()};
    return euler{detail::unchecked_t{}, n, n, n};
  }
  // == (rotation_base): exact equality of the three angles (not of the rotations: see
  // same_rotation).
  constexpr bool stored_equal(const euler& b) const noexcept {
    return a_[0] == b.a_[0] && a_[1] == b.a_[1] && a_[2] == b.a_[2];
  }
  constexpr bool finite() const noexcept {
    return detail::is_finite(a_[0].value()) && detail::is_finite(a_[1].value()) && detail::is_finite(a_[2].value());
  }
  constexpr void poison() noexcept {
    const T n = detail::quiet_nan<T>();
    a_[0] = a_[1] = a_[2] = angle_type{n};
  }

  angle_type a_[3]{};
};

/// Aerospace yaw, pitch, roll: intrinsic z-y'-x'' (first() = yaw about z, second() = pitch about
/// the new y, third() = roll about the newest x). R = Rz(yaw) Ry(pitch) Rx(roll).
template <class T, class Unit = radian>
using yaw_pitch_roll = euler<axis::z, axis::y, axis::x, intrinsic, T, Unit>;

/// Roll, pitch, yaw about the fixed axes x, y, z (ROS RPY, WPILib Rotation3d(roll, pitch, yaw)):
/// extrinsic x-y-z, first() = roll. The same rotation as yaw_pitch_roll{yaw, pitch, roll}.
template <class T, class Unit = radian>
using roll_pitch_yaw = euler<axis::x, axis::y, axis::z, extrinsic, T, Unit>;

template <class E>
struct is_euler : std::false_type {};
template <class A1, class A2, class A3, class O, class T, class U>
struct is_euler<euler<A1, A2, A3, O, T, U>> : std::true_type {};
template <class E>
inline constexpr bool is_euler_v = is_euler<E>::value;

namespace detail {

template <class A1, class A2, class A3, class O, class T, class U>
constexpr bool is_poisoned(const euler<A1, A2, A3, O, T, U>& e) noexcept {
  return !is_finite(e.first().value()) || !is_finite(e.second().value()) || !is_finite(e.third().value());
}

// The Euler angles of a rotation matrix for the convention E (see the header comment for ranges
// and the gimbal-lock rule). Precondition: m is a rotation matrix. A matrix with a non-finite
// entry gives all three angles NaN (the poisoned euler), decided on the bits first: the gimbal
// test `cb > tolerance` is false for NaN and would otherwise set the locked angle to exactly 0.
template <class E>
constexpr E euler_from_matrix(const mat3<typename E::value_type>& m) noexcept {
  using T = typename E::value_type;
  using U = typename E::unit;
  constexpr std::size_t i1 = E::first_axis::index, i2 = E::second_axis::index, i3 = E::third_axis::index;
  if (!all_finite(m)) {
    const angle<T, U> nan{quiet_nan<T>()};
    return access::unchecked<E>(nan, nan, nan);
  }
  if constexpr (std::is_same_v<typename E::order, intrinsic>) {
    const angles3<T> r = intrinsic_angles_from_matrix(m, i1, i2, i3);
    return access::unchecked<E>(angle<T, U>{radians<T>{r.a}}, angle<T, U>{radians<T>{r.b}},
                                angle<T, U>{radians<T>{r.c}});
  } else {
    // extrinsic <A1, A2, A3> (a1, a2, a3) = intrinsic <A3, A2, A1> (a3, a2, a1)
    const angles3<T> r = intrinsic_angles_from_matrix(m, i3, i2, i1);
    return access::unchecked<E>(angle<T, U>{radians<T>{r.c}}, angle<T, U>{radians<T>{r.b}},
                                angle<T, U>{radians<T>{r.a}});
  }
}

}  // namespace detail

}  // namespace rotkit

#endif  // ROTKIT_EULER_HPP
