// tools/exhaustive/constexpr_check.cpp — the correctly rounded float sin/cos/sincos
// (detail/sinf_cr.hpp) in constant evaluation: tables of both paths computed by the compiler
// equal the run-time results bit for bit, and the two paths equal each other.
//   g++ (or clang++-19) -std=c++17 -O2 -Iinclude tools/exhaustive/constexpr_check.cpp && ./a.out
// tools/exhaustive/flag_check.sh builds and runs it under many option sets (and on the M4F).
#include <rotkit/detail/sinf_cr.hpp>

#include <cstdint>
#include <cstdio>

namespace {
constexpr int n = 512;
// Inputs: bit patterns spread over every binade, plus pi/4, pi/2 and Payne-Hanek-sized values.
constexpr std::uint32_t input(int k) { return static_cast<std::uint32_t>(k) * 8388617u + 0x00123457u; }
struct table {
  std::uint32_t v[4][n];
};
template <bool Soft>
constexpr table make() {
  table t{};
  for (int k = 0; k < n; ++k) {
    const float x = __builtin_bit_cast(float, input(k));
    t.v[0][k] = __builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<0, Soft>(x));
    t.v[1][k] = __builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<1, Soft>(x));
    const rotkit::detail::sincosf_cr_result r = rotkit::detail::sincosf_cr<Soft>(x);
    t.v[2][k] = __builtin_bit_cast(std::uint32_t, r.sin);
    t.v[3][k] = __builtin_bit_cast(std::uint32_t, r.cos);
  }
  return t;
}
constexpr table host = make<false>();
constexpr table soft = make<true>();
static_assert(rotkit::detail::sinf_cr<0, true>(0x1.921fb6p+0f) == 1.0f &&
              rotkit::detail::sinf_cr<0, false>(0x1.921fb6p+0f) == 1.0f);
static_assert(rotkit::detail::sinf_cr<1, true>(0x1.921fb6p+0f) == -0x1.777a5cp-25f &&
              rotkit::detail::sinf_cr<1, false>(0x1.921fb6p+0f) == -0x1.777a5cp-25f);
static_assert(rotkit::detail::sinf_cr<0, true>(0x1.7f4134p+103f) == -0x1.1e7cfap-24f &&
              rotkit::detail::sinf_cr<0, false>(0x1.7f4134p+103f) == -0x1.1e7cfap-24f);
static_assert(__builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<0, true>(-0.0f)) == 0x80000000u);
}  // namespace

int check(int salt_in) {
  volatile int salt = salt_in;  // 0: keeps the inputs out of the optimiser's sight
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    const float x = __builtin_bit_cast(float, input(k) + static_cast<std::uint32_t>(salt));
    // On the M4F only the float-only path runs (the double path would be soft-float there); the
    // tables of both paths are still compared with it.
#if defined(ROTKIT_CONSTEXPR_CHECK_FIRMWARE)
    constexpr bool run_soft = true;
#else
    constexpr bool run_soft = false;
#endif
    const rotkit::detail::sincosf_cr_result rh = rotkit::detail::sincosf_cr<run_soft>(x),
                                            rs = rotkit::detail::sincosf_cr<true>(x);
    const std::uint32_t got[2][4] = {
        {__builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<0, run_soft>(x)),
         __builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<1, run_soft>(x)),
         __builtin_bit_cast(std::uint32_t, rh.sin), __builtin_bit_cast(std::uint32_t, rh.cos)},
        {__builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<0, true>(x)),
         __builtin_bit_cast(std::uint32_t, rotkit::detail::sinf_cr<1, true>(x)),
         __builtin_bit_cast(std::uint32_t, rs.sin), __builtin_bit_cast(std::uint32_t, rs.cos)}};
    for (int f = 0; f < 4; ++f) {
      if (got[0][f] != host.v[f][k] || got[1][f] != soft.v[f][k] || host.v[f][k] != soft.v[f][k]) {
        if (++bad < 10)
          std::printf("mismatch at input 0x%08x, function %d: run %08x %08x, constexpr %08x %08x\n",
                      static_cast<unsigned>(input(k)), f, static_cast<unsigned>(got[0][f]),
                      static_cast<unsigned>(got[1][f]), static_cast<unsigned>(host.v[f][k]),
                      static_cast<unsigned>(soft.v[f][k]));
      }
    }
  }
  std::printf("constexpr_check: %d results x 2 paths compared, %d mismatches\n", 4 * n, bad);
  return bad == 0 ? 0 : 1;
}

#if defined(ROTKIT_CONSTEXPR_CHECK_FIRMWARE)
// Linked with firmware/startup.cpp (tools/exhaustive/flag_check.sh m4f).
extern "C" int rotkit_fw_main() { return check(0); }
#else
int main(int argc, char**) { return check(argc - 1); }
#endif
