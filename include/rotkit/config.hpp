// rotkit/config.hpp — the floating-point environment rotkit relies on, checked where the
// preprocessor can see it. See docs/conventions.md, "Floating-point assumptions".
//
// rotkit's guarantees (exact quarter turns, ULP bounds, the same bits at compile time and at run
// time) assume IEEE-754 binary32/binary64 arithmetic with round-to-nearest-even, no excess
// precision (FLT_EVAL_METHOD == 0) and no contraction of a*b+c into a fused multiply-add inside
// rotkit's code, which rotkit ensures itself under every -ffp-contract mode (detail/fence.hpp).
// What the preprocessor can see and rotkit cannot make safe is refused below with an #error.
#ifndef ROTKIT_CONFIG_HPP
#define ROTKIT_CONFIG_HPP

// The language standard, checked before anything else is read: every public header includes this
// file first, so a C++14 (or older, or C) build stops here with one error that says what to do,
// instead of thousands of lines about C++17 syntax (hex floats, `if constexpr`) further down. MSVC
// reports the standard in _MSVC_LANG (its __cplusplus stays 199711L without /Zc:__cplusplus).
// GCC and Clang go on after an #error; the #include of a file that does not exist that follows is
// a fatal error on both, so that compilation ends right after the message.
#if defined(_MSVC_LANG)
#define ROTKIT_DETAIL_CPLUSPLUS _MSVC_LANG
#elif defined(__cplusplus)
#define ROTKIT_DETAIL_CPLUSPLUS __cplusplus
#else
#define ROTKIT_DETAIL_CPLUSPLUS 0L
#endif
#if ROTKIT_DETAIL_CPLUSPLUS < 201703L
#error "rotkit needs C++17 or later (compile with -std=c++17, /std:c++17 or a later standard)"
#include "rotkit: compilation stopped, see the error above"  // NOLINT: ends the compilation on purpose
#endif

#include <cfloat>
#include <limits>

#include "detail/fence.hpp"

#if defined(__FAST_MATH__) && !defined(ROTKIT_ALLOW_FAST_MATH)
// It assumes no NaN/Inf, drops signed zeros and reassociates. ROTKIT_ALLOW_FAST_MATH accepts
// unverified results.
#error "rotkit: -ffast-math (or -Ofast) breaks every accuracy and exactness guarantee (docs/conventions.md)"
#endif

// The parts of -ffast-math, one by one, where the compiler reveals them (GCC defines a macro for
// each; Clang only for -ffinite-math-only): each breaks a documented result, so each is refused.
// Flags no macro reveals are listed in docs/conventions.md with what they break.
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ && !defined(ROTKIT_ALLOW_FAST_MATH)
// rotkit's poisoned (NaN) results and non-finite checks would disappear: bad input would become a
// wrong rotation. Fix: -fno-finite-math-only.
#error "rotkit: -ffinite-math-only (or -ffast-math) lets the compiler assume no NaN and no Inf (docs/conventions.md)"
#endif
#if defined(__NO_SIGNED_ZEROS__) && !defined(ROTKIT_ALLOW_FAST_MATH)
// rotkit's results and exact quarter turns define the sign of zero (sin(-0) = -0). Fix: -fsigned-zeros.
#error "rotkit: -fno-signed-zeros (or -funsafe-math-optimizations) lets the compiler drop the sign of zero"
#endif
#if defined(__ASSOCIATIVE_MATH__) && !defined(ROTKIT_ALLOW_FAST_MATH)
// Reassociation destroys the error-free transformations of the kernels and their error bounds.
// Fix: -fno-associative-math.
#error "rotkit: -fassociative-math (or -funsafe-math-optimizations) lets the compiler reassociate sums"
#endif
#if defined(__RECIPROCAL_MATH__) && !defined(ROTKIT_ALLOW_FAST_MATH)
// Two roundings instead of one break the correctly rounded results. Fix: -fno-reciprocal-math.
#error "rotkit: -freciprocal-math (or -funsafe-math-optimizations) replaces x / y by x * (1 / y)"
#endif

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(ROTKIT_ALLOW_EXCESS_PRECISION)
// Excess precision in intermediate results breaks the error-free transformations.
// ROTKIT_ALLOW_EXCESS_PRECISION accepts it.
#error "rotkit: FLT_EVAL_METHOD != 0 (e.g. x87 code, -mfpmath=387): use SSE2/VFP arithmetic"
#endif

// No contraction, whatever the flags. Every rotkit product that feeds an addition is written
// detail::prod(a, b) (detail/fence.hpp), which neither GCC nor Clang fuses into a multiply-add under
// any -ffp-contract mode, so no flag is asked of the user and none is needed.
// ROTKIT_DETAIL_FAST_FMAF: the target has a float fused multiply-add in hardware (used by
// detail::fma_exact_product, which fuses only products it has proved exact). Internal.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMAF)
#define ROTKIT_DETAIL_FAST_FMAF 1
#endif

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "rotkit: float and double must be IEEE-754 binary32 and binary64");
static_assert(std::numeric_limits<float>::radix == 2 && std::numeric_limits<float>::digits == 24 &&
                  std::numeric_limits<double>::digits == 53,
              "rotkit: float and double must be IEEE-754 binary32 and binary64");

#endif  // ROTKIT_CONFIG_HPP
