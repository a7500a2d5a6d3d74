// rotkit/detail/double_word.hpp — error-free transformations (Knuth's TwoSum, Dekker's
// FastTwoSum and TwoProduct with Veltkamp splitting) and the unevaluated-sum type built on them.
//
// Why not fma: std::fma is not constexpr before C++23, Clang does not fold it, and a float-only
// FPU emulates double fma in software. Dekker's product needs only +, -, * in T, and is exact
// under round-to-nearest when no intermediate overflows or underflows. That needs the no-contraction
// guarantee of config.hpp: an FMA contraction inside these functions would change their results.
#ifndef ROTKIT_DETAIL_DOUBLE_WORD_HPP
#define ROTKIT_DETAIL_DOUBLE_WORD_HPP

#include "float_bits.hpp"

namespace rotkit::detail {

// hi + lo with |lo| <= ulp(hi)/2: a number carried to about twice T's precision.
template <class T>
struct dword {
  T hi;
  T lo;
};

// RN(a * b + c) where the caller has proved the product a * b exact (representable in float):
// then one rounding of a * b + c and the unfused RN(RN(a * b) + c) are the same operation, so the
// fused instruction is taken where the target has one in hardware (x86-64 with FMA, the
// Cortex-M4F's VFMA.F32, GCC's __FP_FAST_FMAF elsewhere) and the bits do not depend on it, nor on
// constant evaluation, which takes the unfused form. Never used for a product that rounds.
constexpr float fma_exact_product(float a, float b, float c) noexcept {
#if defined(ROTKIT_DETAIL_FAST_FMAF)  // config.hpp
  if (!__builtin_is_constant_evaluated()) return __builtin_fmaf(a, b, c);
#endif
  return ROTKIT_MUL(a, b) + c;
}

// a + b = s + e exactly, for any finite a, b.
template <class T>
constexpr dword<T> two_sum(T a, T b) noexcept {
  const T s = a + b;
  const T bb = s - a;
  const T e = (a - (s - bb)) + (b - bb);
  return {s, e};
}

// a + b = s + e exactly, when |a| >= |b| (or a == 0).
template <class T>
constexpr dword<T> fast_two_sum(T a, T b) noexcept {
  const T s = a + b;
  const T e = b - (s - a);
  return {s, e};
}

// Veltkamp's split: a = hi + lo, each half fitting in ceil(digits/2) bits.
template <class T>
constexpr dword<T> split(T a) noexcept {
  constexpr T factor = static_cast<T>((std::uint64_t{1} << ((float_format<T>::digits + 1) / 2)) + 1);
  const T c = ROTKIT_MUL(factor, a);
  const T hi = c - (c - a);
  return {hi, a - hi};
}

// a * b = p + e exactly (Dekker), barring overflow and underflow.
template <class T>
constexpr dword<T> two_prod(T a, T b) noexcept {
  const T p = ROTKIT_MUL(a, b);
  const dword<T> as = split(a);
  const dword<T> bs = split(b);
  const T e =
      ((ROTKIT_MUL(as.hi, bs.hi) - p) + ROTKIT_MUL(as.hi, bs.lo) + ROTKIT_MUL(as.lo, bs.hi)) + ROTKIT_MUL(as.lo, bs.lo);
  return {p, e};
}

// (x.hi + x.lo) * (c.hi + c.lo), renormalised; relative error about 2^(-2*digits+2).
template <class T>
constexpr dword<T> mul(dword<T> x, dword<T> c) noexcept {
  dword<T> p = two_prod(x.hi, c.hi);
  p.lo += ROTKIT_MUL(x.hi, c.lo) + ROTKIT_MUL(x.lo, c.hi);
  return fast_two_sum(p.hi, p.lo);
}

// a * (c.hi + c.lo) for a plain a.
template <class T>
constexpr dword<T> mul(T a, dword<T> c) noexcept {
  dword<T> p = two_prod(a, c.hi);
  p.lo += ROTKIT_MUL(a, c.lo);
  return fast_two_sum(p.hi, p.lo);
}

// RN((v.hi + v.lo) * 2^e) for a normalised pair, rounded once even when the result is subnormal
// (scaling v.hi alone would round it a second time there and lose v.lo).
// A result beyond the largest finite T is +-Inf, made from the bits: the scaling would overflow
// (FE_OVERFLOW at run time; GCC rejects the overflowing product in constant evaluation with a
// message that names nothing, Clang gives Inf), so the callers can report it by name (angle.hpp:
// angle_error_conversion_overflows). v.hi has P significant bits, so v.hi * 2^e is representable
// exactly when its leading bit stays at or below max_exponent, and overflows otherwise.
template <class T>
constexpr T scale_rounded(dword<T> v, int e) noexcept {
  if (e > 0 && !exactly_equal(v.hi, T(0)) &&
      decompose(v.hi).e + float_format<T>::digits - 1 + e > float_format<T>::max_exponent)
    return from_bits<T>(static_cast<bits_t<T>>((to_bits(v.hi) & sign_mask<T>) | exponent_mask<T>));
  const T h = scale2(v.hi, e);
  if (e >= 0 || !(abs(h) <= pow2<T>(float_format<T>::min_exponent))) return h;  // exact
  // h is v.hi rounded to the subnormal grid; d is what is left of v, in v's scale.
  const T d = (v.hi - scale2(h, -e)) + v.lo;
  const T half_ulp = scale2(T(0.5), float_format<T>::min_exponent - float_format<T>::digits + 1 - e);
  const T ulp = from_bits<T>(1);  // the smallest subnormal
  if (d > half_ulp) return h + ulp;
  if (d < -half_ulp) return h - ulp;
  return h;
}

// RN(a * (c.hi + c.lo)) for every finite a, without overflow in Dekker's split and without
// losing the error term in the subnormal range: |a| is first scaled by a power of two.
// a * 2^-e with e chosen so that Dekker's split and product of the result by a factor of
// magnitude below 2^(digits) neither overflow nor lose their error terms to underflow; e = 0 for
// the usual magnitudes. Finite nonzero a.
template <class T>
struct scaled {
  T value;
  int e;  // a = value * 2^e
};
template <class T>
constexpr scaled<T> scale_for_products(T a) noexcept {
  constexpr int D = float_format<T>::digits;
  if (abs(a) < pow2<T>(float_format<T>::min_exponent + 2 * D)) return {scale2(a, 3 * D + 10), -(3 * D + 10)};
  if (abs(a) > pow2<T>(float_format<T>::max_exponent - 2 * D)) return {scale2(a, -2 * D), 2 * D};
  return {a, 0};
}

template <class T>
constexpr T mul_rounded(T a, dword<T> c) noexcept {
  if (!is_finite(a) || exactly_equal(a, T(0))) return is_nan(a) ? a : ROTKIT_MUL(a, c.hi);
  const scaled<T> s = scale_for_products(a);
  return scale_rounded(mul(s.value, c), s.e);
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_DOUBLE_WORD_HPP
