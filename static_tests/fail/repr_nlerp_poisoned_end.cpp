// nlerp's ends must be finite: a poisoned (all-NaN) end is a compile error naming the problem in a
// constant expression (not the misleading message of from_unnormalized).
// covers: REQ-REP-13
// expect: slerp_error_end_is_not_finite
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr auto a = rotkit::quaternion<double>{0, 0, 0, 1};
#else
constexpr auto a = rotkit::detail::access::poisoned<rotkit::quaternion<double> >();
#endif
constexpr auto q = rotkit::nlerp(a, rotkit::quaternion<double>{}, 2.0);
int main() { return q.w() > 0 ? 0 : 1; }
