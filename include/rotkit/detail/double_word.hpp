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
  const T c = factor * a;
  const T hi = c - (c - a);
  return {hi, a - hi};
}

// a * b = p + e exactly (Dekker), barring overflow and underflow.
template <class T>
constexpr dword<T> two_prod(T a, T b) noexcept {
  const T p = a * b;
  const dword<T> as = split(a);
  const dword<T> bs = split(b);
  const T e = ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo;
  return {p, e};
}

// (x.hi + x.lo) * (c.hi + c.lo), renormalised; relative error about 2^(-2*digits+2).
template <class T>
constexpr dword<T> mul(dword<T> x, dword<T> c) noexcept {
  dword<T> p = two_prod(x.hi, c.hi);
  p.lo += x.hi * c.lo + x.lo * c.hi;
  return fast_two_sum(p.hi, p.lo);
}

// a * (c.hi + c.lo) for a plain a.
template <class T>
constexpr dword<T> mul(T a, dword<T> c) noexcept {
  dword<T> p = two_prod(a, c.hi);
  p.lo += a * c.lo;
  return fast_two_sum(p.hi, p.lo);
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_DOUBLE_WORD_HPP
