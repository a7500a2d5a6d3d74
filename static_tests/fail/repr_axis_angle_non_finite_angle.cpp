// A non-finite angle in an axis_angle is a compile error in a constant expression.
// covers: REQ-REP-4
// expect: axis_angle_error_angle_is_not_finite
#include <limits>
#include <rotkit/axis_angle.hpp>
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr double angle_value = 0.5;
#else
constexpr double angle_value = std::numeric_limits<double>::quiet_NaN();
#endif
constexpr rotkit::axis_angle<double> r{{0, 1, 0}, rotkit::radians<double>{angle_value}};
int main() { return r.axis()[1] > 0 ? 0 : 1; }
