// A function that needs R_WB (body -> world) refuses R_BW (world -> body): there is no
// conversion between framed types of different frame pairs, and the diagnostic names both pairs.
// covers: REQ-FRM-2
// expect-gcc: error: could not convert 'R_BW' from 'framed<body,world,\[\.\.\.\]>' to 'framed<world,body,\[\.\.\.\]>'
// expect-clang: error: no matching function for call to 'heading_of'
// expect-clang: note: candidate function not viable: no known conversion from 'const framed<body, world, \[\.\.\.\]>' to 'framed<world, body, \[\.\.\.\]>' for 1st argument
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct body {};

using namespace rotkit::literals;

// The body's x axis, expressed in world coordinates: column 0 of R_WB.
constexpr double heading_of(rotkit::framed<world, body, rotkit::rotation3<double>> R_WB) { return R_WB.col(0)[1]; }

constexpr rotkit::framed<body, world, rotkit::rotation3<double>> R_BW =
    rotkit::frames<body, world>(rotkit::rotation3<double>(rotkit::rot_z(-90_deg)));
#ifdef ROTKIT_TWIN
constexpr double h = heading_of(R_BW.inverse());
#else
constexpr double h = heading_of(R_BW);
#endif
int main() { return h == 1 ? 0 : 1; }
