// rotkit/math/sqrt.hpp — correctly rounded square root and an overflow-free hypot, constexpr.
//
// sqrt is computed exactly in integers (digit-by-digit, two bits per step), then rounded once to
// nearest-even, so it is correctly rounded for every input and identical at compile time, at run
// time and to IEEE-754's sqrt. Because IEEE-754 requires the hardware square root to be correctly
// rounded too, the run-time path uses the instruction where the target has one (SSE2 sqrtsd/sqrtss,
// ARM VFP vsqrt), through inline assembly rather than __builtin_sqrt, which would keep a call to
// libm's sqrt for errno. Same bits either way; tests/trig_accuracy_test.cpp checks the run-time
// path against MPFR and static_tests/trig.cpp the compile-time one. hypot scales by a power of two (no spurious
// overflow or underflow) and sums the squares in double-word arithmetic, so its error stays below 1 ULP.
#ifndef ROTKIT_MATH_SQRT_HPP
#define ROTKIT_MATH_SQRT_HPP

#include "../config.hpp"

#include <cstdint>
#include <type_traits>

#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"

namespace rotkit {
namespace detail {

// The square-root instruction, for a finite x > 0, when the target has one. Returns false if not.
template <class T>
inline bool hardware_sqrt(T x, T& out) noexcept {
#if defined(__GNUC__) && (defined(__x86_64__) || (defined(__i386__) && defined(__SSE2__)))
  // In place, on a copy of x: "sqrtsd src, dst" writes only the low lane of dst and so waits
  // for dst's previous value; with dst = src that is x itself, not the register's last
  // contents (an output-only operand would make each call wait for an unrelated earlier result).
  out = x;
  if constexpr (std::is_same_v<T, double>) {
    __asm__("sqrtsd %0, %0" : "+x"(out));  // NOLINT(hicpp-no-assembler): see above
  } else {
    __asm__("sqrtss %0, %0" : "+x"(out));  // NOLINT(hicpp-no-assembler): see above
  }
  return true;
#elif defined(__GNUC__) && defined(__ARM_FP) && !defined(__aarch64__)
  if constexpr (std::is_same_v<T, float>) {
#if (__ARM_FP & 4) != 0
    __asm__("vsqrt.f32 %0, %1" : "=t"(out) : "t"(x));
    return true;
#endif
  } else {
#if (__ARM_FP & 8) != 0
    __asm__("vsqrt.f64 %P0, %P1" : "=w"(out) : "w"(x));
    return true;
#endif
  }
  return false;
#elif defined(__GNUC__) && defined(__aarch64__)
  if constexpr (std::is_same_v<T, double>) {
    __asm__("fsqrt %d0, %d1" : "=w"(out) : "w"(x));
  } else {
    __asm__("fsqrt %s0, %s1" : "=w"(out) : "w"(x));
  }
  return true;
#else
  (void)x;
  (void)out;
  return false;
#endif
}

// The integer square root for a finite x > 0, correctly rounded: what constant evaluation uses,
// and what run time uses on targets without a square-root instruction (also tested at run time
// against the instruction, tests/sqrt_paths_test.cpp).
template <class T>
constexpr T sqrt_integer(T x) noexcept {
  constexpr int P = float_format<T>::digits;
  const decomposed<T> d = decompose(x);  // x = m * 2^e, 2^(P-1) <= m < 2^P
  // R = m * 2^t with R in [2^(2P), 2^(2P+2)) and e - t even, so sqrt(R) has P + 1 bits.
  const int t = ((d.e - (P + 1)) % 2 == 0) ? P + 1 : P + 2;
  // Digit-by-digit square root of R = m * 2^t. R's bits come from m (pairs aligned at t, even
  // or odd) followed by zeros; the remainder never exceeds 2*root + 1 < 2^(P+3).
  std::uint64_t root = 0;
  std::uint64_t rem = 0;
  const int total_pairs = P + 1;  // R < 2^(2P+2)
  for (int i = total_pairs - 1; i >= 0; --i) {
    // bits 2i+1 and 2i of R = bits (2i+1-t) and (2i-t) of m
    const int lo_bit = 2 * i - t;
    std::uint64_t pair = 0;
    if (lo_bit + 1 >= 0) {
      const std::uint64_t b1 = (d.m >> (lo_bit + 1)) & 1u;
      const std::uint64_t b0 = lo_bit >= 0 ? ((d.m >> lo_bit) & 1u) : 0u;
      pair = (b1 << 1) | b0;
    }
    rem = (rem << 2) | pair;
    const std::uint64_t trial = (root << 2) | 1u;
    if (rem >= trial) {
      rem -= trial;
      root = (root << 1) | 1u;
    } else {
      root <<= 1;
    }
  }
  // root has P + 1 bits: P significand bits and one rounding bit; rem != 0 is the sticky bit.
  std::uint64_t sig = root >> 1;
  const bool round_bit = (root & 1u) != 0;
  const bool sticky = rem != 0;
  if (round_bit && (sticky || (sig & 1u) != 0)) ++sig;  // sig may become 2^P: still exact in T
  return scale2(static_cast<T>(sig), (d.e - t) / 2 + 1);
}

}  // namespace detail

namespace math {

/// Correctly rounded sqrt(x). sqrt(-0) = -0, sqrt(+Inf) = +Inf, x < 0 or NaN gives NaN.
/// Example: `static_assert(rotkit::math::sqrt(2.0) * rotkit::math::sqrt(2.0) == 2.0000000000000004);`
template <class T>
constexpr T sqrt(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sqrt takes float or double");
  if (detail::is_nan(x)) return x;
  if (detail::exactly_equal(x, T(0))) return x;  // keeps the sign of zero
  if (x < T(0)) return detail::quiet_nan<T>();
  if (detail::is_inf(x)) return x;
  if (!__builtin_is_constant_evaluated()) {
    T hw = T(0);
    if (detail::hardware_sqrt(x, hw)) return hw;
  }
  return detail::sqrt_integer(x);
}

/// sqrt(x^2 + y^2) without undue overflow or underflow, below 1 ULP.
/// hypot(+-Inf, y) = +Inf even if y is NaN (C Annex F); otherwise NaN in gives NaN out.
template <class T>
constexpr T hypot(T x, T y) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::hypot takes float or double");
  if (detail::is_inf(x) || detail::is_inf(y)) return detail::infinity<T>();
  if (detail::is_nan(x)) return x;  // no arithmetic on NaN: Clang rejects it in constant evaluation
  if (detail::is_nan(y)) return y;
  T a = detail::abs(x);
  T b = detail::abs(y);
  if (a < b) {
    const T tmp = a;
    a = b;
    b = tmp;
  }
  if (detail::exactly_equal(b, T(0))) return a;
  // Scale so that a is near 1: a * 2^-k in [1, 2). Squares then neither overflow nor underflow
  // for b/a >= 2^-(digits+2); smaller b cannot change the rounded result.
  const int k = static_cast<int>(detail::decompose(a).e) + detail::float_format<T>::digits - 1;
  if (k - static_cast<int>(detail::decompose(b).e) - (detail::float_format<T>::digits - 1) >
      detail::float_format<T>::digits + 2)
    return a;
  const T as = detail::scale2(a, -k);
  const T bs = detail::scale2(b, -k);
  const detail::dword<T> a2 = detail::two_prod(as, as);
  const detail::dword<T> b2 = detail::two_prod(bs, bs);
  detail::dword<T> s = detail::two_sum(a2.hi, b2.hi);
  s = detail::fast_two_sum(s.hi, s.lo + a2.lo + b2.lo);
  // sqrt(s.hi + s.lo) ~ r + (s.hi - r^2 + s.lo) / (2r), with r^2 exact.
  const T r = sqrt(s.hi);
  const detail::dword<T> r2 = detail::two_prod(r, r);
  const T corr = ((s.hi - r2.hi) - r2.lo + s.lo) / (T(2) * r);  // no product feeds a sum
  return detail::scale2(r + corr, k);
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_SQRT_HPP
