// rotkit/representation.hpp — the representation hub: what makes a type a 3D rotation
// representation for rotation_cast, try_rotation_cast, mixed products and the poison checks, and
// the registration of rotkit's own representations.
//
// A representation is a type R plus one specialisation of rotkit::representation_traits<R>.
// rotation_cast.hpp is written against the members below only; it names no representation.
//
//   template <class T> struct xyzw { T x, y, z, w; };               // scalar-last storage
//   template <class T> struct rotkit::representation_traits<xyzw<T>> {
//     using value_type = T;
//     template <class T2> using rebind = xyzw<T2>;
//     static constexpr rotkit::quaternion<T> to_quaternion(const xyzw<T>& r) noexcept;
//     static constexpr xyzw<T> from_quaternion(const rotkit::quaternion<T>& q) noexcept;
//     static constexpr xyzw<T> poisoned() noexcept;                 // every number NaN
//   };
//   // now rotation_cast<xyzw<double>>(rot_z(90_deg)), rotation_cast<euler<...>>(xyzw<double>{...})
//   // and xyzw<double>{...} * rotation3<double>{...} work (tests/representation_hub_test.cpp).
//
// The members of representation_traits<R> (T = value_type; every function static, constexpr and
// noexcept; R's own invariants are R's business, the hub only relies on what is listed):
//   required
//     value_type                      float or double
//     to_matrix(const R&) -> mat3<T>  the rotation matrix (p' = M p), or, instead,
//     to_quaternion(const R&) -> quaternion<T>   a unit quaternion of the rotation
//   required of a cast target (a To of rotation_cast)
//     template <class T2> using rebind             the same representation in T2
//     from_matrix(const mat3<T>&) -> R             precondition: a rotation matrix; or, instead,
//     from_quaternion(const quaternion<T>&) -> R   precondition: a canonical unit quaternion (w >= 0)
//     poisoned() -> R                              the value that has_non_finite reports
//   optional, with the default the hub uses without it
//     has_non_finite(const R&) -> bool   a non-finite number is held (a poisoned value). Default:
//                                        some entry of to_matrix is not finite.
//     is_valid(const R&) -> bool         a valid rotation, for try_rotation_cast. Default:
//                                        !has_non_finite.
//     reduced(const R&) -> R             the same rotation with its angles reduced into a half
//                                        turn, applied before a cast to the same representation
//                                        in another unit or value type. Default: the identity.
//     template <class T2> value_cast(const R&) -> rebind<T2>   the same representation in T2,
//                                        rounded once. Default: through the quaternion if R has
//                                        both quaternion members, through the matrix otherwise.
//     convert_from(const S&) -> R        a direct conversion from another representation S (a
//                                        sibling: another unit or convention) that the hub takes
//                                        before any other route.
//     template <class B> static constexpr bool has_own_product   R * B (and B * R) is declared by
//                                        R itself: the hub's mixed product steps aside.
//
// Routes (detail::convert_same_type, equal value types): the same type is returned unchanged;
// else To's convert_from(from) when it exists; else through the quaternion when From has
// to_quaternion and To has from_quaternion; else from_matrix(to_matrix(from)) (a to_quaternion-
// only source gives its quaternion's matrix; a from_quaternion-only target takes Shepperd's
// quaternion of the matrix). Value types: rotation_cast.hpp.
#ifndef ROTKIT_REPRESENTATION_HPP
#define ROTKIT_REPRESENTATION_HPP

#include "config.hpp"

#include <cstddef>
#include <type_traits>
#include <utility>

#include "angle.hpp"
#include "axis_angle.hpp"
#include "axis_rotation.hpp"
#include "checks.hpp"
#include "detail/constants.hpp"
#include "detail/float_bits.hpp"
#include "euler.hpp"
#include "mat.hpp"
#include "quaternion.hpp"
#include "rotation3.hpp"
#include "vec.hpp"

namespace rotkit {

/// representation_traits<R>: the hub's customisation point (see the header comment for its
/// members). Empty for a type that is not a representation.
template <class R>
struct representation_traits {};

namespace detail {

template <class R>
using traits_of = representation_traits<std::remove_cv_t<R>>;

// The detection idiom: is_detected<Op, Args...> is true_type when Op<Args...> is well-formed.
template <class, template <class...> class Op, class... Args>
struct detector : std::false_type {};
template <template <class...> class Op, class... Args>
struct detector<std::void_t<Op<Args...>>, Op, Args...> : std::true_type {};
template <template <class...> class Op, class... Args>
using is_detected = detector<void, Op, Args...>;

// The members of representation_traits, one operation each.
template <class R>
using value_type_op = typename traits_of<R>::value_type;
template <class R>
using to_matrix_op = decltype(traits_of<R>::to_matrix(std::declval<const R&>()));
template <class R>
using to_quaternion_op = decltype(traits_of<R>::to_quaternion(std::declval<const R&>()));
template <class R>
using from_matrix_op = decltype(traits_of<R>::from_matrix(std::declval<const mat3<value_type_op<R>>&>()));
template <class R>
using from_quaternion_op = decltype(traits_of<R>::from_quaternion(std::declval<const quaternion<value_type_op<R>>&>()));
template <class R>
using rebind_op =
    std::void_t<typename traits_of<R>::template rebind<float>, typename traits_of<R>::template rebind<double>>;
template <class R>
using poisoned_op = decltype(traits_of<R>::poisoned());
template <class R>
using has_non_finite_op = decltype(traits_of<R>::has_non_finite(std::declval<const R&>()));
template <class R>
using is_valid_op = decltype(traits_of<R>::is_valid(std::declval<const R&>()));
template <class R>
using reduced_op = decltype(traits_of<R>::reduced(std::declval<const R&>()));
template <class R, class T2>
using value_cast_op = decltype(traits_of<R>::template value_cast<T2>(std::declval<const R&>()));
template <class To, class From>
using convert_from_op = decltype(traits_of<To>::convert_from(std::declval<const From&>()));
template <class A, class B>
using own_product_op = std::enable_if_t<traits_of<A>::template has_own_product<B>>;

template <class R>
using has_value_type = is_detected<value_type_op, R>;
template <class R>
using has_to_matrix = is_detected<to_matrix_op, R>;
template <class R>
using has_to_quaternion = is_detected<to_quaternion_op, R>;
template <class R>
using has_from_matrix = is_detected<from_matrix_op, R>;
template <class R>
using has_from_quaternion = is_detected<from_quaternion_op, R>;
template <class R>
using has_rebind = is_detected<rebind_op, R>;
template <class R>
using has_poisoned = is_detected<poisoned_op, R>;
template <class R>
using has_non_finite_member = is_detected<has_non_finite_op, R>;
template <class R>
using has_is_valid = is_detected<is_valid_op, R>;
template <class R>
using has_reduced = is_detected<reduced_op, R>;
template <class R, class T2>
using has_value_cast = is_detected<value_cast_op, R, T2>;
template <class To, class From>
using has_convert_from = is_detected<convert_from_op, To, From>;
template <class A, class B>
using declares_product = is_detected<own_product_op, A, B>;

}  // namespace detail

/// Is R a representation: representation_traits<R> names a value_type and to_matrix or
/// to_quaternion (a source of rotation_cast, an operand of mixed products)?
template <class R>
struct is_representation : std::conjunction<detail::has_value_type<R>,
                                            std::disjunction<detail::has_to_matrix<R>, detail::has_to_quaternion<R>>> {
};
template <class R>
inline constexpr bool is_representation_v = is_representation<R>::value;

/// Is R a target of rotation_cast: a representation with rebind, from_matrix or from_quaternion,
/// and poisoned()?
template <class R>
struct is_cast_target : std::conjunction<is_representation<R>, detail::has_rebind<R>,
                                         std::disjunction<detail::has_from_matrix<R>, detail::has_from_quaternion<R>>,
                                         detail::has_poisoned<R>> {};
template <class R>
inline constexpr bool is_cast_target_v = is_cast_target<R>::value;

namespace detail {

// The hub's operations on any representation, with the defaults of the header comment.
template <class R>
using value_type_of_t = typename traits_of<R>::value_type;

template <class R>
constexpr mat3<value_type_of_t<R>> to_matrix(const R& r) noexcept {
  if constexpr (has_to_matrix<R>::value) {
    return traits_of<R>::to_matrix(r);
  } else {
    return traits_of<R>::to_quaternion(r).matrix();
  }
}

// Precondition: m is a rotation matrix.
template <class R>
constexpr R from_matrix(const mat3<value_type_of_t<R>>& m) noexcept {
  if constexpr (has_from_matrix<R>::value) {
    return traits_of<R>::from_matrix(m);
  } else {
    return traits_of<R>::from_quaternion(quaternion_from_rotation_matrix(m));
  }
}

// Whether r holds a non-finite number (on the bits: no comparison with a NaN, so no FE_INVALID).
// The poisoned value of every representation is such a value, and so is every product, inverse
// or cast of one.
template <class R>
constexpr bool has_non_finite(const R& r) noexcept {
  if constexpr (has_non_finite_member<R>::value) {
    return traits_of<R>::has_non_finite(r);
  } else {
    return !all_finite(to_matrix(r));
  }
}

template <class R>
constexpr bool is_valid_rotation(const R& r) noexcept {
  if constexpr (has_is_valid<R>::value) {
    return traits_of<R>::is_valid(r);
  } else {
    return !has_non_finite(r);
  }
}

template <class R>
constexpr R reduced(const R& r) noexcept {
  if constexpr (has_reduced<R>::value) {
    return traits_of<R>::reduced(r);
  } else {
    return r;  // a copy, not a reference
  }
}

// The same rotation in value type T2: rebind<T2> for a cast target, rotation3<T2> for a source
// without rebind (axis_rotation).
template <class T2, class R>
constexpr auto value_cast(const R& r) noexcept {
  if constexpr (has_value_cast<R, T2>::value) {
    return traits_of<R>::template value_cast<T2>(r);
  } else if constexpr (!has_rebind<R>::value) {
    return value_cast<T2>(access::unchecked(to_matrix(r)));
  } else {
    using R2 = typename traits_of<R>::template rebind<T2>;
    if constexpr (std::conjunction_v<has_to_quaternion<R>, has_from_quaternion<R2>>) {
      return traits_of<R2>::from_quaternion(value_cast<T2>(traits_of<R>::to_quaternion(r)));
    } else {
      return from_matrix<R2>(value_cast<T2>(access::unchecked(to_matrix(r))).matrix());
    }
  }
}

// An angle beyond a half turn reduced into [-half turn, half turn) of its own unit and value type
// (angle::wrapped(): exact in degrees, turns and gradians, x mod 2 pi rounded once in radians);
// an angle within a half turn unchanged (wrapped() would move +half turn to -half turn).
template <class T, class U>
constexpr angle<T, U> reduced_angle(angle<T, U> a) noexcept {
  if constexpr (unit_traits<U>::periodic) {
    if (abs(a.value()) <= T(U::period) / T(2)) return a;
  }
  return a.wrapped();  // radians: the identity on [-pi, pi)
}

// The half and the quarter turn of unit U in value type T: RN(pi) and RN(pi)/2 in radians (the
// ends of the documented ranges, docs/conventions.md), period/2 and period/4 otherwise (exact).
template <class T, class U>
constexpr T half_turn() noexcept {
  if constexpr (unit_traits<U>::periodic) {
    return T(U::period) / T(2);
  } else {
    return constants<T>::pi.hi;
  }
}

// Whether the Euler angles e lie in the ranges rotation_cast<E> returns: a1, a3 in
// [-half, half], a2 in [-quarter, quarter] (Tait-Bryan) or [0, half] (proper Euler), with half
// and quarter those of half_turn. Comparisons only: exact, no rounding. NaN gives false. (The
// gimbal-lock rule is not required: a triple at an exact lock with a non-zero rightmost angle is
// in range and is kept.)
template <class E>
constexpr bool euler_in_canonical_range(const E& e) noexcept {
  using T = typename E::value_type;
  const T half = half_turn<T, typename E::unit>();
  const T a1 = e.first().value(), a2 = e.second().value(), a3 = e.third().value();
  if (!(abs(a1) <= half && abs(a3) <= half)) return false;
  if constexpr (E::is_tait_bryan) {
    return abs(a2) <= ROTKIT_MUL(half, T(0.5));
  } else {
    return a2 >= T(0) && a2 <= half;
  }
}

template <class T>
struct is_axis_rotation : std::false_type {};
template <class A, class T>
struct is_axis_rotation<axis_rotation<A, T>> : std::true_type {};

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// rotkit's own representations. Value-type rule (all of them): converted in the wider of the two
// types and rounded once to the narrower; a float rotation widened to double is re-normalised in
// double (a float-accurate matrix or quaternion is not unit within double's tolerance otherwise).

template <class T>
struct representation_traits<rotation3<T>> {
  using value_type = T;
  template <class T2>
  using rebind = rotation3<T2>;
  static constexpr mat3<T> to_matrix(const rotation3<T>& r) noexcept { return r.matrix(); }
  static constexpr rotation3<T> from_matrix(const mat3<T>& m) noexcept { return detail::access::unchecked(m); }
  static constexpr rotation3<T> poisoned() noexcept { return detail::access::poisoned<rotation3<T>>(); }
  static constexpr bool has_non_finite(const rotation3<T>& r) noexcept { return !detail::all_finite(r.matrix()); }
  /// A poisoned or drifted matrix is refused (is_rotation, default_tolerance).
  static constexpr bool is_valid(const rotation3<T>& r) noexcept { return is_rotation(r.matrix()); }
  template <class T2>
  static constexpr rotation3<T2> value_cast(const rotation3<T>& r) noexcept {
    const mat3<T2> c = detail::elementwise_cast<T2>(r.matrix());
    if constexpr (sizeof(T2) > sizeof(T)) {  // widened: re-normalise through the quaternion
      return detail::access::unchecked(detail::quaternion_from_rotation_matrix(c).normalized().matrix());
    } else {
      return detail::access::unchecked(c);
    }
  }
  /// rotation3 * axis_rotation: axis_rotation.hpp.
  template <class B>
  static constexpr bool has_own_product = detail::is_axis_rotation<B>::value;
};

template <class T>
struct representation_traits<quaternion<T>> {
  using value_type = T;
  template <class T2>
  using rebind = quaternion<T2>;
  static constexpr mat3<T> to_matrix(const quaternion<T>& q) noexcept { return q.matrix(); }
  static constexpr quaternion<T> to_quaternion(const quaternion<T>& q) noexcept { return q; }
  static constexpr quaternion<T> from_quaternion(const quaternion<T>& q) noexcept { return q; }
  /// Shepperd's method (detail::quaternion_from_rotation_matrix), canonical.
  static constexpr quaternion<T> from_matrix(const mat3<T>& m) noexcept {
    return detail::quaternion_from_rotation_matrix(m);
  }
  static constexpr quaternion<T> poisoned() noexcept { return detail::access::poisoned<quaternion<T>>(); }
  static constexpr bool has_non_finite(const quaternion<T>& q) noexcept { return detail::is_poisoned(q); }
  /// Unit within default_tolerance.
  static constexpr bool is_valid(const quaternion<T>& q) noexcept {
    return detail::classify_quaternion(q.w(), q.x(), q.y(), q.z(), default_tolerance<T>) ==
           detail::quaternion_defect::none;
  }
  /// Canonical after the rounding: a tiny w that rounds to 0 leaves the sign choice to x, y, z.
  template <class T2>
  static constexpr quaternion<T2> value_cast(const quaternion<T>& q) noexcept {
    const quaternion<T2> c = detail::access::unchecked(static_cast<T2>(q.w()), static_cast<T2>(q.x()),
                                                       static_cast<T2>(q.y()), static_cast<T2>(q.z()));
    if constexpr (sizeof(T2) > sizeof(T)) {
      return c.normalized().canonical();
    } else {
      return c.canonical();
    }
  }
};

template <class T, class U>
struct representation_traits<axis_angle<T, U>> {
  using value_type = T;
  template <class T2>
  using rebind = axis_angle<T2, U>;
  static constexpr mat3<T> to_matrix(const axis_angle<T, U>& r) noexcept { return r.matrix(); }
  /// (cos(a/2), sin(a/2) n), canonical.
  static constexpr quaternion<T> to_quaternion(const axis_angle<T, U>& r) noexcept {
    return detail::quaternion_from_axis_angle(r);
  }
  /// Angle in [0, half turn] (detail::axis_angle_from_quaternion), converted to U.
  static constexpr axis_angle<T, U> from_quaternion(const quaternion<T>& q) noexcept {
    const axis_angle<T, radian> r = detail::axis_angle_from_quaternion(q);
    return detail::access::unchecked(r.axis(), angle<T, U>{r.angle()});
  }
  static constexpr axis_angle<T, U> from_matrix(const mat3<T>& m) noexcept {
    return from_quaternion(detail::quaternion_from_rotation_matrix(m));
  }
  /// Another unit: the same axis, the angle converted (rounded once).
  template <class U2>
  static constexpr axis_angle<T, U> convert_from(const axis_angle<T, U2>& r) noexcept {
    return detail::access::unchecked(r.axis(), angle<T, U>{r.angle()});
  }
  static constexpr axis_angle<T, U> poisoned() noexcept { return detail::access::poisoned<axis_angle<T, U>>(); }
  static constexpr bool has_non_finite(const axis_angle<T, U>& r) noexcept { return detail::is_poisoned(r); }
  static constexpr axis_angle<T, U> reduced(const axis_angle<T, U>& r) noexcept {
    return detail::access::unchecked(r.axis(), detail::reduced_angle(r.angle()));
  }
  template <class T2>
  static constexpr axis_angle<T2, U> value_cast(const axis_angle<T, U>& r) noexcept {
    const vec3<T2> n = detail::elementwise_cast<T2>(r.axis());
    const angle<T2, U> a = angle_cast<angle<T2, U>>(r.angle());
    if constexpr (sizeof(T2) > sizeof(T)) {
      return axis_angle<T2, U>{n, a};  // re-normalises the axis
    } else {
      return detail::access::unchecked(n, a);
    }
  }
};

template <class A1, class A2, class A3, class O, class T, class U>
struct representation_traits<euler<A1, A2, A3, O, T, U>> {
  using E = euler<A1, A2, A3, O, T, U>;
  using value_type = T;
  template <class T2>
  using rebind = euler<A1, A2, A3, O, T2, U>;
  static constexpr mat3<T> to_matrix(const E& e) noexcept { return e.matrix(); }
  /// Output ranges and the gimbal-lock rule: euler.hpp.
  static constexpr E from_matrix(const mat3<T>& m) noexcept { return detail::euler_from_matrix<E>(m); }
  /// The same convention in another unit: angles in the ranges of the source's unit
  /// (detail::euler_in_canonical_range) are converted one by one (rounded once; rounding is
  /// monotone and the range ends map to range ends, so the result is in the target's ranges); any
  /// other triple is extracted from its matrix, exactly as rotation_cast<E>(e.matrix()) does.
  template <class U2>
  static constexpr E convert_from(const euler<A1, A2, A3, O, T, U2>& e) noexcept {
    if (detail::euler_in_canonical_range(e)) return E{e};
    return detail::euler_from_matrix<E>(e.matrix());
  }
  static constexpr E poisoned() noexcept { return detail::access::poisoned<E>(); }
  static constexpr bool has_non_finite(const E& e) noexcept { return detail::is_poisoned(e); }
  static constexpr E reduced(const E& e) noexcept {
    return detail::access::unchecked<E>(detail::reduced_angle(e.first()), detail::reduced_angle(e.second()),
                                        detail::reduced_angle(e.third()));
  }
  /// Another value type: canonical angles (detail::euler_in_canonical_range) are rounded one by
  /// one; any other triple goes through its matrix, exactly as rotation_cast<rebind<T2>> of
  /// rotation3<T>{e.matrix()} does (extracted in double, then rounded once when narrowing; the
  /// float matrix widened and re-normalised, then extracted, when widening).
  template <class T2>
  static constexpr rebind<T2> value_cast(const E& e) noexcept {
    using AT = angle<T2, U>;
    if (detail::euler_in_canonical_range(e)) {
      return detail::access::unchecked<rebind<T2>>(angle_cast<AT>(e.first()), angle_cast<AT>(e.second()),
                                                   angle_cast<AT>(e.third()));
    }
    const rotation3<T> r = detail::access::unchecked(e.matrix());
    if constexpr (sizeof(T2) > sizeof(T)) {
      return detail::euler_from_matrix<rebind<T2>>(
          representation_traits<rotation3<T>>::template value_cast<T2>(r).matrix());
    } else {
      const E c = detail::euler_from_matrix<E>(r.matrix());
      return detail::access::unchecked<rebind<T2>>(angle_cast<AT>(c.first()), angle_cast<AT>(c.second()),
                                                   angle_cast<AT>(c.third()));
    }
  }
};

/// axis_rotation is a source only: a general rotation is not about a principal axis.
template <class A, class T>
struct representation_traits<axis_rotation<A, T>> {
  using value_type = T;
  static constexpr mat3<T> to_matrix(const axis_rotation<A, T>& r) noexcept { return r.matrix(); }
  static constexpr bool has_non_finite(const axis_rotation<A, T>& r) noexcept {
    return !detail::is_finite(r.cos()) || !detail::is_finite(r.sin());
  }
  /// axis_rotation * axis_rotation and axis_rotation * rotation3: axis_rotation.hpp.
  template <class B>
  static constexpr bool has_own_product =
      std::disjunction_v<detail::is_axis_rotation<B>, std::is_same<B, rotation3<T>>>;
};

}  // namespace rotkit

#endif  // ROTKIT_REPRESENTATION_HPP
