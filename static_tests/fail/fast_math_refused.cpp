// -ffast-math (which defines __FAST_MATH__) breaks every guarantee: rotkit refuses it with an
// #error that says why; ROTKIT_ALLOW_FAST_MATH is the explicit opt-out (the twin).
// covers: REQ-FW-4
// expect: rotkit: -ffast-math \(or -Ofast\) breaks every accuracy and exactness guarantee
#define __FAST_MATH__ 1
#ifdef ROTKIT_TWIN
#define ROTKIT_ALLOW_FAST_MATH 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
