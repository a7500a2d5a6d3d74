// Consecutive equal axes are not an Euler sequence: a compile error that says so.
// covers: REQ-REP-5
// expect: rotkit: euler<A1, A2, A3, Order, T>: consecutive axes must differ
#include <rotkit/euler.hpp>

namespace ax = rotkit::axis;
#ifdef ROTKIT_TWIN
using E = rotkit::euler<ax::z, ax::x, ax::z, rotkit::intrinsic, double>;  // proper Euler z-x-z: fine
#else
using E = rotkit::euler<ax::z, ax::z, ax::x, rotkit::intrinsic, double>;
#endif
constexpr E e{};
int main() { return e.matrix()(0, 0) > 0 ? 0 : 1; }
