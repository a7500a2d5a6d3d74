// A double is not silently rounded into a float angle (firmware code stays float-only).
// covers: REQ-API-2
// expect-gcc: use of deleted function
// expect-clang: call to deleted constructor
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::radians<float> a{0.5f};
#else
constexpr rotkit::radians<float> a{0.5};
#endif
int main() { return a.value() > 0 ? 0 : 1; }
