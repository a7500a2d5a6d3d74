// A matrix with a NaN or infinite entry is rejected by name.
// covers: REQ-API-11
// expect: rotation3_from_matrix_error_matrix_has_non_finite_entries
#include <rotkit/rotkit.hpp>

#include <limits>

#ifdef ROTKIT_TWIN
constexpr double e = 1;
#else
constexpr double e = std::numeric_limits<double>::infinity();
#endif
constexpr auto r = rotkit::rotation3<double>{{e, 0, 0, 0, 1, 0, 0, 0, 1}};
int main() { return r.matrix()(0, 0) > 0 ? 0 : 1; }
