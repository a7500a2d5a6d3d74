// rotkit/detail/fence.hpp — products that no compiler flag can fuse into a multiply-add.
//
// rotkit's results are defined as the unfused IEEE-754 operations written in its source: every
// product is rounded before it is added. GCC contracts a*b+c into a fused multiply-add by default
// (-ffp-contract=fast, the default of the GNU dialects), Clang within an expression by default
// (-ffp-contract=on) and anywhere with -ffp-contract=fast, wherever the target has the instruction
// (x86-64 with FMA, AArch64, the Cortex-M4F's VFMA.F32, ...). A contracted result differs from the
// unfused one in the last bit, and from constant evaluation, which never contracts. No predefined
// macro tells a header which mode is in force, so rotkit does not rely on the mode: every
// floating-point product whose result can reach an addition or subtraction (its own, or its
// caller's after inlining) is written ROTKIT_MUL(a, b), whose result the optimiser cannot see
// through. tools/contraction/sites.sh lists any product GCC still fuses, and the flag-matrix test
// (tests/flag_matrix) compares run-time results with constant evaluation under every flag set.
//
// How it holds on each compiler (docs/conventions.md, "Floating-point assumptions"): at run time
// the product passes through an empty asm statement that takes it and gives it back in a
// floating-point register. No instruction is emitted, but the value that comes out is opaque to
// the compiler, so neither Clang's front end (llvm.fmuladd under -ffp-contract=on), the optimisers
// (folding, SLP vectorisation) nor the back ends (fusion of a multiplication and an addition under
// -ffp-contract=fast) can fuse it with the addition it feeds; this holds inside inlined code, since
// the asm is part of the callee's body, not of its flags. In constant evaluation the asm is not
// reached (__builtin_is_constant_evaluated()) and the product is plain: constant evaluation never
// fuses. Targets where the type has no fused multiply-add in hardware need no fence (soft-float
// double on the Cortex-M4F: fusing needs the instruction); unknown targets get a memory operand,
// which holds everywhere at the cost of a store and a load.
// What does not hold, and why rotkit does not use it: `#pragma clang fp contract(off)` is ignored
// by Clang under -ffp-contract=fast (its back end then fuses any multiplication with an addition),
// and so is __arithmetic_fence; GCC does not implement `#pragma STDC FP_CONTRACT`, its
// `optimize("fp-contract=off")` attribute is lost when the function is inlined into a caller
// compiled with contraction, and its __builtin_assoc_barrier is dropped by the SLP vectoriser,
// which then fuses the vectorised products (seen with GCC 12 at -O2).
//
// They are macros, not functions, because a function call costs a statement or more of the
// compilers' constant-evaluation budgets (-fconstexpr-steps, -fconstexpr-ops-limit) per product,
// and constexpr tables of thousands of entries must fit those budgets: the conditional expression
// below costs no statement. Internal to rotkit: not part of its API.
//
// Cost at run time, on targets with FMA: no instruction where the value is in a register already,
// but the optimiser can no longer fold a product of constants it could see, nor vectorise across
// the fence (a rotation3 product by a vector is scalar code there).
#ifndef ROTKIT_DETAIL_FENCE_HPP
#define ROTKIT_DETAIL_FENCE_HPP

#include <type_traits>

namespace rotkit::detail {

#if defined(__GNUC__) || defined(__clang__)
// The run-time half of ROTKIT_FENCE. Not constexpr: an asm statement may not appear in a
// constexpr function before C++20.
// Types other than float and double (integers, rotkit's fixed-point types in vec and mat) are
// returned as they are: their arithmetic is exact or has no fused form.
template <class T>
inline T fence_at_run_time(T x) noexcept {
  if constexpr (!std::is_same_v<T, float> && !std::is_same_v<T, double>) {
    return x;
  } else {
#if defined(__x86_64__) || defined(__i386__)
    __asm__("" : "+x"(x));  // NOLINT(hicpp-no-assembler): an empty asm, see the header comment
#elif defined(__aarch64__)
    __asm__("" : "+w"(x));  // NOLINT(hicpp-no-assembler)
#elif defined(__arm__)
    if constexpr (sizeof(T) == 4) {
#if defined(__ARM_FP) && (__ARM_FP & 4)
      __asm__("" : "+t"(x));  // NOLINT(hicpp-no-assembler): single-precision VFP register
#endif
    } else {
#if defined(__ARM_FP) && (__ARM_FP & 8)
      __asm__("" : "+w"(x));  // NOLINT(hicpp-no-assembler): double-precision VFP register
#endif
    }
#elif defined(__riscv) && defined(__riscv_flen)
    if constexpr (sizeof(T) * 8 <= __riscv_flen) {
      __asm__("" : "+f"(x));  // NOLINT(hicpp-no-assembler)
    }
#else
    __asm__("" : "+m"(x));  // NOLINT(hicpp-no-assembler): any target, through memory
#endif
    return x;
  }
}
#endif

}  // namespace rotkit::detail

// ROTKIT_FENCE(x): x, as a value the optimiser cannot fuse into the operation that uses it.
// ROTKIT_MUL(a, b): RN(a * b), never fused with the addition or subtraction that uses it.
// Each argument is evaluated once.
// Only where the translation unit's target has a fused multiply-add can a product be fused, so
// only there is it fenced: x86 with FMA or FMA4 (-mfma, -march=haswell and later, x86-64-v3),
// 32-bit Arm with VFPv4 or later (__ARM_FEATURE_FMA: the Cortex-M4F, M7, A-profile), and every
// other architecture (AArch64, RISC-V with F, POWER, ...: all have the instruction, and an unknown
// one is assumed to). Plain x86-64 (SSE2) and Arm without an FMA-capable FPU (Cortex-M0+/M3,
// soft-float) keep their unfenced code, which the optimiser may vectorise: there, contraction is
// impossible. What the preprocessor cannot see: a function given FMA by a target attribute
// (`__attribute__((target("fma")))`, `target_clones`) in a translation unit compiled without it;
// rotkit code inlined there is not fenced unless ROTKIT_ALWAYS_FENCE is defined, which fences on
// every target (docs/conventions.md, "Contraction").
#if defined(ROTKIT_ALWAYS_FENCE)
#define ROTKIT_DETAIL_TARGET_FUSES 1
#elif defined(__x86_64__) || defined(__i386__)
#if defined(__FMA__) || defined(__FMA4__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
#define ROTKIT_DETAIL_TARGET_FUSES 1
#endif
#elif defined(__arm__) && !defined(__aarch64__)
#if defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
#define ROTKIT_DETAIL_TARGET_FUSES 1
#endif
#else
#define ROTKIT_DETAIL_TARGET_FUSES 1
#endif

// NOLINTBEGIN(cppcoreguidelines-macro-usage): macros, not functions, for the constant-evaluation
// budgets (above); used by every header, so not #undef'd.
#if (defined(__GNUC__) || defined(__clang__)) && defined(ROTKIT_DETAIL_TARGET_FUSES)
#define ROTKIT_FENCE(x) (__builtin_is_constant_evaluated() ? (x) : ::rotkit::detail::fence_at_run_time(x))
#else
#define ROTKIT_FENCE(x) (x)  // no FMA on the target, or a compiler that does not contract by default
#endif
#define ROTKIT_MUL(a, b) ROTKIT_FENCE((a) * (b))
// NOLINTEND(cppcoreguidelines-macro-usage)

#endif  // ROTKIT_DETAIL_FENCE_HPP
