// tests/mix64.hpp — splitmix64's output function, constexpr: the counter-based generator of the
// tests' fixed-seed inputs, the same at compile time and at run time (no other dependency, so
// that tests without MPFR can use it too).
#ifndef ROTKIT_TESTS_MIX64_HPP
#define ROTKIT_TESTS_MIX64_HPP

#include <cstdint>

namespace rotkit_test {

// splitmix64's output function (Steele, Lea, Flood 2014; its published constants).
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15u;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

}  // namespace rotkit_test

#endif  // ROTKIT_TESTS_MIX64_HPP
