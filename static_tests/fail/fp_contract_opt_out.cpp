// ROTKIT_ALLOW_FP_CONTRACT is the explicit opt-out of the check of fp_contract_refused.cpp: the
// twin defines it and compiles; without it the build is refused.
// covers: REQ-FW-9
// flags: -mfma
// expect: rotkit: this target has fused multiply-add instructions
#undef ROTKIT_FP_CONTRACT_OFF
#ifdef ROTKIT_TWIN
#define ROTKIT_ALLOW_FP_CONTRACT 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
