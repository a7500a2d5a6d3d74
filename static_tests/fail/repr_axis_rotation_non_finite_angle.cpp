// rot_x of a non-finite angle in a constant expression is a compile error naming the problem (at
// run time it is the poisoned (NaN, NaN), which every operation propagates); never a rotation
// holding NaN that a later step could turn into something finite.
// covers: REQ-BAD-12
// expect: axis_rotation_error_angle_is_not_finite
#include <limits>
#include <rotkit/axis_rotation.hpp>

#ifdef ROTKIT_TWIN
constexpr double angle_value = 0.5;
#else
constexpr double angle_value = std::numeric_limits<double>::infinity();
#endif
constexpr auto r = rotkit::rot_x(rotkit::radians<double>{angle_value});
int main() { return r.cos() > 0 ? 0 : 1; }
