// The representation hub (include/rotkit/representation.hpp) is open: a representation defined
// here, outside rotkit, with no rotkit header edited, works with rotation_cast to and from every
// representation of rotkit::rotation_types, with try_rotation_cast, with mixed products and with
// the poison rules, at compile time and at run time.
//
// The representation is a scalar-last unit quaternion (x, y, z, w), the storage order of Eigen,
// ROS and many sensor drivers. Its traits declare only the quaternion members, so every cast goes
// through rotkit's quaternion: each result must have exactly the bits of the same cast from the
// quaternion<T> it holds, for every target type, value type and unit, and from every source.
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <type_traits>

#include "catch.hpp"
#include "test_tools.hpp"

namespace hub_test {

// ---- the whole representation: a type and one traits specialisation ----
template <class T>
struct xyzw {
  T x, y, z, w;
};
}  // namespace hub_test

template <class T>
struct rotkit::representation_traits<hub_test::xyzw<T>> {
  using value_type = T;
  template <class T2>
  using rebind = hub_test::xyzw<T2>;
  static constexpr rotkit::quaternion<T> to_quaternion(const hub_test::xyzw<T>& r) noexcept {
    return rotkit::quaternion<T>{r.w, r.x, r.y, r.z};  // checked: unit within default_tolerance
  }
  static constexpr hub_test::xyzw<T> from_quaternion(const rotkit::quaternion<T>& q) noexcept {
    return {q.x(), q.y(), q.z(), q.w()};
  }
  static constexpr hub_test::xyzw<T> poisoned() noexcept {
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  static constexpr bool has_non_finite(const hub_test::xyzw<T>& r) noexcept {
    constexpr T big = std::numeric_limits<T>::max();
    return !(r.x >= -big && r.x <= big && r.y >= -big && r.y <= big && r.z >= -big && r.z <= big && r.w >= -big &&
             r.w <= big);
  }
};
// ---- end of the representation ----

namespace {

using hub_test::xyzw;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::try_rotation_cast;
using rotkit::type_list;
using rotkit::detail::kind_v;
using rotkit::detail::representation_kind;
using namespace rotkit::literals;

// ---- compile time ----
static_assert(rotkit::is_representation_v<xyzw<double>> && rotkit::is_cast_target_v<xyzw<float>>);
static_assert(!rotkit::is_representation_v<rotkit::rotation2<double>> && !rotkit::is_representation_v<int>);

constexpr auto R = rotkit::rot_z(90_deg) * rotkit::rot_x(90_deg);  // rotation3<double>
constexpr xyzw<double> r = rotation_cast<xyzw<double>>(R);
constexpr quaternion<double> qR = rotation_cast<quaternion<double>>(R);
static_assert(r.x == qR.x() && r.y == qR.y() && r.z == qR.z() && r.w == qR.w());  // Shepperd's bits
static_assert(r.x == 0.5 && r.y == 0.5 && r.z == 0.5 && r.w == 0.5);              // exact quarter turns
static_assert(rotation_cast<rotation3<double>>(r) == R);                          // back, exactly
using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;
static_assert(rotation_cast<ypr>(r) == ypr{90_deg, 0_deg, 90_deg});
static_assert(rotation_cast<rotkit::axis_angle<double, rotkit::degree>>(r) ==
              rotation_cast<rotkit::axis_angle<double, rotkit::degree>>(qR));
constexpr xyzw<float> rf = rotation_cast<xyzw<float>>(ypr{90_deg, 0_deg, 90_deg});  // value type and unit
static_assert(rf.x == 0.5f && rf.y == 0.5f && rf.z == 0.5f && rf.w == 0.5f);
static_assert(std::is_same_v<decltype(r * R), rotation3<double>> && std::is_same_v<decltype(R * r), rotation3<double>>);
static_assert((r * R) == qR * R && (rotkit::rot_y(30_deg) * r) == rotkit::rot_y(30_deg) * qR);
static_assert(!try_rotation_cast<quaternion<double>>(rotkit::representation_traits<xyzw<double>>::poisoned()));
static_assert(try_rotation_cast<xyzw<double>>(R).has_value());

// ---- run time: every source and target type, both value types, every unit ----
using rotkit_test::opaque;
using rotkit_test::same_bits;
template <class R1>
bool same_stored(const R1& a, const R1& b) {
  if constexpr (kind_v<R1> == representation_kind::quaternion) {
    return same_bits(a.w(), b.w()) && same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
  } else if constexpr (kind_v<R1> == representation_kind::axis_angle) {
    return same_bits(a.axis()[0], b.axis()[0]) && same_bits(a.axis()[1], b.axis()[1]) &&
           same_bits(a.axis()[2], b.axis()[2]) && same_bits(a.angle().value(), b.angle().value());
  } else if constexpr (kind_v<R1> == representation_kind::euler) {
    return same_bits(a.first().value(), b.first().value()) && same_bits(a.second().value(), b.second().value()) &&
           same_bits(a.third().value(), b.third().value());
  } else if constexpr (kind_v<R1> == representation_kind::rotation_vector) {
    return same_bits(a.vector()[0], b.vector()[0]) && same_bits(a.vector()[1], b.vector()[1]) &&
           same_bits(a.vector()[2], b.vector()[2]);
  } else if constexpr (std::is_same_v<R1, xyzw<typename rotkit::representation_traits<R1>::value_type>>) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && same_bits(a.w, b.w);
  } else {
    bool ok = true;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) ok = ok && same_bits(a.matrix()(i, j), b.matrix()(i, j));
    return ok;
  }
}
template <class T>
bool all_nan(const xyzw<T>& a) {
  return std::isnan(a.x) && std::isnan(a.y) && std::isnan(a.z) && std::isnan(a.w);
}

struct counts {
  std::size_t to_rep = 0, from_rep = 0, products = 0, poison = 0, failures = 0;
};

// rotation_cast<To>(rep) against rotation_cast<To>(the quaternion rep holds), and the try_ form.
template <class T, class To>
void from_rep(const xyzw<T>& rep, const quaternion<T>& q, counts& c) {
  if constexpr (kind_v<To> != representation_kind::axis_rotation) {
    ++c.from_rep;
    const std::optional<To> t = try_rotation_cast<To>(rep);
    if (!same_stored(rotation_cast<To>(rep), rotation_cast<To>(q)) || !t || !same_stored(*t, rotation_cast<To>(q)))
      ++c.failures;
    ++c.poison;
    const xyzw<T> bad = rotkit::representation_traits<xyzw<T>>::poisoned();
    if (try_rotation_cast<To>(bad) || !rotkit::detail::has_non_finite(rotation_cast<To>(bad))) ++c.failures;
  }
}
template <class T, class... To>
void from_rep_all(const xyzw<T>& rep, const quaternion<T>& q, type_list<To...>, counts& c) {
  (from_rep<T, To>(rep, q, c), ...);
}

// rotation_cast<xyzw<T2>>(src) against rotation_cast<quaternion<T2>>(src); mixed products.
template <class T2, class From>
void to_rep(const From& src, counts& c) {
  using TF = typename rotkit::representation_traits<From>::value_type;
  ++c.to_rep;
  const xyzw<T2> a = rotation_cast<xyzw<T2>>(src);
  const quaternion<T2> b = rotation_cast<quaternion<T2>>(src);
  if (!same_bits(a.x, b.x()) || !same_bits(a.y, b.y()) || !same_bits(a.z, b.z()) || !same_bits(a.w, b.w()))
    ++c.failures;
  if constexpr (std::is_same_v<T2, TF>) {  // mixed products: the matrix product, both orders
    ++c.products;
    const rotation3<T2> ab =
        rotkit::detail::access::unchecked(rotkit::detail::rotation_matrix_product(b.matrix(), src.matrix()));
    const rotation3<T2> ba =
        rotkit::detail::access::unchecked(rotkit::detail::rotation_matrix_product(src.matrix(), b.matrix()));
    if (!same_stored(a * src, ab) || !same_stored(src * a, ba)) ++c.failures;
  }
}

template <class From, class T>
From source(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  if constexpr (kind_v<From> == representation_kind::axis_rotation) {
    return From{rotkit::radians<T>{static_cast<T>(400 * u(rng))}};
  } else {
    const double w = u(rng), x = u(rng), y = u(rng), z = u(rng);
    return rotation_cast<From>(
        quaternion<T>::from_unnormalized(static_cast<T>(w), static_cast<T>(x), static_cast<T>(y), static_cast<T>(z)));
  }
}

template <class T, class... From>
void sources(type_list<From...>, std::mt19937_64& rng, counts& c) {
  ((to_rep<float>(source<From, T>(rng), c), to_rep<double>(source<From, T>(rng), c)), ...);
}

template <class T>
void one_round(std::mt19937_64& rng, counts& c) {
  std::uniform_real_distribution<double> u(-1, 1);
  const quaternion<T> q = quaternion<T>::from_unnormalized(opaque(static_cast<T>(u(rng))), static_cast<T>(u(rng)),
                                                           static_cast<T>(u(rng)), static_cast<T>(u(rng)));
  const xyzw<T> rep{q.x(), q.y(), q.z(), q.w()};
  from_rep_all(rep, q, rotkit::rotation_types<float, rotkit::radian>{}, c);
  from_rep_all(rep, q, rotkit::rotation_types<double, rotkit::degree>{}, c);
  from_rep_all(rep, q, rotkit::rotation_types<float, rotkit::turn>{}, c);
  from_rep_all(rep, q, rotkit::rotation_types<double, rotkit::gradian>{}, c);
  sources<T>(rotkit::rotation_types<T, rotkit::radian>{}, rng, c);
  sources<T>(rotkit::rotation_types<T, rotkit::degree>{}, rng, c);
}

TEST_CASE("representation hub: a test-only representation casts to and from every representation, bit for bit",
          "[representation_hub][REQ-REP-15]") {
  std::mt19937_64 rng(20261222);
  counts c;
  for (int k = 0; k < 40; ++k) {
    one_round<float>(rng, c);
    one_round<double>(rng, c);
  }
  CHECK(c.failures == 0);
  // 40 rounds x 2 value types: 4 x 28 targets, 2 units x 31 sources x 2 value types.
  CHECK(c.from_rep == 80 * 4 * 28);
  CHECK(c.to_rep == 80 * 2 * 31 * 2);
  CHECK(c.products == 80 * 2 * 31);
  CHECK(c.poison == c.from_rep);
}

TEST_CASE("representation hub: a poisoned test-only representation gives the poisoned target and an empty try_",
          "[representation_hub][REQ-REP-15][REQ-BAD-4]") {
  const xyzw<double> bad{opaque(std::numeric_limits<double>::quiet_NaN()), 0, 0, 1};
  CHECK(rotkit::detail::has_non_finite(rotation_cast<rotation3<double>>(bad)));
  CHECK(!try_rotation_cast<quaternion<float>>(bad));
  CHECK(all_nan(rotation_cast<xyzw<float>>(rotkit::detail::access::poisoned<quaternion<double>>())));
  CHECK(!try_rotation_cast<xyzw<double>>(rotkit::detail::access::poisoned<rotation3<double>>()));
  const xyzw<double> good{0, 0, 0, opaque(1.0)};  // control: the identity
  CHECK(try_rotation_cast<rotation3<double>>(good).has_value());
  CHECK(rotation_cast<rotation3<double>>(good) == rotation3<double>{});
}

}  // namespace
