// A plain number is not an angle: rotation2(0.5) must not compile, and the message must say why.
// covers: REQ-API-1
// expect-gcc: use of deleted function .rotkit::rotation2<T>::rotation2.N. .with N = double. <template-parameter-2-2> = rotkit::detail::rotation2_takes_an_angle_not_a_plain_number_write_rotation2_30_deg_or_rotation2_radians_x
// expect-clang: uses deleted function: rotkit: rotation2 takes an angle, not a plain number. write rotation2.30_deg.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rotation2(0.5_rad);
#else
constexpr auto r = rotkit::rotation2(0.5);
#endif
int main() { return r.sin() > 0 ? 0 : 1; }
