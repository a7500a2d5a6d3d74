// frames<A, B>(r) takes a plain rotation: giving it an already framed one would silently relabel
// its frames, so it is refused, and the message shows the explicit spelling.
// covers: REQ-FRM-2
// expect: rotkit: framed<A, B, R>: R is already a framed rotation. relabelling its frames must be explicit: frames<A, B>\(r\.unframed\(\)\)
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

struct world {};
struct body {};

using namespace rotkit::literals;
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
#ifdef ROTKIT_TWIN
constexpr auto R_BW = rotkit::frames<body, world>(R_WB.unframed());
#else
constexpr auto R_BW = rotkit::frames<body, world>(R_WB);
#endif
int main() { return R_BW.matrix()(2, 2) == 1 ? 0 : 1; }
