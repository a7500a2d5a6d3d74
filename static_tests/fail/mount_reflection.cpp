// A signed permutation with det -1 (a mirror: the 24 improper ones) is a compile error naming the
// defect; its twin is the proper one with the last sign flipped.
// covers: REQ-MNT-2
// expect: signed_permutation_error_determinant_is_minus_one_a_reflection
#include <rotkit/signed_permutation.hpp>

using rotkit::signed_axis;
#ifdef ROTKIT_TWIN
constexpr rotkit::signed_permutation p{signed_axis::pos_x, signed_axis::pos_y, signed_axis::pos_z};
#else
constexpr rotkit::signed_permutation p{signed_axis::pos_x, signed_axis::pos_y, signed_axis::neg_z};
#endif
int main() { return p.sign(2) > 0 ? 0 : 1; }
