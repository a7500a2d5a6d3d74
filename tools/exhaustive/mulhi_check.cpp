// tools/exhaustive/mulhi_check.cpp — the 32-bit form of sinf_cr_mulhi (the one a 32-bit core
// compiles) against a 128-bit product, on 2^30 random pairs and the edge values (0, 1, 2^32 - 1,
// 2^32, 2^63, 2^64 - 1 and their neighbours, pairwise).
//   g++ -std=c++17 -O2 -Iinclude -DROTKIT_DETAIL_SINF_CR_NO_INT128 tools/exhaustive/mulhi_check.cpp && ./a.out
#include <rotkit/detail/sinf_cr.hpp>

#include <cstdint>
#include <cstdio>

#if defined(ROTKIT_DETAIL_SINF_CR_INT128) || !defined(__SIZEOF_INT128__)
#error "build with -DROTKIT_DETAIL_SINF_CR_NO_INT128 on a host with unsigned __int128"
#endif

namespace {
__extension__ typedef unsigned __int128 u128;
std::uint64_t ref(std::uint64_t a, std::uint64_t b) {
  return static_cast<std::uint64_t>((static_cast<u128>(a) * b) >> 64);
}
std::uint64_t mix(std::uint64_t& s) {
  s += 0x9e3779b97f4a7c15u;
  std::uint64_t z = s;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}
}  // namespace

int main() {
  std::uint64_t bad = 0, n = 0, s = 1;
  const std::uint64_t edges[] = {0u,
                                 1u,
                                 2u,
                                 0xffffffffu,
                                 0x100000000u,
                                 0x100000001u,
                                 0x7fffffffffffffffu,
                                 0x8000000000000000u,
                                 0xfffffffeffffffffu,
                                 0xffffffff00000000u,
                                 0xfffffffffffffffeu,
                                 0xffffffffffffffffu};
  for (std::uint64_t a : edges)
    for (std::uint64_t b : edges) bad += rotkit::detail::sinf_cr_mulhi(a, b) != ref(a, b), ++n;
  for (std::uint64_t k = 0; k < (std::uint64_t{1} << 30); ++k) {
    std::uint64_t a = mix(s), b = mix(s);
    if ((k & 3) == 1) a >>= (b & 63);  // small operands too
    if ((k & 3) == 2) b |= 0xffffffff00000000u;
    bad += rotkit::detail::sinf_cr_mulhi(a, b) != ref(a, b), ++n;
  }
  std::printf("mulhi_check: %llu pairs, %llu differ\n", static_cast<unsigned long long>(n),
              static_cast<unsigned long long>(bad));
  return bad == 0 ? 0 : 1;
}
