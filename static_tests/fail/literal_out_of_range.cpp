// An angle literal that does not fit its type is a compile error, not an infinity.
// covers: REQ-API-6
// expect: rotkit: angle literal is out of range for the type: too large
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto a = 1e300_rad;
#else
constexpr auto a = 1e400_rad;
#endif
int main() { return a.value() > 0 ? 0 : 1; }
