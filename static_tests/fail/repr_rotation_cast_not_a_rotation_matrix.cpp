// rotation_cast from a plain mat3 checks it like rotation3's constructor: in a constant expression
// a matrix that is not a rotation is a compile error naming the defect.
// covers: REQ-REP-7
// expect: rotation3_from_matrix_error_matrix_is_not_orthonormal
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::mat3<double> m{0, -1, 0, 1, 0, 0, 0, 0, 1};
#else
constexpr rotkit::mat3<double> m{0, -1, 0, 1, 0.1, 0, 0, 0, 1};
#endif
constexpr auto q = rotkit::rotation_cast<rotkit::quaternion<double>>(m);
int main() { return q.w() > 0 ? 0 : 1; }
