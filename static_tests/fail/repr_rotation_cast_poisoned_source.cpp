// A non-finite source of rotation_cast is a compile error naming the problem, never the identity
// (issue 19: g++ constant-evaluated rotation_cast<axis_angle>(rot_x(NaN)) to ((1, 0, 0), 0)). No
// public constructor makes a non-finite rotation in a constant expression (each is a named error
// of its own, static_tests/poison.cpp), so the source comes through rotkit's internal door.
// covers: REQ-BAD-12
// expect: rotation_cast_error_source_is_poisoned_or_not_finite
#include <limits>
#include <rotkit/rotation_cast.hpp>

#ifdef ROTKIT_TWIN
constexpr double c_value = 0.5;
#else
constexpr double c_value = std::numeric_limits<double>::quiet_NaN();
#endif
constexpr auto source = rotkit::detail::access::unchecked(c_value, 0.0, 0.0, 0.8660254037844386);
constexpr auto r = rotkit::rotation_cast<rotkit::axis_angle<double>>(source);
int main() { return r.angle().value() > 0 ? 0 : 1; }
