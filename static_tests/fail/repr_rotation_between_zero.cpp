// A zero direction in a constant-expression rotation_between is a compile error naming the
// defect (at run time: the poisoned quaternion, or an empty optional from try_rotation_between).
// covers: REQ-BTW-3
// expect: rotation_between_error_second_vector_is_zero
#include <rotkit/rotation_between.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::vec3<double> b{0, 1, 0};
#else
constexpr rotkit::vec3<double> b{0, 0, 0};
#endif
constexpr auto q = rotkit::rotation_between(rotkit::vec3<double>{1, 0, 0}, b);
int main() { return q.w() > 0 ? 0 : 1; }
