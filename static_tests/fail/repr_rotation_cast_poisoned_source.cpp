// A non-finite source of rotation_cast (here rot_x of a NaN angle, which is a constant expression
// holding NaN (cos, sin)) is a compile error naming the problem, never the identity (issue 19: g++
// constant-evaluated rotation_cast<axis_angle>(rot_x(NaN)) to ((1, 0, 0), 0)).
// covers: REQ-BAD-12
// expect: rotation_cast_error_source_is_poisoned_or_not_finite
#include <limits>
#include <rotkit/rotation_cast.hpp>

#ifdef ROTKIT_TWIN
constexpr double angle_value = 0.5;
#else
constexpr double angle_value = std::numeric_limits<double>::quiet_NaN();
#endif
constexpr auto r = rotkit::rotation_cast<rotkit::axis_angle<double>>(rotkit::rot_x(rotkit::radians<double>{angle_value}));
int main() { return r.angle().value() > 0 ? 0 : 1; }
