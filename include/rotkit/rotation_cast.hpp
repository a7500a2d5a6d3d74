// rotkit/rotation_cast.hpp — conversions between every pair of rotation representations, with one
// spelling mirroring angle_cast; mixed-type composition; same_rotation for any two rotations.
//
//   using namespace rotkit::literals;
//   constexpr auto R = rotkit::rot_z(90_deg) * rotkit::rot_x(90_deg);                 // rotation3<double>
//   constexpr auto q = rotkit::rotation_cast<rotkit::quaternion<double>>(R);          // Shepperd
//   constexpr auto e = rotkit::rotation_cast<rotkit::yaw_pitch_roll<double, rotkit::degree>>(q);
//   static_assert(e == rotkit::yaw_pitch_roll<double, rotkit::degree>{90_deg, 0_deg, 90_deg});
//   static_assert(rotkit::rotation_cast<rotkit::rotation3<double>>(e) == R);             // exact here
//   static_assert(std::is_same_v<decltype(q * R), rotkit::rotation3<double>>);          // mixed product
//
// rotation_cast<To>(from):
//   To:   rotation3<T>, quaternion<T>, axis_angle<T, Unit>, euler<A1, A2, A3, Order, T, Unit>.
//         (axis_rotation is not a target: a general rotation is not about a principal axis.)
//   from: any of those, an axis_rotation<Axis, T>, or a mat3<T>, which must be a rotation: checked
//         like rotation3::from_matrix (a compile error naming the defect in a constant expression;
//         at run time the poisoned result — use try_rotation_cast there).
//   Routes: to rotation3 through from.matrix(); to quaternion by Shepperd's method on the matrix
//   (from axis_angle directly by the half angle); to axis_angle through the quaternion (accurate
//   near 0 and near a half turn); to euler from the matrix. Results in canonical form: quaternion
//   w >= 0, axis_angle angle in [0, half turn], Euler ranges as in euler.hpp. Same type: returned
//   unchanged. Same convention, other unit: the angles converted (rounded once).
//   Value type: as angle_cast, the representation is converted in the wider of the two types and
//   rounded once to the narrower; a float rotation widened to double is re-normalised in double
//   (a float-accurate matrix or quaternion is not unit within double's tolerance otherwise).
//
// try_rotation_cast<To>(from): std::optional<To>, empty when the source is not a valid rotation:
// a mat3 that is not a rotation within default_tolerance, a rotation3 whose matrix no longer is (a
// poisoned or drifted one), a quaternion that is not unit within default_tolerance, or a poisoned
// axis_angle, euler or axis_rotation (non-finite).
//
// Composition rule for mixed types: a * b with a and b of different rotation types (same T) is the
// rotation3<T> of the matrix product a.matrix() * b.matrix(). Same-type products keep the type
// where it is closed (rotation3, quaternion, same-axis axis_rotation) and are rotation3 otherwise
// (axis_angle, euler, axis rotations about different axes).
#ifndef ROTKIT_ROTATION_CAST_HPP
#define ROTKIT_ROTATION_CAST_HPP

#include <cstddef>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "axis_angle.hpp"
#include "axis_rotation.hpp"
#include "checks.hpp"
#include "detail/float_bits.hpp"
#include "euler.hpp"
#include "mat.hpp"
#include "quaternion.hpp"
#include "rotation3.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

enum class representation_kind { none, matrix, rotation3, quaternion, axis_angle, euler, axis_rotation };

template <class R>
struct representation_traits {
  static constexpr representation_kind kind = representation_kind::none;
};
template <class T>
struct representation_traits<mat<T, 3, 3>> {
  static constexpr representation_kind kind = representation_kind::matrix;
  using value_type = T;
};
template <class T>
struct representation_traits<rotation3<T>> {
  static constexpr representation_kind kind = representation_kind::rotation3;
  using value_type = T;
  template <class T2>
  using rebind = rotation3<T2>;
};
template <class T>
struct representation_traits<quaternion<T>> {
  static constexpr representation_kind kind = representation_kind::quaternion;
  using value_type = T;
  template <class T2>
  using rebind = quaternion<T2>;
};
template <class T, class U>
struct representation_traits<axis_angle<T, U>> {
  static constexpr representation_kind kind = representation_kind::axis_angle;
  using value_type = T;
  template <class T2>
  using rebind = axis_angle<T2, U>;
};
template <class A1, class A2, class A3, class O, class T, class U>
struct representation_traits<euler<A1, A2, A3, O, T, U>> {
  static constexpr representation_kind kind = representation_kind::euler;
  using value_type = T;
  template <class T2>
  using rebind = euler<A1, A2, A3, O, T2, U>;
};
template <class A, class T>
struct representation_traits<axis_rotation<A, T>> {
  static constexpr representation_kind kind = representation_kind::axis_rotation;
  using value_type = T;
};

template <class R>
inline constexpr representation_kind kind_v = representation_traits<std::remove_cv_t<R>>::kind;

template <class R>
inline constexpr bool is_cast_target_v = kind_v<R> == representation_kind::rotation3 || kind_v<R> == representation_kind::quaternion ||
                                         kind_v<R> == representation_kind::axis_angle || kind_v<R> == representation_kind::euler;

// The same representation in another value type (see the header comment for the rounding rule).
template <class T2, class T>
constexpr rotation3<T2> value_cast(const rotation3<T>& r) noexcept {
  const mat3<T>& m = r.matrix();
  mat3<T2> c;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) c(i, j) = static_cast<T2>(m(i, j));
  if constexpr (sizeof(T2) > sizeof(T)) {  // widened: re-normalise through the quaternion
    return rotation_access::unchecked(quaternion_from_rotation_matrix(c).normalized().matrix());
  } else {
    return rotation_access::unchecked(c);
  }
}
template <class T2, class T>
constexpr quaternion<T2> value_cast(const quaternion<T>& q) noexcept {
  const quaternion<T2> c = quaternion_access::unchecked(static_cast<T2>(q.w()), static_cast<T2>(q.x()),
                                                        static_cast<T2>(q.y()), static_cast<T2>(q.z()));
  if constexpr (sizeof(T2) > sizeof(T)) {
    return c.normalized();
  } else {
    return c;
  }
}
template <class T2, class T, class U>
constexpr axis_angle<T2, U> value_cast(const axis_angle<T, U>& r) noexcept {
  const vec3<T2> n{static_cast<T2>(r.axis()[0]), static_cast<T2>(r.axis()[1]), static_cast<T2>(r.axis()[2])};
  const angle<T2, U> a = angle_cast<angle<T2, U>>(r.angle());
  if constexpr (sizeof(T2) > sizeof(T)) {
    return axis_angle<T2, U>{n, a};  // re-normalises the axis
  } else {
    return axis_angle_access::unchecked(n, a);
  }
}
template <class T2, class A1, class A2, class A3, class O, class T, class U>
constexpr euler<A1, A2, A3, O, T2, U> value_cast(const euler<A1, A2, A3, O, T, U>& e) noexcept {
  using To = euler<A1, A2, A3, O, T2, U>;
  using AT = angle<T2, U>;
  return euler_access::unchecked<To>(angle_cast<AT>(e.first()), angle_cast<AT>(e.second()), angle_cast<AT>(e.third()));
}
template <class T2, class A, class T>
constexpr rotation3<T2> value_cast(const axis_rotation<A, T>& r) noexcept {
  return value_cast<T2>(static_cast<rotation3<T>>(r));
}

// Conversion with equal value types.
template <class To, class From>
constexpr To convert_same_type(const From& from) noexcept {
  using T = typename representation_traits<To>::value_type;
  constexpr representation_kind to = kind_v<To>;
  constexpr representation_kind src = kind_v<From>;
  if constexpr (std::is_same_v<To, From>) {
    return from;
  } else if constexpr (to == representation_kind::rotation3) {
    return rotation_access::unchecked(from.matrix());
  } else if constexpr (to == representation_kind::quaternion) {
    if constexpr (src == representation_kind::axis_angle) {
      return quaternion_from_axis_angle(from);
    } else {
      return quaternion_from_rotation_matrix(from.matrix());
    }
  } else if constexpr (to == representation_kind::axis_angle) {
    using U = typename To::unit;
    if constexpr (src == representation_kind::axis_angle) {  // another unit
      return axis_angle_access::unchecked(from.axis(), angle<T, U>{from.angle()});
    } else {
      const axis_angle<T, radian> r = [&from] {
        if constexpr (src == representation_kind::quaternion) {
          return axis_angle_from_quaternion(from);
        } else {
          return axis_angle_from_quaternion(quaternion_from_rotation_matrix(from.matrix()));
        }
      }();
      return axis_angle_access::unchecked(r.axis(), angle<T, U>{r.angle()});
    }
  } else {  // euler
    if constexpr (src == representation_kind::euler) {
      constexpr bool same_convention =
          std::is_same_v<typename To::first_axis, typename From::first_axis> &&
          std::is_same_v<typename To::second_axis, typename From::second_axis> &&
          std::is_same_v<typename To::third_axis, typename From::third_axis> &&
          std::is_same_v<typename To::order, typename From::order>;
      if constexpr (same_convention) {
        return To{from};  // the unit conversion
      } else {
        return euler_from_matrix<To>(from.matrix());
      }
    } else {
      return euler_from_matrix<To>(from.matrix());
    }
  }
}

template <class To, class From>
constexpr void check_cast_types() noexcept {
  static_assert(kind_v<To> != representation_kind::axis_rotation,
                "rotkit: rotation_cast<To>: To cannot be an axis_rotation (a general rotation is not a rotation about "
                "a principal axis); convert to rotation3, quaternion, axis_angle or euler");
  static_assert(kind_v<To> == representation_kind::axis_rotation || is_cast_target_v<To>,
                "rotkit: rotation_cast<To>: To must be rotation3<T>, quaternion<T>, axis_angle<T, Unit> or "
                "euler<A1, A2, A3, Order, T, Unit>");
  static_assert(kind_v<From> != representation_kind::none,
                "rotkit: rotation_cast<To>(from): from must be a rotation (rotation3, quaternion, axis_angle, euler, "
                "axis_rotation) or a mat3<T> that is a rotation matrix");
}

}  // namespace detail

/// Is R one of rotkit's 3D rotation types (rotation3, quaternion, axis_angle, euler, axis_rotation)?
template <class R>
inline constexpr bool is_rotation_type_v =
    detail::kind_v<R> != detail::representation_kind::none && detail::kind_v<R> != detail::representation_kind::matrix;

/// rotation_cast<To>(from): the rotation `from` as a To (see the header comment).
template <class To, class From>
constexpr To rotation_cast(const From& from) noexcept {
  detail::check_cast_types<To, From>();
  if constexpr (detail::is_cast_target_v<To> && detail::kind_v<From> != detail::representation_kind::none) {
    using TF = typename detail::representation_traits<From>::value_type;
    using TT = typename detail::representation_traits<To>::value_type;
    if constexpr (detail::kind_v<From> == detail::representation_kind::matrix) {
      return rotation_cast<To>(rotation3<TF>::from_matrix(from));
    } else if constexpr (std::is_same_v<TF, TT>) {
      return detail::convert_same_type<To>(from);
    } else if constexpr (sizeof(TT) > sizeof(TF)) {
      return detail::convert_same_type<To>(detail::value_cast<TT>(from));
    } else {
      using Mid = typename detail::representation_traits<To>::template rebind<TF>;
      return detail::value_cast<TT>(detail::convert_same_type<Mid>(from));
    }
  } else {
    return To{};
  }
}

/// try_rotation_cast<To>(from): rotation_cast, or empty if `from` is not a valid rotation (see the
/// header comment).
template <class To, class From>
constexpr std::optional<To> try_rotation_cast(const From& from) noexcept {
  detail::check_cast_types<To, From>();
  if constexpr (detail::is_cast_target_v<To> && detail::kind_v<From> != detail::representation_kind::none) {
    using TF = typename detail::representation_traits<From>::value_type;
    constexpr detail::representation_kind src = detail::kind_v<From>;
    if constexpr (src == detail::representation_kind::matrix) {
      const std::optional<rotation3<TF>> r = rotation3<TF>::try_from_matrix(from);
      if (!r) return std::nullopt;
      return rotation_cast<To>(*r);
    } else {
      bool ok = true;
      if constexpr (src == detail::representation_kind::rotation3) {
        ok = is_rotation(from.matrix());
      } else if constexpr (src == detail::representation_kind::quaternion) {
        ok = detail::classify_quaternion(from.w(), from.x(), from.y(), from.z(), default_tolerance<TF>) ==
             detail::quaternion_defect::none;
      } else if constexpr (src == detail::representation_kind::axis_rotation) {
        ok = detail::is_finite(from.cos()) && detail::is_finite(from.sin());
      } else {
        ok = !detail::is_poisoned(from);
      }
      if (!ok) return std::nullopt;
      return rotation_cast<To>(from);
    }
  } else {
    return std::nullopt;
  }
}

namespace detail {
template <class A, class B>
inline constexpr bool is_mixed_product_v = [] {
  if constexpr (is_rotation_type_v<A> && is_rotation_type_v<B> && !std::is_same_v<A, B>) {
    using TA = typename representation_traits<A>::value_type;
    using TB = typename representation_traits<B>::value_type;
    constexpr representation_kind ka = kind_v<A>, kb = kind_v<B>;
    // axis_rotation.hpp already composes axis rotations with each other and with rotation3
    constexpr bool covered = (ka == representation_kind::axis_rotation && kb == representation_kind::axis_rotation) ||
                             (ka == representation_kind::axis_rotation && kb == representation_kind::rotation3) ||
                             (ka == representation_kind::rotation3 && kb == representation_kind::axis_rotation);
    return std::is_same_v<TA, TB> && !covered;
  } else {
    return false;
  }
}();
}  // namespace detail

/// a * b for rotations of different types (same T): the rotation3 of a.matrix() * b.matrix(),
/// i.e. (a * b) p = a (b p) (detail::rotation_matrix_product: no spurious FE_UNDERFLOW).
template <class A, class B, class = std::enable_if_t<detail::is_mixed_product_v<A, B>>>
constexpr rotation3<typename detail::representation_traits<A>::value_type> operator*(const A& a, const B& b) noexcept {
  return detail::rotation_access::unchecked(detail::rotation_matrix_product(a.matrix(), b.matrix()));
}

/// Same rotation, exactly: equal matrices (for two quaternions, quaternion.hpp's overload
/// compares q and -q instead). (n, a) and (-n, -a) axis-angles, or Euler angles a full turn
/// apart in degrees, give equal matrices.
template <class A, class B,
          class = std::enable_if_t<is_rotation_type_v<A> && is_rotation_type_v<B> &&
                                   std::is_same_v<typename detail::representation_traits<A>::value_type,
                                                  typename detail::representation_traits<B>::value_type>>>
constexpr bool same_rotation(const A& a, const B& b) noexcept {
  return a.matrix() == b.matrix();
}

/// Same rotation within tol: every entry of the two matrices differs by at most tol (about the
/// rotation angle between them, in radians). NaN compares false.
template <class A, class B,
          class = std::enable_if_t<is_rotation_type_v<A> && is_rotation_type_v<B> &&
                                   std::is_same_v<typename detail::representation_traits<A>::value_type,
                                                  typename detail::representation_traits<B>::value_type>>>
constexpr bool same_rotation(const A& a, const B& b, typename detail::representation_traits<A>::value_type tol) noexcept {
  const auto ma = a.matrix();
  const auto mb = b.matrix();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!(detail::abs(ma(i, j) - mb(i, j)) <= tol)) return false;
  return true;
}

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_CAST_HPP
