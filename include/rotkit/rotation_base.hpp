// rotkit/rotation_base.hpp — the members every rotation type shares, written once:
// rotation_base<Derived> (CRTP), the one passkey detail::access, and same_rotation.
//
//   using namespace rotkit::literals;
//   constexpr auto R = rotkit::rot_z(90_deg);                   // any rotation type
//   static_assert(R.row(0) == R.matrix().row(0) && R.col(1) == R.matrix().col(1));
//   static_assert(R.transpose() == R.inverse() && R != R.inverse());
//   static_assert(rotkit::same_rotation(R, rotkit::rotation3<double>{R.matrix()}));
//
// A rotation type D (rotation2, axis_rotation, rotation3, quaternion, axis_angle, euler,
// rotation_vector) derives
// from rotation_base<D> and defines
//   * matrix()  — its matrix (mat2<T> for rotation2, mat3<T> otherwise; p' = matrix() p);
//   * inverse() — the inverse rotation, computed in D's own form;
//   * private stored_equal(const D&) — exact equality of what D stores;
//   * private static poisoned() and a private constructor taking detail::unchecked_t first,
//     reached only through detail::access (rotkit's own constructions).
// (rotation2 and axis_rotation, which both store a (cos, sin) pair, get inverse(), stored_equal,
// poisoned() and those constructors from detail::plane_rotation_base.)
// rotation_base<D> then gives row(i), col(i), transpose() and ==, != with the same meaning on
// every type: row(i) / col(i) are matrix().row(i) / matrix().col(i) (rows: the rotated frame's
// axes, docs/conventions.md), transpose() is inverse() (a rotation's transpose is its inverse),
// == compares the stored values exactly (not the rotations: see same_rotation), != is !(==).
#ifndef ROTKIT_ROTATION_BASE_HPP
#define ROTKIT_ROTATION_BASE_HPP

#include "config.hpp"

#include <cstddef>
#include <type_traits>

#include "detail/float_bits.hpp"
#include "mat.hpp"
#include "vec.hpp"

namespace rotkit {

template <class T, class Unit>
class angle;
template <class T>
class rotation2;
template <class T>
class rotation3;
template <class Axis, class T>
class axis_rotation;
template <class T>
class quaternion;
template <class T, class Unit>
class axis_angle;
template <class A1, class A2, class A3, class Order, class T, class Unit>
class euler;
template <class T>
class rotation_vector;

namespace detail {

/// The first parameter of the rotation types' private constructors that store their arguments
/// unchecked.
struct unchecked_t {
  explicit unchecked_t() = default;
};

/// The one passkey: rotkit's own constructions whose result is valid by the mathematics (products,
/// conversions, table entries) and the poisoned values. Every rotation type befriends it.
struct access {
  /// rotation3<T> holding m.
  template <class T>
  static constexpr rotation3<T> unchecked(const mat3<T>& m) noexcept {
    return rotation3<T>{unchecked_t{}, m};
  }
  /// quaternion<T>{w, x, y, z}, components known to be unit.
  template <class T>
  static constexpr quaternion<T> unchecked(T w, T x, T y, T z) noexcept {
    return quaternion<T>{unchecked_t{}, w, x, y, z};
  }
  /// axis_angle<T, U> with axis n known to be unit and a finite angle.
  template <class T, class U>
  static constexpr axis_angle<T, U> unchecked(const vec3<T>& n, angle<T, U> a) noexcept {
    return axis_angle<T, U>{unchecked_t{}, n, a};
  }
  /// rotation_vector<T> holding v, known to be finite.
  template <class T>
  static constexpr rotation_vector<T> unchecked(const vec3<T>& v) noexcept {
    return rotation_vector<T>{unchecked_t{}, v};
  }
  /// The euler E with three angles known to be finite.
  template <class E>
  static constexpr E unchecked(typename E::angle_type a1, typename E::angle_type a2,
                               typename E::angle_type a3) noexcept {
    return E{unchecked_t{}, a1, a2, a3};
  }
  /// rotation2<T> or axis_rotation<A, T> from a (cos, sin) pair that rotkit computed itself
  /// (e.g. correctly rounded table entries): no arithmetic, no check.
  template <class Rot, class T>
  static constexpr Rot from_cos_sin(T c, T s) noexcept {
    return Rot{unchecked_t{}, c, s};
  }
  /// The poisoned value of Rot: every stored number NaN.
  template <class Rot>
  static constexpr Rot poisoned() noexcept {
    return Rot::poisoned();
  }
  template <class Rot>
  static constexpr bool stored_equal(const Rot& a, const Rot& b) noexcept {
    return a.stored_equal(b);
  }
};

template <class R>
struct is_quaternion : std::false_type {};
template <class T>
struct is_quaternion<quaternion<T>> : std::true_type {};

}  // namespace detail

/// rotation_base<Derived>: row, col, transpose, == and != of every rotation type (see the header
/// comment for what Derived provides).
template <class Derived>
class rotation_base {
 public:
  /// Row i of matrix(): axis i of the rotated frame (the derivation's x', y', z').
  [[nodiscard]] constexpr auto row(std::size_t i) const noexcept { return self().matrix().row(i); }
  /// Column i of matrix(): R e_i, the image of the i-th basis vector.
  [[nodiscard]] constexpr auto col(std::size_t i) const noexcept { return self().matrix().col(i); }
  /// The transpose of a rotation is its inverse: the value inverse() returns.
  [[nodiscard]] constexpr auto transpose() const noexcept { return self().inverse(); }

  /// Exact equality of the stored values (-0 == +0; NaN is unequal to everything). Two values of
  /// one type that store different numbers compare unequal even when they are the same rotation
  /// (q and -q, (n, a) and (-n, -a)): compare rotations with same_rotation.
  friend constexpr bool operator==(const Derived& a, const Derived& b) noexcept {
    return detail::access::stored_equal(a, b);
  }
  friend constexpr bool operator!=(const Derived& a, const Derived& b) noexcept { return !(a == b); }

 private:
  friend Derived;  // only Derived derives from rotation_base<Derived>
  constexpr rotation_base() noexcept = default;
  [[nodiscard]] constexpr const Derived& self() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Is R a 3D rotation type of rotkit (rotation3, axis_rotation, quaternion, axis_angle, euler,
/// rotation_vector)?
template <class R, class = void>
struct is_rotation_type : std::false_type {};
template <class R>
struct is_rotation_type<R, std::enable_if_t<std::is_base_of_v<rotation_base<R>, R>>>
    : std::bool_constant<
          std::is_same_v<std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const R&>().matrix())>>,
                         mat3<typename R::value_type>>> {};
template <class R>
inline constexpr bool is_rotation_type_v = is_rotation_type<R>::value;

namespace detail {
template <class A, class B, class = void>
struct same_value_rotations : std::false_type {};
template <class A, class B>
struct same_value_rotations<A, B, std::enable_if_t<is_rotation_type_v<A> && is_rotation_type_v<B>>>
    : std::is_same<typename A::value_type, typename B::value_type> {};
}  // namespace detail

/// Same rotation, exactly: for two quaternions a == b || a == -b (the double cover), otherwise
/// equal matrices ((n, a) and (-n, -a) axis-angles, or Euler angles a full turn apart in degrees,
/// give equal matrices). Both operands are 3D rotation types of the same value type.
template <class A, class B, class = std::enable_if_t<detail::same_value_rotations<A, B>::value>>
[[nodiscard]] constexpr bool same_rotation(const A& a, const B& b) noexcept {
  if constexpr (detail::is_quaternion<A>::value && detail::is_quaternion<B>::value) {
    return a == b || a == -b;
  } else {
    return a.matrix() == b.matrix();
  }
}

/// Same rotation within tol. Two quaternions: every component of a - b, or every component of
/// a + b, is at most tol in magnitude (for unit quaternions this bounds the rotation angle between
/// them by about 4 tol). Otherwise: every entry of the two matrices differs by at most tol (about
/// the rotation angle between them, in radians). NaN compares false.
template <class A, class B, class = std::enable_if_t<detail::same_value_rotations<A, B>::value>>
[[nodiscard]] constexpr bool same_rotation(const A& a, const B& b, typename A::value_type tol) noexcept {
  if constexpr (detail::is_quaternion<A>::value && detail::is_quaternion<B>::value) {
    const auto p = a.wxyz(), q = b.wxyz();
    bool minus = true, plus = true;
    for (std::size_t i = 0; i < 4; ++i) {
      if (!(detail::abs(p[i] - q[i]) <= tol)) minus = false;
      if (!(detail::abs(p[i] + q[i]) <= tol)) plus = false;
    }
    return minus || plus;
  } else {
    const auto ma = a.matrix();
    const auto mb = b.matrix();
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (!(detail::abs(ma(i, j) - mb(i, j)) <= tol)) return false;
    return true;
  }
}

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_BASE_HPP
