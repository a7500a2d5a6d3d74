// Compile time == run time when the float kernels fuse their exact products.
// covers: REQ-DET-8
//
// detail::fma_exact_product takes the fused instruction at run time where the target has one, and
// the unfused product and sum in constant evaluation; the two are the same operation because the
// product is exact (detail/double_word.hpp). This file is built with -mfma (x86-64), so its run
// time takes the fused path, and compares the results with tables the compiler computed. Exit
// status: 0 pass, 1 mismatch, 77 (CTest: skipped) when the CPU has no FMA.
#include <rotkit/rotkit.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "../mix64.hpp"
#include "../test_tools.hpp"

#if !defined(__FMA__)
#error "fma_determinism.cpp must be compiled with FMA enabled (-mfma)"
#endif

namespace {

constexpr std::size_t table_size = 2048;

// Four ranges: within pi/4 and the Cody-Waite reduction below 2^6 ([-64, 64]), the Payne-Hanek
// reduction ([-1e5, 1e5] and every exponent), and every finite bit pattern class.
enum class range { small, medium, big, bits };

constexpr float input(range r, std::size_t i) noexcept {
  const std::uint64_t u = rotkit_test::mix64(0x5eedu + i * 7919u + static_cast<std::uint64_t>(r) * 104729u);
  const float unit = static_cast<float>(static_cast<std::uint32_t>(u >> 40)) * 0x1p-24f;  // [0, 1)
  switch (r) {
    case range::small: return (unit * 2.0f - 1.0f) * 64.0f;
    case range::medium: return (unit * 2.0f - 1.0f) * 1e5f;
    case range::big: {  // exponents 2^6 .. 2^127, random significand and sign
      const auto e = static_cast<std::uint32_t>(133u + (u >> 8) % 122u);
      return __builtin_bit_cast(float, (static_cast<std::uint32_t>(u) & 0x807fffffu) | (e << 23));
    }
    case range::bits:
    default: {
      const float x = __builtin_bit_cast(float, static_cast<std::uint32_t>(u));
      return rotkit::detail::is_finite(x) ? x : 0.5f;
    }
  }
}

struct results {
  float sin, cos, sincos_sin, sincos_cos, tan;
};

constexpr results evaluate(range r, std::size_t i) noexcept {
  const float x = input(r, i);
  const rotkit::sincos_result<float> sc = rotkit::math::sincos(x);
  return {rotkit::math::sin(x), rotkit::math::cos(x), sc.sin, sc.cos, rotkit::math::tan(x)};
}

template <range R>
constexpr std::array<results, table_size> make_table() noexcept {
  std::array<results, table_size> t{};
  for (std::size_t i = 0; i < table_size; ++i) t[i] = evaluate(R, i);
  return t;
}

constexpr auto t_small = make_table<range::small>();
constexpr auto t_medium = make_table<range::medium>();
constexpr auto t_big = make_table<range::big>();
constexpr auto t_bits = make_table<range::bits>();

using rotkit_test::same_bits;

std::size_t mismatches(const std::array<results, table_size>& table, range r, const char* name) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < table_size; ++i) {
    volatile std::size_t vi = i;  // keep the run-time path a run-time path
    const results got = evaluate(r, vi), want = table[i];
    if (!same_bits(got.sin, want.sin) || !same_bits(got.cos, want.cos) || !same_bits(got.sincos_sin, want.sincos_sin) ||
        !same_bits(got.sincos_cos, want.sincos_cos) || !same_bits(got.tan, want.tan)) {
      if (bad < 5) std::printf("mismatch (%s) at x = %a\n", name, static_cast<double>(input(r, i)));
      ++bad;
    }
  }
  return bad;
}

}  // namespace

int main() {
  if (!__builtin_cpu_supports("fma")) {
    std::puts("fma_determinism: this CPU has no FMA; skipped");
    return 77;
  }
  const std::size_t bad =
      mismatches(t_small, range::small, "|x| < 64") + mismatches(t_medium, range::medium, "|x| < 1e5") +
      mismatches(t_big, range::big, "2^6 .. 2^128") + mismatches(t_bits, range::bits, "bit patterns");
  std::printf("fma_determinism: %zu of %zu float inputs differ between fused run time and constant evaluation\n", bad,
              4 * table_size);
  return bad == 0 ? 0 : 1;
}
