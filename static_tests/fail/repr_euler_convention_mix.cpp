// Intrinsic and extrinsic (or two axis sequences) are different types: no silent conversion
// between them. The error names rotation_cast and the intrinsic/extrinsic correspondence.
// expect: rotkit: no implicit conversion between Euler conventions
// expect: rotation_cast
#include <rotkit/rotkit.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/rotation_cast.hpp>

using namespace rotkit::literals;
namespace ax = rotkit::axis;
using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;      // intrinsic z-y-x
using xyz = rotkit::euler<ax::x, ax::y, ax::z, rotkit::intrinsic, double, rotkit::degree>;
constexpr ypr e{30_deg, 20_deg, 10_deg};
#ifdef ROTKIT_TWIN
constexpr xyz f = rotkit::rotation_cast<xyz>(e);
#else
constexpr xyz f = e;
#endif
int main() { return f.first().value() > 0 ? 0 : 1; }
