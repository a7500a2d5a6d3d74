// slerp's parameter must be finite: a compile error naming the problem in a constant expression.
// covers: REQ-REP-10
// expect: slerp_error_parameter_t_is_not_finite
#include <limits>
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr double t = 0.5;
#else
constexpr double t = std::numeric_limits<double>::quiet_NaN();
#endif
constexpr auto q = rotkit::slerp(rotkit::quaternion<double>{}, rotkit::quaternion<double>{0, 0, 0, 1}, t);
int main() { return q.w() > 0 ? 0 : 1; }
