// rotkit/detail/float_bits.hpp — bit-level access to float and double that works in constant
// expressions (C++17) and gives the same answer at run time.
//
// Why: rotkit computes at compile time exactly what it computes at run time, so classification,
// scaling by powers of two and the decomposition x = m * 2^e are done on the IEEE-754 bit
// pattern with integer arithmetic. __builtin_bit_cast is constexpr on GCC >= 11 and Clang >= 9 in
// every language mode (std::bit_cast needs C++20).
#ifndef ROTKIT_DETAIL_FLOAT_BITS_HPP
#define ROTKIT_DETAIL_FLOAT_BITS_HPP

#include <cstdint>
#include <type_traits>

#include "../config.hpp"

namespace rotkit::detail {

template <class T>
struct float_format;  // defined for float and double only

template <>
struct float_format<float> {
  using bits_type = std::uint32_t;
  static constexpr int digits = 24;  // significand bits, hidden bit included
  static constexpr int exponent_bias = 127;
  static constexpr int max_exponent = 127;  // of the leading bit, for normal numbers
  static constexpr int min_exponent = -126;
};

template <>
struct float_format<double> {
  using bits_type = std::uint64_t;
  static constexpr int digits = 53;
  static constexpr int exponent_bias = 1023;
  static constexpr int max_exponent = 1023;
  static constexpr int min_exponent = -1022;
};

template <class T>
inline constexpr bool is_supported_float_v = std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
using bits_t = typename float_format<T>::bits_type;

template <class T>
constexpr bits_t<T> to_bits(T x) noexcept {
  return __builtin_bit_cast(bits_t<T>, x);
}

template <class T>
constexpr T from_bits(bits_t<T> b) noexcept {
  return __builtin_bit_cast(T, b);
}

template <class T>
inline constexpr int fraction_bits = float_format<T>::digits - 1;

template <class T>
inline constexpr bits_t<T> sign_mask = bits_t<T>{1} << (sizeof(T) * 8 - 1);

// Every bit but the sign: bits(x) & abs_mask is bits(|x|) (one constant, not ~sign_mask per use).
template <class T>
inline constexpr bits_t<T> abs_mask = static_cast<bits_t<T>>(~sign_mask<T>);

template <class T>
inline constexpr bits_t<T> exponent_mask =
    static_cast<bits_t<T>>(~sign_mask<T> & ~((bits_t<T>{1} << fraction_bits<T>)-1));

template <class T>
inline constexpr bits_t<T> fraction_mask = (bits_t<T>{1} << fraction_bits<T>)-1;

template <class T>
constexpr bool is_nan(T x) noexcept {
  return (to_bits(x) & ~sign_mask<T>) > exponent_mask<T>;
}

template <class T>
constexpr bool is_inf(T x) noexcept {
  return (to_bits(x) & ~sign_mask<T>) == exponent_mask<T>;
}

template <class T>
constexpr bool is_finite(T x) noexcept {
  return (to_bits(x) & exponent_mask<T>) != exponent_mask<T>;
}

// Exact IEEE-754 equality, a == b (so -0 equals +0 and a NaN equals nothing), for the
// comparisons whose exactness is the point: zero tests, exact special angles, exact boundaries.
// Every intended floating-point == in rotkit's headers goes through this one function, so that
// -Wfloat-equal can flag any other (the compile checks fail on such a warning in include/rotkit,
// cmake/compile_check.cmake). Quiet comparison: raises no flag for quiet NaN operands.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
template <class T>
constexpr bool exactly_equal(T a, T b) noexcept {
  return a == b;
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

template <class T>
constexpr bool sign_bit(T x) noexcept {
  return (to_bits(x) & sign_mask<T>) != 0;
}

template <class T>
constexpr T abs(T x) noexcept {
  return from_bits<T>(static_cast<bits_t<T>>(to_bits(x) & ~sign_mask<T>));
}

template <class T>
constexpr T copysign(T magnitude, T sign) noexcept {
  return from_bits<T>(static_cast<bits_t<T>>((to_bits(magnitude) & ~sign_mask<T>) | (to_bits(sign) & sign_mask<T>)));
}

// The quiet bit of a NaN: the top fraction bit (IEEE 754-2019 6.2.1).
template <class T>
inline constexpr bits_t<T> quiet_bit = (bits_t<T>{1} << fraction_bits<T>) >> 1;

// A quiet NaN made from bits, so that producing it raises no floating-point exception.
template <class T>
constexpr T quiet_nan() noexcept {
  return from_bits<T>(static_cast<bits_t<T>>(exponent_mask<T> | quiet_bit<T>));
}

// A NaN x with its quiet bit set, from bits: sign and payload are kept, a signalling NaN becomes
// quiet (IEEE 754-2019 6.2: an operation on a signalling NaN delivers a quiet NaN), and no
// floating-point exception is raised. Precondition: is_nan(x). Example: quieted(sNaN) is the qNaN
// of the same payload; quieted(qNaN) is qNaN itself.
template <class T>
constexpr T quieted(T x) noexcept {
  return from_bits<T>(static_cast<bits_t<T>>(to_bits(x) | quiet_bit<T>));
}

// +Infinity made from bits (no division by zero, no exception).
template <class T>
constexpr T infinity() noexcept {
  return from_bits<T>(exponent_mask<T>);
}

// 2^e as T, for e in the normal range [min_exponent, max_exponent]. Exact.
template <class T>
constexpr T pow2(int e) noexcept {
  return from_bits<T>(
      static_cast<bits_t<T>>(static_cast<bits_t<T>>(e + float_format<T>::exponent_bias) << fraction_bits<T>));
}

// x * 2^e for any int e. Exact when the result is a normal number (the only way rotkit uses it);
// a result in the subnormal range may be rounded twice.
template <class T>
constexpr T scale2(T x, int e) noexcept {
  constexpr int hi = float_format<T>::max_exponent;
  constexpr int lo = float_format<T>::min_exponent;
  while (e > hi) {
    x *= pow2<T>(hi);
    e -= hi;
  }
  while (e < lo) {
    x *= pow2<T>(lo);
    e -= lo;
  }
  return ROTKIT_MUL(x, pow2<T>(e));
}

// |x| = m * 2^e with m an integer of exactly `digits` bits (leading bit set), for finite x != 0.
// Subnormals are normalised.
template <class T>
struct decomposed {
  std::uint64_t m;
  int e;
};

template <class T>
constexpr decomposed<T> decompose(T x) noexcept {
  const bits_t<T> b = to_bits(x);
  const int biased = static_cast<int>((b & exponent_mask<T>) >> fraction_bits<T>);
  std::uint64_t m = static_cast<std::uint64_t>(b & fraction_mask<T>);
  int e = 0;
  if (biased == 0) {  // subnormal: shift the leading bit up to the hidden-bit position
    e = float_format<T>::min_exponent - fraction_bits<T>;
    while ((m >> fraction_bits<T>) == 0) {
      m <<= 1;
      --e;
    }
  } else {
    m |= std::uint64_t{1} << fraction_bits<T>;
    e = biased - float_format<T>::exponent_bias - fraction_bits<T>;
  }
  return {m, e};
}

// Number of leading zero bits of a non-zero 64-bit value (portable, constexpr, no builtins).
constexpr int clz64(std::uint64_t v) noexcept {
  int n = 0;
  for (int shift = 32; shift > 0; shift >>= 1) {
    if ((v >> (64 - shift)) == 0) {
      n += shift;
      v <<= shift;
    }
  }
  return n;
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_FLOAT_BITS_HPP
