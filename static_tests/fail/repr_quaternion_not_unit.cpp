// A quaternion literal that is not of unit norm is a compile error naming the problem and the
// way out (from_unnormalized); it is never silently accepted or renormalised.
// covers: REQ-REP-3
// expect: quaternion_error_components_are_not_unit_norm_use_from_unnormalized
#include <rotkit/quaternion.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::quaternion<double> q{0.5, 0.5, 0.5, 0.5};
#else
constexpr rotkit::quaternion<double> q{1, 1, 0, 0};
#endif
int main() { return q.w() > 0 ? 0 : 1; }
