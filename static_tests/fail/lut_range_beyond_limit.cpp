// The documented limit of a table's range is den N < 2^48: den N = 2^48 is refused with the named
// error, and the twin, den N = 2^48 - 2 (refused before the limit was enforced as documented),
// compiles.
// covers: REQ-BAD-6
// expect: lut_error_invalid_range
#include <cstdint>
#include <rotkit/lut.hpp>

#ifdef ROTKIT_TWIN
inline constexpr auto t = rotkit::lut::sin_table<double, 2>(rotkit::lut::turn_range{1, 2, (std::int64_t{1} << 47) - 1});
#else
inline constexpr auto t = rotkit::lut::sin_table<double, 2>(rotkit::lut::turn_range{1, 2, std::int64_t{1} << 47});
#endif
int main() { return t[0] > 0.0 ? 0 : 1; }
