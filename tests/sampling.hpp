// tests/sampling.hpp — the fixed-seed sampling and reporting helpers shared by the MPFR accuracy
// tests (trig_accuracy_test.cpp, inverse_trig_test.cpp). Counter-based, so every run and every
// machine draws the same inputs; each test file keeps its own seed.
#ifndef ROTKIT_TESTS_SAMPLING_HPP
#define ROTKIT_TESTS_SAMPLING_HPP

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "mix64.hpp"
#include "mpfr_oracle.hpp"

namespace rotkit_test {

// One independent stream per (seed, stream) pair.
class rng {
 public:
  rng(std::uint64_t seed, std::uint64_t stream) noexcept : state_(mix64(seed ^ mix64(stream))) {}
  std::uint64_t next() noexcept {
    state_ += 0x9e3779b97f4a7c15u;
    return mix64(state_);
  }
  // Uniform on [0, 1) with 53 random bits.
  double unit() noexcept { return static_cast<double>(next() >> 11) * 0x1p-53; }

 private:
  std::uint64_t state_;
};

// rng with a file's fixed seed: `using rng = rotkit_test::seeded_rng<seed>;` gives rng(stream).
template <std::uint64_t Seed>
struct seeded_rng : rng {
  explicit seeded_rng(std::uint64_t stream) noexcept : rng(Seed, stream) {}
};

// The float (low 32 bits) or double whose bit pattern is b.
template <class T>
T bits_to(std::uint64_t b) noexcept {
  T r;
  if constexpr (std::is_same_v<T, float>) {
    const auto u = static_cast<std::uint32_t>(b);
    std::memcpy(&r, &u, sizeof r);
  } else {
    std::memcpy(&r, &b, sizeof r);
  }
  return r;
}

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// The largest error seen, and where.
struct worst {
  double err = -1;
  std::string where;
  void update(double e, const std::string& what) {
    if (e > err) {
      err = e;
      where = what;
    }
  }
};

template <class T>
std::string describe(const char* fn, T x, T got, mpfr_srcptr exact) {
  return std::string(fn) + "(" + hex(static_cast<double>(x)) + ") = " + hex(static_cast<double>(got)) +
         ", RN(exact) = " + hex(static_cast<double>(round_to<T>(exact)));
}

}  // namespace rotkit_test

#endif  // ROTKIT_TESTS_SAMPLING_HPP
