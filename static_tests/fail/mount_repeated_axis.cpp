// Two output axes fed by the same input axis is not a rotation: a compile error naming the defect.
// covers: REQ-MNT-2
// expect: signed_permutation_error_axes_repeat_not_a_permutation
#include <rotkit/signed_permutation.hpp>

using rotkit::signed_axis;
#ifdef ROTKIT_TWIN
constexpr rotkit::signed_permutation p{signed_axis::pos_y, signed_axis::neg_x, signed_axis::pos_z};
#else
constexpr rotkit::signed_permutation p{signed_axis::pos_y, signed_axis::neg_y, signed_axis::pos_z};
#endif
int main() { return p.sign(0) > 0 ? 0 : 1; }
