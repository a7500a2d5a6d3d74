// Compile-time suite: conversions between every pair of rotation representations (rotation3,
// quaternion, axis_angle, all 24 Euler conventions), exact round trips at the 24 quarter-turn
// rotations, gimbal lock and near-half-turn cases, value-type casts, mixed composition,
// try_rotation_cast and nearest_rotation. Every check is a namespace-scope static_assert.
// covers: REQ-REP-4, REQ-REP-6, REQ-REP-8, REQ-REP-9, REQ-REP-11
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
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
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;
namespace ax = rotkit::axis;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double h = 0x1.6a09e667f3bcdp-1;   // RN(sqrt(1/2)) = sin(45 deg) = cos(45 deg) in rotkit
constexpr double hs = 0x1.6a09e667f3bccp-1;  // one ulp below: Shepperd's 2 RN(1/(2 RN(sqrt 2)))

// ---------------------------------------------------------------------------------------------
// The 24 rotations that map axes to axes (the rotation group of the cube): every matrix with
// entries in {0, +-1} and det +1, generated as yaw-pitch-roll quarter turns (exact in degrees).
// ---------------------------------------------------------------------------------------------
struct cube_group {
  mat3<double> m[24];
};
constexpr cube_group make_cube_group() {
  cube_group g{};
  int n = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        const rotkit::degrees<double> A{90.0 * a}, B{90.0 * b}, C{90.0 * c};
        const mat3<double> m = (rotkit::rot_z(A) * rotkit::rot_y(B) * rotkit::rot_x(C)).matrix();
        bool seen = false;
        for (int k = 0; k < n; ++k) seen = seen || g.m[k] == m;
        if (!seen && n < 24) g.m[n++] = m;
      }
  return g;
}
constexpr cube_group cube = make_cube_group();
constexpr bool cube_is_complete() {
  for (const auto& m : cube.m) {
    if (!rotkit::is_rotation(m, 0.0)) return false;  // exactly orthonormal, det exactly 1
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (!(m(i, j) == 0 || m(i, j) == 1 || m(i, j) == -1)) return false;
  }
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < i; ++j)
      if (cube.m[i] == cube.m[j]) return false;
  return true;
}
static_assert(cube_is_complete(), "24 distinct exact quarter-turn rotations");

// ---------------------------------------------------------------------------------------------
// rotation3 <-> quaternion: exact matrix round trips for all 24 (components in {0, +-1/2, 1} or
// equal to within 1 ulp of sqrt(1/2): the 2/|q|^2 scaling of matrix() makes those exact)
// ---------------------------------------------------------------------------------------------
constexpr bool quaternion_round_trips() {
  for (const auto& m : cube.m) {
    const rotation3<double> R = rotation3<double>{m};
    const quaternion<double> q = rotation_cast<quaternion<double>>(R);
    if (rotation_cast<rotation3<double>>(q) != R) return false;  // exact
    if (!(q.w() >= 0)) return false;                             // canonical
    for (double c : {q.w(), q.x(), q.y(), q.z()})
      if (!(c == 0 || c == 0.5 || c == -0.5 || c == hs || c == -hs || c == 1)) return false;
    if (rotation_cast<quaternion<double>>(rotation_cast<rotation3<double>>(q)) != q) return false;
    // the quaternion with the correctly rounded sqrt(1/2) gives the same exact matrix
    const auto cr = [](double c) { return c == hs ? h : c == -hs ? -h : c; };
    if (rotation_cast<rotation3<double>>(quaternion<double>{cr(q.w()), cr(q.x()), cr(q.y()), cr(q.z())}) != R)
      return false;
    if (rotation_cast<quaternion<double>>(m) != q) return false;  // from a plain mat3 (checked)
  }
  return true;
}
static_assert(quaternion_round_trips());

// ---------------------------------------------------------------------------------------------
// rotation3 / quaternion <-> every Euler convention (degrees): exact for all 24 x 24
// ---------------------------------------------------------------------------------------------
template <class E>
constexpr bool euler_round_trips() {
  using mirror = euler<typename E::third_axis, typename E::second_axis, typename E::first_axis,
                       std::conditional_t<std::is_same_v<typename E::order, intrinsic>, extrinsic, intrinsic>, double,
                       rotkit::degree>;
  for (const auto& m : cube.m) {
    const rotation3<double> R = rotation3<double>{m};
    const E e = rotation_cast<E>(R);
    if (e.matrix() != m) return false;  // R -> euler -> R exact
    // every angle is an exact multiple of 90 degrees, within the documented ranges
    for (double a : {e.first().value(), e.second().value(), e.third().value()}) {
      if (!(a == 0 || a == 90 || a == -90 || a == 180)) return false;  // +180 for half turns, never -180
    }
    if (E::is_tait_bryan ? !(e.second().value() >= -90 && e.second().value() <= 90)
                         : !(e.second().value() >= 0 && e.second().value() <= 180))
      return false;
    // through the quaternion: exact too
    const quaternion<double> q = rotation_cast<quaternion<double>>(R);
    if (rotation_cast<E>(q) != e) return false;
    // intrinsic <A1, A2, A3> (a1, a2, a3) == extrinsic <A3, A2, A1> (a3, a2, a1), gimbal lock included
    const mirror f = rotation_cast<mirror>(R);
    if (!(f.first() == e.third() && f.second() == e.second() && f.third() == e.first())) return false;
  }
  return true;
}
// One static_assert per convention: each evaluation stays below Clang's constexpr step limit.
using deg = rotkit::degree;
#define ROTKIT_EULER_ROUND_TRIPS(a, b, c)                                                \
  static_assert(euler_round_trips<euler<ax::a, ax::b, ax::c, intrinsic, double, deg>>(), \
                "intrinsic " #a #b #c ": 24 quarter-turn rotations, exact");             \
  static_assert(euler_round_trips<euler<ax::a, ax::b, ax::c, extrinsic, double, deg>>(), \
                "extrinsic " #a #b #c ": 24 quarter-turn rotations, exact");
ROTKIT_EULER_ROUND_TRIPS(x, y, z)
ROTKIT_EULER_ROUND_TRIPS(x, z, y)
ROTKIT_EULER_ROUND_TRIPS(y, x, z)
ROTKIT_EULER_ROUND_TRIPS(y, z, x)
ROTKIT_EULER_ROUND_TRIPS(z, x, y)
ROTKIT_EULER_ROUND_TRIPS(z, y, x)
ROTKIT_EULER_ROUND_TRIPS(x, y, x)
ROTKIT_EULER_ROUND_TRIPS(x, z, x)
ROTKIT_EULER_ROUND_TRIPS(y, x, y)
ROTKIT_EULER_ROUND_TRIPS(y, z, y)
ROTKIT_EULER_ROUND_TRIPS(z, x, z)
ROTKIT_EULER_ROUND_TRIPS(z, y, z)
#undef ROTKIT_EULER_ROUND_TRIPS

// ---------------------------------------------------------------------------------------------
// rotation3 / quaternion <-> axis_angle: exact where the axis is rational (identity, 6 quarter
// turns and 3 half turns about a principal axis); within a few epsilon for the 14 rotations
// about diagonals, whose unit axes have irrational components.
// ---------------------------------------------------------------------------------------------
constexpr bool axis_angle_round_trips() {
  int exact = 0;
  for (const auto& m : cube.m) {
    const rotation3<double> R = rotation3<double>{m};
    const auto r = rotation_cast<axis_angle<double, rotkit::degree>>(R);
    const double a = r.angle().value();
    if (!(a >= 0 && a <= 180)) return false;  // documented range [0, half turn]
    const vec3<double>& n = r.axis();
    const bool principal = (n[0] == 0) + (n[1] == 0) + (n[2] == 0) == 2;
    if (principal) {
      if (rotation_cast<rotation3<double>>(r) != R) return false;  // exact
      if (!(a == 0 || a == 90 || a == 180)) return false;
      ++exact;
    } else {
      if (!near(rotation_cast<rotation3<double>>(r).matrix(), m, 4 * eps)) return false;
    }
    // through the quaternion the axis-angle is the same (the same code path)
    const auto q = rotation_cast<quaternion<double>>(R);
    if (rotation_cast<axis_angle<double, rotkit::degree>>(q) != r) return false;
    if (!rotkit::same_rotation(rotation_cast<quaternion<double>>(r), q, 2 * eps)) return false;
  }
  return exact == 10;
}
static_assert(axis_angle_round_trips());
// identity: axis (1, 0, 0) and angle 0, as Eigen's AngleAxis
static_assert(rotation_cast<axis_angle<double>>(rotation3<double>{}) == axis_angle<double>{});
static_assert(axis_angle<double>{}.axis() == vec3<double>{1, 0, 0} && axis_angle<double>{}.angle().value() == 0);

// ---------------------------------------------------------------------------------------------
// Axis-angle and quaternion: principal axes agree exactly with axis_rotation at any angle
// ---------------------------------------------------------------------------------------------
static_assert(axis_angle{vec3<double>{0, 0, 1}, 30_deg}.matrix() == rotkit::rot_z(30_deg).matrix());
static_assert(axis_angle{vec3<double>{1, 0, 0}, 1.25_rad}.matrix() == rotkit::rot_x(1.25_rad).matrix());
static_assert(axis_angle{vec3<double>{0, -3, 0}, 0.3_turn}.matrix() == rotkit::rot_y(-0.3_turn).matrix());
static_assert(rotation_cast<quaternion<double>>(axis_angle{vec3<double>{0, 0, 1}, 90_deg}) ==
              quaternion<double>{h, 0, 0, h});
static_assert(rotation_cast<quaternion<double>>(rotkit::rot_z(90_deg)) == quaternion<double>{hs, 0, 0, hs});
static_assert(rotkit::same_rotation(rotation_cast<quaternion<double>>(rotkit::rot_z(90_deg)),
                                    rotation_cast<quaternion<double>>(axis_angle{vec3<double>{0, 0, 1}, 90_deg}), eps));
static_assert(rotkit::same_rotation(rotation_cast<quaternion<double>>(axis_angle{vec3<double>{1, 1, 1}, 120_deg}),
                                    quaternion<double>{0.5, 0.5, 0.5, 0.5}, 2 * eps));
// (n, a) and (-n, -a) are different values, the same rotation, the same matrix
constexpr axis_angle r1{vec3<double>{1, 2, 2}, 40_deg};
constexpr axis_angle r2{vec3<double>{-1, -2, -2}, -40_deg};
static_assert(r1 != r2 && rotkit::same_rotation(r1, r2));
static_assert(
    rotation_cast<axis_angle<double, rotkit::degree>>(rotation_cast<quaternion<double>>(r2)).angle().value() >=
    0);                                                                      // canonical: angle >= 0
static_assert(rotation_cast<axis_angle<double, rotkit::degree>>(r2) == r2);  // same type: unchanged, like angle_cast
static_assert(r1.axis() == vec3<double>{1.0 / 3, 2.0 / 3, 2.0 / 3});         // normalised, correctly rounded here

// ---------------------------------------------------------------------------------------------
// Near the identity and near a half turn (accuracy of the extraction; Shepperd + atan2)
// ---------------------------------------------------------------------------------------------
constexpr axis_angle tiny{vec3<double>{0, 0.6, 0.8}, 1e-9_rad};
constexpr auto tiny_back = rotation_cast<axis_angle<double>>(tiny);
static_assert(near(tiny_back.angle().value(), 1e-9, 1e-9 * 8 * eps));  // relative accuracy at 1e-9 rad
static_assert(near(tiny_back.axis()[1], 0.6, 1e-6) && near(tiny_back.axis()[2], 0.8, 1e-6));
constexpr axis_angle almost_half{vec3<double>{0, 0.6, 0.8}, rotkit::radians<double>{3.141592653589793 - 1e-9}};
constexpr auto almost_back = rotation_cast<axis_angle<double>>(almost_half);
static_assert(near(almost_back.angle().value(), 3.141592653589793 - 1e-9, 8 * eps));
static_assert(near(almost_back.axis()[1], 0.6, 4 * eps) && near(almost_back.axis()[2], 0.8, 4 * eps));
constexpr axis_angle half{vec3<double>{0, 0.6, 0.8}, 180_deg};
constexpr auto half_back = rotation_cast<axis_angle<double, rotkit::degree>>(half);
static_assert(near(half_back.angle().value(), 180, 180 * 2 * eps));
static_assert(near(half_back.axis()[1], 0.6, 4 * eps) && near(half_back.axis()[2], 0.8, 4 * eps) &&
              half_back.axis()[1] > 0);
// past a half turn: the equivalent rotation by less than a half turn about the opposite axis
constexpr auto past_half = rotation_cast<axis_angle<double, rotkit::degree>>(
    rotation_cast<rotation3<double>>(axis_angle{vec3<double>{0, 0, 1}, 270_deg}));
static_assert(past_half.axis() == vec3<double>{0, 0, -1} && past_half.angle().value() == 90);

// ---------------------------------------------------------------------------------------------
// Gimbal lock: Tait-Bryan at pitch +-90 deg, proper Euler at 0 and 180 deg. The rightmost factor's
// angle is 0 (intrinsic: third, extrinsic: first) and the other outer angle carries the rotation.
// ---------------------------------------------------------------------------------------------
using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;
using rpy = rotkit::roll_pitch_yaw<double, rotkit::degree>;
static_assert(rotation_cast<ypr>(ypr{30_deg, 90_deg, 20_deg}) == ypr{30_deg, 90_deg, 20_deg});  // same type: unchanged
constexpr auto lock_up = rotation_cast<ypr>(rotation_cast<rotation3<double>>(ypr{30_deg, 90_deg, 20_deg}));
static_assert(lock_up.third().value() == 0 && lock_up.second().value() == 90);
static_assert(near(lock_up.first().value(), 10, 1e-12));  // pitch +90: yaw - roll is what is determined
constexpr auto lock_down = rotation_cast<ypr>(rotation_cast<rotation3<double>>(ypr{30_deg, -90_deg, 20_deg}));
static_assert(lock_down.third().value() == 0 && lock_down.second().value() == -90);
static_assert(near(lock_down.first().value(), 50, 1e-12));  // pitch -90: yaw + roll
static_assert(rotkit::same_rotation(lock_up, ypr{30_deg, 90_deg, 20_deg}, 4 * eps));
// the extrinsic mirror locks the same way: roll (its first angle) = 0, yaw (third) carries it
constexpr auto lock_rpy = rotation_cast<rpy>(ypr{30_deg, 90_deg, 20_deg});
static_assert(lock_rpy.first().value() == 0 && lock_rpy.second().value() == 90 &&
              near(lock_rpy.third().value(), 10, 1e-12));
// proper Euler z-x-z at 0 and 180 degrees
using zxz = euler<ax::z, ax::x, ax::z, intrinsic, double, rotkit::degree>;
constexpr auto zxz0 = rotation_cast<zxz>(rotation_cast<rotation3<double>>(zxz{30_deg, 0_deg, 20_deg}));
static_assert(zxz0.third().value() == 0 && zxz0.second().value() == 0 && near(zxz0.first().value(), 50, 1e-12));
constexpr auto zxz180 = rotation_cast<zxz>(rotation_cast<quaternion<double>>(zxz{30_deg, 180_deg, 20_deg}));
static_assert(zxz180.third().value() == 0 && near(zxz180.second().value(), 180, 1e-12) &&
              near(zxz180.first().value(), 10, 1e-12));
// in radians, cos(pi/2 rounded) = 6e-17 is below the lock tolerance (2 eps): still locked, exact 0
constexpr auto lock_rad = rotation_cast<rotkit::yaw_pitch_roll<double>>(
    rotation_cast<rotation3<double>>(rotkit::yaw_pitch_roll<double>{0.5_rad, 1.5707963267948966_rad, 0.25_rad}));
static_assert(lock_rad.third().value() == 0 && near(lock_rad.first().value(), 0.25, 4 * eps));
// just off the lock the angles are ill-conditioned, but the rotation still comes back accurately
constexpr rotkit::yaw_pitch_roll<double> near_lock{0.5_rad, rotkit::radians<double>{1.5707963267948966 - 1e-10},
                                                   0.25_rad};
static_assert(rotkit::same_rotation(rotation_cast<rotkit::yaw_pitch_roll<double>>(near_lock.matrix()), near_lock,
                                    8 * eps));

// ---------------------------------------------------------------------------------------------
// Named conventions: yaw_pitch_roll (intrinsic z-y-x) == roll_pitch_yaw (extrinsic x-y-z) reversed
// ---------------------------------------------------------------------------------------------
static_assert(ypr{30_deg, 20_deg, 10_deg}.matrix() == rpy{10_deg, 20_deg, 30_deg}.matrix());
static_assert(ypr{30_deg, 20_deg, 10_deg}.matrix() ==
              (rotkit::rot_z(30_deg) * rotkit::rot_y(20_deg) * rotkit::rot_x(10_deg)).matrix());
static_assert(near(rotation_cast<rpy>(ypr{30_deg, 20_deg, 10_deg}).first().value(), 10, 1e-12));
static_assert(near(rotation_cast<rpy>(ypr{30_deg, 20_deg, 10_deg}).third().value(), 30, 1e-12));
// pitch up is positive about y: the nose (x) goes toward -z for a positive pitch (right-hand rule)
static_assert((ypr{0_deg, 90_deg, 0_deg} * vec3<double>{1, 0, 0}) == vec3<double>{0, 0, -1});
// yaw turns x toward y
static_assert((ypr{90_deg, 0_deg, 0_deg} * vec3<double>{1, 0, 0}) == vec3<double>{0, 1, 0});

// ---------------------------------------------------------------------------------------------
// Every type: matrix(), inverse(), * vec3, frame rows
// ---------------------------------------------------------------------------------------------
constexpr ypr e1{30_deg, 20_deg, 10_deg};
constexpr quaternion<double> q1 = rotation_cast<quaternion<double>>(e1);
constexpr axis_angle<double, rotkit::degree> a1 = rotation_cast<axis_angle<double, rotkit::degree>>(e1);
constexpr rotation3<double> R1 = rotation_cast<rotation3<double>>(e1);
constexpr vec3<double> p{1, -2, 0.5};
static_assert(near(q1 * p, (R1 * p), 8 * eps) && near(a1 * p, (R1 * p), 8 * eps) && near(e1 * p, (R1 * p), 8 * eps));
static_assert(near(q1.matrix(), R1.matrix(), 4 * eps) && near(a1.matrix(), R1.matrix(), 4 * eps));
static_assert(near(q1.inverse().matrix(), rotkit::transpose(R1.matrix()), 4 * eps));
static_assert(near(a1.inverse().matrix(), rotkit::transpose(R1.matrix()), 4 * eps));
static_assert(near(e1.inverse().matrix(), rotkit::transpose(e1.matrix()), 2 * eps));
static_assert(std::is_same_v<decltype(e1.inverse()), euler<ax::x, ax::y, ax::z, intrinsic, double, rotkit::degree>>);
// frame rows: row i of the matrix of every type is axis i of the rotated frame
static_assert(q1.row(0) == q1.matrix().row(0) && a1.row(2) == a1.matrix().row(2) && e1.row(1) == e1.matrix().row(1));
static_assert(near(q1.row(0), R1.row(0), 4 * eps) && near(q1.col(1), R1.col(1), 4 * eps));

// ---------------------------------------------------------------------------------------------
// Composition: same type where closed, rotation3 otherwise and for mixed types (matrix product)
// ---------------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(q1 * q1), quaternion<double>>);
static_assert(std::is_same_v<decltype(R1 * R1), rotation3<double>>);
static_assert(std::is_same_v<decltype(a1 * a1), rotation3<double>>);
static_assert(std::is_same_v<decltype(e1 * e1), rotation3<double>>);
static_assert(std::is_same_v<decltype(q1 * R1), rotation3<double>>);
static_assert(std::is_same_v<decltype(R1 * q1), rotation3<double>>);
static_assert(std::is_same_v<decltype(q1 * a1), rotation3<double>>);
static_assert(std::is_same_v<decltype(e1 * q1), rotation3<double>>);
static_assert(std::is_same_v<decltype(rotkit::rot_x(1_rad) * q1), rotation3<double>>);
static_assert(std::is_same_v<decltype(a1 * rotkit::rot_x(1_rad)), rotation3<double>>);
static_assert(std::is_same_v<decltype(e1 * rpy{}), rotation3<double>>);
static_assert((q1 * R1).matrix() == q1.matrix() * R1.matrix());
static_assert((e1 * a1).matrix() == e1.matrix() * a1.matrix());
// q1 * q2 <-> R1 * R2 (Hamilton product = matrix product, active rotations)
constexpr quaternion<double> q2 = rotation_cast<quaternion<double>>(rotkit::rot_x(50_deg) * rotkit::rot_y(-25_deg));
static_assert(near((q1 * q2).matrix(), q1.matrix() * q2.matrix(), 8 * eps));
static_assert(near((q1 * q2) * p, (q1 * (q2 * p)), 16 * eps));
static_assert(near((q1 * q1.conjugate()).matrix(), rotkit::identity<double, 3>(), 4 * eps));

// ---------------------------------------------------------------------------------------------
// Value types: rounded once to float; widened to double and re-normalised
// ---------------------------------------------------------------------------------------------
constexpr auto qf = rotation_cast<quaternion<float>>(q1);
static_assert(qf.w() == static_cast<float>(q1.w()) && qf.z() == static_cast<float>(q1.z()));
constexpr auto qd = rotation_cast<quaternion<double>>(qf);
static_assert(near(qd.w() * qd.w() + qd.x() * qd.x() + qd.y() * qd.y() + qd.z() * qd.z(), 1, 4 * eps));
constexpr auto Rf = rotation_cast<rotation3<float>>(R1);
static_assert(rotkit::is_rotation(Rf.matrix()));
constexpr auto Rd = rotation_cast<rotation3<double>>(Rf);
static_assert(rotkit::is_rotation(Rd.matrix(), 8 * eps));  // double-accurate rotation again
static_assert(near(Rd.matrix(), R1.matrix(), 1e-6));
static_assert(rotation_cast<ypr>(rotation_cast<rotkit::yaw_pitch_roll<float, rotkit::degree>>(ypr{
                  90_deg, 0_deg, 90_deg})) == ypr{90_deg, 0_deg, 90_deg});
static_assert(
    std::is_same_v<decltype(rotation_cast<axis_angle<float, rotkit::turn>>(R1)), axis_angle<float, rotkit::turn>>);
// the same convention in another unit: the angles converted (one rounding each)
static_assert(rotation_cast<rotkit::yaw_pitch_roll<double, rotkit::turn>>(ypr{90_deg, -90_deg, 180_deg}) ==
              rotkit::yaw_pitch_roll<double, rotkit::turn>{0.25_turn, -0.25_turn, 0.5_turn});
static_assert(rotation_cast<axis_angle<double, rotkit::turn>>(axis_angle{vec3<double>{0, 1, 0}, 90_deg}).angle() ==
              0.25_turn);

// ---------------------------------------------------------------------------------------------
// try_rotation_cast: empty for sources that are not rotations
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::try_rotation_cast<quaternion<double>>(mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1}).has_value());
static_assert(!rotkit::try_rotation_cast<quaternion<double>>(mat3<double>{1, 0.01, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(!rotkit::try_rotation_cast<ypr>(mat3<double>{-1, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());  // reflection
static_assert(*rotkit::try_rotation_cast<rotation3<double>>(q1) == rotation_cast<rotation3<double>>(q1));
static_assert(rotkit::try_rotation_cast<axis_angle<double>>(e1).has_value());

// ---------------------------------------------------------------------------------------------
// nearest_rotation: exact on exact rotations; projects drifted and scaled matrices; det < 0
// ---------------------------------------------------------------------------------------------
constexpr bool nearest_keeps_cube() {
  for (const auto& m : cube.m)
    if (rotkit::nearest_rotation(m).matrix() != m) return false;
  return true;
}
static_assert(nearest_keeps_cube());
static_assert(rotkit::nearest_rotation(rotkit::identity<double, 3>()) == rotation3<double>{});
static_assert(rotkit::nearest_rotation(R1.matrix() * 4.0) == rotkit::nearest_rotation(R1.matrix()));  // exact scaling
static_assert(near(rotkit::nearest_rotation(R1.matrix() * 3.0).matrix(), R1.matrix(), 8 * eps));      // scale-invariant
static_assert(near(rotkit::nearest_rotation(R1.matrix()).matrix(), R1.matrix(), 8 * eps));
constexpr mat3<double> drifted = R1.matrix() + mat3<double>{1e-7, -2e-7, 0, 3e-7, 1e-7, -1e-7, 0, 2e-7, -1e-7};
static_assert(rotkit::is_rotation(rotkit::nearest_rotation(drifted).matrix(), 4 * eps));
static_assert(near(rotkit::nearest_rotation(drifted).matrix(), R1.matrix(), 1e-6));
// det < 0: the nearest proper rotation flips the direction of the smallest singular value
// (diag(2, 1, -0.5) = U S V^T with S = (2, 1, 0.5), V = diag(1, 1, -1): the answer is the identity)
static_assert(rotkit::nearest_rotation(mat3<double>{2, 0, 0, 0, 1, 0, 0, 0, -0.5}) == rotation3<double>{});
static_assert(rotkit::nearest_rotation(mat3<double>{0, 3, 0, 0.5, 0, 0, 0, 0, 1}).matrix() ==
              mat3<double>{0, 1, 0, -1, 0, 0, 0, 0, 1});  // x <-> y swap scaled: the nearest is rot_z(-90)
static_assert(rotkit::is_rotation(rotkit::nearest_rotation(mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}).matrix(),
                                  4 * eps));
static_assert(rotkit::nearest_rotation(mat3<double>{}) == rotation3<double>{});  // not unique: the identity
static_assert(!rotkit::try_nearest_rotation(mat3<double>{std::numeric_limits<double>::infinity(), 0, 0, 0, 1, 0, 0, 0,
                                                         1})
                   .has_value());

// ---------------------------------------------------------------------------------------------
// float works the same way
// ---------------------------------------------------------------------------------------------
constexpr auto qzf = rotation_cast<quaternion<float>>(rotkit::rot_z(90_degf));
static_assert(qzf == quaternion<float>{0x1.6a09e6p-1f, 0, 0, 0x1.6a09e6p-1f});
static_assert(rotation_cast<rotation3<float>>(qzf) == rotation3<float>(rotkit::rot_z(90_degf)));
static_assert(rotation_cast<rotkit::yaw_pitch_roll<float, rotkit::degree>>(qzf) ==
              rotkit::yaw_pitch_roll<float, rotkit::degree>{90_degf, 0_degf, 0_degf});

// the 24 quarter turns in float: R -> q -> R and R -> Euler -> R exact as in double
constexpr bool float_cube_round_trips() {
  constexpr float hf = 0x1.6a09e6p-1f;
  for (const auto& md : cube.m) {
    mat3<float> m;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = static_cast<float>(md(i, j));
    const rotation3<float> R = rotation3<float>{m};
    const quaternion<float> q = rotation_cast<quaternion<float>>(R);
    for (float c : {q.w(), q.x(), q.y(), q.z()})
      if (!(c == 0 || c == 0.5f || c == -0.5f || c == hf || c == -hf || c == 1)) return false;
    if (rotation_cast<rotation3<float>>(q) != R) return false;
    if (rotation_cast<rotkit::yaw_pitch_roll<float, rotkit::degree>>(q).matrix() != m) return false;
    if (rotation_cast<euler<ax::y, ax::z, ax::y, extrinsic, float, rotkit::degree>>(R).matrix() != m) return false;
  }
  return true;
}
static_assert(float_cube_round_trips());

}  // namespace
