// angle_cast to a narrower value type of a finite angle beyond its range: one named compile
// error in constant evaluation on GCC and Clang (Clang used to give Inf, GCC an unnamed error).
// The twin is the largest double that still rounds to the largest float (just below
// FLT_MAX + ulp/2 = 2^128 - 2^103): it must compile and give FLT_MAX.
// covers: REQ-API-19
// expect: angle_error_conversion_overflows
#include <cfloat>
#include <rotkit/angle.hpp>

#ifdef ROTKIT_TWIN
constexpr double v = 0x1.fffffefffffffp+127;
#else
constexpr double v = 0x1.ffffffp+127;  // the midpoint: rounds to Inf
#endif
constexpr auto a = rotkit::angle_cast<rotkit::radians<float>>(rotkit::radians<double>{v});
static_assert(a.value() == FLT_MAX);
int main() { return 0; }
