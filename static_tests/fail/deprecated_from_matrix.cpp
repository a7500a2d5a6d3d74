// The deprecated rotation3::from_matrix warns with a message that names the checked constructor,
// so a -Werror build stops at it.
// covers: REQ-API-22
// expect: deprecated.*use rotation3<T>.m, tol. \(the checked constructor\)
#include <rotkit/rotkit.hpp>

constexpr rotkit::mat3<double> m{0, -1, 0, 1, 0, 0, 0, 0, 1};
#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rotation3<double>{m};
#else
constexpr auto r = rotkit::rotation3<double>::from_matrix(m);
#endif
int main() { return r.matrix()(2, 2) > 0 ? 0 : 1; }
