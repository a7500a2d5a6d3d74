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
// Everything below is written against representation_traits (representation.hpp, the hub), so
// a representation registered there works with rotation_cast, try_rotation_cast and mixed *.
//
// rotation_cast<To>(from):
//   To:   rotation3<T>, quaternion<T>, axis_angle<T, Unit>, euler<A1, A2, A3, Order, T, Unit>,
//         rotation_vector<T> (rotation_vector.hpp: the log on the branch |v| <= RN(pi)), or
//         any other cast target of the hub (is_cast_target_v). (axis_rotation is not a target: a
//         general rotation is not about a principal axis.)
//   from: any representation (is_representation_v: those, an axis_rotation<Axis, T>, ...), or a
//         mat3<T>, which must be a rotation: checked like rotation3's constructor (a compile error
//         naming the defect in a constant expression; at run time the poisoned result — use
//         try_rotation_cast there).
//   Routes (representation.hpp), for rotkit's own representations: to rotation3 through
//   from.matrix(); to quaternion by Shepperd's method on the matrix
//   (from axis_angle directly by the half angle); to axis_angle through the quaternion (accurate
//   near 0 and near a half turn); to euler from the matrix. Results in canonical form: quaternion
//   w >= 0, axis_angle angle in [0, half turn], Euler ranges as in euler.hpp. Same type: returned
//   unchanged. Same convention, other unit or value type: the angles, reduced into a half turn,
//   converted one by one (rounded once) when they are in the target's ranges, otherwise
//   re-extracted from their matrix, so the result is always in the documented ranges
//   (docs/representations.md, "Euler casts within one convention land in the target's ranges").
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
// axis_angle, euler, rotation_vector or axis_rotation (non-finite).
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

#include "config.hpp"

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
#include "representation.hpp"
#include "rotation3.hpp"
#include "rotation_vector.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

// rotkit's own representation kinds: for the completeness check of rotation_types below and for
// tests that branch on them. The hub (representation.hpp) and the casts below do not use them.
// `end` is not a kind: it bounds the loop of the completeness check, so a kind added before it
// without a member of rotation_types does not compile.
enum class representation_kind {
  none,
  matrix,
  rotation3,
  quaternion,
  axis_angle,
  euler,
  axis_rotation,
  rotation_vector,
  end
};

template <class R>
struct builtin_kind : std::integral_constant<representation_kind, representation_kind::none> {};
template <class T>
struct builtin_kind<mat<T, 3, 3>> : std::integral_constant<representation_kind, representation_kind::matrix> {};
template <class T>
struct builtin_kind<rotation3<T>> : std::integral_constant<representation_kind, representation_kind::rotation3> {};
template <class T>
struct builtin_kind<quaternion<T>> : std::integral_constant<representation_kind, representation_kind::quaternion> {};
template <class T, class U>
struct builtin_kind<axis_angle<T, U>> : std::integral_constant<representation_kind, representation_kind::axis_angle> {};
template <class A1, class A2, class A3, class O, class T, class U>
struct builtin_kind<euler<A1, A2, A3, O, T, U>>
    : std::integral_constant<representation_kind, representation_kind::euler> {};
template <class A, class T>
struct builtin_kind<axis_rotation<A, T>>
    : std::integral_constant<representation_kind, representation_kind::axis_rotation> {};

template <class T>
struct builtin_kind<rotation_vector<T>>
    : std::integral_constant<representation_kind, representation_kind::rotation_vector> {};

template <class R>
inline constexpr representation_kind kind_v = builtin_kind<std::remove_cv_t<R>>::value;

// Reaching one of these in a constant expression is the compile error; the name is the message.
inline void rotation_cast_error_source_is_poisoned_or_not_finite() noexcept {}

template <class R>
struct is_mat3 : std::false_type {};
template <class T>
struct is_mat3<mat<T, 3, 3>> : std::true_type {};

// The value type of a source: a representation's, or a mat3's element type.
template <class R, class = void>
struct source_value_type {};
template <class R>
struct source_value_type<R, std::enable_if_t<is_representation_v<R>>> {
  using type = value_type_of_t<R>;
};
template <class T>
struct source_value_type<mat<T, 3, 3>> {
  using type = T;
};
template <class R>
using source_value_type_t = typename source_value_type<std::remove_cv_t<R>>::type;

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
/// axis_angle, rotation_vector, the three axis_rotations and the 24 Euler conventions (12 sequences, intrinsic and
/// extrinsic). Complete by construction: the static_assert below fails when a representation kind
/// has no member here, or when an axis or an Euler convention is missing. Tests enumerate
/// representations and cast pairs from this list (tests/poison_test.cpp, static_tests/poison.cpp).
template <class T, class Unit = radian>
using rotation_types =
    detail::concat_t<type_list<rotation3<T>, quaternion<T>, axis_angle<T, Unit>, rotation_vector<T>,
                               axis_rotation<axis::x, T>, axis_rotation<axis::y, T>, axis_rotation<axis::z, T>>,
                     detail::concat_t<euler_sequences<intrinsic, T, Unit>, euler_sequences<extrinsic, T, Unit>>>;

namespace detail {

// The completeness check: a bit per kind, per principal axis and per Euler convention
// (A1, A2, A3, order) that the list holds; it must equal the bits of every kind, axis and valid
// convention, computed from the definitions (consecutive axes differ). Bits 0-5: the kinds
// (rotation3 .. rotation_vector, at kind - rotation3); 6-8: the axes; 9-62: an axis triple and an
// order each (the 24 valid conventions among the 54). The size check rules out duplicates.
template <class R>
constexpr unsigned long long coverage_bits() noexcept {
  constexpr representation_kind k = kind_v<R>;
  constexpr unsigned long long kind_bit =
      1ULL << (static_cast<unsigned>(k) - static_cast<unsigned>(representation_kind::rotation3));
  if constexpr (k == representation_kind::axis_rotation) {
    return kind_bit | (1ULL << (6U + static_cast<unsigned>(R::axis_type::index)));
  } else if constexpr (k == representation_kind::euler) {
    constexpr unsigned code =
        static_cast<unsigned>((R::first_axis::index * 3 + R::second_axis::index) * 3 + R::third_axis::index);
    constexpr bool is_intrinsic = std::is_same_v<typename R::order, intrinsic>;
    constexpr unsigned order_offset = is_intrinsic ? 0U : 27U;
    return kind_bit | (1ULL << (9U + order_offset + code));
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
    b |= 1ULL << (k - static_cast<unsigned>(representation_kind::rotation3));
  for (unsigned a = 0; a < 3; ++a) b |= 1ULL << (6U + a);
  for (unsigned o = 0; o < 2; ++o)
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        for (unsigned l = 0; l < 3; ++l)
          if (i != j && j != l) b |= 1ULL << (9U + 27U * o + (i * 3 + j) * 3 + l);
  return b;
}
static_assert(coverage_of(rotation_types<double>{}) == expected_coverage() && rotation_types<double>::size == 31,
              "rotkit: rotation_types must list every representation kind, axis and Euler convention once");

// Conversion with equal value types: the routes of representation.hpp's header comment.
template <class To, class From>
constexpr To convert_same_type(const From& from) noexcept {
  if constexpr (std::is_same_v<To, From>) {
    return from;
  } else if constexpr (has_convert_from<To, From>::value) {
    return traits_of<To>::convert_from(from);
  } else if constexpr (std::conjunction_v<has_to_quaternion<From>, has_from_quaternion<To>>) {
    return traits_of<To>::from_quaternion(traits_of<From>::to_quaternion(from));
  } else {
    return from_matrix<To>(to_matrix(from));
  }
}

template <class To, class From>
constexpr void check_cast_types() noexcept {
  static_assert(!is_axis_rotation<To>::value,
                "rotkit: rotation_cast<To>: To cannot be an axis_rotation (a general rotation is not a rotation about "
                "a principal axis); convert to rotation3, quaternion, axis_angle or euler");
  static_assert(std::disjunction_v<is_axis_rotation<To>, std::bool_constant<is_cast_target_v<To>>>,
                "rotkit: rotation_cast<To>: To must be rotation3<T>, quaternion<T>, axis_angle<T, Unit>, "
                "euler<A1, A2, A3, Order, T, Unit>, or a type whose representation_traits make it a cast target "
                "(representation.hpp)");
  static_assert(std::disjunction_v<std::bool_constant<is_representation_v<From>>, is_mat3<From>>,
                "rotkit: rotation_cast<To>(from): from must be a rotation (rotation3, quaternion, axis_angle, euler, "
                "axis_rotation, or a type with representation_traits) or a mat3<T> that is a rotation matrix");
}

}  // namespace detail

namespace detail {
// To and From are specialisations of one class template (two units or value types of axis_angle,
// two conventions of euler, ...).
template <class A, class B>
struct same_template : std::false_type {};
template <template <class...> class X, class... A, class... B>
struct same_template<X<A...>, X<B...>> : std::true_type {};

// The conversion of a reduced source.
template <class To, class From>
constexpr To convert_reduced(const From& from) noexcept {
  using TF = value_type_of_t<From>;
  using TT = value_type_of_t<To>;
  if constexpr (std::is_same_v<TF, TT>) {
    return convert_same_type<To>(from);
  } else if constexpr (sizeof(TT) > sizeof(TF)) {
    return convert_same_type<To>(value_cast<TT>(from));
  } else {
    using Mid = typename traits_of<To>::template rebind<TF>;
    return value_cast<TT>(convert_same_type<Mid>(from));
  }
}
// The conversion proper, for a finite rotation (not a mat3) of a valid pair of types. A source of
// the target's class template (axis_angle, or Euler angles: the only routes that carry an angle
// through unreduced) has its angles reduced first (traits' reduced), in its own type and unit;
// other routes go through the quaternion or the matrix, whose trigonometry reduces exactly. Same
// type: unchanged.
template <class To, class From>
constexpr To convert(const From& from) noexcept {
  if constexpr (std::conjunction_v<same_template<To, From>, std::negation<std::is_same<To, From>>>) {
    return convert_reduced<To>(reduced(from));
  } else {
    return convert_reduced<To>(from);
  }
}

template <class To, class From>
inline constexpr bool is_valid_cast_v =
    std::conjunction_v<std::bool_constant<is_cast_target_v<To>>,
                       std::disjunction<std::bool_constant<is_representation_v<From>>, is_mat3<From>>>;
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
  if constexpr (detail::is_valid_cast_v<To, From>) {
    if constexpr (detail::is_mat3<From>::value) {
      return rotation_cast<To>(rotation3<detail::source_value_type_t<From>>{from});
    } else {
      if (detail::has_non_finite(from)) {
        detail::rotation_cast_error_source_is_poisoned_or_not_finite();
        return detail::traits_of<To>::poisoned();
      }
      return detail::convert<To>(from);
    }
  } else {
    return To{};
  }
}

/// try_rotation_cast<To>(from): rotation_cast, or empty if `from` is not a valid rotation (see the
/// header comment; the test is representation_traits' is_valid).
template <class To, class From>
[[nodiscard]] constexpr std::optional<To> try_rotation_cast(const From& from) noexcept {
  detail::check_cast_types<To, From>();
  if constexpr (detail::is_valid_cast_v<To, From>) {
    if constexpr (detail::is_mat3<From>::value) {
      const std::optional<rotation3<detail::source_value_type_t<From>>> r =
          rotation3<detail::source_value_type_t<From>>::try_make(from);
      if (!r) return std::nullopt;
      return try_rotation_cast<To>(*r);
    } else {
      if (!detail::is_valid_rotation(from)) return std::nullopt;
      return detail::convert<To>(from);
    }
  } else {
    return std::nullopt;
  }
}

namespace detail {
// Different representations of one value type, neither of which declares the product itself
// (representation_traits' has_own_product: axis_rotation.hpp composes axis rotations with each
// other and with rotation3).
template <class A, class B>
inline constexpr bool is_mixed_product_v = [] {
  if constexpr (is_representation_v<A> && is_representation_v<B> && !std::is_same_v<A, B>) {
    return std::conjunction_v<std::is_same<value_type_of_t<A>, value_type_of_t<B>>,
                              std::negation<std::disjunction<declares_product<A, B>, declares_product<B, A>>>>;
  } else {
    return false;
  }
}();
}  // namespace detail

/// a * b for representations of different types (same T): the rotation3 of the matrix product,
/// i.e. (a * b) p = a (b p) (detail::rotation_matrix_product: no spurious FE_UNDERFLOW).
template <class A, class B, class = std::enable_if_t<detail::is_mixed_product_v<A, B>>>
constexpr rotation3<detail::value_type_of_t<A>> operator*(const A& a, const B& b) noexcept {
  return detail::access::unchecked(detail::rotation_matrix_product(detail::to_matrix(a), detail::to_matrix(b)));
}

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_CAST_HPP
