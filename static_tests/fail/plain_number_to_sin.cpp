// rotkit::sin takes an angle; a double in radians goes to rotkit::math::sin.
// covers: REQ-API-1
// expect: rotkit: sin takes an angle, not a plain number
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr double s = rotkit::sin(rotkit::radians<double>{0.5});
#else
constexpr double s = rotkit::sin(0.5);
#endif
int main() { return s > 0 ? 0 : 1; }
