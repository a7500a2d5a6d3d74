// q15 and q31 do not mix implicitly: the message names the conversion to write.
// covers: REQ-API-17
// expect: rotkit: mixing q15 and q31 in one operation
#include <rotkit/fixed.hpp>

constexpr rotkit::q15 a = rotkit::q15::from_double(0.5);
constexpr rotkit::q31 b = rotkit::q31::from_double(0.25);
#ifdef ROTKIT_TWIN
constexpr auto c = rotkit::fixed_cast<rotkit::q31>(a) + b;
#else
constexpr auto c = a + b;
#endif
int main() { return c.raw() > 0 ? 0 : 1; }
