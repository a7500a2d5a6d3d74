// A non-finite Euler angle is a compile error in a constant expression.
// covers: REQ-REP-5
// expect: euler_error_angle_is_not_finite
#include <limits>
#include <rotkit/euler.hpp>

#ifdef ROTKIT_TWIN
constexpr double angle_value = 1;
#else
constexpr double angle_value = std::numeric_limits<double>::infinity();
#endif
constexpr rotkit::yaw_pitch_roll<double> e{rotkit::radians<double>{0}, rotkit::radians<double>{angle_value},
                                           rotkit::radians<double>{0}};
int main() { return e.matrix()(2, 2) > 0 ? 0 : 1; }
