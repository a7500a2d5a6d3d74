// tests/test_tools.hpp — the helpers shared by the run-time tests (tests/*.cpp), the fuzzers and the
// accuracy tool. No MPFR here (tests/mpfr_oracle.hpp has the reference values and ULP errors).
//
//   same_bits(a, b)   the same bit pattern: for float and double -0 differs from +0 and a NaN equals
//                     a NaN of the same payload; element by element for vec, mat and quaternion
//                     (compared in w, x, y, z order); the raw integers for fixed. Unlike ==.
//   same_bits_or_both_nan(a, b)   same_bits, or both NaN whatever their payloads and signs (for
//                     results whose NaN payload is not specified).
//   hex(x)            x (a float or double) as printf's %a, for messages.
//   opaque(v)         v through a volatile round trip, element by element for mat and quaternion.
//                     GCC folds calls of constexpr functions with constant arguments even at -O0, so
//                     a test of run-time code must hide its inputs from the optimiser.
//   max_abs_diff(a, b)   the largest |a_ij - b_ij| of two matrices, starting from 0 (a NaN
//                     difference is passed over: std::max(worst, NaN) is worst); for two vectors
//                     std::max({|a_0 - b_0|, ...}) (a NaN first difference is the result).
//   all_nan(m)        every element of the matrix m is NaN (the poisoned value of a rotation).
//   is_neg_zero(v), is_pos_zero(v)   v is -0 (+0): zero with the sign bit set (clear).
#ifndef ROTKIT_TESTS_TEST_TOOLS_HPP
#define ROTKIT_TESTS_TEST_TOOLS_HPP

#include <rotkit/fixed.hpp>
#include <rotkit/mat.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/vec.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

namespace rotkit_test {

/// Bit pattern equality of two numbers (distinguishes -0 from +0 and NaN payloads).
template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
inline bool same_bits(T a, T b) noexcept {
  unsigned char ba[sizeof(T)];
  unsigned char bb[sizeof(T)];
  std::memcpy(ba, &a, sizeof(T));
  std::memcpy(bb, &b, sizeof(T));
  return std::memcmp(ba, bb, sizeof(T)) == 0;
}

/// same_bits(a, b), or a and b both NaN (any payloads).
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
inline bool same_bits_or_both_nan(T a, T b) noexcept {
  return same_bits(a, b) || (std::isnan(a) && std::isnan(b));
}

/// Fixed point: the same raw integer.
template <class Int, int F>
inline bool same_bits(rotkit::fixed<Int, F> a, rotkit::fixed<Int, F> b) noexcept {
  return a.raw() == b.raw();
}

template <class T, std::size_t N>
inline bool same_bits(const rotkit::vec<T, N>& a, const rotkit::vec<T, N>& b) noexcept {
  for (std::size_t i = 0; i < N; ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

template <class T, std::size_t R, std::size_t C>
inline bool same_bits(const rotkit::mat<T, R, C>& a, const rotkit::mat<T, R, C>& b) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (!same_bits(a(i, j), b(i, j))) return false;
  return true;
}

template <class T>
inline bool same_bits(const rotkit::quaternion<T>& a, const rotkit::quaternion<T>& b) noexcept {
  const auto p = a.wxyz();
  const auto q = b.wxyz();
  for (std::size_t i = 0; i < 4; ++i)
    if (!same_bits(p[i], q[i])) return false;
  return true;
}

template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
inline std::string hex(T x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", static_cast<double>(x));
  return buf;
}

template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
inline T opaque(T v) {
  volatile T x = v;
  return x;
}

template <class T, std::size_t R, std::size_t C>
inline rotkit::mat<T, R, C> opaque(const rotkit::mat<T, R, C>& m) {
  rotkit::mat<T, R, C> r;
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) r(i, j) = opaque(m(i, j));
  return r;
}

/// The same four stored numbers, unchecked (a test may hide a non-unit or NaN quaternion too).
template <class T>
inline rotkit::quaternion<T> opaque(const rotkit::quaternion<T>& q) {
  return rotkit::detail::access::unchecked(opaque(q.w()), opaque(q.x()), opaque(q.y()), opaque(q.z()));
}

template <class T, std::size_t R, std::size_t C>
inline T max_abs_diff(const rotkit::mat<T, R, C>& a, const rotkit::mat<T, R, C>& b) {
  T worst = 0;
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) worst = std::max(worst, std::abs(a(i, j) - b(i, j)));
  return worst;
}

template <class T, std::size_t N>
inline T max_abs_diff(const rotkit::vec<T, N>& a, const rotkit::vec<T, N>& b) {
  T worst = std::abs(a[0] - b[0]);  // std::max({...}): the first of the largest, by <
  for (std::size_t i = 1; i < N; ++i)
    if (worst < std::abs(a[i] - b[i])) worst = std::abs(a[i] - b[i]);
  return worst;
}

template <class T, std::size_t R, std::size_t C>
inline bool all_nan(const rotkit::mat<T, R, C>& m) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (!std::isnan(m(i, j))) return false;
  return true;
}

template <class T>
inline bool is_neg_zero(T v) noexcept {
  return v == T(0) && std::signbit(v);
}

template <class T>
inline bool is_pos_zero(T v) noexcept {
  return v == T(0) && !std::signbit(v);
}

}  // namespace rotkit_test

#endif  // ROTKIT_TESTS_TEST_TOOLS_HPP
