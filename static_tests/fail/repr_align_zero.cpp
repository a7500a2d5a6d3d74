// A zero vector in a constant-expression align<Axis> is a compile error naming the defect (at
// run time: the poisoned quaternion, or an empty optional from try_align).
// covers: REQ-BTW-3
// expect: align_error_vector_is_zero
#include <rotkit/rotation_between.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::vec3<double> v{0, 0, 2};
#else
constexpr rotkit::vec3<double> v{0, 0, 0};
#endif
constexpr auto q = rotkit::align<rotkit::axis::z>(v);
int main() { return q.w() > 0 ? 0 : 1; }
