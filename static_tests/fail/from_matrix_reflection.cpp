// An orthonormal matrix with determinant -1 is a reflection, not a rotation.
// covers: REQ-API-11
// expect: rotation3_from_matrix_error_matrix_is_a_reflection_determinant_is_minus_1
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::mat3<double> m{0, -1, 0, 1, 0, 0, 0, 0, 1};
#else
constexpr rotkit::mat3<double> m{0, 1, 0, 1, 0, 0, 0, 0, 1};  // swaps x and y
#endif
constexpr auto r = rotkit::rotation3<double>{m};
int main() { return r.matrix()(2, 2) > 0 ? 0 : 1; }
