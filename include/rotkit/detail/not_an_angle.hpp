// rotkit/detail/not_an_angle.hpp — how rotkit refuses a plain number where an angle is expected.
//
// sin, cos, sincos, tan, rot_x, rot_y, rot_z and rotation2 take angles. For each, an overload for
// a plain number (any arithmetic type) is declared deleted, so that rotkit::sin(0.5) is a compile
// error whose first line names the problem and the fix, and so that a detection idiom sees the
// call as invalid (std::is_invocable_v is false; static_tests/trig.cpp, static_tests/rotations.cpp).
// The overloads take N by value as a template parameter: an exact match, ranked as before
// against other candidates (e.g. ::sin(double) after `using namespace rotkit`).
//
// The message is carried two ways, so that each compiler shows it in the first error line:
//   * ROTKIT_DETAIL_DELETED(reason) is `delete(reason)` where the compiler has it (P2573, C++26;
//     feature-test macro __cpp_deleted_function >= 202403L, which Clang 19 defines in every
//     language mode): "call to deleted function 'sin': rotkit: sin takes an angle, ...";
//     otherwise `delete`.
//   * The deleted function's return type (for a constructor, a defaulted template argument) is a
//     type of detail:: whose name spells the message, e.g.
//     detail::sin_takes_an_angle_not_a_plain_number_write_sin_30_deg_or_sin_radians_x_or_math_sin_x;
//     GCC prints it in "use of deleted function '...'".
// ROTKIT_DETAIL_DELETED_BEGIN / _END enclose the declarations: Clang warns about delete(reason)
// before C++26 (-Wc++26-extensions), which the pair silences for those lines only.
#ifndef ROTKIT_DETAIL_NOT_AN_ANGLE_HPP
#define ROTKIT_DETAIL_NOT_AN_ANGLE_HPP

#include <type_traits>

#if defined(__cpp_deleted_function) && __cpp_deleted_function >= 202403L
#define ROTKIT_DETAIL_DELETED(reason) delete (reason)
#if defined(__clang__) && __cplusplus <= 202302L
#define ROTKIT_DETAIL_DELETED_BEGIN \
  _Pragma("clang diagnostic push") _Pragma("clang diagnostic ignored \"-Wc++26-extensions\"")
#define ROTKIT_DETAIL_DELETED_END _Pragma("clang diagnostic pop")
#endif
#else
#define ROTKIT_DETAIL_DELETED(reason) delete
#endif
#ifndef ROTKIT_DETAIL_DELETED_BEGIN
#define ROTKIT_DETAIL_DELETED_BEGIN
#define ROTKIT_DETAIL_DELETED_END
#endif

namespace rotkit::detail {

/// Deduces only for a plain number (an arithmetic type).
template <class N, class R = void>
using if_plain_number = std::enable_if_t<std::is_arithmetic_v<N>, R>;

// The names that GCC prints (see above); never defined beyond being empty.
struct sin_takes_an_angle_not_a_plain_number_write_sin_30_deg_or_sin_radians_x_or_math_sin_x {};
struct cos_takes_an_angle_not_a_plain_number_write_cos_30_deg_or_cos_radians_x_or_math_cos_x {};
struct sincos_takes_an_angle_not_a_plain_number_write_sincos_30_deg_or_math_sincos_x {};
struct tan_takes_an_angle_not_a_plain_number_write_tan_30_deg_or_tan_radians_x_or_math_tan_x {};
struct rot_x_takes_an_angle_not_a_plain_number_write_rot_x_30_deg_or_rot_x_radians_x {};
struct rot_y_takes_an_angle_not_a_plain_number_write_rot_y_30_deg_or_rot_y_radians_x {};
struct rot_z_takes_an_angle_not_a_plain_number_write_rot_z_30_deg_or_rot_z_radians_x {};
struct rotation2_takes_an_angle_not_a_plain_number_write_rotation2_30_deg_or_rotation2_radians_x {};

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_NOT_AN_ANGLE_HPP
