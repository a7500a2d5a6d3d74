// Adding degrees to radians needs an explicit conversion.
// covers: REQ-API-3
// expect: rotkit: adding angles of different units
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto a = 30_deg + rotkit::degrees<double>(1_rad);
#else
constexpr auto a = 30_deg + 1_rad;
#endif
int main() { return a.value() > 0 ? 0 : 1; }
