// The run-time sqrt (the square-root instruction where the target has one) and the integer
// algorithm that constant evaluation uses must agree bit for bit: both are correctly rounded.
// Running the integer path at run time here also lets coverage see it.
#include <rotkit/math/sqrt.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::same_bits;
template <class T, class U>
T from_bits(U u) {
  T x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}
}  // namespace

TEST_CASE("sqrt: instruction and integer algorithm agree bit for bit", "[sqrt][REQ-DET-2]") {
  std::mt19937_64 gen(5);
  std::size_t bad = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t u = gen() & 0x7fffffffffffffffu;  // positive bit patterns
    const double x = from_bits<double>(u);
    if (!(x > 0) || x == std::numeric_limits<double>::infinity()) continue;
    if (!same_bits(rotkit::math::sqrt(x), rotkit::detail::sqrt_integer(x))) ++bad;
    const float f = from_bits<float>(static_cast<std::uint32_t>(u >> 33));
    if (!(f > 0) || f == std::numeric_limits<float>::infinity()) continue;
    if (!same_bits(rotkit::math::sqrt(f), rotkit::detail::sqrt_integer(f))) ++bad;
  }
  CHECK(bad == 0);
  CHECK(rotkit::detail::sqrt_integer(std::numeric_limits<double>::denorm_min()) == 0x1p-537);
  CHECK(rotkit::detail::sqrt_integer(std::numeric_limits<float>::max()) ==
        rotkit::math::sqrt(std::numeric_limits<float>::max()));
}
