// A general rotation is not a rotation about a principal axis: rotation_cast cannot target
// axis_rotation, and says so.
// covers: REQ-REP-7
// expect: rotkit: rotation_cast<To>: To cannot be an axis_rotation
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
constexpr auto q = rotkit::rotation_cast<rotkit::quaternion<double>>(rotkit::rot_z(30_deg));
#ifdef ROTKIT_TWIN
constexpr auto r = rotkit::rotation_cast<rotkit::rotation3<double>>(q);
#else
constexpr auto r = rotkit::rotation_cast<rotkit::axis_rotation<rotkit::axis::z, double>>(q);
#endif
int main() { return r.matrix()(2, 2) > 0 ? 0 : 1; }
