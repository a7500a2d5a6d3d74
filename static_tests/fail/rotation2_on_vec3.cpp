// A 2D rotation cannot be applied to a 3D vector.
// covers: REQ-API-13
// expect: rotkit: a 2D rotation \(rotation2\) cannot be applied to a 3D vector
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto v = rotkit::rotation2(30_deg) * rotkit::vec2<double>{1, 0};
#else
constexpr auto v = rotkit::rotation2(30_deg) * rotkit::vec3<double>{1, 0, 0};
#endif
int main() { return v[0] > 0 ? 0 : 1; }
