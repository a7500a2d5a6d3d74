// A zero axis in a constant-expression axis_angle -> rotation conversion is a compile error
// naming the problem (at run time: the poisoned value, or an empty optional from try_make).
// covers: REQ-REP-4
// expect: axis_angle_error_axis_is_zero
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr rotkit::vec3<double> axis{0, 0, 1};
#else
constexpr rotkit::vec3<double> axis{0, 0, 0};
#endif
constexpr auto R = rotkit::rotation_cast<rotkit::rotation3<double>>(rotkit::axis_angle{axis, 30_deg});
int main() { return R.matrix()(2, 2) > 0 ? 0 : 1; }
