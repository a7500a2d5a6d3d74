// Composing R_AB * R_CD needs B == C: chaining body<-sensor after world<-body is fine, but
// sensor<-body after world<-body skips a frame. The error names both frames (frames_match<B, C>,
// (In the expect lines '.' stands for '[' and ';': compile_check.cmake reads the lines as a CMake
// list, in which an unmatched '[' joins the following lines into one item.)
// covers: REQ-FRM-2
// expected first) and says what was expected.
// expect-gcc: error: static assertion failed: rotkit: frame mismatch in R_AB \* R_CD: the left rotation takes coordinates expressed in frame B, so the right one must give coordinates in B, but it gives them in frame C
// expect-gcc: note: 'rotkit::detail::frames_match<body, sensor>::value' evaluates to false
// expect-gcc: In instantiation of 'constexpr auto rotkit::operator\*\(const framed<A, B, R>&, .*\) .with C = sensor. D = body. .*A = world. B = body
// expect-clang: error: static assertion failed due to requirement 'detail::frames_match<body, sensor>::value': rotkit: frame mismatch in R_AB \* R_CD: the left rotation takes coordinates expressed in frame B
// expect-clang: note: in instantiation of function template specialization 'rotkit::operator\*<sensor, body,
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct body {};
struct sensor {};

using namespace rotkit::literals;
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
#ifdef ROTKIT_TWIN
constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));
constexpr auto R_WS = R_WB * R_BS;
#else
constexpr auto R_SB = rotkit::frames<sensor, body>(rotkit::rot_x(90_deg));
constexpr auto R_WS = R_WB * R_SB;
#endif
int main() { return R_WS.matrix()(2, 2) == 0 ? 0 : 1; }
