// On a target with FMA instructions GCC and Clang contract a*b+c by default, which would change
// rotkit's run-time results, and no macro reveals -ffp-contract=off: rotkit refuses such a build
// unless it defines ROTKIT_FP_CONTRACT_OFF (the CMake target does, with the flag) with an #error
// that says why. The flags file of these checks defines it, so this case takes it away again and
// enables FMA (-mfma, x86-64; -fsyntax-only, so nothing runs). The twin defines it back.
// covers: REQ-FW-9
// flags: -mfma
// expect: rotkit: this target has fused multiply-add instructions, and GCC and Clang contract
#undef ROTKIT_FP_CONTRACT_OFF
#ifdef ROTKIT_TWIN
#define ROTKIT_FP_CONTRACT_OFF 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
