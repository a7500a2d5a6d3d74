// A non-finite rotation-vector component is a compile error naming the problem.
// covers: REQ-RV-1
// expect: rotation_vector_error_components_are_not_finite
#include <limits>
#include <rotkit/rotation_vector.hpp>

#ifdef ROTKIT_TWIN
constexpr double x = 0;
#else
constexpr double x = std::numeric_limits<double>::infinity();
#endif
constexpr rotkit::rotation_vector<double> rv{rotkit::vec3<double>{1, x, 0}};
int main() { return rv.vector()[0] > 0 ? 0 : 1; }
