// The order is a required tag, rotkit::intrinsic or rotkit::extrinsic; swapping it with the value
// type (or leaving it out) does not compile, and the error says what is expected.
// covers: REQ-REP-5
// expect: rotkit: euler<A1, A2, A3, Order, T>: Order must be rotkit::intrinsic or rotkit::extrinsic
#include <rotkit/euler.hpp>

namespace ax = rotkit::axis;
#ifdef ROTKIT_TWIN
using E = rotkit::euler<ax::z, ax::y, ax::x, rotkit::intrinsic, double>;
#else
using E = rotkit::euler<ax::z, ax::y, ax::x, double, rotkit::intrinsic>;
#endif
constexpr E e{};
int main() { return e.matrix()(0, 0) > 0 ? 0 : 1; }
