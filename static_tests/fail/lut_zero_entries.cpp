// A look-up table of 0 entries is refused with a message.
// covers: REQ-BAD-6
// expect: rotkit: a look-up table needs at least one entry
#include <rotkit/lut.hpp>

#ifdef ROTKIT_TWIN
inline constexpr auto t = rotkit::lut::sin_table<rotkit::q15, 1>();
#else
inline constexpr auto t = rotkit::lut::sin_table<rotkit::q15, 0>();
#endif
int main() { return static_cast<int>(t.size()) - 1; }
