// A non-finite quaternion component is a compile error naming the problem.
// covers: REQ-REP-3
// expect: quaternion_error_components_are_not_finite
#include <limits>
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr double w = 1;
#else
constexpr double w = std::numeric_limits<double>::quiet_NaN();
#endif
constexpr rotkit::quaternion<double> q{w, 0, 0, 0};
int main() { return q.w() > 0 ? 0 : 1; }
