// A non-finite direction in a constant-expression rotation_between is a compile error naming the
// defect (at run time: the poisoned quaternion, or an empty optional from try_rotation_between).
// covers: REQ-BTW-3
// expect: rotation_between_error_first_vector_is_not_finite
#include <rotkit/rotation_between.hpp>

#include <limits>

#ifdef ROTKIT_TWIN
constexpr rotkit::vec3<float> a{1, 0, 0};
#else
constexpr rotkit::vec3<float> a{std::numeric_limits<float>::infinity(), 0, 0};
#endif
constexpr auto q = rotkit::rotation_between(a, rotkit::vec3<float>{0, 1, 0});
int main() { return q.w() > 0 ? 0 : 1; }
