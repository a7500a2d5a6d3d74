// Intrinsic and extrinsic (or two axis sequences) are different types: no silent conversion
// between them. The converting constructor is deleted (so std::is_convertible_v is false, see
// static_tests/euler.cpp); both compilers quote its declaration line, which names the remedy.
// covers: REQ-REP-5
// expect: deleted
// expect: rotkit: no implicit conversion. rotation_cast<To>
// expect-gcc: deleted function .*no_implicit_conversion_between_euler_conventions_write_rotation_cast
// expect-gcc: rotkit: no implicit conversion. rotation_cast<To>
#include <rotkit/euler.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
namespace ax = rotkit::axis;
using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;  // intrinsic z-y-x
using xyz = rotkit::euler<ax::x, ax::y, ax::z, rotkit::intrinsic, double, rotkit::degree>;
constexpr ypr e{30_deg, 20_deg, 10_deg};
#ifdef ROTKIT_TWIN
constexpr xyz f = rotkit::rotation_cast<xyz>(e);
#else
constexpr xyz f = e;
#endif
int main() { return f.first().value() > 0 ? 0 : 1; }
