// A unit conversion whose finite result overflows (the largest double radians in degrees): the
// named compile error in constant evaluation on GCC and Clang, not GCC's unnamed "is not a
// constant expression" at an internal product nor Clang's silent Inf. The twin converts the
// largest double degrees to radians, which is finite.
// covers: REQ-API-19
// expect: angle_error_conversion_overflows
#include <cfloat>
#include <rotkit/angle.hpp>

#ifdef ROTKIT_TWIN
constexpr auto a = rotkit::angle_cast<rotkit::radians<double>>(rotkit::degrees<double>{DBL_MAX});
#else
constexpr auto a = rotkit::angle_cast<rotkit::degrees<double>>(rotkit::radians<double>{DBL_MAX});
#endif
static_assert(a.value() > 0);
int main() { return 0; }
