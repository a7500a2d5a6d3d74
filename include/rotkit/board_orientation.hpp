// rotkit/board_orientation.hpp — the usual sensor-board orientations by name, as flight
// controllers list them: rotkit::board::roll_180_yaw_90 (a signed_permutation, exact) and
// rotkit::board::yaw_45<T> (a rotation3<T>, the 45 degree ones).
//
//   constexpr rotkit::vec3<std::int16_t> raw{100, -32768, 7};                 // sensor frame
//   constexpr auto body = rotkit::board::roll_180_yaw_90.apply_saturating(raw);
//   static_assert(body == rotkit::vec3<std::int16_t>{-32768, 100, -7});        // x' = y, y' = x, z' = -z
//   static_assert(rotkit::board::yaw_45<float>.matrix()(0, 0) == 0x1.6a09e6p-1F);  // RN(sqrt(1/2))
//   static_assert(rotkit::board::try_from_mav_sensor_orientation(10) == rotkit::board::roll_180_yaw_90);
//
// Source of the facts (the names, their numbers and their meaning; no code): the MAVLink enum
// MAV_SENSOR_ORIENTATION (message_definitions/common.xml, values 0 to 40, each documented as
// "Roll: r, Pitch: p, Yaw: y" in degrees), which ArduPilot's AHRS_ORIENTATION / INS_*_ROT /
// COMPASS_ORIENT parameters and PX4's SENS_BOARD_ROT parameter number the same way. The name
// roll_r_pitch_p_yaw_y is the rotation applied to a sensor vector to give it in the vehicle's
// frame: roll first, then pitch, then yaw, each about the fixed axes of that frame:
//
//   R = rot_z(y) * rot_y(p) * rot_x(r),   v_vehicle = R v_sensor
//
// (right-hand rule, column vectors: docs/conventions.md). The formula does not depend on where
// the axes point: in the flight controllers' forward-right-down frame the same matrix is the same
// rotation. Every constant is checked at compile time against that product of rotkit's own
// rot_x / rot_y / rot_z in degrees (static_tests/mounting.cpp), exact at multiples of 90 degrees.
//
// Not provided: MAV_SENSOR_ROTATION_ROLL_90_PITCH_68_YAW_293 (38), whose entries are not exact
// in any floating-point type, and CUSTOM (100).
#ifndef ROTKIT_BOARD_ORIENTATION_HPP
#define ROTKIT_BOARD_ORIENTATION_HPP

#include "config.hpp"

#include <optional>

#include "angle.hpp"
#include "axis.hpp"
#include "axis_rotation.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "signed_permutation.hpp"

namespace rotkit {
namespace detail {

// rot_z(90 y) * rot_y(90 p) * rot_x(90 r), in integers.
constexpr signed_permutation quarter_turn_orientation(int r, int p, int y) noexcept {
  return signed_permutation::from_quarter_turns<axis::z>(y) * signed_permutation::from_quarter_turns<axis::y>(p) *
         signed_permutation::from_quarter_turns<axis::x>(r);
}

// Roll, pitch and yaw in quarter turns of the MAVLink MAV_SENSOR_ORIENTATION values 0 to 37
// (the header comment); -1: not a multiple of 90 degrees.
struct quarter_turns {
  signed char roll, pitch, yaw;
};
inline constexpr quarter_turns mav_sensor_orientations[38] = {
    {0, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, 2}, {-1, 0, 0}, {0, 0, 3}, {-1, 0, 0},  // 0-7
    {2, 0, 0}, {-1, 0, 0}, {2, 0, 1}, {-1, 0, 0}, {0, 2, 0}, {-1, 0, 0}, {2, 0, 3}, {-1, 0, 0},  // 8-15
    {1, 0, 0}, {-1, 0, 0}, {1, 0, 1}, {-1, 0, 0}, {3, 0, 0}, {-1, 0, 0}, {3, 0, 1}, {-1, 0, 0},  // 16-23
    {0, 1, 0}, {0, 3, 0},  {0, 2, 1}, {0, 2, 3},  {1, 1, 0}, {2, 1, 0},  {3, 1, 0}, {1, 2, 0},   // 24-31
    {3, 2, 0}, {1, 3, 0},  {2, 3, 0}, {3, 3, 0},  {1, 2, 1}, {1, 0, 3}};                         // 32-37

// The signed permutation of a value of the table that is a multiple of 90 degrees.
constexpr signed_permutation mav_orientation(int id) noexcept {
  const quarter_turns& e = mav_sensor_orientations[id];
  return quarter_turn_orientation(e.roll, e.pitch, e.yaw);
}

// rot_A(a) as a rotation3<T>, a in degrees (exactly reduced: the entries at 45 degrees are
// RN(sqrt(1/2))).
template <class A, class T>
constexpr rotation3<T> degree_turn(T a) noexcept {
  return access::unchecked(axis_rotation<A, T>{degrees<T>{a}}.matrix());
}

}  // namespace detail

namespace board {

// The multiples of 90 degrees: signed permutations (exact in every type), by MAVLink value.
inline constexpr signed_permutation none = detail::mav_orientation(0);
inline constexpr signed_permutation yaw_90 = detail::mav_orientation(2);
inline constexpr signed_permutation yaw_180 = detail::mav_orientation(4);
inline constexpr signed_permutation yaw_270 = detail::mav_orientation(6);
inline constexpr signed_permutation roll_180 = detail::mav_orientation(8);
inline constexpr signed_permutation roll_180_yaw_90 = detail::mav_orientation(10);
inline constexpr signed_permutation pitch_180 = detail::mav_orientation(12);
inline constexpr signed_permutation roll_180_yaw_270 = detail::mav_orientation(14);
inline constexpr signed_permutation roll_90 = detail::mav_orientation(16);
inline constexpr signed_permutation roll_90_yaw_90 = detail::mav_orientation(18);
inline constexpr signed_permutation roll_270 = detail::mav_orientation(20);
inline constexpr signed_permutation roll_270_yaw_90 = detail::mav_orientation(22);
inline constexpr signed_permutation pitch_90 = detail::mav_orientation(24);
inline constexpr signed_permutation pitch_270 = detail::mav_orientation(25);
inline constexpr signed_permutation pitch_180_yaw_90 = detail::mav_orientation(26);
inline constexpr signed_permutation pitch_180_yaw_270 = detail::mav_orientation(27);
inline constexpr signed_permutation roll_90_pitch_90 = detail::mav_orientation(28);
inline constexpr signed_permutation roll_180_pitch_90 = detail::mav_orientation(29);
inline constexpr signed_permutation roll_270_pitch_90 = detail::mav_orientation(30);
inline constexpr signed_permutation roll_90_pitch_180 = detail::mav_orientation(31);
inline constexpr signed_permutation roll_270_pitch_180 = detail::mav_orientation(32);
inline constexpr signed_permutation roll_90_pitch_270 = detail::mav_orientation(33);
inline constexpr signed_permutation roll_180_pitch_270 = detail::mav_orientation(34);
inline constexpr signed_permutation roll_270_pitch_270 = detail::mav_orientation(35);
inline constexpr signed_permutation roll_90_pitch_180_yaw_90 = detail::mav_orientation(36);
inline constexpr signed_permutation roll_90_yaw_270 = detail::mav_orientation(37);

// The odd multiples of 45 degrees: rotation3<T> (float or double) whose +-sqrt(1/2) entries are
// the correctly rounded values and whose other entries are exactly 0 and +-1. Each is
// rot_A(45 k deg) composed exactly with a signed permutation (column negation and exchange).
// MAVLink value in brackets.
template <class T>
inline constexpr rotation3<T> yaw_45 = detail::degree_turn<axis::z>(T(45));  // [1]
template <class T>
inline constexpr rotation3<T> yaw_135 = detail::degree_turn<axis::z>(T(135));  // [3]
template <class T>
inline constexpr rotation3<T> yaw_225 = detail::degree_turn<axis::z>(T(225));  // [5]
template <class T>
inline constexpr rotation3<T> yaw_315 = detail::degree_turn<axis::z>(T(315));  // [7]
template <class T>
inline constexpr rotation3<T> roll_180_yaw_45 = yaw_45<T> * roll_180;  // [9]
template <class T>
inline constexpr rotation3<T> roll_180_yaw_135 = yaw_135<T> * roll_180;  // [11]
template <class T>
inline constexpr rotation3<T> roll_180_yaw_225 = yaw_225<T> * roll_180;  // [13]
template <class T>
inline constexpr rotation3<T> roll_180_yaw_315 = yaw_315<T> * roll_180;  // [15]
template <class T>
inline constexpr rotation3<T> roll_90_yaw_45 = yaw_45<T> * roll_90;  // [17]
template <class T>
inline constexpr rotation3<T> roll_90_yaw_135 = yaw_135<T> * roll_90;  // [19]
template <class T>
inline constexpr rotation3<T> roll_270_yaw_45 = yaw_45<T> * roll_270;  // [21]
template <class T>
inline constexpr rotation3<T> roll_270_yaw_135 = yaw_135<T> * roll_270;  // [23]
template <class T>
inline constexpr rotation3<T> pitch_315 = detail::degree_turn<axis::y>(T(315));  // [39]
template <class T>
inline constexpr rotation3<T> roll_90_pitch_315 = pitch_315<T> * roll_90;  // [40]

/// The MAVLink MAV_SENSOR_ORIENTATION value id as a signed permutation: the 26 multiples of 90
/// degrees above. Empty for the 45 degree ones (1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 39,
/// 40: use the rotation3 constants), for 38 and for every other value.
///
///   static_assert(*rotkit::board::try_from_mav_sensor_orientation(25) == rotkit::board::pitch_270);
[[nodiscard]] constexpr std::optional<signed_permutation> try_from_mav_sensor_orientation(int id) noexcept {
  if (id < 0 || id >= 38 || detail::mav_sensor_orientations[id].roll < 0) return std::nullopt;
  return detail::mav_orientation(id);
}

}  // namespace board
}  // namespace rotkit

#endif  // ROTKIT_BOARD_ORIENTATION_HPP
