// slerp's ends must be finite: a poisoned (all-NaN) end is a compile error naming the problem in a
// constant expression, not the other end returned as if nothing happened. The poisoned value can
// reach a constant expression only through rotkit internals or a NaN angle; detail access makes it
// directly here.
// covers: REQ-REP-13
// expect: slerp_error_end_is_not_finite
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr auto b = rotkit::quaternion<double>{0, 0, 0, 1};
#else
constexpr auto b = rotkit::detail::access::poisoned<rotkit::quaternion<double> >();
#endif
constexpr auto q = rotkit::slerp(rotkit::quaternion<double>{}, b, 0.5);
int main() { return q.w() > 0 ? 0 : 1; }
