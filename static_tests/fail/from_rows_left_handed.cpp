// from_rows with a left-handed frame (z' = -(x' x y')) is a reflection.
// covers: REQ-API-11
// expect: rotation3_from_matrix_error_matrix_is_a_reflection_determinant_is_minus_1
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rotation3<double>::from_rows({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
#else
constexpr auto r = rotkit::rotation3<double>::from_rows({1, 0, 0}, {0, 1, 0}, {0, 0, -1});
#endif
int main() { return r.matrix()(0, 0) > 0 ? 0 : 1; }
