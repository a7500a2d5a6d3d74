// static_tests/test_tools.h — the helpers shared by the compile-time suites (static_tests/*.cpp).
// Test-only; every function is constexpr and usable in a namespace-scope static_assert.
//
//   near(a, b, tol)    |a - b| <= tol, an ABSOLUTE tolerance, for double and element-wise for
//                      vec<double, N> and mat<double, R, C>. False when either side is NaN
//                      (every comparison with NaN is false). The caller always states tol.
//   same_bits(a, b)    the same bit pattern (float or double): -0 differs from +0, a NaN equals a
//                      NaN of the same payload. Independent of rotkit (__builtin_bit_cast).
//   bits_of(x)         the bit pattern of a float (as uint32) or double (as uint64).
//   ROTKIT_TEST_CALLABLE(name, fn)   defines a function object type `name` whose call with one
//                      argument x is fn(x), with fn(x) in its return type: std::is_invocable_v<name, X>
//                      is false, not an error, when fn(x) does not resolve or resolves to a deleted
//                      function (the detection idiom of the plain-number checks).
#ifndef ROTKIT_STATIC_TESTS_TEST_TOOLS_H
#define ROTKIT_STATIC_TESTS_TEST_TOOLS_H

#include <rotkit/mat.hpp>
#include <rotkit/vec.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace rotkit_test {

constexpr bool near(double a, double b, double tol) { return (a - b <= tol) && (b - a <= tol); }

template <std::size_t N>
constexpr bool near(const rotkit::vec<double, N>& a, const rotkit::vec<double, N>& b, double tol) {
  for (std::size_t i = 0; i < N; ++i)
    if (!near(a[i], b[i], tol)) return false;
  return true;
}

template <std::size_t R, std::size_t C>
constexpr bool near(const rotkit::mat<double, R, C>& a, const rotkit::mat<double, R, C>& b, double tol) {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (!near(a(i, j), b(i, j), tol)) return false;
  return true;
}

template <class T>
constexpr auto bits_of(T v) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  if constexpr (sizeof(T) == 4) {
    return __builtin_bit_cast(std::uint32_t, v);
  } else {
    return __builtin_bit_cast(std::uint64_t, v);
  }
}

template <class T>
constexpr bool same_bits(T a, T b) noexcept {
  return bits_of(a) == bits_of(b);
}

}  // namespace rotkit_test

#define ROTKIT_TEST_CALLABLE(name, fn)                                 \
  struct name {                                                        \
    template <class X>                                                 \
    constexpr auto operator()(X x) const noexcept -> decltype(fn(x)) { \
      return fn(x);                                                    \
    }                                                                  \
  };

#endif  // ROTKIT_STATIC_TESTS_TEST_TOOLS_H
