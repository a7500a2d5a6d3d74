// -fassociative-math: GCC defines __ASSOCIATIVE_MATH__ (Clang defines nothing,
// docs/conventions.md), set here by hand so that the check runs on both compilers. Refused with an
// #error that names the flag; ROTKIT_ALLOW_FAST_MATH is the opt-out (the twin).
// covers: REQ-FW-4
// expect: rotkit: -fassociative-math \(or -funsafe-math-optimizations\) lets the compiler reassociate sums
#define __ASSOCIATIVE_MATH__ 1
#ifdef ROTKIT_TWIN
#define ROTKIT_ALLOW_FAST_MATH 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
