// Every generated header's values against rotkit's constexpr tables, bit for bit.
//
// C++17 headers (inline constexpr arrays): static_assert on every entry (raw integers for Q15/Q31;
// values for float/double, and their bits too with C++20 std::bit_cast), and each header checks
// itself too (ROTKIT_GEN_VERIFY). C99 headers (static const arrays, not usable in constant
// expressions in C++): every entry's bits compared at run time with the same constexpr tables.
#define ROTKIT_GEN_VERIFY 1

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

#include <rotkit/lut.hpp>

#include "cos_double_37_range.h"
#include "cos_float_100_range.h"
#include "cos_q15_6_quarter.h"
#include "cos_q31_360.h"
#include "default.h"
#include "sin_double_2048.h"
#include "sin_float_256_quarter.h"
#include "sin_q15_1000.h"
#include "sin_q31_1.h"
#include "sincos_double_12_quarter.h"
#include "sincos_float_64.h"
#include "sincos_q15_4096.h"
#include "sincos_q31_1024.h"

#include "cos_double_37_range_cxx.hpp"
#include "cos_float_100_range_cxx.hpp"
#include "cos_q15_6_quarter_cxx.hpp"
#include "cos_q31_360_cxx.hpp"
#include "sin_float_256_quarter_cxx.hpp"
#include "sin_q15_1000_cxx.hpp"
#include "sin_q31_1_cxx.hpp"
#include "sincos_double_12_quarter_cxx.hpp"
#include "sincos_float_64_cxx.hpp"
#include "sincos_q15_4096_cxx.hpp"

int plain_cxx_check();  // cxx_plain.cpp

namespace {

namespace lut = rotkit::lut;
using rotkit::q15;
using rotkit::q31;

constexpr lut::turn_range eighth_range{1, 3, 8};
constexpr lut::turn_range sevenths_range{-3, 5, 7};

// The reference tables, computed by the compiler.
constexpr auto r_sincos_q15_256 = lut::sincos_table<q15, 256>();
constexpr auto r_sin_q15_1000 = lut::sin_table<q15, 1000>();
constexpr auto r_cos_q15_6_quarter = lut::cos_table<q15, 6>(lut::quarter_wave);
constexpr auto r_sincos_q15_4096 = lut::sincos_table<q15, 4096>();
constexpr auto r_sin_q31_1 = lut::sin_table<q31, 1>();
constexpr auto r_cos_q31_360 = lut::cos_table<q31, 360>();
constexpr auto r_sincos_q31_1024 = lut::sincos_table<q31, 1024>();
constexpr auto r_sin_float_256_quarter = lut::sin_table<float, 256>(lut::quarter_wave);
constexpr auto r_cos_float_100_range = lut::cos_table<float, 100>(eighth_range);
constexpr auto r_sincos_float_64 = lut::sincos_table<float, 64>();
constexpr auto r_sin_double_2048 = lut::sin_table<double, 2048>();
constexpr auto r_cos_double_37_range = lut::cos_table<double, 37>(sevenths_range);
constexpr auto r_sincos_double_12_quarter = lut::sincos_table<double, 12>(lut::quarter_wave);

// ---- compile time: the C++ headers ----
template <class V, class G>
constexpr bool same(V ref, G gen) noexcept {
  if constexpr (rotkit::is_fixed_v<V>) {
    return ref.raw() == gen;
  } else {
#if defined(__cpp_lib_bit_cast) && __cpp_lib_bit_cast >= 201806L
    return std::bit_cast<std::conditional_t<sizeof(V) == 4, std::uint32_t, std::uint64_t>>(ref) ==
           std::bit_cast<std::conditional_t<sizeof(G) == 4, std::uint32_t, std::uint64_t>>(gen);
#else
    return ref == gen;  // no -0 in either (lut.hpp makes every zero +0); run time compares bits
#endif
  }
}
template <class V, std::size_t N, class G>
constexpr bool all_same(const std::array<V, N>& ref, const G (&gen)[N]) noexcept {
  for (std::size_t k = 0; k < N; ++k)
    if (!same(ref[k], gen[k])) return false;
  return true;
}
template <class V, std::size_t N, class E>
constexpr bool all_same(const std::array<rotkit::sincos_result<V>, N>& ref, const E (&gen)[N]) noexcept {
  for (std::size_t k = 0; k < N; ++k)
    if (!same(ref[k].sin, gen[k].sin) || !same(ref[k].cos, gen[k].cos)) return false;
  return true;
}
static_assert(all_same(r_sin_q15_1000, gen_sin_q15_1000_cxx));
static_assert(all_same(r_cos_q15_6_quarter, gen_cos_q15_6_quarter_cxx));
static_assert(all_same(r_sincos_q15_4096, gen_sincos_q15_4096_cxx));
static_assert(all_same(r_sin_q31_1, gen_sin_q31_1_cxx));
static_assert(all_same(r_cos_q31_360, gen_cos_q31_360_cxx));
static_assert(all_same(r_sin_float_256_quarter, gen_sin_float_256_quarter_cxx));
static_assert(all_same(r_cos_float_100_range, gen_cos_float_100_range_cxx));
static_assert(all_same(r_sincos_float_64, gen_sincos_float_64_cxx));
static_assert(all_same(r_cos_double_37_range, gen_cos_double_37_range_cxx));
static_assert(all_same(r_sincos_double_12_quarter, gen_sincos_double_12_quarter_cxx));
// The run-time-N entry functions the generator uses, at compile time.
static_assert(lut::try_sin_entry<q15>(lut::full_turn, 1000, 123)->raw() == r_sin_q15_1000[123].raw());
static_assert(*lut::try_cos_entry<double>(sevenths_range, 37, 36) == r_cos_double_37_range[36]);
static_assert(!lut::try_sin_entry<float>(lut::full_turn, 0, 0) &&
              !lut::try_cos_entry<q31>(lut::turn_range{1, 1, 4}, 8, 0));

// ---- run time: the C headers, bit for bit ----
template <class T>
std::uint64_t bits(T v) {
  if constexpr (rotkit::is_fixed_v<T>) {
    return bits(v.raw());
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<std::uint64_t>(static_cast<std::make_unsigned_t<T>>(v));
  } else {
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> b{};
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
}

int failures = 0;
int compared = 0;

void check(const char* what, std::size_t k, std::uint64_t ref, std::uint64_t gen) {
  ++compared;
  if (ref != gen) {
    if (++failures <= 10)
      std::printf("MISMATCH %s[%zu]: rotkit 0x%llx, header 0x%llx\n", what, k, static_cast<unsigned long long>(ref),
                  static_cast<unsigned long long>(gen));
  }
}
template <class V, std::size_t N, class G>
void compare(const char* what, const std::array<V, N>& ref, const G (&gen)[N]) {
  for (std::size_t k = 0; k < N; ++k) check(what, k, bits(ref[k]), bits(gen[k]));
}
template <class V, std::size_t N, class E>
void compare(const char* what, const std::array<rotkit::sincos_result<V>, N>& ref, const E (&gen)[N]) {
  for (std::size_t k = 0; k < N; ++k) {
    check(what, k, bits(ref[k].sin), bits(gen[k].sin));
    check(what, k, bits(ref[k].cos), bits(gen[k].cos));
  }
}

}  // namespace

int main() {
  compare("default (rotkit_sincos_q15_256)", r_sincos_q15_256, rotkit_sincos_q15_256);
  compare("sin_q15_1000", r_sin_q15_1000, gen_sin_q15_1000);
  compare("cos_q15_6_quarter", r_cos_q15_6_quarter, gen_cos_q15_6_quarter);
  compare("sincos_q15_4096", r_sincos_q15_4096, gen_sincos_q15_4096);
  compare("sin_q31_1", r_sin_q31_1, gen_sin_q31_1);
  compare("cos_q31_360", r_cos_q31_360, gen_cos_q31_360);
  compare("sincos_q31_1024", r_sincos_q31_1024, gen_sincos_q31_1024);
  compare("sin_float_256_quarter", r_sin_float_256_quarter, gen_sin_float_256_quarter);
  compare("cos_float_100_range", r_cos_float_100_range, gen_cos_float_100_range);
  compare("sincos_float_64", r_sincos_float_64, gen_sincos_float_64);
  compare("sin_double_2048", r_sin_double_2048, gen_sin_double_2048);
  compare("cos_double_37_range", r_cos_double_37_range, gen_cos_double_37_range);
  compare("sincos_double_12_quarter", r_sincos_double_12_quarter, gen_sincos_double_12_quarter);
  // The C++ headers at run time too (their bits, which C++17 cannot compare at compile time for float).
  compare("sin_float_256_quarter_cxx", r_sin_float_256_quarter, gen_sin_float_256_quarter_cxx);
  compare("cos_float_100_range_cxx", r_cos_float_100_range, gen_cos_float_100_range_cxx);
  compare("sincos_float_64_cxx", r_sincos_float_64, gen_sincos_float_64_cxx);
  compare("cos_double_37_range_cxx", r_cos_double_37_range, gen_cos_double_37_range_cxx);
  compare("sincos_double_12_quarter_cxx", r_sincos_double_12_quarter, gen_sincos_double_12_quarter_cxx);
  if (ROTKIT_SINCOS_Q15_256_SIZE != 256 || ROTKIT_SINCOS_Q15_256_FRAC_BITS != 15) ++failures;
  failures += plain_cxx_check();
  std::printf("%d values compared with rotkit's constexpr tables, %d mismatches\n", compared, failures);
  return failures == 0 ? 0 : 1;
}
