// rotkit::sin takes an angle; a double in radians goes to rotkit::math::sin.
// covers: REQ-API-1
// expect-gcc: use of deleted function .rotkit::detail::sin_takes_an_angle_not_a_plain_number_write_sin_30_deg_or_sin_radians_x_or_math_sin_x rotkit::sin
// expect-clang: call to deleted function .sin.: rotkit: sin takes an angle, not a plain number. write sin.30_deg.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr double s = rotkit::sin(rotkit::radians<double>{0.5});
#else
constexpr double s = rotkit::sin(0.5);
#endif
int main() { return s > 0 ? 0 : 1; }
