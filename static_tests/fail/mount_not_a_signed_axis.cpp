// A signed_axis value outside +-1..+-3 (made by a cast) is a compile error naming the defect.
// covers: REQ-MNT-2
// expect: signed_permutation_error_entry_is_not_a_signed_axis
#include <rotkit/signed_permutation.hpp>

using rotkit::signed_axis;
#ifdef ROTKIT_TWIN
constexpr auto bad = static_cast<signed_axis>(3);
#else
constexpr auto bad = static_cast<signed_axis>(0);
#endif
constexpr rotkit::signed_permutation p{signed_axis::pos_x, signed_axis::pos_y, bad};
int main() { return p.sign(2) > 0 ? 0 : 1; }
