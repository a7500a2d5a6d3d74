// A dot product of coordinates in different frames has no meaning; the error names both frames.
// (In the expect lines '.' stands for '[' and ';': compile_check.cmake reads the lines as a CMake
// list, in which an unmatched '[' joins the following lines into one item.)
// covers: REQ-FRM-2
// expect-gcc: error: static assertion failed: rotkit: frame mismatch in dot\(v_F, w_G\): the vectors are expressed in different frames F and G
// expect-gcc: note: 'rotkit::detail::frames_match<world, sensor>::value' evaluates to false
// expect-gcc: In instantiation of 'constexpr auto rotkit::dot\(const vec_in<F, V>&, const vec_in<G, V2>&\) .with F = world. .*G = sensor
// expect-clang: error: static assertion failed due to requirement 'detail::frames_match<world, sensor>::value': rotkit: frame mismatch in dot\(v_F, w_G\)
// expect-clang: note: in instantiation of function template specialization 'rotkit::dot<world, rotkit::vec<double, 3>, sensor,
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct sensor {};

using namespace rotkit::literals;
constexpr auto R_WS = rotkit::frames<world, sensor>(rotkit::rot_y(90_deg));
constexpr auto up_W = rotkit::in<world>(rotkit::vec3<double>{0, 0, 1});
constexpr auto boresight_S = rotkit::in<sensor>(rotkit::vec3<double>{1, 0, 0});
#ifdef ROTKIT_TWIN
constexpr double elevation_sine = rotkit::dot(up_W, (R_WS * boresight_S));
#else
constexpr double elevation_sine = rotkit::dot(up_W, boresight_S);
#endif
int main() { return elevation_sine < 0 ? 0 : 1; }
