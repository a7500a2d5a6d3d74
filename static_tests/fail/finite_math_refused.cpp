// -ffinite-math-only (__FINITE_MATH_ONLY__, defined by GCC and Clang) lets the compiler assume
// that no NaN and no Inf exist, so rotkit's poisoned results and non-finite checks would vanish:
// refused with an #error that names the flag; ROTKIT_ALLOW_FAST_MATH is the opt-out (the twin).
// covers: REQ-FW-4
// flags: -ffinite-math-only
// expect: rotkit: -ffinite-math-only \(or -ffast-math\) lets the compiler assume no NaN and no Inf
#ifdef ROTKIT_TWIN
#define ROTKIT_ALLOW_FAST_MATH 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
