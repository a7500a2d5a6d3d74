// x87 arithmetic (FLT_EVAL_METHOD == 2: -mno-sse on x86-64 makes both GCC and Clang evaluate in
// long double registers) breaks the error-free transformations rotkit's kernels are built on, so
// rotkit refuses it with an #error that says why; ROTKIT_ALLOW_EXCESS_PRECISION is the explicit
// opt-out (the twin). Checked with -fsyntax-only, so no code is generated for the SSE-less ABI.
// covers: REQ-FW-5
// flags: -mno-sse
// expect: rotkit: FLT_EVAL_METHOD != 0 \(e.g. x87 code, -mfpmath=387\)
#ifdef ROTKIT_TWIN
#define ROTKIT_ALLOW_EXCESS_PRECISION 1
#endif
#include <rotkit/rotkit.hpp>

int main() { return 0; }
