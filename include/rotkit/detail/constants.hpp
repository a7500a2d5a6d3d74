// rotkit/detail/constants.hpp — the numeric constants of rotkit's kernels.
//
// Values marked "MPFR" were computed by tools/gen_constants (MPFR, 2048-bit working precision,
// one rounding to nearest; `tools/gen_constants/run.sh` prints them all) and are re-derived with
// MPFR by tests/constants_test.cpp. Each pair {hi, lo} is hi = RN(c), lo = RN(c - hi).
#ifndef ROTKIT_DETAIL_CONSTANTS_HPP
#define ROTKIT_DETAIL_CONSTANTS_HPP

#include <cstdint>

#include "double_word.hpp"

namespace rotkit::detail {

template <class T>
struct constants;

template <>
struct constants<double> {
  static constexpr dword<double> pi_2{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54};           // MPFR
  static constexpr dword<double> pi{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};             // MPFR
  static constexpr dword<double> pi_4{0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55};           // MPFR
  static constexpr dword<double> two_pi{0x1.921fb54442d18p+2, 0x1.1a62633145c07p-52};         // MPFR
  static constexpr dword<double> pi_180{0x1.1df46a2529d39p-6, 0x1.5c1d8becdd291p-62};         // MPFR
  static constexpr dword<double> pi_200{0x1.015bf9217271ap-6, -0x1.c9bf81089c7a5p-61};        // MPFR
  static constexpr dword<double> deg_per_rad{0x1.ca5dc1a63c1f8p+5, -0x1.1e7ab456405f9p-49};   // 180/pi, MPFR
  static constexpr dword<double> grad_per_rad{0x1.fd4bbab8b494cp+5, 0x1.1199fd79380f2p-50};   // 200/pi, MPFR
  static constexpr dword<double> turn_per_rad{0x1.45f306dc9c883p-3, -0x1.6b01ec5417056p-57};  // 1/(2pi), MPFR
  static constexpr double sqrt1_2 = 0x1.6a09e667f3bcdp-1;  // sqrt(2)/2 correctly rounded, MPFR
  static constexpr double sqrt3_2 = 0x1.bb67ae8584caap-1;  // sqrt(3)/2 correctly rounded, MPFR
  static constexpr dword<double> atan_half{0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56};  // atan(1/2), MPFR
  static constexpr dword<double> atan_3_2{0x1.f730bd281f69bp-1, 0x1.007887af0cbbdp-56};   // atan(3/2), MPFR
  static constexpr double two_over_pi = 0x1.45f306dc9c883p-1;                             // RN(2/pi), MPFR
  // Cody-Waite pieces of pi/2 (MPFR): three of 33 bits (truncated), then RN of the rest, so k*piece
  // is exact for |k| < 2^20 and the sum carries pi/2 to about 2^-157.
  static constexpr double cody_waite_limit = 0x1p20;  // |x| below it: k < 2^20
  static constexpr double cody_waite_pi_2[4] = {0x1.921fb544p+0, 0x1.0b4611a6p-34, 0x1.3198a2ep-69,
                                                0x1.b839a252049c1p-104};
};

template <>
struct constants<float> {
  static constexpr dword<float> pi_2{0x1.921fb6p+0f, -0x1.777a5cp-25f};         // MPFR
  static constexpr dword<float> pi{0x1.921fb6p+1f, -0x1.777a5cp-24f};           // MPFR
  static constexpr dword<float> pi_4{0x1.921fb6p-1f, -0x1.777a5cp-26f};         // MPFR
  static constexpr dword<float> two_pi{0x1.921fb6p+2f, -0x1.777a5cp-23f};       // MPFR
  static constexpr dword<float> pi_180{0x1.1df46ap-6f, 0x1.294e9cp-33f};        // MPFR
  static constexpr dword<float> pi_200{0x1.015bfap-6f, -0x1.bd1b1cp-31f};       // MPFR
  static constexpr dword<float> deg_per_rad{0x1.ca5dc2p+5f, -0x1.670f82p-21f};  // 180/pi, MPFR
  static constexpr dword<float> grad_per_rad{0x1.fd4bbap+5f, 0x1.71692ap-20f};  // 200/pi, MPFR
  static constexpr dword<float> turn_per_rad{0x1.45f306p-3f, 0x1.b9391p-28f};   // 1/(2pi), MPFR
  static constexpr float sqrt1_2 = 0x1.6a09e6p-1f;                              // MPFR
  static constexpr float sqrt3_2 = 0x1.bb67aep-1f;                              // MPFR
  static constexpr dword<float> atan_half{0x1.dac67p-2f, 0x1.586ed4p-28f};      // MPFR
  static constexpr dword<float> atan_3_2{0x1.f730bep-1f, -0x1.afc12cp-26f};     // MPFR
  static constexpr float two_over_pi = 0x1.45f306p-1f;                          // MPFR
  // (No Cody-Waite pieces: the float reduction has its own, in detail/reduce.hpp.)
};

// Bits of 2/pi after the binary point, 32 per limb, most significant first: limb j holds bits
// 32j+1 .. 32j+32. 40 limbs = 1280 bits: enough for Payne-Hanek reduction of every finite double
// (exponent <= 1023, plus 256 bits of window). MPFR; cross-checked by tests/constants_test.cpp.
inline constexpr std::uint32_t two_over_pi_bits[40] = {
    0xA2F9836Eu, 0x4E441529u, 0xFC2757D1u, 0xF534DDC0u, 0xDB629599u, 0x3C439041u, 0xFE5163ABu, 0xDEBBC561u,
    0xB7246E3Au, 0x424DD2E0u, 0x06492EEAu, 0x09D1921Cu, 0xFE1DEB1Cu, 0xB129A73Eu, 0xE88235F5u, 0x2EBB4484u,
    0xE99C7026u, 0xB45F7E41u, 0x3991D639u, 0x835339F4u, 0x9C845F8Bu, 0xBDF9283Bu, 0x1FF897FFu, 0xDE05980Fu,
    0xEF2F118Bu, 0x5A0A6D1Fu, 0x6D367ECFu, 0x27CB09B7u, 0x4F463F66u, 0x9E5FEA2Du, 0x7527BAC7u, 0xEBE5F17Bu,
    0x3D0739F7u, 0x8A5292EAu, 0x6BFB5FB1u, 0x1F8D5D08u, 0x56033046u, 0xFC7B6BABu, 0xF0CFBC20u, 0x9AF4361Du,
};

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_CONSTANTS_HPP
