// A non-finite axis is a compile error in a constant expression, naming the problem.
// covers: REQ-REP-4
// expect: axis_angle_error_axis_is_not_finite
#include <limits>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr rotkit::vec3<double> axis{1, 0, 0};
#else
constexpr rotkit::vec3<double> axis{std::numeric_limits<double>::infinity(), 0, 0};
#endif
constexpr auto q = rotkit::rotation_cast<rotkit::quaternion<double>>(rotkit::axis_angle{axis, 1.5_rad});
int main() { return q.w() > 0 ? 0 : 1; }
