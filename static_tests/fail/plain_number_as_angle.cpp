// A plain number is not an angle: rot_z(0.5) must not compile, and the message must say why.
// covers: REQ-API-1
// expect: rotkit: rot_z takes an angle, not a plain number
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rot_z(0.5_rad);
#else
constexpr auto r = rotkit::rot_z(0.5);
#endif
int main() { return r.sin() > 0 ? 0 : 1; }
