// Compile-time suite: quaternion<T> — component order, Hamilton convention, products and
// matrices, conjugate, the double cover, normalisation, checked and try_ construction, slerp/nlerp.
// covers: REQ-REP-1, REQ-REP-2, REQ-REP-3, REQ-REP-10, REQ-REP-13
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <limits>
#include <type_traits>

#include "test_tools.h"

namespace {
using rotkit_test::near;
using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::vec3;
using Q = quaternion<double>;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double h = 0x1.6a09e667f3bcdp-1;  // RN(sqrt(1/2))
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Component order: given w first, stored w first, read back by name
// ---------------------------------------------------------------------------------------------
constexpr Q q0{0.5, -0.5, 0.5, 0.5};
static_assert(q0.w() == 0.5 && q0.x() == -0.5 && q0.y() == 0.5 && q0.z() == 0.5);
static_assert(q0.wxyz() == rotkit::vec<double, 4>{0.5, -0.5, 0.5, 0.5});
static_assert(q0.vector_part() == vec3<double>{-0.5, 0.5, 0.5});
static_assert(Q{} == Q{1, 0, 0, 0});  // default: the identity
static_assert(sizeof(Q) == 4 * sizeof(double) && sizeof(quaternion<float>) == 4 * sizeof(float));
static_assert(std::is_trivially_copyable_v<Q>);
static_assert(!std::is_constructible_v<Q, double, double, double>);
static_assert(!std::is_constructible_v<Q, mat3<double>>);     // conversions: rotation_cast only
static_assert(!std::is_convertible_v<quaternion<float>, Q>);  // value type: rotation_cast only

// ---------------------------------------------------------------------------------------------
// Hamilton: i^2 = j^2 = k^2 = ijk = -1, so ij = k, jk = i, ki = j (JPL's convention has ij = -k)
// ---------------------------------------------------------------------------------------------
constexpr Q one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
static_assert(i * j == k && j * k == i && k * i == j);
static_assert(j * i == -k && k * j == -i && i * k == -j);
static_assert(i * i == -one && j * j == -one && k * k == -one && i * j * k == -one);
// as rotations: i, j, k are the half turns about x, y, z
static_assert(i.matrix() == mat3<double>{1, 0, 0, 0, -1, 0, 0, 0, -1});
static_assert(j.matrix() == rotkit::rot_y(180_deg).matrix() && k.matrix() == rotkit::rot_z(180_deg).matrix());

// ---------------------------------------------------------------------------------------------
// Active rotation, right-hand rule: {cos(a/2), sin(a/2) n} turns by +a about n
// ---------------------------------------------------------------------------------------------
constexpr Q z90{h, 0, 0, h};                                                       // 90 degrees about z
static_assert(z90.matrix() == rotkit::rot_z(90_deg).matrix());                     // exact (2/|q|^2 scaling)
static_assert(near(z90 * vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}, 2 * eps));  // x toward y
constexpr Q x90{h, h, 0, 0}, y90{h, 0, h, 0};
static_assert(x90.matrix() == rotkit::rot_x(90_deg).matrix() && y90.matrix() == rotkit::rot_y(90_deg).matrix());
static_assert(near(x90 * vec3<double>{0, 1, 0}, vec3<double>{0, 0, 1}, 2 * eps));  // y toward z
static_assert(near(y90 * vec3<double>{0, 0, 1}, vec3<double>{1, 0, 0}, 2 * eps));  // z toward x
// exact components give exact results: 120 degrees about (1, 1, 1) cycles the axes
constexpr Q cyc{0.5, 0.5, 0.5, 0.5};
static_assert(cyc * vec3<double>{1, 0, 0} == vec3<double>{0, 1, 0});
static_assert(cyc * vec3<double>{0, 1, 0} == vec3<double>{0, 0, 1});
static_assert(cyc.matrix() == mat3<double>{0, 0, 1, 1, 0, 0, 0, 1, 0});
static_assert(cyc * cyc * cyc == -one);  // three 120-degree turns: the identity, on the other sheet

// ---------------------------------------------------------------------------------------------
// Composition = matrix product (q1 q2 <-> R1 R2), applied right to left
// ---------------------------------------------------------------------------------------------
static_assert((z90 * x90).matrix() == (rotkit::rot_z(90_deg) * rotkit::rot_x(90_deg)).matrix());
static_assert((cyc * i).matrix() == cyc.matrix() * i.matrix());
static_assert((q0 * cyc).matrix() == q0.matrix() * cyc.matrix());
constexpr vec3<double> p{1, -2, 0.5};
static_assert((cyc * q0) * p == cyc * (q0 * p));
static_assert(near((z90 * x90) * p, (z90 * (x90 * p)), 8 * eps));
// the rows of the matrix are the rotated frame's axes, as for rotation3
static_assert(cyc.row(0) == vec3<double>{0, 0, 1} && cyc.col(0) == vec3<double>{0, 1, 0});

// ---------------------------------------------------------------------------------------------
// conjugate = inverse (exact)
// ---------------------------------------------------------------------------------------------
static_assert(q0.conjugate() == Q{0.5, 0.5, -0.5, -0.5} && q0.inverse() == q0.conjugate());
static_assert(q0 * q0.conjugate() == one && cyc.conjugate() * cyc == one);
static_assert(cyc.inverse().matrix() == rotkit::transpose(cyc.matrix()));
static_assert(cyc.inverse() * (cyc * p) == p);

// ---------------------------------------------------------------------------------------------
// The double cover: q and -q, different quaternions, the same rotation
// ---------------------------------------------------------------------------------------------
static_assert(-q0 != q0 && rotkit::same_rotation(q0, -q0) && (-q0).matrix() == q0.matrix());
static_assert(!rotkit::same_rotation(q0, cyc));
static_assert(rotkit::same_rotation(z90 * z90, k, 4 * eps) && !rotkit::same_rotation(z90 * z90, k));  // 2 RN(h^2) != 1
static_assert(rotkit::same_rotation(-(z90 * z90), k, 4 * eps));
static_assert((-q0).canonical() == q0 && q0.canonical() == q0);                                          // w > 0
static_assert(Q{0, -1, 0, 0}.canonical() == i && Q{0, 0, -0.6, 0.8}.canonical() == Q{0, 0, 0.6, -0.8});  // w = 0
static_assert(rotkit::dot(q0, -q0) == -1 && rotkit::dot(q0, q0) == 1);

// ---------------------------------------------------------------------------------------------
// Checked construction and the try_ / normalising factories
// ---------------------------------------------------------------------------------------------
static_assert(Q::try_make(0.5, 0.5, 0.5, 0.5).has_value());
static_assert(!Q::try_make(1, 1, 0, 0).has_value());  // |q|^2 = 2
static_assert(!Q::try_make(0, 0, 0, 0).has_value());  // zero
static_assert(!Q::try_make(nan, 0, 0, 0).has_value() && !Q::try_make(inf, 0, 0, 0).has_value());
static_assert(Q::try_make(1.001, 0, 0, 0, 0.01).has_value());  // an explicit tolerance
static_assert(Q::try_make(1 + 32 * eps, 0, 0, 0).has_value() && !Q::try_make(1 + 64 * eps, 0, 0, 0).has_value());
static_assert(Q::from_unnormalized(2, 0, 0, 0) == one);
static_assert(Q::from_unnormalized(1, 1, 1, 1) == cyc);
static_assert(Q::from_unnormalized(-3, 0, 0, 0) == -one);  // the sign is kept
static_assert(rotkit::same_rotation(Q::from_unnormalized(0, 0, 3, 4), Q{0, 0, 0.6, 0.8}, eps));
static_assert(Q::from_unnormalized(1e300, 1e300, 0, 0) == x90);    // no overflow
static_assert(Q::from_unnormalized(1e-310, 0, 0, 1e-310) == z90);  // subnormals
static_assert(Q::from_unnormalized(0x1p-1074, 0, 0, 0) == one);    // the smallest one
static_assert(!Q::try_from_unnormalized(0, 0, 0, 0).has_value() && !Q::try_from_unnormalized(0, nan, 0, 0).has_value());
static_assert(*Q::try_from_unnormalized(0, 5, 0, 0) == i);
static_assert((z90 * x90 * z90 * y90).normalized() ==
              (z90 * x90 * z90 * y90).normalized().normalized());  // idempotent here
static_assert(rotkit::same_rotation((z90 * x90 * z90 * y90).normalized(), (z90 * x90 * z90 * y90), 4 * eps));
constexpr Q drifted = Q::try_make(1 + 16 * eps, 0, 0, 0).value();
static_assert(drifted.normalized() == one);

// ---------------------------------------------------------------------------------------------
// slerp and nlerp
// ---------------------------------------------------------------------------------------------
constexpr Q z45 = rotkit::rotation_cast<Q>(rotkit::rot_z(45_deg));
static_assert(rotkit::slerp(one, z90, 0.0) == one);                                // t = 0: exactly a
static_assert(rotkit::same_rotation(rotkit::slerp(one, z90, 1.0), z90, 2 * eps));  // t = 1: b (or -b)
static_assert(rotkit::same_rotation(rotkit::slerp(one, z90, 0.5), z45, 2 * eps));  // halfway
static_assert(rotkit::same_rotation(rotkit::slerp(one, -z90, 0.5), z45,
                                    2 * eps));                                   // the shorter arc, whatever the sign
static_assert(rotkit::same_rotation(rotkit::slerp(one, k, 0.5), z90, 2 * eps));  // a half turn: 90 degrees halfway
constexpr Q z30 = rotkit::rotation_cast<Q>(rotkit::rot_z(30_deg));
static_assert(rotkit::same_rotation(rotkit::slerp(one, z90, 1.0 / 3), z30, 4 * eps));  // linear in the angle
static_assert(rotkit::same_rotation(rotkit::slerp(z90, z90, 0.7), z90));               // a == b
// tiny arcs: no cancellation (angle from atan2(|a - b|, |a + b|), not acos)
constexpr Q tiny = rotkit::rotation_cast<Q>(rotkit::rot_x(rotkit::radians<double>{2e-9}));
constexpr Q tiny_half = rotkit::rotation_cast<Q>(rotkit::rot_x(rotkit::radians<double>{1e-9}));
static_assert(near(rotkit::slerp(one, tiny, 0.5).x(), tiny_half.x(), 1e-9 * 4 * eps));
static_assert(rotkit::same_rotation(rotkit::nlerp(one, z90, 0.5), z45, 2 * eps));  // symmetric: exact path at 1/2
static_assert(rotkit::same_rotation(rotkit::nlerp(one, -z90, 0.5), z45, 2 * eps));
static_assert(rotkit::nlerp(one, z90, 0.0) == one);
static_assert(!rotkit::same_rotation(rotkit::nlerp(one, z90, 1.0 / 3), z30, 1e-4));  // not linear in the angle
// every finite t (REQ-REP-13): unit within 8 eps (tests/interpolation_test.cpp derives the bound),
// the same great circle, nlerp(q, q, t) == q
constexpr bool unit8(const Q& q) {
  return near((q.w() * q.w() + q.x() * q.x()) + (q.y() * q.y() + q.z() * q.z()), 1, 8 * eps);
}
static_assert(unit8(rotkit::slerp(one, z90, 1000.0)));  // was -280 eps off unit
static_assert(near(rotkit::slerp(one, z90, 1000.0).w(), 1, 8 * eps) ||
              near(rotkit::slerp(one, z90, 1000.0).w(), -1, 8 * eps));  // 250 turns
static_assert(rotkit::same_rotation(rotkit::slerp(one, z90, 3.0), rotkit::rotation_cast<Q>(rotkit::rot_z(270_deg)),
                                    8 * eps));
static_assert(rotkit::same_rotation(rotkit::slerp(one, z90, -1.0), rotkit::rotation_cast<Q>(rotkit::rot_z(-90_deg)),
                                    8 * eps));
static_assert(unit8(rotkit::slerp(one, z90, 1e300)) &&
              unit8(rotkit::slerp(one, z90, -std::numeric_limits<double>::max())));
static_assert(rotkit::slerp(one, z90, 1e300).x() == 0 && rotkit::slerp(one, z90, 1e300).y() == 0);  // the z-axis circle
static_assert(rotkit::nlerp(z90, z90, 1e17) == z90);  // was quaternion_error_components_are_all_zero
static_assert(rotkit::nlerp(z90, -z90, 1e300) == z90);
static_assert(unit8(rotkit::nlerp(one, z90, 1e300)) &&
              rotkit::same_rotation(rotkit::nlerp(one, z90, 1e300), rotkit::nlerp(one, z90, 1e16), 2 * eps));
static_assert(rotkit::same_rotation(rotkit::nlerp(one, z90, 2.0), Q::from_unnormalized(2 * h - 1, 0, 0, 2 * h),
                                    2 * eps));  // a + 2 (b - a)

// ---------------------------------------------------------------------------------------------
// float
// ---------------------------------------------------------------------------------------------
constexpr quaternion<float> cf{0.5f, 0.5f, 0.5f, 0.5f};
static_assert(cf * vec3<float>{1, 0, 0} == vec3<float>{0, 1, 0});
static_assert(quaternion<float>{0x1.6a09e6p-1f, 0, 0, 0x1.6a09e6p-1f}.matrix() == rotkit::rot_z(90_degf).matrix());
static_assert(quaternion<float>::from_unnormalized(1e30f, 0, 1e30f, 0) ==
              quaternion<float>{0x1.6a09e6p-1f, 0, 0x1.6a09e6p-1f, 0});

}  // namespace
