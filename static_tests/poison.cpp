// Poison propagation in constant evaluation, generically (the run-time half is
// tests/poison_test.cpp). For every representation of rotkit::rotation_types<T, Unit> (the
// library's own list, checked complete in rotation_cast.hpp), in float and double:
//
//   (1) the checked constructor with a non-finite number is not a constant expression, while the
//       same constructor with finite numbers is (the control: the probe can fail both ways),
//       axis_rotation from a non-finite angle included (axis_rotation_error_angle_is_not_finite);
//   (2) every rotation_cast pair (float and double on both sides, every unit as a source and as
//       a target) from a non-finite source is not a constant expression, while the same cast of
//       a rotation is. The non-finite source is made through rotkit's internal door, because no
//       public constructor can make one in a constant expression (that is (1));
//   (3) nearest_rotation of a non-finite matrix, and try_ forms (which are constant expressions
//       that give an empty optional).
//
// Detection idiom: a constant-expression probe in a template argument; a call that reaches one of
// the named error functions (not constexpr) makes the substitution fail. Which error is reached is
// checked by the must-not-compile cases: fail/repr_rotation_cast_poisoned_source.cpp
// and the repr_* constructor cases (static_tests/fail/).
// covers: REQ-BAD-12
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cstddef>
#include <limits>
#include <type_traits>

namespace {

using namespace rotkit;
using detail::kind_v;
using detail::representation_kind;

template <class T>
constexpr T nan_v = std::numeric_limits<T>::quiet_NaN();

// A valid rotation of R (public constructors).
template <class R>
struct good {
  static constexpr R make() noexcept {
    using T = typename R::value_type;
    constexpr representation_kind k = kind_v<R>;
    if constexpr (k == representation_kind::rotation3) {
      return R{mat3<T>{0, -1, 0, 1, 0, 0, 0, 0, 1}};
    } else if constexpr (k == representation_kind::quaternion) {
      return R{T(0.5), T(0.5), T(0.5), T(0.5)};
    } else if constexpr (k == representation_kind::axis_angle) {
      return R{vec3<T>{1, 2, 3}, typename R::angle_type{T(0.75)}};
    } else if constexpr (k == representation_kind::euler) {
      using A = typename R::angle_type;
      return R{A{T(0.25)}, A{T(-0.5)}, A{T(1)}};
    } else if constexpr (k == representation_kind::rotation_vector) {
      return R{vec3<T>{T(0.25), T(-0.5), T(4)}};
    } else {
      return R{radians<T>{T(0.5)}};
    }
  }
};

// R's checked constructor with a non-finite number (slot S picks which).
template <class R, int S>
struct bad_public {
  static constexpr R make() noexcept {
    using T = typename R::value_type;
    constexpr T x = S % 2 == 0 ? nan_v<T> : std::numeric_limits<T>::infinity();
    constexpr representation_kind k = kind_v<R>;
    if constexpr (k == representation_kind::rotation3) {
      return R{mat3<T>{1, 0, 0, 0, 1, 0, 0, 0, x}};
    } else if constexpr (k == representation_kind::quaternion) {
      return R{T(1), T(0), x, T(0)};
    } else if constexpr (k == representation_kind::axis_angle) {
      return S < 2 ? R{vec3<T>{0, 0, 1}, typename R::angle_type{x}} : R{vec3<T>{x, 0, 1}, typename R::angle_type{T(1)}};
    } else if constexpr (k == representation_kind::euler) {
      using A = typename R::angle_type;
      return R{A{T(0)}, A{x}, A{T(0)}};
    } else if constexpr (k == representation_kind::rotation_vector) {
      return S < 2 ? R{vec3<T>{x, T(0), T(0)}} : R{vec3<T>{T(1), T(0), x}};
    } else {
      return R{radians<T>{x}};
    }
  }
};

// A non-finite R in a constant expression: through the internal door (see the header comment).
template <class R>
struct bad_internal {
  static constexpr R make() noexcept {
    using T = typename R::value_type;
    constexpr T n = nan_v<T>;
    constexpr representation_kind k = kind_v<R>;
    if constexpr (k == representation_kind::rotation3) {
      return detail::access::unchecked(mat3<T>{1, 0, 0, 0, n, 0, 0, 0, 1});
    } else if constexpr (k == representation_kind::quaternion) {
      return detail::access::unchecked(n, T(0), T(0), T(0));
    } else if constexpr (k == representation_kind::axis_angle) {
      return detail::access::unchecked(vec3<T>{0, 0, 1}, typename R::angle_type{n});
    } else if constexpr (k == representation_kind::euler) {
      using A = typename R::angle_type;
      return detail::access::unchecked<R>(A{T(0)}, A{T(0)}, A{n});
    } else if constexpr (k == representation_kind::rotation_vector) {
      return detail::access::unchecked(vec3<T>{T(0), n, T(0)});
    } else {
      return detail::access::from_cos_sin<R>(n, n);
    }
  }
};

// Probes: is Maker::make() / rotation_cast<To>(Maker::make()) a constant expression?
template <class Maker, class = void>
struct makes_constant : std::false_type {};
template <class Maker>
struct makes_constant<Maker, std::void_t<std::integral_constant<bool, (Maker::make(), true)>>> : std::true_type {};

template <class To, class Maker, class = void>
struct casts_constant : std::false_type {};
template <class To, class Maker>
struct casts_constant<
    To, Maker, std::void_t<std::integral_constant<bool, (static_cast<void>(rotation_cast<To>(Maker::make())), true)>>>
    : std::true_type {};

template <class To, class Maker, class = void>
struct try_casts_empty : std::false_type {};
template <class To, class Maker>
struct try_casts_empty<To, Maker,
                       std::void_t<std::integral_constant<bool, !try_rotation_cast<To>(Maker::make()).has_value()>>>
    : std::integral_constant<bool, !try_rotation_cast<To>(Maker::make()).has_value()> {};

// (1) constructors
template <class R>
constexpr bool constructor_ok() noexcept {
  return makes_constant<good<R>>::value && !makes_constant<bad_public<R, 0>>::value &&
         !makes_constant<bad_public<R, 1>>::value && !makes_constant<bad_public<R, 2>>::value &&
         !makes_constant<bad_public<R, 3>>::value;
}
template <class... R>
constexpr std::size_t constructors_ok(type_list<R...>) noexcept {
  return (std::size_t{0} + ... + (constructor_ok<R>() ? 1U : 0U));
}

// (2) every pair: From in the first list, every cast target To in the second
template <class From, class To>
constexpr std::size_t pair_ok() noexcept {
  if constexpr (is_cast_target_v<To>) {
    return casts_constant<To, good<From>>::value && !casts_constant<To, bad_internal<From>>::value &&
                   try_casts_empty<To, bad_internal<From>>::value && !try_casts_empty<To, good<From>>::value
               ? 1U
               : 0U;
  } else {
    return 1U;
  }
}
template <class From, class... To>
constexpr std::size_t row_ok(type_list<To...>) noexcept {
  return (std::size_t{0} + ... + pair_ok<From, To>());
}
template <class Targets, class... From>
constexpr std::size_t pairs_ok(type_list<From...>) noexcept {
  return (std::size_t{0} + ... + row_ok<From>(Targets{}));
}

template <class T, class U>
using list = rotation_types<T, U>;
constexpr std::size_t n = list<double, radian>::size;  // 31, and the list is complete (rotation_cast.hpp)
static_assert(n == 31);

static_assert(constructors_ok(list<double, radian>{}) == n);
static_assert(constructors_ok(list<float, degree>{}) == n);
static_assert(constructors_ok(list<double, turn>{}) == n);
static_assert(constructors_ok(list<float, gradian>{}) == n);

// Every pair, in the four value-type combinations; every unit appears as a source and a target.
static_assert(pairs_ok<list<double, gradian>>(list<double, radian>{}) == n * n);
static_assert(pairs_ok<list<float, radian>>(list<float, turn>{}) == n * n);
static_assert(pairs_ok<list<float, turn>>(list<double, degree>{}) == n * n);
static_assert(pairs_ok<list<double, degree>>(list<float, gradian>{}) == n * n);

// (3) nearest_rotation, and a mat3 source
struct bad_matrix {
  static constexpr mat3<double> m{1, 0, 0, 0, 1, 0, 0, 0, nan_v<double>};
};
struct nearest_of_bad {
  static constexpr rotation3<double> make() noexcept { return nearest_rotation(bad_matrix::m); }
};
struct nearest_of_good {
  static constexpr rotation3<double> make() noexcept {
    return nearest_rotation(mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, 1});
  }
};
struct cast_of_bad_matrix {
  static constexpr axis_angle<double> make() noexcept { return rotation_cast<axis_angle<double>>(bad_matrix::m); }
};
static_assert(!makes_constant<nearest_of_bad>::value && makes_constant<nearest_of_good>::value);
static_assert(!makes_constant<cast_of_bad_matrix>::value);
static_assert(!try_nearest_rotation(bad_matrix::m).has_value());
static_assert(!try_rotation_cast<axis_angle<double>>(bad_matrix::m).has_value());

// A finite angle of any size in another unit (issue 19: 1e308 turns overflowed in radians, and an
// unreduced angle lost its residue): reduced in its own unit first, 1e308 turns is 0.
constexpr axis_angle<double, turn> huge_turns{vec3<double>{0, 0, 1}, turns<double>{1e308}};
static_assert(rotation_cast<axis_angle<double>>(huge_turns).angle().value() == 0.0);
static_assert(rotation_cast<axis_angle<float, degree>>(huge_turns).angle().value() == 0.0f);
static_assert(rotation_cast<axis_angle<float, turn>>(axis_angle<double, degree>{vec3<double>{0, 0, 1},
                                                                                degrees<double>{1e300 + 0.0}})
                  .angle()
                  .value() == static_cast<float>(detail::wrap_period(1e300, 360) / 360));

}  // namespace

int main() { return 0; }
