// Compile-time tests of rotation_between, align, nearest_rotation's reflection policy and
// residual, and Euler casts that change the unit or the value type (rotation_between.hpp,
// nearest_rotation.hpp, representation.hpp).
// covers: REQ-BTW-1, REQ-BTW-2, REQ-BTW-3, REQ-BTW-4, REQ-BTW-5
#include <rotkit/rotation_between.hpp>
#include <rotkit/rotkit.hpp>

#include <limits>

#include "test_tools.h"

using namespace rotkit::literals;
using rotkit::quaternion;
using rotkit::vec3;
namespace axis = rotkit::axis;

// ---- rotation_between: exact cases -------------------------------------------------------------
// The quarter turns between coordinate axes: the quaternion (RN(sqrt 1/2), ...) whose matrix is
// the exact 0/+-1 matrix of the axis rotation, in double and float; the lengths do not matter.
static_assert(rotkit::rotation_between(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}).matrix() ==
              rotkit::rot_z(90_deg).matrix());
static_assert(rotkit::rotation_between(vec3<double>{0, 5, 0}, vec3<double>{0, 0, 0.25}).matrix() ==
              rotkit::rot_x(90_deg).matrix());
static_assert(rotkit::rotation_between(vec3<double>{0, 0, 3}, vec3<double>{7, 0, 0}).matrix() ==
              rotkit::rot_y(90_deg).matrix());
static_assert(rotkit::rotation_between(vec3<double>{0, 1, 0}, vec3<double>{1, 0, 0}).matrix() ==
              rotkit::rot_z(-90_deg).matrix());
static_assert(rotkit::rotation_between(vec3<float>{1, 0, 0}, vec3<float>{0, 1, 0}).matrix() ==
              rotkit::rot_z(90_degf).matrix());
static_assert(rotkit::rotation_between(vec3<float>{0, 0, 2}, vec3<float>{0, -3, 0}).matrix() ==
              rotkit::rot_x(90_degf).matrix());
// The quaternion itself: (2, 0, 0, 2) normalised, RN(sqrt 1/2) in both places (rsqrt).
static_assert(rotkit::rotation_between(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}) ==
              quaternion<double>{0x1.6a09e667f3bcdp-1, 0, 0, 0x1.6a09e667f3bcdp-1});
// Parallel: the identity exactly, whatever the lengths.
static_assert(rotkit::rotation_between(vec3<double>{1, 2, 3}, vec3<double>{1, 2, 3}) == quaternion<double>{});
static_assert(rotkit::rotation_between(vec3<double>{1, 2, 3}, vec3<double>{4, 8, 12}) == quaternion<double>{});
// Antiparallel: the documented axis, the unit vector of a x e_k with e_k least aligned with a
// (ties to the lower index), canonical sign.
static_assert(rotkit::rotation_between(vec3<double>{1, 0, 0}, vec3<double>{-2, 0, 0}) ==
              quaternion<double>{0, 0, 0, 1});  // x x y = z
static_assert(rotkit::rotation_between(vec3<double>{0, 1, 0}, vec3<double>{0, -1, 0}) ==
              quaternion<double>{0, 0, 0, 1});  // y x x = -z, canonical +z
static_assert(rotkit::rotation_between(vec3<double>{0, 0, 1}, vec3<double>{0, 0, -1}) ==
              quaternion<double>{0, 0, 1, 0});  // z x x = y
static_assert(rotkit::rotation_between(vec3<double>{1, 2, 3}, vec3<double>{-1, -2, -3}) ==
              quaternion<double>::from_unnormalized(0, 0, 3, -2).canonical());  // e_x: (1,2,3) x x = (0,3,-2)
// (3, 2, 1): e_z is least aligned, (3, 2, 1) x e_z = (2, -3, 0), canonical (0, 2, -3, 0) / sqrt 13.
static_assert(rotkit_test::near(rotkit::rotation_cast<rotkit::rotation3<double>>(
                                    rotkit::rotation_between(vec3<double>{3, 2, 1}, vec3<double>{-3, -2, -1}))
                                    .matrix(),
                                quaternion<double>::from_unnormalized(0, 2, -3, 0).matrix(),
                                4 * std::numeric_limits<double>::epsilon()));
static_assert(rotkit::rotation_between(vec3<double>{3, 2, 1}, vec3<double>{-3, -2, -1}).x() > 0 &&
              rotkit::rotation_between(vec3<double>{3, 2, 1}, vec3<double>{-3, -2, -1}).z() == 0);
// The image of a is b: 45 degrees in the x-y plane, within 2 eps per component.
constexpr auto q45 = rotkit::rotation_between(vec3<double>{1, 0, 0}, vec3<double>{1, 1, 0});
static_assert(rotkit_test::near(q45 * vec3<double>{1, 0, 0},
                                vec3<double>{0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1, 0},
                                2 * std::numeric_limits<double>::epsilon()));
static_assert(q45.w() > 0 && q45.x() == 0 && q45.y() == 0 && q45.z() > 0);
// try_ twins
static_assert(rotkit::try_rotation_between(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}).value() ==
              rotkit::rotation_between(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}));
static_assert(!rotkit::try_rotation_between(vec3<double>{}, vec3<double>{0, 1, 0}));
static_assert(!rotkit::try_rotation_between(vec3<double>{1, 0, 0}, vec3<double>{}));
static_assert(!rotkit::try_rotation_between(vec3<double>{std::numeric_limits<double>::infinity(), 0, 0},
                                            vec3<double>{0, 1, 0}));
static_assert(!rotkit::try_rotation_between(vec3<float>{1, 0, 0},
                                            vec3<float>{0, std::numeric_limits<float>::quiet_NaN(), 0}));

// ---- align: the rotated frame's axis (a row) along v -------------------------------------------
static_assert(rotkit::align<axis::z>(vec3<double>{0, 3, 0}).row(2) == vec3<double>{0, 1, 0});
static_assert(rotkit::align<axis::x>(vec3<double>{0, 0, -2}).row(0) == vec3<double>{0, 0, -1});
static_assert(rotkit::align<axis::y>(vec3<float>{4, 0, 0}).row(1) == vec3<float>{1, 0, 0});
// The shortest arc: align<A>(v) = rotation_between(v, e_A), so R v = |v| e_A.
static_assert(rotkit::align<axis::z>(vec3<double>{1, 2, 3}) ==
              rotkit::rotation_between(vec3<double>{1, 2, 3}, vec3<double>{0, 0, 1}));
static_assert(rotkit::align<axis::z>(vec3<double>{0, 0, 5}) == quaternion<double>{});
static_assert(rotkit::align<axis::z>(vec3<double>{0, 0, -5}) == quaternion<double>{0, 0, 1, 0});  // about y
static_assert(rotkit::align<axis::x>(vec3<double>{0, 1, 0}).matrix() == rotkit::rot_z(-90_deg).matrix());
static_assert(!rotkit::try_align<axis::y>(vec3<double>{}));
static_assert(!rotkit::try_align<axis::y>(vec3<float>{0, std::numeric_limits<float>::infinity(), 0}));
static_assert(rotkit::try_align<axis::y>(vec3<double>{0, 2, 0}).value() == quaternion<double>{});
constexpr auto frame = rotkit::align<axis::z>(vec3<double>{1, 1, 1});
static_assert(rotkit_test::near(frame.row(2),
                                vec3<double>{0x1.279a74590331cp-1, 0x1.279a74590331cp-1, 0x1.279a74590331cp-1},
                                4 * std::numeric_limits<double>::epsilon()));  // 1/sqrt 3

// ---- nearest_rotation: refusing reflections, the residual ---------------------------------------
using rotkit::if_reflection;
using rotkit::mat3;
constexpr mat3<double> reflection{1, 0, 0, 0, 1, 0, 0, 0, -1};
static_assert(!rotkit::try_nearest_rotation(reflection, if_reflection::refuse));
static_assert(rotkit::try_nearest_rotation(reflection, if_reflection::flip).has_value());
static_assert(rotkit::try_nearest_rotation(reflection, if_reflection::flip).value() ==
              rotkit::try_nearest_rotation(reflection).value());
static_assert(!rotkit::try_nearest_rotation(mat3<double>{}, if_reflection::refuse));  // det 0
static_assert(rotkit::try_nearest_rotation(mat3<double>{}, if_reflection::flip).value() == rotkit::rotation3<double>{});
static_assert(!rotkit::try_nearest_rotation(mat3<double>{1, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0,
                                                         1},
                                            if_reflection::refuse));
static_assert(rotkit::try_nearest_rotation(rotkit::rot_z(90_deg).matrix(), if_reflection::refuse).value().matrix() ==
              rotkit::rot_z(90_deg).matrix());
// A tiny determinant of either sign is decided on the scaled matrix (1e-300 * a rotation).
static_assert(rotkit::try_nearest_rotation(mat3<double>{1e-300, 0, 0, 0, 1e-300, 0, 0, 0, 1e-300},
                                           if_reflection::refuse)
                  .has_value());
static_assert(!rotkit::try_nearest_rotation(mat3<double>{-1e-300, 0, 0, 0, 1e-300, 0, 0, 0, 1e-300},
                                            if_reflection::refuse));
// frobenius_distance: exact for these (one difference, or squares of powers of two).
static_assert(rotkit::frobenius_distance(mat3<double>{2, 0, 0, 0, 1, 0, 0, 0, 1}, rotkit::rotation3<double>{}) == 1);
static_assert(rotkit::frobenius_distance(mat3<double>{3, 0, 0, 0, 3, 0, 0, 0, 3}, rotkit::rotation3<double>{}) ==
              rotkit::math::sqrt(12.0));
static_assert(rotkit::frobenius_distance(rotkit::rot_z(90_deg).matrix(),
                                         rotkit::rotation3<double>{rotkit::rot_z(90_deg).matrix()}) == 0);
static_assert(rotkit::frobenius_distance(mat3<double>{1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300},
                                         rotkit::rotation3<double>{}) > 1e300);  // no overflow
static_assert(rotkit::frobenius_distance(mat3<float>{1, 0, 0, 0, 1, 0, 0, 0, 1 + 0x1p-23f},
                                         rotkit::rotation3<float>{}) == 0x1p-23f);  // no underflow of the square
static_assert(!(rotkit::frobenius_distance(mat3<double>{std::numeric_limits<double>::infinity(), 0, 0, 0, 1, 0, 0, 0,
                                                        1},
                                           rotkit::rotation3<double>{}) >= 0));  // NaN

// ---- Euler casts that change the unit or the value type land in the target's ranges -----------
template <class T, class U = rotkit::radian>
using ypr = rotkit::yaw_pitch_roll<T, U>;
using rotkit::degree;
using rotkit::radian;
using rotkit::rotation_cast;
// Pitch 180 deg (outside [-90, 90]): the same rotation as yaw 180, pitch 0, roll 180, which is
// what the cast through the matrix gives, bit for bit.
constexpr ypr<float, degree> flipped{0_degf, 180_degf, 0_degf};
constexpr auto flipped_rad = rotation_cast<ypr<float>>(flipped);
static_assert(flipped_rad == rotation_cast<ypr<float>>(rotkit::rotation3<float>{flipped.matrix()}));
static_assert(rotkit_test::same_bits(flipped_rad.first().value(), 0x1.921fb6p+1f) &&
              rotkit_test::same_bits(flipped_rad.second().value(), 0.0f) &&
              rotkit_test::same_bits(flipped_rad.third().value(), 0x1.921fb6p+1f));
// Value type changes too (narrowing and widening), and the unit the other way.
static_assert(rotation_cast<ypr<float, degree>>(ypr<double, degree>{0_deg, 180_deg, 0_deg}) ==
              rotation_cast<ypr<float, degree>>(rotkit::rotation3<double>{
                  ypr<double, degree>{0_deg, 180_deg, 0_deg}.matrix()}));
static_assert(rotation_cast<ypr<double, degree>>(flipped) ==
              rotation_cast<ypr<double, degree>>(rotkit::rotation3<float>{flipped.matrix()}));
static_assert(rotation_cast<ypr<double, degree>>(flipped) == ypr<double, degree>{180_deg, 0_deg, 180_deg});
static_assert(rotation_cast<ypr<float, degree>>(ypr<float>{0_radf, 3_radf, 0_radf}).second().value() <= 90.0f);
// Proper Euler: a negative middle angle (outside [0, 180]).
using zxz = rotkit::euler<axis::z, axis::x, axis::z, rotkit::intrinsic, double, degree>;
using zxz_rad = rotkit::euler<axis::z, axis::x, axis::z, rotkit::intrinsic, double, radian>;
constexpr zxz negative_middle{30_deg, -60_deg, 45_deg};
static_assert(rotation_cast<zxz_rad>(negative_middle) ==
              rotation_cast<zxz_rad>(rotkit::rotation3<double>{negative_middle.matrix()}));
static_assert(rotation_cast<zxz_rad>(negative_middle).second().value() > 0);
// Angles already in range are converted one by one, as before (each rounded once).
static_assert(rotation_cast<ypr<double>>(ypr<double, degree>{10_deg, 90_deg, 20_deg}) ==
              ypr<double>{10_deg, 90_deg, 20_deg});
static_assert(rotation_cast<ypr<double>>(ypr<double, degree>{-180_deg, -90_deg, 180_deg}) ==
              ypr<double>{-180_deg, -90_deg, 180_deg});
// RN(pi) in float is above pi: reduced first (angle::wrapped()) to RN(RN(pi) - 2 pi), just above
// -pi, which is -179.99998 degrees: in range.
constexpr float yaw_of_rn_pi =
    rotation_cast<ypr<float, degree>>(ypr<float>{rotkit::radians<float>{0x1.921fb6p+1f}, 0_radf, 0_radf})
        .first()
        .value();
static_assert(yaw_of_rn_pi > -180.0f && yaw_of_rn_pi < -179.99f);

int main() { return 0; }
