// rotkit/rotation_cast.hpp — conversions between every pair of rotation representations, with one
// spelling mirroring angle_cast; mixed-type composition. (same_rotation: rotation_base.hpp.)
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
//         like rotation3's constructor (a compile error naming the defect in a constant expression;
//         at run time the poisoned result — use try_rotation_cast there).
//   Routes: to rotation3 through from.matrix(); to quaternion by Shepperd's method on the matrix
//   (from axis_angle directly by the half angle); to axis_angle through the quaternion (accurate
//   near 0 and near a half turn); to euler from the matrix. Results in canonical form: quaternion
//   w >= 0, axis_angle angle in [0, half turn], Euler ranges as in euler.hpp. Same type: returned
//   unchanged. Same convention, other unit: the angles converted (rounded once).
//   Value type: as angle_cast, the representation is converted in the wider of the two types and
//   rounded once to the narrower; a float rotation widened to double is re-normalised in double
//   (a float-accurate matrix or quaternion is not unit within double's tolerance otherwise), and a
//   quaternion result is canonical. A change of value type or unit rounds the rotation, not an
//   angle: an axis_angle or Euler source of the target's kind has each angle beyond a half turn
//   reduced into one, in its own type and unit, first, so any finite angle gives the source
//   rotation within 4 eps of the target type (axis_angle, quaternion; Euler 8 eps;
//   docs/representations.md) and never overflows.
//   Bad input: a source with a non-finite number (a poisoned value, an axis_rotation of a NaN
//   angle) gives the poisoned To; in a constant expression it is a compile error
//   (rotation_cast_error_source_is_poisoned_or_not_finite).
//
// try_rotation_cast<To>(from): std::optional<To>, empty when the source is not a valid rotation:
// a mat3 that is not a rotation within default_tolerance, a rotation3 whose matrix no longer is (a
// poisoned or drifted one), a quaternion that is not unit within default_tolerance, or a poisoned
// axis_angle, euler or axis_rotation (non-finite).
//
// rotation_types<T, Unit>: every 3D rotation type as a type_list (checked complete below), for
// generic code and tests.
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

// The kinds of representation. `end` is not a kind: it bounds the loop of the completeness check
// of rotation_types below, so a kind added before it without a member of that list does not compile.
enum class representation_kind { none, matrix, rotation3, quaternion, axis_angle, euler, axis_rotation, end };

// Reaching one of these in a constant expression is the compile error; the name is the message.
inline void rotation_cast_error_source_is_poisoned_or_not_finite() noexcept {}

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
inline constexpr bool is_cast_target_v =
    kind_v<R> == representation_kind::rotation3 || kind_v<R> == representation_kind::quaternion ||
    kind_v<R> == representation_kind::axis_angle || kind_v<R> == representation_kind::euler;

// Whether a rotation of any kind holds a non-finite number (on the bits: no comparison with a
// NaN, so no FE_INVALID). The poisoned value of every type is such a rotation, and so is every
// product, inverse or cast of one. A mat3 is a source too (checked by rotation3's constructor instead).
template <class R>
constexpr bool has_non_finite(const R& r) noexcept {
  constexpr representation_kind k = kind_v<R>;
  if constexpr (k == representation_kind::matrix) {
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (!is_finite(r(i, j))) return true;
    return false;
  } else if constexpr (k == representation_kind::rotation3) {
    return has_non_finite(r.matrix());
  } else if constexpr (k == representation_kind::axis_rotation) {
    return !is_finite(r.cos()) || !is_finite(r.sin());
  } else {
    return is_poisoned(r);  // quaternion, axis_angle, euler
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
// The same rotation with every angle reduced so: applied before a cast of an axis_angle or an
// Euler triple to the same kind in another unit or value type, so that the cast rounds the
// rotation, not an angle of any size (1e10 rad or 1e300 degrees would otherwise lose every digit
// of their residue when rounded to float or multiplied into another unit, or overflow).
template <class T, class U>
constexpr axis_angle<T, U> reduced(const axis_angle<T, U>& r) noexcept {
  return access::unchecked(r.axis(), reduced_angle(r.angle()));
}
template <class A1, class A2, class A3, class O, class T, class U>
constexpr euler<A1, A2, A3, O, T, U> reduced(const euler<A1, A2, A3, O, T, U>& e) noexcept {
  return access::unchecked<euler<A1, A2, A3, O, T, U>>(reduced_angle(e.first()), reduced_angle(e.second()),
                                                       reduced_angle(e.third()));
}
template <class R>
constexpr R reduced(const R& r) noexcept {  // other kinds: no angle to reduce (a copy, not a reference)
  return r;
}

}  // namespace detail

/// A list of types, for the enumerations below.
template <class... R>
struct type_list {
  static constexpr std::size_t size = sizeof...(R);
};

namespace detail {
template <class L1, class L2>
struct concat;
template <class... A, class... B>
struct concat<type_list<A...>, type_list<B...>> {
  using type = type_list<A..., B...>;
};
template <class L1, class L2>
using concat_t = typename concat<L1, L2>::type;
}  // namespace detail

/// The angle units, as a type list.
using angle_units = type_list<radian, degree, turn, gradian>;

/// The 12 Euler axis sequences of one order, value type and unit: Tait-Bryan, then proper Euler.
template <class Order, class T, class Unit = radian>
using euler_sequences =
    type_list<euler<axis::x, axis::y, axis::z, Order, T, Unit>, euler<axis::x, axis::z, axis::y, Order, T, Unit>,
              euler<axis::y, axis::x, axis::z, Order, T, Unit>, euler<axis::y, axis::z, axis::x, Order, T, Unit>,
              euler<axis::z, axis::x, axis::y, Order, T, Unit>, euler<axis::z, axis::y, axis::x, Order, T, Unit>,
              euler<axis::x, axis::y, axis::x, Order, T, Unit>, euler<axis::x, axis::z, axis::x, Order, T, Unit>,
              euler<axis::y, axis::x, axis::y, Order, T, Unit>, euler<axis::y, axis::z, axis::y, Order, T, Unit>,
              euler<axis::z, axis::x, axis::z, Order, T, Unit>, euler<axis::z, axis::y, axis::z, Order, T, Unit>>;

/// Every 3D rotation type of rotkit for one value type T and angle unit: rotation3, quaternion,
/// axis_angle, the three axis_rotations and the 24 Euler conventions (12 sequences, intrinsic and
/// extrinsic). Complete by construction: the static_assert below fails when a representation kind
/// has no member here, or when an axis or an Euler convention is missing. Tests enumerate
/// representations and cast pairs from this list (tests/poison_test.cpp, static_tests/poison.cpp).
template <class T, class Unit = radian>
using rotation_types =
    detail::concat_t<type_list<rotation3<T>, quaternion<T>, axis_angle<T, Unit>, axis_rotation<axis::x, T>,
                               axis_rotation<axis::y, T>, axis_rotation<axis::z, T>>,
                     detail::concat_t<euler_sequences<intrinsic, T, Unit>, euler_sequences<extrinsic, T, Unit>>>;

namespace detail {

// The completeness check: a bit per kind, per principal axis and per Euler convention
// (A1, A2, A3, order) that the list holds; it must equal the bits of every kind, axis and valid
// convention, computed from the definitions (consecutive axes differ). Bits 2-6: the kinds
// (rotation3 .. axis_rotation); 7-9: the axes; 10-63: an axis triple and an order each (the 24
// valid conventions among the 54). The size check rules out duplicates.
template <class R>
constexpr unsigned long long coverage_bits() noexcept {
  constexpr representation_kind k = kind_v<R>;
  constexpr unsigned long long kind_bit = 1ULL << static_cast<unsigned>(k);
  if constexpr (k == representation_kind::axis_rotation) {
    return kind_bit | (1ULL << (7U + static_cast<unsigned>(R::axis_type::index)));
  } else if constexpr (k == representation_kind::euler) {
    constexpr unsigned code =
        static_cast<unsigned>((R::first_axis::index * 3 + R::second_axis::index) * 3 + R::third_axis::index);
    constexpr bool is_intrinsic = std::is_same_v<typename R::order, intrinsic>;
    constexpr unsigned order_offset = is_intrinsic ? 0U : 27U;
    return kind_bit | (1ULL << (10U + order_offset + code));
  } else {
    return kind_bit;
  }
}
template <class... R>
constexpr unsigned long long coverage_of(type_list<R...>) noexcept {
  return (0ULL | ... | coverage_bits<R>());
}
constexpr unsigned long long expected_coverage() noexcept {
  unsigned long long b = 0;
  for (unsigned k = static_cast<unsigned>(representation_kind::rotation3);
       k < static_cast<unsigned>(representation_kind::end); ++k)
    b |= 1ULL << k;
  for (unsigned a = 0; a < 3; ++a) b |= 1ULL << (7U + a);
  for (unsigned o = 0; o < 2; ++o)
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        for (unsigned l = 0; l < 3; ++l)
          if (i != j && j != l) b |= 1ULL << (10U + 27U * o + (i * 3 + j) * 3 + l);
  return b;
}
static_assert(coverage_of(rotation_types<double>{}) == expected_coverage() && rotation_types<double>::size == 30,
              "rotkit: rotation_types must list every representation kind, axis and Euler convention once");

// The same representation in another value type (see the header comment for the rounding rule).
template <class T2, class T>
constexpr rotation3<T2> value_cast(const rotation3<T>& r) noexcept {
  const mat3<T>& m = r.matrix();
  mat3<T2> c;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) c(i, j) = static_cast<T2>(m(i, j));
  if constexpr (sizeof(T2) > sizeof(T)) {  // widened: re-normalise through the quaternion
    return access::unchecked(quaternion_from_rotation_matrix(c).normalized().matrix());
  } else {
    return access::unchecked(c);
  }
}
template <class T2, class T>
constexpr quaternion<T2> value_cast(const quaternion<T>& q) noexcept {
  const quaternion<T2> c =
      access::unchecked(static_cast<T2>(q.w()), static_cast<T2>(q.x()), static_cast<T2>(q.y()), static_cast<T2>(q.z()));
  // canonical after the rounding: a tiny w that rounds to 0 leaves the sign choice to x, y, z
  if constexpr (sizeof(T2) > sizeof(T)) {
    return c.normalized().canonical();
  } else {
    return c.canonical();
  }
}
template <class T2, class T, class U>
constexpr axis_angle<T2, U> value_cast(const axis_angle<T, U>& r) noexcept {
  const vec3<T2> n{static_cast<T2>(r.axis()[0]), static_cast<T2>(r.axis()[1]), static_cast<T2>(r.axis()[2])};
  const angle<T2, U> a = angle_cast<angle<T2, U>>(r.angle());
  if constexpr (sizeof(T2) > sizeof(T)) {
    return axis_angle<T2, U>{n, a};  // re-normalises the axis
  } else {
    return access::unchecked(n, a);
  }
}
template <class T2, class A1, class A2, class A3, class O, class T, class U>
constexpr euler<A1, A2, A3, O, T2, U> value_cast(const euler<A1, A2, A3, O, T, U>& e) noexcept {
  using To = euler<A1, A2, A3, O, T2, U>;
  using AT = angle<T2, U>;
  return access::unchecked<To>(angle_cast<AT>(e.first()), angle_cast<AT>(e.second()), angle_cast<AT>(e.third()));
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
    return access::unchecked(from.matrix());
  } else if constexpr (to == representation_kind::quaternion) {
    if constexpr (src == representation_kind::axis_angle) {
      return quaternion_from_axis_angle(from);
    } else {
      return quaternion_from_rotation_matrix(from.matrix());
    }
  } else if constexpr (to == representation_kind::axis_angle) {
    using U = typename To::unit;
    if constexpr (src == representation_kind::axis_angle) {  // another unit
      return access::unchecked(from.axis(), angle<T, U>{from.angle()});
    } else {
      const axis_angle<T, radian> r = [&from] {
        if constexpr (src == representation_kind::quaternion) {
          return axis_angle_from_quaternion(from);
        } else {
          return axis_angle_from_quaternion(quaternion_from_rotation_matrix(from.matrix()));
        }
      }();
      return access::unchecked(r.axis(), angle<T, U>{r.angle()});
    }
  } else {  // euler
    if constexpr (src == representation_kind::euler) {
      constexpr bool same_convention = std::is_same_v<typename To::first_axis, typename From::first_axis> &&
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

// is_rotation_type_v (rotation3, quaternion, axis_angle, euler, axis_rotation): rotation_base.hpp.

namespace detail {
// The conversion of a reduced source.
template <class To, class From>
constexpr To convert_reduced(const From& from) noexcept {
  using TF = typename representation_traits<From>::value_type;
  using TT = typename representation_traits<To>::value_type;
  if constexpr (std::is_same_v<TF, TT>) {
    return convert_same_type<To>(from);
  } else if constexpr (sizeof(TT) > sizeof(TF)) {
    return convert_same_type<To>(value_cast<TT>(from));
  } else {
    using Mid = typename representation_traits<To>::template rebind<TF>;
    return value_cast<TT>(convert_same_type<Mid>(from));
  }
}
// The conversion proper, for a finite rotation (not a mat3) of a valid pair of types. A source of
// the target's kind (axis_angle, or Euler angles: the only routes that carry an angle through
// unreduced) has its angles reduced first, in its own type and unit; other routes go through the
// quaternion or the matrix, whose trigonometry reduces exactly. Same type: unchanged.
template <class To, class From>
constexpr To convert(const From& from) noexcept {
  if constexpr (kind_v<From> == kind_v<To> && !std::is_same_v<To, From>) {
    return convert_reduced<To>(reduced(from));
  } else {
    return convert_reduced<To>(from);
  }
}
}  // namespace detail

/// rotation_cast<To>(from): the rotation `from` as a To (see the header comment). A source with a
/// non-finite number (a poisoned value, or an axis_rotation of a non-finite angle) gives the
/// poisoned To: a compile error in a constant expression
/// (rotation_cast_error_source_is_poisoned_or_not_finite). A finite source gives a finite result:
/// the angles carried through are reduced first (detail::convert), so no unit or value-type
/// conversion overflows.
template <class To, class From>
[[nodiscard]] constexpr To rotation_cast(const From& from) noexcept {
  detail::check_cast_types<To, From>();
  if constexpr (detail::is_cast_target_v<To> && detail::kind_v<From> != detail::representation_kind::none) {
    using TF = typename detail::representation_traits<From>::value_type;
    if constexpr (detail::kind_v<From> == detail::representation_kind::matrix) {
      return rotation_cast<To>(rotation3<TF>{from});
    } else {
      if (detail::has_non_finite(from)) {
        detail::rotation_cast_error_source_is_poisoned_or_not_finite();
        return detail::access::poisoned<To>();
      }
      return detail::convert<To>(from);
    }
  } else {
    return To{};
  }
}

/// try_rotation_cast<To>(from): rotation_cast, or empty if `from` is not a valid rotation (see the
/// header comment).
template <class To, class From>
[[nodiscard]] constexpr std::optional<To> try_rotation_cast(const From& from) noexcept {
  detail::check_cast_types<To, From>();
  if constexpr (detail::is_cast_target_v<To> && detail::kind_v<From> != detail::representation_kind::none) {
    using TF = typename detail::representation_traits<From>::value_type;
    constexpr detail::representation_kind src = detail::kind_v<From>;
    if constexpr (src == detail::representation_kind::matrix) {
      const std::optional<rotation3<TF>> r = rotation3<TF>::try_make(from);
      if (!r) return std::nullopt;
      return try_rotation_cast<To>(*r);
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
      return detail::convert<To>(from);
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
  return detail::access::unchecked(detail::rotation_matrix_product(a.matrix(), b.matrix()));
}

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_CAST_HPP
