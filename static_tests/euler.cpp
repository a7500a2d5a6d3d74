// Compile-time suite: euler<A1, A2, A3, Order, T, Unit> — the meaning of intrinsic and extrinsic
// (checked against rotations about moving / fixed axes built independently with axis_angle),
// round trips at general angles for all 24 conventions, output ranges, gimbal lock for every
// sequence, the named aliases, inverse, types and unit conversion.
// covers: REQ-REP-5, REQ-REP-6
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <limits>
#include <type_traits>

#include "test_tools.h"

namespace {
using rotkit_test::near;
using namespace rotkit::literals;
using rotkit::axis_angle;
using rotkit::euler;
using rotkit::extrinsic;
using rotkit::intrinsic;
using rotkit::mat3;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;
namespace ax = rotkit::axis;
using deg = rotkit::degree;
using D = rotkit::degrees<double>;

constexpr double eps = std::numeric_limits<double>::epsilon();
template <class A>
constexpr vec3<double> unit() {
  vec3<double> v;
  v[A::index] = 1;
  return v;
}

// ---------------------------------------------------------------------------------------------
// Types
// ---------------------------------------------------------------------------------------------
using ypr = rotkit::yaw_pitch_roll<double, deg>;
using rpy = rotkit::roll_pitch_yaw<double, deg>;
static_assert(std::is_same_v<ypr, euler<ax::z, ax::y, ax::x, intrinsic, double, deg>>);
static_assert(std::is_same_v<rpy, euler<ax::x, ax::y, ax::z, extrinsic, double, deg>>);
static_assert(
    std::is_same_v<rotkit::yaw_pitch_roll<float>, euler<ax::z, ax::y, ax::x, intrinsic, float, rotkit::radian>>);
static_assert(ypr::is_tait_bryan && !euler<ax::z, ax::x, ax::z, intrinsic, double>::is_tait_bryan);
static_assert(std::is_same_v<decltype(ypr{}.inverse()), euler<ax::x, ax::y, ax::z, intrinsic, double, deg>>);
static_assert(std::is_same_v<decltype(rpy{}.inverse()), euler<ax::z, ax::y, ax::x, extrinsic, double, deg>>);
static_assert(std::is_same_v<decltype(ypr{}.first()), rotkit::degrees<double>>);
static_assert(sizeof(ypr) == 3 * sizeof(double) && std::is_trivially_copyable_v<ypr>);
static_assert(ypr{}.matrix() == rotkit::identity<double, 3>());
static_assert(!std::is_constructible_v<ypr, double, double, double>);  // angles, not numbers
// Another convention or value type never converts implicitly, and detection idioms see it (the
// converting constructor is deleted, not a static_assert in a body): convert with rotation_cast.
static_assert(!std::is_convertible_v<ypr, euler<ax::x, ax::y, ax::z, intrinsic, double, deg>>);  // sequence
static_assert(!std::is_convertible_v<ypr, euler<ax::z, ax::y, ax::x, extrinsic, double, deg>>);  // order
static_assert(!std::is_convertible_v<euler<ax::z, ax::y, ax::x, intrinsic, double>,
                                     euler<ax::x, ax::y, ax::z, extrinsic, double>>);  // same rotation, other type
static_assert(!std::is_convertible_v<ypr, rotkit::yaw_pitch_roll<float, deg>>);        // value type
static_assert(!std::is_constructible_v<rotkit::yaw_pitch_roll<float, deg>, ypr>);      // not even explicitly
static_assert(!std::is_constructible_v<euler<ax::z, ax::x, ax::z, intrinsic, double, deg>, ypr>);
static_assert(std::is_convertible_v<ypr, rotkit::yaw_pitch_roll<double, rotkit::turn>>);  // same convention
// the same convention in another unit converts implicitly (rounded once), like angle
constexpr rotkit::yaw_pitch_roll<double, rotkit::turn> in_turns = ypr{90_deg, -45_deg, 180_deg};
static_assert(in_turns == rotkit::yaw_pitch_roll<double, rotkit::turn>{0.25_turn, -0.125_turn, 0.5_turn});
static_assert(ypr::try_make(1_deg, 2_deg, 3_deg).has_value());
static_assert(!ypr::try_make(1_deg, D{std::numeric_limits<double>::infinity()}, 3_deg).has_value());
static_assert(!ypr::try_make(D{std::numeric_limits<double>::quiet_NaN()}, 2_deg, 3_deg).has_value());

// ---------------------------------------------------------------------------------------------
// Meaning. intrinsic: about A1, then about the moved A2, then about the twice-moved A3.
//          extrinsic: about the fixed A1, then the fixed A2, then the fixed A3.
// Built here from axis_angle rotations about explicitly computed axes (Rodrigues), an
// independent route from euler's product of axis rotations.
// ---------------------------------------------------------------------------------------------
template <class A1, class A2, class A3>
constexpr bool meaning_holds(D a1, D a2, D a3) {
  using ei = euler<A1, A2, A3, intrinsic, double, deg>;
  using ee = euler<A1, A2, A3, extrinsic, double, deg>;
  // moving axes
  const rotation3<double> R1 = rotation_cast<rotation3<double>>(axis_angle{unit<A1>(), a1});
  const vec3<double> n2 = R1 * unit<A2>();  // A2 after the first rotation
  const rotation3<double> R12 = axis_angle{n2, a2} * R1;
  const vec3<double> n3 = R12 * unit<A3>();  // A3 after the first two
  const rotation3<double> Ri = axis_angle{n3, a3} * R12;
  // fixed axes: each later rotation is applied after (to the left of) the earlier ones
  const rotation3<double> Re = axis_angle{unit<A3>(), a3} * (axis_angle{unit<A2>(), a2} * axis_angle{unit<A1>(), a1});
  return near(ei{a1, a2, a3}.matrix(), Ri.matrix(), 8 * eps) && near(ee{a1, a2, a3}.matrix(), Re.matrix(), 8 * eps) &&
         // and intrinsic A1 A2 A3 (a1, a2, a3) is extrinsic A3 A2 A1 (a3, a2, a1), exactly
         ei{a1, a2, a3}.matrix() == euler<A3, A2, A1, extrinsic, double, deg>{a3, a2, a1}.matrix();
}
#define ROTKIT_MEANING(a, b, c)                                            \
  static_assert(meaning_holds<ax::a, ax::b, ax::c>(D{37}, D{-61}, D{118}), \
                #a #b #c ": intrinsic = moving axes, extrinsic = fixed axes");
ROTKIT_MEANING(x, y, z)
ROTKIT_MEANING(x, z, y)
ROTKIT_MEANING(y, x, z)
ROTKIT_MEANING(y, z, x)
ROTKIT_MEANING(z, x, y)
ROTKIT_MEANING(z, y, x)
ROTKIT_MEANING(x, y, x)
ROTKIT_MEANING(x, z, x)
ROTKIT_MEANING(y, x, y)
ROTKIT_MEANING(y, z, y)
ROTKIT_MEANING(z, x, z)
ROTKIT_MEANING(z, y, z)
#undef ROTKIT_MEANING
// The aerospace reading: yaw turns the nose (x) toward y; positive pitch lifts it toward -z
// (right-hand rule about y; in a z-down NED body frame that is nose up); roll turns y toward z.
static_assert(ypr{90_deg, 0_deg, 0_deg} * vec3<double>{1, 0, 0} == vec3<double>{0, 1, 0});
static_assert(ypr{0_deg, 90_deg, 0_deg} * vec3<double>{1, 0, 0} == vec3<double>{0, 0, -1});
static_assert(ypr{0_deg, 0_deg, 90_deg} * vec3<double>{0, 1, 0} == vec3<double>{0, 0, 1});
static_assert(ypr{30_deg, 20_deg, 10_deg}.matrix() == rpy{10_deg, 20_deg, 30_deg}.matrix());
// euler * p is the three rotations in turn; equal to matrix() * p to rounding
constexpr vec3<double> p{1, -2, 0.5};
static_assert(near((ypr{30_deg, 20_deg, 10_deg} * p)[0], (ypr{30_deg, 20_deg, 10_deg}.matrix() * p)[0], 8 * eps));
static_assert(near((rpy{30_deg, 20_deg, 10_deg} * p)[2], (rpy{30_deg, 20_deg, 10_deg}.matrix() * p)[2], 8 * eps));
// inverse: the reversed sequence, angles negated and reversed, exactly the transpose here
static_assert(ypr{90_deg, 90_deg, 0_deg}.inverse().matrix() == rotkit::transpose(ypr{90_deg, 90_deg, 0_deg}.matrix()));
static_assert(near(ypr{30_deg, 20_deg, 10_deg}.inverse().matrix(),
                   rotkit::transpose(ypr{30_deg, 20_deg, 10_deg}.matrix()), 2 * eps));
static_assert(ypr{30_deg, 20_deg, 10_deg}.inverse().first().value() == -10);

// ---------------------------------------------------------------------------------------------
// Round trips at general angles inside the ranges: the angles come back (to a few ulp, in
// degrees: atan2 in radians then one conversion); outside the ranges: an equivalent set inside
// them. Gimbal lock for every sequence: the rightmost factor's angle is exactly 0.
// ---------------------------------------------------------------------------------------------
template <class E>
constexpr bool general_round_trip() {
  constexpr double tol = 1e-12;  // degrees; a few ulp of the radian results times 180/pi
  // inside the ranges
  const double a2 = E::is_tait_bryan ? -61.0 : 61.0;
  const E e{D{37}, D{a2}, D{118}};
  const E back = rotation_cast<E>(e.matrix());
  if (!(near(back.first().value(), 37, tol) && near(back.second().value(), a2, tol) &&
        near(back.third().value(), 118, tol)))
    return false;
  // outside: TB middle angle beyond 90, proper Euler middle angle negative
  const E out{D{-150}, D{E::is_tait_bryan ? 100.0 : -40.0}, D{170}};
  const E in = rotation_cast<E>(rotation_cast<rotation3<double>>(out));
  if (!rotkit::same_rotation(in, out, 8 * eps)) return false;
  const double lo = E::is_tait_bryan ? -90 : 0, hi = E::is_tait_bryan ? 90 : 180;
  if (!(in.second().value() >= lo && in.second().value() <= hi)) return false;
  for (double a : {in.first().value(), in.third().value()})
    if (!(a >= -180 && a <= 180)) return false;
  if (E::is_tait_bryan &&
      !(near(in.second().value(), 80, tol) && near(in.first().value(), 30, tol) && near(in.third().value(), -10, tol)))
    return false;  // (a1 + 180, 180 - a2, a3 + 180), wrapped
  if (!E::is_tait_bryan &&
      !(near(in.second().value(), 40, tol) && near(in.first().value(), 30, tol) && near(in.third().value(), -10, tol)))
    return false;  // (a1 + 180, -a2, a3 + 180), wrapped
  // gimbal lock: TB middle angle +-90, proper Euler 0 and 180
  const double locks[2] = {E::is_tait_bryan ? 90.0 : 0.0, E::is_tait_bryan ? -90.0 : 180.0};
  for (double l : locks) {
    const E locked{D{25}, D{l}, D{-70}};
    const E r = rotation_cast<E>(locked.matrix());
    const bool intr = std::is_same_v<typename E::order, intrinsic>;
    if ((intr ? r.third() : r.first()).value() != 0) return false;  // the rightmost factor's angle
    if (!(near(r.second().value(), l, tol))) return false;
    if (!rotkit::same_rotation(r, locked, 4 * eps)) return false;
  }
  // euler -> quaternion -> euler, axis-angle -> euler
  if (rotation_cast<E>(rotation_cast<rotkit::quaternion<double>>(e)) !=
      rotation_cast<E>(rotation_cast<rotkit::quaternion<double>>(e).matrix()))
    return false;
  if (!rotkit::same_rotation(rotation_cast<E>(rotation_cast<axis_angle<double, deg>>(e)), e, 8 * eps)) return false;
  return true;
}
#define ROTKIT_GENERAL(a, b, c)                                                                                   \
  static_assert(general_round_trip<euler<ax::a, ax::b, ax::c, intrinsic, double, deg>>(), "intrinsic " #a #b #c); \
  static_assert(general_round_trip<euler<ax::a, ax::b, ax::c, extrinsic, double, deg>>(), "extrinsic " #a #b #c);
ROTKIT_GENERAL(x, y, z)
ROTKIT_GENERAL(x, z, y)
ROTKIT_GENERAL(y, x, z)
ROTKIT_GENERAL(y, z, x)
ROTKIT_GENERAL(z, x, y)
ROTKIT_GENERAL(z, y, x)
ROTKIT_GENERAL(x, y, x)
ROTKIT_GENERAL(x, z, x)
ROTKIT_GENERAL(y, x, y)
ROTKIT_GENERAL(y, z, y)
ROTKIT_GENERAL(z, x, z)
ROTKIT_GENERAL(z, y, z)
#undef ROTKIT_GENERAL

// radians and float
constexpr rotkit::yaw_pitch_roll<double> yr{0.5_rad, -0.25_rad, 2_rad};
static_assert(near(rotation_cast<rotkit::yaw_pitch_roll<double>>(yr.matrix()).third().value(), 2, 4 * eps));
constexpr rotkit::yaw_pitch_roll<float, deg> yf{30_degf, 20_degf, 10_degf};
static_assert(rotation_cast<rotkit::yaw_pitch_roll<float, deg>>(yf.matrix()).second().value() - 20 < 1e-4f);
static_assert(rotation_cast<rotkit::yaw_pitch_roll<float, deg>>(ypr{90_deg, 90_deg, 0_deg}) ==
              rotkit::yaw_pitch_roll<float, deg>{90_degf, 90_degf, 0_degf});

}  // namespace
