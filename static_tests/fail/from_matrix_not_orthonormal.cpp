// rotation3's checked constructor in a constant expression rejects a non-orthonormal matrix by name.
// covers: REQ-API-11
// expect: rotation3_from_matrix_error_matrix_is_not_orthonormal
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::mat3<double> m{1, 0, 0, 0, 0, -1, 0, 1, 0};
#else
constexpr rotkit::mat3<double> m{1, 0.01, 0, 0, 0, -1, 0, 1, 0};
#endif
constexpr auto r = rotkit::rotation3<double>{m};
int main() { return r.matrix()(0, 0) > 0 ? 0 : 1; }
