// nearest_rotation of a matrix with a non-finite entry is a compile error naming the problem.
// covers: REQ-REP-9
// expect: nearest_rotation_error_matrix_has_non_finite_entries
#include <limits>
#include <rotkit/nearest_rotation.hpp>

#ifdef ROTKIT_TWIN
constexpr double e = 0.001;
#else
constexpr double e = std::numeric_limits<double>::infinity();
#endif
constexpr auto R = rotkit::nearest_rotation(rotkit::mat3<double>{1, e, 0, 0, 1, 0, 0, 0, 1});
int main() { return R.matrix()(0, 0) > 0 ? 0 : 1; }
