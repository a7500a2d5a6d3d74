// Coordinates in different frames cannot be added: rotate one into the other's frame first.
// The error names both frames (left, right).
// (In the expect lines '.' stands for '[' and ';': compile_check.cmake reads the lines as a CMake
// list, in which an unmatched '[' joins the following lines into one item.)
// covers: REQ-FRM-2
// expect-gcc: error: static assertion failed: rotkit: frame mismatch in v_F \+ w_G: the vectors are expressed in different frames F and G
// expect-gcc: note: 'rotkit::detail::frames_match<world, body>::value' evaluates to false
// expect-gcc: In instantiation of 'constexpr auto rotkit::operator\+\(const vec_in<F, V>&, .*\) .with G = body. .*F = world
// expect-clang: error: static assertion failed due to requirement 'detail::frames_match<world, body>::value': rotkit: frame mismatch in v_F \+ w_G: the vectors are expressed in different frames F and G
// expect-clang: note: in instantiation of function template specialization 'rotkit::operator\+<body, rotkit::vec<double, 3>
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct body {};

using namespace rotkit::literals;
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
constexpr auto gravity_W = rotkit::in<world>(rotkit::vec3<double>{0, 0, -9.75});
constexpr auto thrust_B = rotkit::in<body>(rotkit::vec3<double>{1, 0, 0});
#ifdef ROTKIT_TWIN
constexpr auto force_W = gravity_W + R_WB * thrust_B;
#else
constexpr auto force_W = gravity_W + thrust_B;
#endif
int main() { return force_W[1] == 1 ? 0 : 1; }
