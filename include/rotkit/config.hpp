// rotkit/config.hpp — the floating-point environment rotkit relies on, checked where the
// preprocessor can see it. See docs/conventions.md, "Floating-point assumptions".
//
// rotkit's guarantees (exact quarter turns, ULP bounds, the same bits at compile time and at run
// time) assume IEEE-754 binary32/binary64 arithmetic with round-to-nearest-even, no excess
// precision (FLT_EVAL_METHOD == 0) and no contraction of a*b+c into a fused multiply-add inside
// rotkit's kernels (the CMake target adds -ffp-contract=off -DROTKIT_FP_CONTRACT_OFF; on a target
// with FMA instructions a build without ROTKIT_FP_CONTRACT_OFF is refused, below; see
// docs/conventions.md).
#ifndef ROTKIT_CONFIG_HPP
#define ROTKIT_CONFIG_HPP

#include <cfloat>
#include <limits>

#if defined(__FAST_MATH__) && !defined(ROTKIT_ALLOW_FAST_MATH)
#error "rotkit: -ffast-math (or -Ofast) breaks every accuracy and exactness guarantee rotkit makes (it assumes no NaN/Inf, reassociates and contracts). Compile rotkit code without it, or define ROTKIT_ALLOW_FAST_MATH to accept unverified results."
#endif

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(ROTKIT_ALLOW_EXCESS_PRECISION)
#error "rotkit: FLT_EVAL_METHOD != 0 (e.g. x87 code, -mfpmath=387): intermediate results would carry excess precision and rotkit's error-free transformations would break. Use SSE2/VFP arithmetic (FLT_EVAL_METHOD == 0), or define ROTKIT_ALLOW_EXCESS_PRECISION."
#endif

// No contraction. GCC contracts a*b+c into a fused multiply-add by default (-ffp-contract=fast),
// Clang within an expression (-ffp-contract=on), wherever the target has the instruction, and no
// predefined macro tells a header which mode is in force. On such a target (x86-64 with -mfma or
// -march=haswell and later, AArch64, the Cortex-M4F, ...) the build must therefore state that it
// compiles with -ffp-contract=off, by defining ROTKIT_FP_CONTRACT_OFF; the CMake target
// rotkit::rotkit adds both. (rotkit's own fused operations, detail::fma_exact_product, are
// explicit calls that no flag changes.)
// ROTKIT_DETAIL_FAST_FMAF: the target has a float fused multiply-add in hardware (used by
// detail::fma_exact_product too). Internal.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMAF)
#define ROTKIT_DETAIL_FAST_FMAF 1
#endif
#if (defined(ROTKIT_DETAIL_FAST_FMAF) || defined(__FP_FAST_FMA)) && !defined(ROTKIT_FP_CONTRACT_OFF) && \
    !defined(ROTKIT_ALLOW_FP_CONTRACT)
#error "rotkit: this target has fused multiply-add instructions, and GCC and Clang contract a*b+c into them by default, which changes rotkit's run-time results: they would no longer equal constant evaluation, and their error bounds were not measured. Compile with -ffp-contract=off -DROTKIT_FP_CONTRACT_OFF (the CMake target rotkit::rotkit adds both), or define ROTKIT_ALLOW_FP_CONTRACT to accept unverified results."
#endif

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "rotkit: float and double must be IEEE-754 binary32 and binary64");
static_assert(std::numeric_limits<float>::radix == 2 && std::numeric_limits<float>::digits == 24 &&
                  std::numeric_limits<double>::digits == 53,
              "rotkit: float and double must be IEEE-754 binary32 and binary64");

#endif  // ROTKIT_CONFIG_HPP
