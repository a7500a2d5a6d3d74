// rotkit::tan takes an angle; a double in radians goes to rotkit::math::tan.
// expect: rotkit: tan takes an angle, not a plain number
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr double t = rotkit::tan(rotkit::radians<double>{0.5});
#else
constexpr double t = rotkit::tan(0.5);
#endif
int main() { return t > 0 ? 0 : 1; }
