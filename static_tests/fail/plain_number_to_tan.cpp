// rotkit::tan takes an angle; a double in radians goes to rotkit::math::tan.
// covers: REQ-API-1
// expect-gcc: use of deleted function .rotkit::detail::tan_takes_an_angle_not_a_plain_number_write_tan_30_deg_or_tan_radians_x_or_math_tan_x rotkit::tan
// expect-clang: call to deleted function .tan.: rotkit: tan takes an angle, not a plain number. write tan.30_deg.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr double t = rotkit::tan(rotkit::radians<double>{0.5});
#else
constexpr double t = rotkit::tan(0.5);
#endif
int main() { return t > 0 ? 0 : 1; }
