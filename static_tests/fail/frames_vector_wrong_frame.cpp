// R_AB applies to vectors expressed in B only: a vector in the sensor frame must go through
// R_BS first. The error names the expected frame (body) and the given one (sensor).
// (In the expect lines '.' stands for '[' and ';': compile_check.cmake reads the lines as a CMake
// list, in which an unmatched '[' joins the following lines into one item.)
// covers: REQ-FRM-2
// expect-gcc: error: static assertion failed: rotkit: frame mismatch in R_AB \* v_C: the rotation takes coordinates expressed in frame B, but the vector is expressed in frame C
// expect-gcc: note: 'rotkit::detail::frames_match<body, sensor>::value' evaluates to false
// expect-gcc: In instantiation of 'constexpr auto rotkit::operator\*\(const framed<A, B, R>&, .*\) .with C = sensor. .*A = world. B = body
// expect-clang: error: static assertion failed due to requirement 'detail::frames_match<body, sensor>::value': rotkit: frame mismatch in R_AB \* v_C: the rotation takes coordinates expressed in frame B, but the vector is expressed in frame C
// expect-clang: note: in instantiation of function template specialization 'rotkit::operator\*<sensor, rotkit::vec<double, 3>
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct body {};
struct sensor {};

using namespace rotkit::literals;
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));
constexpr auto accel_S = rotkit::in<sensor>(rotkit::vec3<double>{0, 0, 1});
#ifdef ROTKIT_TWIN
constexpr auto accel_W = R_WB * (R_BS * accel_S);
#else
constexpr auto accel_W = R_WB * accel_S;
#endif
int main() { return accel_W[0] == 1 ? 0 : 1; }
