// Compile time == run time, bit for bit: tables of results computed by the compiler (constexpr)
// are compared with the same calls made at run time on inputs the optimiser cannot see.
// 12,288 inputs in six tables (each table is one constant expression, so each stays inside the
// compilers' default constexpr budgets), covering the Cody-Waite and Payne-Hanek reductions,
// every finite double/float bit pattern class, and the exact degree path.
#include <rotkit/rotkit.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

#include "catch.hpp"
#include "mix64.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::same_bits;

constexpr std::size_t table_size = 2048;

enum class range { pi, big, bits, degrees };

template <class T>
constexpr T input(range r, std::size_t i) noexcept {
  // splitmix64's output function: constexpr, so the inputs are the same at compile and run time.
  const std::uint64_t u = rotkit_test::mix64(0x1234u + i * 7919u + static_cast<std::uint64_t>(r) * 104729u);
  const T unit = static_cast<T>(u >> 11) * static_cast<T>(0x1p-53);  // [0, 1)
  switch (r) {
    case range::pi: return (unit * T(2) - T(1)) * T(3.14159265);
    case range::big: return (unit * T(2) - T(1)) * T(1e5);
    case range::degrees: return (unit * T(2) - T(1)) * T(1e6);
    case range::bits:
    default: {
      rotkit::detail::bits_t<T> b = static_cast<rotkit::detail::bits_t<T>>(u);
      T x = rotkit::detail::from_bits<T>(b);
      if (!rotkit::detail::is_finite(x)) x = T(0.5);
      return x;
    }
  }
}

template <class T>
constexpr rotkit::sincos_result<T> evaluate(range r, std::size_t i) noexcept {
  const T x = input<T>(r, i);
  if (r == range::degrees) return rotkit::sincos(rotkit::degrees<T>{x});
  return rotkit::math::sincos(x);
}

template <class T, range R>
constexpr std::array<rotkit::sincos_result<T>, table_size> make_table() noexcept {
  std::array<rotkit::sincos_result<T>, table_size> t{};
  for (std::size_t i = 0; i < table_size; ++i) t[i] = evaluate<T>(R, i);
  return t;
}

constexpr auto d_pi = make_table<double, range::pi>();
constexpr auto d_big = make_table<double, range::big>();
constexpr auto d_bits = make_table<double, range::bits>();
constexpr auto d_deg = make_table<double, range::degrees>();
constexpr auto f_pi = make_table<float, range::pi>();
constexpr auto f_bits = make_table<float, range::bits>();

template <class T>
std::size_t mismatches(const std::array<rotkit::sincos_result<T>, table_size>& table, range r) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < table_size; ++i) {
    volatile std::size_t vi = i;  // keep the run-time path a run-time path
    const rotkit::sincos_result<T> rt = evaluate<T>(r, vi);
    if (!same_bits(rt.sin, table[i].sin) || !same_bits(rt.cos, table[i].cos)) ++bad;
    // the separate functions agree with sincos too
    const T x = input<T>(r, vi);
    if (r != range::degrees &&
        (!same_bits(rotkit::math::sin(x), table[i].sin) || !same_bits(rotkit::math::cos(x), table[i].cos)))
      ++bad;
  }
  return bad;
}

}  // namespace

TEST_CASE("determinism: constexpr sincos tables equal run-time results bit for bit", "[determinism][REQ-DET-1]") {
  CHECK(mismatches(d_pi, range::pi) == 0);
  CHECK(mismatches(d_big, range::big) == 0);
  CHECK(mismatches(d_bits, range::bits) == 0);
  CHECK(mismatches(d_deg, range::degrees) == 0);
  CHECK(mismatches(f_pi, range::pi) == 0);
  CHECK(mismatches(f_bits, range::bits) == 0);
}

TEST_CASE("determinism: sqrt and atan2 at compile time equal run time", "[determinism][REQ-DET-2]") {
  constexpr auto table = [] {
    std::array<double, 1024> t{};
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double a = input<double>(range::big, i), b = input<double>(range::pi, i);
      t[i] = rotkit::math::sqrt(a < 0 ? -a : a) + rotkit::math::atan2(a, b);
    }
    return t;
  }();
  std::size_t bad = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    volatile std::size_t vi = i;
    const double a = input<double>(range::big, vi), b = input<double>(range::pi, vi);
    const double v = rotkit::math::sqrt(a < 0 ? -a : a) + rotkit::math::atan2(a, b);
    if (!same_bits(v, table[i])) ++bad;
  }
  CHECK(bad == 0);
}
