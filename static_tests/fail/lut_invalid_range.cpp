// An empty range [1/4, 1/4) cannot be tabulated: constant evaluation names the error.
// covers: REQ-BAD-6
// expect: lut_error_invalid_range
#include <rotkit/lut.hpp>

#ifdef ROTKIT_TWIN
inline constexpr auto t = rotkit::lut::sin_table<float, 8>(rotkit::lut::turn_range{1, 2, 4});
#else
inline constexpr auto t = rotkit::lut::sin_table<float, 8>(rotkit::lut::turn_range{1, 1, 4});
#endif
int main() { return t[0] > 0.0f ? 0 : 1; }
