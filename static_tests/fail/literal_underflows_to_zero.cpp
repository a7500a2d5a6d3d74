// A nonzero literal that would round to zero in its type (float here) is a compile error.
// covers: REQ-API-6
// expect: rotkit: angle literal is out of range for the type: too small
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto a = 1e-40_radf;  // a float subnormal: representable
#else
constexpr auto a = 1e-50_radf;
#endif
int main() { return a.value() > 0 ? 0 : 1; }
