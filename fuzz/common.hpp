// fuzz/common.hpp — shared helpers of rotkit's libFuzzer targets (fuzz/*.cpp).
//
// Fuzz-only code: it may use <cstdio>, <cstring> and <cmath>, unlike the public headers. The
// targets decode IEEE-754 values from raw bytes (so NaN, Inf, subnormals and huge values all
// occur), check a documented property and, on a violation, print the input bits and stop with
// __builtin_trap(), which libFuzzer reports as a crash and saves as a reproducer
// (crash-<sha1>; rerun it with `<target> crash-<sha1>`).
#ifndef ROTKIT_FUZZ_COMMON_HPP
#define ROTKIT_FUZZ_COMMON_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

namespace rotkit_fuzz {

template <class T>
using bits_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

/// The IEEE encoding of x, widened for printing with %llx.
template <class T>
unsigned long long bits_of(T x) noexcept {
  bits_t<T> b{};
  std::memcpy(&b, &x, sizeof b);
  return static_cast<unsigned long long>(b);
}

template <class T>
T from_bits(bits_t<T> b) noexcept {
  T x{};
  std::memcpy(&x, &b, sizeof x);
  return x;
}

template <class T>
constexpr const char* type_name() noexcept {
  return std::is_same_v<T, float> ? "float" : "double";
}

/// Hex digits of T's encoding (8 or 16), for "%0*llx".
template <class T>
constexpr int hex_width() noexcept {
  return static_cast<int>(2 * sizeof(T));
}

/// Same encoding, or both NaN (payloads may differ).
template <class T>
bool same_or_both_nan(T a, T b) noexcept {
  return bits_of(a) == bits_of(b) || (std::isnan(a) && std::isnan(b));
}

/// Reads the fuzzer's bytes front to back; past the end it yields zero bytes, so every input,
/// however short, decodes to something.
class reader {
 public:
  reader(const std::uint8_t* data, std::size_t size) noexcept : d_(data), n_(size) {}

  template <class U>
  U take() noexcept {
    static_assert(std::is_trivially_copyable_v<U>, "raw bytes only");
    unsigned char b[sizeof(U)] = {};
    for (std::size_t k = 0; k < sizeof(U) && i_ < n_; ++k) b[k] = d_[i_++];
    U v{};
    std::memcpy(&v, b, sizeof(U));
    return v;
  }
  std::uint8_t byte() noexcept { return take<std::uint8_t>(); }
  bool empty() const noexcept { return i_ >= n_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t i_ = 0;
};

/// How a value of T is made from the bytes. The raw bit pattern alone almost never lands near
/// the points where the library has special code (quarter turns, moderate magnitudes), so two
/// of the modes steer towards them.
enum class decode_mode : unsigned { raw = 0, moderate = 1, near_multiple = 2 };
inline constexpr unsigned decode_modes = 3;

/// A value of T from the bytes:
///   raw            the bit pattern itself: every float/double, NaN, Inf and subnormals included;
///   moderate       sign and fraction from the bits, exponent folded into [-40, 40];
///   near_multiple  k * step (k a signed integer below 2^30, 2^20 for float), then moved by
///                  -8..+7 ULP (std::nextafter), to reach the neighbours of quarter turns.
template <class T>
T decode(reader& r, decode_mode mode, T step) noexcept {
  using B = bits_t<T>;
  const B raw = r.take<B>();
  switch (mode) {
    case decode_mode::raw: return from_bits<T>(raw);
    case decode_mode::moderate: {
      constexpr int frac = std::is_same_v<T, float> ? 23 : 52;
      constexpr int bias = std::is_same_v<T, float> ? 127 : 1023;
      constexpr B exp_mask =
          static_cast<B>(static_cast<B>(static_cast<B>(B{1} << (8 * sizeof(B) - 1 - frac)) - 1u) << frac);
      const B sign_frac = static_cast<B>(raw & static_cast<B>(~exp_mask));
      const B e = static_cast<B>(bias - 40 + static_cast<int>((raw >> frac) % 81u));
      return from_bits<T>(sign_frac | (e << frac));
    }
    case decode_mode::near_multiple: {
      constexpr std::uint32_t k_mask = std::is_same_v<T, float> ? (1u << 20) - 1 : (1u << 30) - 1;
      const auto low = static_cast<std::uint32_t>(raw);
      const std::int64_t k = static_cast<std::int64_t>(low & k_mask) * ((low >> 31) != 0 ? -1 : 1);
      T x = static_cast<T>(k) * step;
      const int ulps = static_cast<int>(r.byte() & 15u) - 8;
      const T toward = ulps < 0 ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
      for (int i = 0; i < (ulps < 0 ? -ulps : ulps); ++i) x = std::nextafter(x, toward);
      return x;
    }
  }
  return from_bits<T>(raw);
}

/// Verbose mode (ROTKIT_FUZZ_VERBOSE=1): targets print the largest errors seen as they grow.
inline bool verbose() noexcept {
  static const bool v = [] {
    const char* e = std::getenv("ROTKIT_FUZZ_VERBOSE");
    return e != nullptr && e[0] == '1';
  }();
  return v;
}

}  // namespace rotkit_fuzz

#endif  // ROTKIT_FUZZ_COMMON_HPP
