// The zero quaternion cannot be normalised: a compile error naming the problem.
// covers: REQ-REP-3
// expect: quaternion_error_components_are_all_zero
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr auto q = rotkit::quaternion<double>::from_unnormalized(0, 0, 0, 2);
#else
constexpr auto q = rotkit::quaternion<double>::from_unnormalized(0, 0, 0, 0);
#endif
int main() { return q.z() > 0 ? 0 : 1; }
