// rotation2 of a non-finite angle in a constant expression is a compile error naming the problem
// (at run time it is the poisoned (NaN, NaN), which products propagate).
// covers: REQ-BAD-12
// expect: rotation2_error_angle_is_not_finite
#include <limits>
#include <rotkit/rotation2.hpp>

#ifdef ROTKIT_TWIN
constexpr float angle_value = 30.0f;
#else
constexpr float angle_value = std::numeric_limits<float>::quiet_NaN();
#endif
constexpr rotkit::rotation2<float> r{rotkit::degrees<float>{angle_value}};
int main() { return r.cos() > 0 ? 0 : 1; }
