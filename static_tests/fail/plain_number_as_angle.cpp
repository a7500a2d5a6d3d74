// A plain number is not an angle: rot_z(0.5) must not compile, and the message must say why.
// covers: REQ-API-1
// expect-gcc: use of deleted function .rotkit::detail::rot_z_takes_an_angle_not_a_plain_number_write_rot_z_30_deg_or_rot_z_radians_x rotkit::rot_z
// expect-clang: call to deleted function .rot_z.: rotkit: rot_z takes an angle, not a plain number. write rot_z.30_deg.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rot_z(0.5_rad);
#else
constexpr auto r = rotkit::rot_z(0.5);
#endif
int main() { return r.sin() > 0 ? 0 : 1; }
