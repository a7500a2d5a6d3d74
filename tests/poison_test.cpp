// Poison propagation, proved generically at run time (the compile-time half is
// static_tests/poison.cpp): for every rotation type of rotkit::rotation_types<T, Unit> — the list
// the library defines and checks complete — and every operation on it, a poisoned or non-finite
// input gives the poisoned output (all NaN) or an empty optional, never a finite rotation:
//
//   * constructors and factories (checked constructors, from_rows, from_unnormalized, the try_
//     forms; axis_rotation from an angle, which has no try_ form and holds NaN (cos, sin));
//   * every rotation_cast / try_rotation_cast pair, float and double on both sides, every unit
//     on both sides, and a mat3 source: the poisoned target, and an empty optional;
//   * products of every pair of types: the poisoned value of the product's type (every number NaN),
//     which try_rotation_cast refuses and rotation_cast keeps poisoned;
//   * apply to a vector (a poisoned rotation: every coordinate NaN; a non-finite vector: a
//     non-finite result), inverse (poisoned), Euler extraction (a cast target), nearest_rotation,
//     the frames wrappers and the Boost.Units bridge.
//
// Each enumeration also checks the control (the same operation on a valid input gives a finite
// rotation, or a value), so a test that could not fail would fail. The counts are printed.
//
// Compiled with -O0 (tests/CMakeLists.txt): the 3,584 cast pairs instantiate as many casts, which
// took g++ -O2 five minutes and clang++ -O3 over ten; the property is the value of each operation,
// which -O0 computes with the same IEEE operations (no excess precision, no contraction), and the
// optimised code of the same functions is exercised by every other test file.
//
// Then the regression cases of issue 19 for casts that change the value type: they round the
// rotation, not the angle (bounds derived below, next to the checks).
#include <rotkit/boost_units.hpp>
#include <rotkit/frames.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {

using rotkit::axis_angle;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::try_rotation_cast;
using rotkit::type_list;
using rotkit::vec3;
using rotkit::detail::kind_v;
using rotkit::detail::representation_kind;
using rotkit_test::all_nan;
using rotkit_test::opaque;

// The name of a type, from the compiler (for the message of the first failure).
template <class R>
std::string type_name() {
  return __PRETTY_FUNCTION__;
}

template <class A, class B>
std::string pair_name() {
  return type_name<A>() + " , " + type_name<B>();
}

// Counts checks; the message of the first failure names the check and its types (built only then:
// string code in each of the thousands of instantiations would dominate the compile time).
struct tally {
  long checks = 0;
  long failures = 0;
  std::string first;
  void operator()(bool ok, const char* what, std::string (*name)()) {
    ++checks;
    if (!ok && failures++ == 0) first = std::string(what) + ": " + name();
  }
};

// Each operation out of line, once per pair of types (so each cast is instantiated and compiled
// once, not at every check).
template <class To, class From>
[[gnu::noinline]] To cast(const From& f) {
  return rotation_cast<To>(f);
}
template <class To, class From>
[[gnu::noinline]] std::optional<To> try_cast(const From& f) {
  return try_rotation_cast<To>(f);
}
template <class A, class B>
[[gnu::noinline]] auto product(const A& a, const B& b) {
  return a * b;
}

template <class... R, class F>
void for_each_type(type_list<R...>, F&& f) {
  (f(static_cast<R*>(nullptr)), ...);
}

template <class T>
bool nonfinite(T x) {
  return !std::isfinite(x);
}
template <class T, std::size_t N>
bool any_nonfinite(const rotkit::vec<T, N>& v) {
  for (std::size_t i = 0; i < N; ++i)
    if (nonfinite(v[i])) return true;
  return false;
}
template <class T>
bool any_nonfinite(const mat3<T>& m) {
  for (std::size_t i = 0; i < 3; ++i)
    if (any_nonfinite(m.row(i))) return true;
  return false;
}
template <class T>
bool finite_matrix(const mat3<T>& m) {
  return !any_nonfinite(m);
}

// The documented poisoned value of each type: every stored number NaN. axis_rotation (no poisoned
// state of its own): (cos, sin) both NaN.
template <class R>
bool is_poisoned_value(const R& r) {
  constexpr representation_kind k = kind_v<R>;
  if constexpr (k == representation_kind::rotation3) {
    return all_nan(r.matrix());
  } else if constexpr (k == representation_kind::quaternion) {
    return std::isnan(r.w()) && std::isnan(r.x()) && std::isnan(r.y()) && std::isnan(r.z());
  } else if constexpr (k == representation_kind::axis_angle) {
    return std::isnan(r.axis()[0]) && std::isnan(r.axis()[1]) && std::isnan(r.axis()[2]) &&
           std::isnan(r.angle().value());
  } else if constexpr (k == representation_kind::euler) {
    return std::isnan(r.first().value()) && std::isnan(r.second().value()) && std::isnan(r.third().value());
  } else if constexpr (k == representation_kind::rotation_vector) {
    return std::isnan(r.vector()[0]) && std::isnan(r.vector()[1]) && std::isnan(r.vector()[2]);
  } else {
    return std::isnan(r.cos()) && std::isnan(r.sin());
  }
}

// A result that no check accepts: a non-finite matrix entry, try_rotation_cast empty, and
// rotation_cast the poisoned value.
template <class R>
bool is_rejected(const R& r) {
  using T = typename R::value_type;
  return any_nonfinite(r.matrix()) && !try_cast<quaternion<T>>(r).has_value() &&
         is_poisoned_value(cast<quaternion<T>>(r));
}

// A valid rotation of each type, from a random quaternion / angles (public constructors only).
template <class T>
struct sampler {
  std::mt19937_64 gen{20261222};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  T angle() { return static_cast<T>(3.0 * u(gen)); }
  vec3<T> unit_vector() {
    for (;;) {
      const double x = u(gen), y = u(gen), z = u(gen), n = std::sqrt(x * x + y * y + z * z);
      if (n > 0.1 && n <= 1) return {static_cast<T>(x / n), static_cast<T>(y / n), static_cast<T>(z / n)};
    }
  }
  quaternion<T> q() { return quaternion<T>::from_unnormalized(T(1) + angle(), angle(), angle(), angle()); }
  template <class R>
  R make() {
    constexpr representation_kind k = kind_v<R>;
    using A = typename rotkit::angle<T, rotkit::radian>;
    if constexpr (k == representation_kind::rotation3) {
      return rotation_cast<R>(q());
    } else if constexpr (k == representation_kind::quaternion) {
      return q();
    } else if constexpr (k == representation_kind::axis_angle) {
      return R{unit_vector(), typename R::angle_type{A{angle()}}};
    } else if constexpr (k == representation_kind::euler) {
      return R{typename R::angle_type{A{angle()}}, typename R::angle_type{A{angle()}},
               typename R::angle_type{A{angle()}}};
    } else if constexpr (k == representation_kind::rotation_vector) {
      return R{vec3<T>{angle(), angle(), angle()}};
    } else {
      return R{A{angle()}};
    }
  }
};

// Ways to make each type from bad input at run time: `slot` picks the number that is bad, `bad`
// is NaN, +Inf or -Inf. Through the public checked constructors (at run time they poison).
template <class R>
constexpr int bad_slots() {
  constexpr representation_kind k = kind_v<R>;
  return k == representation_kind::rotation3         ? 9
         : k == representation_kind::quaternion      ? 4
         : k == representation_kind::axis_angle      ? 4
         : k == representation_kind::euler           ? 3
         : k == representation_kind::rotation_vector ? 3
                                                     : 1;
}
template <class R, class T>
R make_bad(T bad, int slot) {
  constexpr representation_kind k = kind_v<R>;
  const T b = opaque(bad);
  if constexpr (k == representation_kind::rotation3) {
    mat3<T> m = rotkit::identity<T, 3>();
    m(static_cast<std::size_t>(slot / 3), static_cast<std::size_t>(slot % 3)) = b;
    return R{m};
  } else if constexpr (k == representation_kind::quaternion) {
    T c[4] = {1, 0, 0, 0};
    c[slot] = b;
    return R{c[0], c[1], c[2], c[3]};
  } else if constexpr (k == representation_kind::axis_angle) {
    vec3<T> n{0, 0, 1};
    T a = T(0.5);
    if (slot < 3) {
      n[static_cast<std::size_t>(slot)] = b;
    } else {
      a = b;
    }
    return R{n, typename R::angle_type{a}};
  } else if constexpr (k == representation_kind::euler) {
    T a[3] = {T(0.25), T(0.5), T(0.75)};
    a[slot] = b;
    using A = typename R::angle_type;
    return R{A{a[0]}, A{a[1]}, A{a[2]}};
  } else if constexpr (k == representation_kind::rotation_vector) {
    vec3<T> v{T(0.25), T(0.5), T(0.75)};
    v[static_cast<std::size_t>(slot)] = b;
    return R{v};
  } else {
    return R{rotkit::radians<T>{b}};
  }
}
template <class T>
const T bad_values[3] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                         -std::numeric_limits<T>::infinity()};

// Calls f(bad) for every bad input of R.
template <class R, class F>
void for_each_bad(F&& f) {
  using T = typename R::value_type;
  for (const T b : bad_values<T>)
    for (int slot = 0; slot < bad_slots<R>(); ++slot) f(make_bad<R>(b, slot));
}

template <class R>
inline constexpr bool is_target_v = rotkit::is_cast_target_v<R>;

// ---- the enumerations -------------------------------------------------------------------------

template <class T, class U>
void check_constructors(tally& t) {
  for_each_type(rotkit::rotation_types<T, U>{}, [&t](auto* tag) {
    using R = std::remove_pointer_t<decltype(tag)>;
    const auto name = &type_name<R>;
    for_each_bad<R>([&](const R& r) { t(is_poisoned_value(r), "constructor poisons", name); });
    constexpr representation_kind k = kind_v<R>;
    for (const T b : bad_values<T>) {
      const T x = opaque(b);
      if constexpr (k == representation_kind::rotation3) {
        t(!R::try_make(mat3<T>{x, 0, 0, 0, 1, 0, 0, 0, 1}).has_value(), "rotation3::try_make", name);
        t(is_poisoned_value(R::from_rows({1, 0, 0}, {0, x, 0}, {0, 0, 1})), "from_rows", name);
      } else if constexpr (k == representation_kind::quaternion) {
        t(!R::try_make(T(1), x, T(0), T(0)).has_value(), "try_make", name);
        t(is_poisoned_value(R::from_unnormalized(T(1), T(0), x, T(0))), "from_unnormalized", name);
        t(!R::try_from_unnormalized(T(1), T(0), T(0), x).has_value(), "try_from_unnormalized", name);
      } else if constexpr (k == representation_kind::axis_angle) {
        t(!R::try_make({0, 0, 1}, typename R::angle_type{x}).has_value(), "try_make angle", name);
        t(!R::try_make({x, 0, 1}, typename R::angle_type{T(1)}).has_value(), "try_make axis", name);
      } else if constexpr (k == representation_kind::euler) {
        using A = typename R::angle_type;
        t(!R::try_make(A{T(0)}, A{x}, A{T(0)}).has_value(), "try_make", name);
      } else if constexpr (k == representation_kind::rotation_vector) {
        t(!R::try_make({T(1), x, T(0)}).has_value(), "try_make", name);
      }
    }
  });
}

template <class TF, class UF, class TT, class UT>
void check_cast_pairs(tally& t, long& pairs) {
  sampler<TF> s;
  for_each_type(rotkit::rotation_types<TF, UF>{}, [&](auto* from_tag) {
    using From = std::remove_pointer_t<decltype(from_tag)>;
    const From good = s.template make<From>();
    for_each_type(rotkit::rotation_types<TT, UT>{}, [&](auto* to_tag) {
      using To = std::remove_pointer_t<decltype(to_tag)>;
      if constexpr (is_target_v<To>) {
        ++pairs;
        const auto name = &pair_name<From, To>;
        for_each_bad<From>([&](const From& bad) {
          t(is_poisoned_value(cast<To>(bad)), "rotation_cast poisons", name);
          t(!try_cast<To>(bad).has_value(), "try_rotation_cast empty", name);
        });
        t(finite_matrix(cast<To>(good).matrix()), "control, rotation_cast of a rotation", name);
        t(try_cast<To>(good).has_value(), "control, try_rotation_cast of a rotation", name);
      }
    });
  });
  // mat3 sources (checked like rotation3(m))
  for_each_type(rotkit::rotation_types<TT, UT>{}, [&](auto* to_tag) {
    using To = std::remove_pointer_t<decltype(to_tag)>;
    if constexpr (is_target_v<To>) {
      ++pairs;
      const auto name = &pair_name<mat3<TF>, To>;
      for (const TF b : bad_values<TF>) {
        const mat3<TF> m{1, 0, 0, 0, 1, 0, 0, 0, opaque(b)};
        t(is_poisoned_value(cast<To>(m)), "rotation_cast poisons", name);
        t(!try_cast<To>(m).has_value(), "try_rotation_cast empty", name);
      }
      // a finite matrix that is not a rotation (issue 19: {1, ..., 9} became the identity)
      const mat3<TF> m9{1, 2, 3, 4, 5, 6, 7, 8, opaque(TF(9))};
      t(is_poisoned_value(cast<To>(m9)), "rotation_cast poisons, {1..9}", name);
      t(!try_cast<To>(m9).has_value(), "try_rotation_cast empty, {1..9}", name);
      t(try_cast<To>(mat3<TF>{0, -1, 0, 1, 0, 0, 0, 0, opaque(TF(1))}).has_value(), "control, rotation matrix", name);
    }
  });
}

template <class T>
void check_products(tally& t, long& pairs) {
  sampler<T> s;
  for_each_type(rotkit::rotation_types<T>{}, [&](auto* a_tag) {
    using A = std::remove_pointer_t<decltype(a_tag)>;
    const A ga = s.template make<A>();
    for_each_type(rotkit::rotation_types<T>{}, [&](auto* b_tag) {
      using B = std::remove_pointer_t<decltype(b_tag)>;
      ++pairs;
      const B gb = s.template make<B>();
      const auto name = &pair_name<A, B>;
      for_each_bad<A>([&](const A& bad) {
        const auto r = product(bad, gb);
        t(is_poisoned_value(r) && is_rejected(r), "bad * good", name);
      });
      for_each_bad<B>([&](const B& bad) {
        const auto r = product(ga, bad);
        t(is_poisoned_value(r) && is_rejected(r), "good * bad", name);
      });
      const auto ok = product(ga, gb);
      t(finite_matrix(ok.matrix()) && try_cast<quaternion<T>>(ok).has_value(), "control, good * good", name);
    });
  });
}

template <class T>
void check_apply_inverse(tally& t) {
  sampler<T> s;
  for_each_type(rotkit::rotation_types<T>{}, [&](auto* tag) {
    using R = std::remove_pointer_t<decltype(tag)>;
    const auto name = &type_name<R>;
    const R good = s.template make<R>();
    const vec3<T> p{T(0.5), T(-0.25), T(2)};
    for_each_bad<R>([&](const R& bad) {
      const vec3<T> q = product(bad, p);
      t(std::isnan(q[0]) && std::isnan(q[1]) && std::isnan(q[2]), "poisoned * p", name);
      t(is_poisoned_value(bad.inverse()) && is_rejected(bad.inverse()), "poisoned inverse", name);
    });
    for (const T b : bad_values<T>)
      for (std::size_t i = 0; i < 3; ++i) {
        vec3<T> v = p;
        v[i] = opaque(b);
        t(any_nonfinite(product(good, v)), "rotation * non-finite p", name);
      }
    t(!any_nonfinite(product(good, p)) && !any_nonfinite(good.inverse().matrix()), "control, apply and inverse", name);
  });
}

template <class T>
void check_nearest_rotation(tally& t) {
  for (const T b : bad_values<T>)
    for (std::size_t k = 0; k < 9; ++k) {
      mat3<T> m{T(0.9), 0, 0, 0, T(1.1), 0, 0, 0, 1};
      m(k / 3, k % 3) = opaque(b);
      t(is_poisoned_value(rotkit::nearest_rotation(m)), "nearest_rotation poisons", &type_name<T>);
      t(!rotkit::try_nearest_rotation(m).has_value(), "try_nearest_rotation empty", &type_name<T>);
    }
  t(rotkit::try_nearest_rotation(mat3<T>{T(0.9), 0, 0, 0, T(1.1), 0, 0, 0, 1}).has_value(), "control, nearest_rotation",
    &type_name<T>);
}

struct frame_a {};
struct frame_b {};
struct frame_c {};

// Every type framed accepts (its inverse must be of the same type: not the Tait-Bryan Euler
// sequences, whose inverse is the reversed sequence; framed refuses them with a static_assert).
template <class T>
void check_frames(tally& t, long& framed_types) {
  sampler<T> s;
  for_each_type(rotkit::rotation_types<T>{}, [&](auto* tag) {
    using R = std::remove_pointer_t<decltype(tag)>;
    if constexpr (rotkit::detail::is_rotation_like<R>::value) {
      ++framed_types;
      const auto name = &type_name<R>;
      const auto good = rotkit::frames<frame_b, frame_c>(s.template make<R>());
      const auto v = rotkit::in<frame_c>(vec3<T>{1, 2, 3});
      for_each_bad<R>([&](const R& bad) {
        const auto f = rotkit::frames<frame_a, frame_b>(bad);
        const auto fg = product(f, good).unframed();
        t(is_poisoned_value(fg) && is_rejected(fg), "framed poisoned * framed", name);
        t(is_poisoned_value(f.inverse().unframed()) && is_rejected(f.inverse().unframed()), "framed poisoned inverse",
          name);
        const vec3<T> w = product(rotkit::frames<frame_a, frame_c>(bad), v).coords();
        t(std::isnan(w[0]) && std::isnan(w[1]) && std::isnan(w[2]), "framed poisoned * vec_in", name);
        t(all_nan(f.matrix()), "framed poisoned matrix", name);
      });
      t(!any_nonfinite(product(good, v).coords()), "control, framed", name);
    }
  });
}

// rotation2 (the plane rotation, outside rotation_types): a non-finite angle gives (NaN, NaN), and
// products, inverse, normalized() and apply keep every number NaN.
template <class T>
void check_rotation2(tally& t) {
  using R2 = rotkit::rotation2<T>;
  const auto name = &type_name<R2>;
  const R2 good{rotkit::radians<T>{T(0.75)}};
  const rotkit::vec2<T> p{T(0.5), T(-2)};
  const auto nan2 = [](const R2& r) { return std::isnan(r.cos()) && std::isnan(r.sin()); };
  for (const T b : bad_values<T>) {
    const R2 bad{rotkit::degrees<T>{opaque(b)}};
    t(nan2(bad), "rotation2 of a non-finite angle", name);
    t(nan2(product(bad, good)) && nan2(product(good, bad)) && nan2(product(bad, bad)), "rotation2 products", name);
    t(nan2(bad.inverse()) && nan2(bad.normalized()), "rotation2 inverse, normalized", name);
    const rotkit::vec2<T> q = product(bad, p);
    t(std::isnan(q[0]) && std::isnan(q[1]), "rotation2 poisoned * p", name);
  }
  const rotkit::vec2<T> q = product(good, p);
  t(std::isfinite(q[0]) && std::isfinite(q[1]) && !nan2(product(good, good)), "control, rotation2", name);
}

template <class T>
void check_boost(tally& t) {
  namespace bu = boost::units;
  for (const T b : bad_values<T>) {
    const auto qd = bu::quantity<bu::degree::plane_angle, T>::from_value(opaque(b));
    const auto qr = bu::quantity<bu::si::plane_angle, T>::from_value(opaque(b));
    t(nonfinite(rotkit::from_boost(qd).value()), "from_boost keeps the non-finite value", &type_name<T>);
    t(is_poisoned_value(rotkit::rot_x(qr)) && is_poisoned_value(rotkit::rot_y(qd)) &&
          is_poisoned_value(rotkit::rot_z(qr)),
      "boost rot_x/y/z of a non-finite quantity", &type_name<T>);
    t(is_poisoned_value(rotation_cast<axis_angle<T>>(rotkit::rot_z(qd))), "boost rot_z -> axis_angle poisons",
      &type_name<T>);
    t(is_poisoned_value(rotation_cast<rotkit::yaw_pitch_roll<T>>(rotkit::rot_x(qr))), "boost rot_x -> euler poisons",
      &type_name<T>);
    const auto r2 = rotkit::make_rotation2(qd);
    t(std::isnan(r2.cos()) && std::isnan(r2.sin()), "boost make_rotation2 of a non-finite quantity", &type_name<T>);
  }
  const auto ok = bu::quantity<bu::degree::plane_angle, T>::from_value(T(30));
  t(try_rotation_cast<axis_angle<T>>(rotkit::rot_z(ok)).has_value(), "control, boost", &type_name<T>);
}

void report(const char* what, const tally& t) {
  std::printf("poison_test: %s: %ld checks, %ld failures\n", what, t.checks, t.failures);
  INFO(what << ": " << t.checks << " checks; first failure: " << t.first);
  CHECK(t.failures == 0);
}

}  // namespace

TEST_CASE("poison: every constructor and factory of every representation poisons non-finite input",
          "[poison][REQ-BAD-4][REQ-BAD-12]") {
  tally t;
  for_each_type(rotkit::angle_units{}, [&t](auto* tag) {
    using U = std::remove_pointer_t<decltype(tag)>;
    check_constructors<float, U>(t);
    check_constructors<double, U>(t);
  });
  report("constructors", t);
}

TEST_CASE("poison: every rotation_cast pair, float and double, every unit: poison in, poison out",
          "[poison][REQ-BAD-12]") {
  tally t;
  long pairs = 0;
  // Every pair of rotation_types (and a mat3 source), in the four value-type combinations; the
  // unit pairs cover every unit as a source and as a target.
  check_cast_pairs<double, rotkit::radian, double, rotkit::gradian>(t, pairs);
  check_cast_pairs<float, rotkit::turn, float, rotkit::radian>(t, pairs);
  check_cast_pairs<double, rotkit::degree, float, rotkit::turn>(t, pairs);
  check_cast_pairs<float, rotkit::gradian, double, rotkit::degree>(t, pairs);
  std::printf("poison_test: %ld cast pairs\n", pairs);
  CHECK(pairs == 4 * (31 + 1) * 28);
  report("casts", t);
}

TEST_CASE("poison: products of every pair of representations propagate the poison", "[poison][REQ-BAD-12]") {
  tally t;
  long pairs = 0;
  check_products<float>(t, pairs);
  check_products<double>(t, pairs);
  std::printf("poison_test: %ld product pairs\n", pairs);
  CHECK(pairs == 2 * 31 * 31);
  report("products", t);
}

TEST_CASE("poison: apply, inverse, nearest_rotation, frames, the Boost bridge and rotation2", "[poison][REQ-BAD-12]") {
  tally t;
  check_apply_inverse<float>(t);
  check_apply_inverse<double>(t);
  check_nearest_rotation<float>(t);
  check_nearest_rotation<double>(t);
  long framed_types = 0;
  check_frames<float>(t, framed_types);
  check_frames<double>(t, framed_types);
  std::printf("poison_test: %ld framed types\n", framed_types);
  CHECK(framed_types == 2 * (31 - 12));  // all but the 12 Tait-Bryan conventions
  check_boost<float>(t);
  check_boost<double>(t);
  check_rotation2<float>(t);
  check_rotation2<double>(t);
  report("apply/inverse/nearest/frames/boost", t);
}
