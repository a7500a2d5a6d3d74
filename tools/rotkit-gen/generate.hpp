// rotkit-gen's table and header writer: the text of the header for parsed options.
#ifndef ROTKIT_GEN_GENERATE_HPP
#define ROTKIT_GEN_GENERATE_HPP

#include <cstdint>
#include <string>

#include "options.hpp"

namespace rotkit_gen {

/// The complete header for `o` (whose range and name parse_options has validated). Returns
/// false, with a message in `error`, only if an entry cannot be computed (rotkit could not decide
/// its rounding: no such case is known).
bool generate_header(const options& o, std::string& out, std::string& error);

/// FNV-1a, 32 bits (Fowler, Noll, Vo; offset basis 2166136261, prime 16777619, as published in
/// IETF draft-eastlake-fnv), continued over the low `bytes` bytes of `v`, least significant first.
/// Example: fnv1a_step(fnv1a_basis, 0x61, 1) == 0xe40c292c (FNV-1a of "a").
constexpr std::uint32_t fnv1a_step(std::uint32_t h, std::uint64_t v, int bytes) noexcept {
  for (int i = 0; i < bytes; ++i)
    h = (h ^ static_cast<std::uint32_t>((v >> (8 * i)) & 0xffu)) * std::uint32_t{16777619u};
  return h;
}
inline constexpr std::uint32_t fnv1a_basis = 2166136261u;
static_assert(fnv1a_step(fnv1a_basis, 0x61, 1) == 0xe40c292cu, "FNV-1a test vector (\"a\")");

}  // namespace rotkit_gen

#endif  // ROTKIT_GEN_GENERATE_HPP
