// rotkit/math/sincos.hpp — sin, cos and sincos of a plain number in radians, for float and double.
//
// Pure C++, constexpr, the same code at compile time and at run time (no <cmath>, no builtins
// that Clang rejects in constant evaluation), so a table built by the compiler equals the values
// computed on the target bit for bit.
//
// Method: exact-to-double-word reduction x = q*pi/2 + r (detail/reduce.hpp), then a kernel on
// |r| <= pi/4 that also takes r's low word into account.
//
//   double: a table kernel (the method of accurate-table libraries, e.g. S. Gal's tables and
//     the IBM Accurate Mathematical Library in glibc; rotkit's own code and table). |r| is
//     rounded to the nearest node x_k = k/128, k = 0 .. 101, r = +-(x_k + d), |d| <= 1/256, and
//       sin(x_k + d) = S + S (cos d - 1) + C d + C (sin d - d),
//       cos(x_k + d) = C + C (cos d - 1) - S d - S (sin d - d),
//     with S = sin x_k, C = cos x_k stored as hi + lo, hi of 26 significant bits
//     (tools/gen_constants, MPFR; checked by tests/sincos_table_test.cpp). d is split as
//     dh + dl, dh of at most 27 bits, so that the leading correction C_hi * dh (S_hi * dh) is exact and
//     is added to S_hi (C_hi) without error (Dekker's FastTwoSum); everything else is a tail far
//     below the result's ULP: the only sizeable error is the final rounding. Polynomials in d are
//     Taylor's, to d^7 (sin d - d) and d^6 (cos d - 1): truncation below 2^-68 absolute.
//     Measured (docs/accuracy.md): max 0.5001 ULP, 99.999 % correctly rounded or better.
//   float: float arithmetic and 32-bit integer operations only (a float-only FPU never runs
//     software double). Reduction: below 2^6 a Cody-Waite reduction with one error-free step
//     (pieces of pi/2 on a 2^-24 grid, detail/reduce.hpp), above it Payne-Hanek in 64-bit
//     integer products; then Taylor coefficients 1/n! rounded to float, to r^9 (sin) and r^10
//     (cos), whose truncation is below the coefficients' own rounding; cos forms r^2 exactly
//     (split by a bit mask) so that 1 - r^2/2 loses nothing. Branch-light: the quadrant's sign
//     is a product by +-1, and sin, cos and sincos share the entry tests and polynomials. Sums
//     after exact products are fused where the target has FMA (detail::fma_exact_product), which
//     changes no bit.
//
// Constant-evaluation cost. Clang limits constant evaluation by statements executed
// (-fconstexpr-steps, 1,048,576 by default) and GCC by operations (-fconstexpr-ops-limit, 2^25),
// and a table of sincos values is one constant evaluation. The double path is therefore written
// with few statements (several declarators per declaration, no loops, bit tests instead of
// helper calls, one call per value) and few operations (a table over a turn costs GCC about 371
// operations and Clang 36.7 steps per entry, the table's loop included); docs/performance.md
// gives the largest tables that fit.
//
// Accuracy (measured against MPFR, see docs/accuracy.md and tests/trig_accuracy_test.cpp): below
// 1 ULP for every finite input in both types. Special values: sin(+-0) = +-0, cos(+-0) = 1,
// sin/cos(+-Inf) = NaN (a quiet NaN made from bits: no floating-point exception is raised), NaN
// in gives NaN out; sin of a tiny x returns x itself and cos 1, with no arithmetic (so no
// underflow is raised).
#ifndef ROTKIT_MATH_SINCOS_HPP
#define ROTKIT_MATH_SINCOS_HPP

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "../detail/constants.hpp"
#include "../detail/double_word.hpp"
#include "../detail/float_bits.hpp"
#include "../detail/reduce.hpp"

namespace rotkit {

// The pair returned by sincos(); `.sin` and `.cos` name the two results.
template <class T>
struct sincos_result {
  T sin;
  T cos;
};

namespace detail {

template <class T>
struct trig_coefficients;

template <>
struct trig_coefficients<double> {
  // Sun fdlibm 5.3, k_sin.c S1..S6 and k_cos.c C1..C6 (as hexadecimal literals; the decimal and
  // bit-pattern spellings in fdlibm's source agree with these): minimax on [-pi/4, pi/4]. No longer
  // used by sin/cos (the table kernel below is more accurate); kept for math/tan.hpp.
  static constexpr double sin[6] = {-0x1.5555555555549p-3, 0x1.111111110f8a6p-7,
                                    -0x1.a01a019c161d5p-13, 0x1.71de357b1fe7dp-19,
                                    -0x1.ae5e68a2b9cebp-26, 0x1.5d93a5acfd57cp-33};
  static constexpr double cos[6] = {0x1.555555555554cp-5, -0x1.6c16c16c15177p-10,
                                    0x1.a01a019cb1590p-16, -0x1.27e4f809c52adp-22,
                                    0x1.1ee9ebdb4b1c4p-29, -0x1.8fae9be8838d4p-37};
  // Taylor coefficients of the table kernel's polynomials in |d| <= 1/256 (+ rounding):
  // sin d - d = d^3 (s3 + d^2 (s5 + d^2 s7)), cos d - 1 = d^2 (c2 + d^2 (c4 + d^2 c6)); each
  // coefficient RN(1/n!) (c2 = -1/2 exact). The first omitted terms, d^9/9! and d^8/8!, are below
  // 2^-90 and 2^-79; the coefficients' own rounding (relative 2^-53) is below 2^-79 absolute.
  static constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0;
  static constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0;
  static constexpr double tiny = 0x1p-27;  // below it sin(r) rounds to r and cos(r) to 1
};

// sin and cos at the kernel's nodes x_k = k/128, k = 0 .. 101 (every |r| <= pi/4 + 2^-10 rounds
// to k <= 101), each value v as {hi, lo}: hi = v rounded to 26 significant bits, lo = RN(v - hi)
// (|v - hi - lo| is below 2^-80 |v|), and RN(v) itself (the kernel's small terms need v to 53
// bits; storing it saves an addition). Printed by tools/gen_constants/run.sh (MPFR, 2048 bits), re-derived by
// tests/sincos_table_test.cpp.
//
// |x| < 2^-27 <=> (bits(x) << 1) < (bits(2^-27) << 1): the shift drops the sign bit.
inline constexpr std::uint64_t trig_tiny_bits = __builtin_bit_cast(std::uint64_t, trig_coefficients<double>::tiny) << 1;

struct trig_node {
  double sin_hi, sin_lo, cos_hi, cos_lo, sin, cos;
};
inline constexpr std::size_t trig_node_count = 102;
inline constexpr trig_node trig_nodes[trig_node_count] = {
    {0x0p+0, 0x0p+0, 0x1p+0, 0x0p+0, 0x0p+0, 0x1p+0},  // 0
    {0x1.fffeaa8p-8, 0x1.57777743743a2p-35, 0x1.fffcp-1, 0x1.555527d28068p-33, 0x1.fffeaaaaeeeefp-8, 0x1.fffc000155552p-1},  // 1
    {0x1.fffaaa8p-7, 0x1.77776a76aa4e3p-34, 0x1.fffp-1, 0x1.55549f4a28a28p-29, 0x1.fffaaaaeeeed5p-7, 0x1.fff000155549fp-1},  // 2
    {0x1.7ff7p-6, 0x1.03325507bf8adp-34, 0x1.ffdc008p-1, -0x1.4008199464946p-29, 0x1.7ff7001033255p-6, 0x1.ffdc006bff7e6p-1},  // 3
    {0x1.ffeaabp-6, -0x1.11179173501bfp-34, 0x1.ffc0018p-1, -0x1.556c16a76a892p-28, 0x1.ffeaaaeeee86fp-6, 0x1.ffc00155527d3p-1},  // 4
    {0x1.3feb2bp-5, 0x1.2d45d529d8a84p-33, 0x1.ff9c038p-1, -0x1.f5ac22f33705ap-28, 0x1.3feb2b12d45d5p-5, 0x1.ff9c03414a7bap-1},  // 5
    {0x1.7fdc01p-5, 0x1.97dd454cc8417p-36, 0x1.ff70068p-1, 0x1.fefccf674c4aap-28, 0x1.7fdc01032fba9p-5, 0x1.ff7006bfdf99fp-1},  // 6
    {0x1.bfc6d78p-5, 0x1.61b6b031c9fap-35, 0x1.ff3c0c8p-1, 0x1.03a31290adb7cp-33, 0x1.bfc6d78586dacp-5, 0x1.ff3c0c8103a31p-1},  // 7
    {0x1.ffaaafp-5, -0x1.12b1254b45b4dp-33, 0x1.ff00158p-1, -0x1.5b059659af8f1p-28, 0x1.ffaaaeeed4edbp-5, 0x1.ff0015549f4d3p-1},  // 8
    {0x1.1fc344p-4, -0x1.3fba08be7a65dp-31, 0x1.febc22p-1, 0x1.5477cf85e4d25p-28, 0x1.1fc343d808befp-4, 0x1.febc222a8ef9fp-1},  // 9
    {0x1.3facb1p-4, 0x1.68baad4dbcdd6p-31, 0x1.fe7034p-1, 0x1.29ef6ee340bcdp-29, 0x1.3facb12d1755bp-4, 0x1.fe7034129ef6fp-1},  // 10
    {0x1.5f912p-4, -0x1.77a464a0309ep-31, 0x1.fe1c4cp-1, 0x1.e439f57ea5637p-28, 0x1.5f911fd10b737p-4, 0x1.fe1c4c3c873ebp-1},  // 11
    {0x1.7f701p-4, 0x1.92a8720d7e169p-31, 0x1.fdc06cp-1, -0x1.0328c96737ea5p-30, 0x1.7f701032550e4p-4, 0x1.fdc06bf7e6b9bp-1},  // 12
    {0x1.9f4903p-4, -0x1.5517035b2d25p-31, 0x1.fd5c948p-1, 0x1.a1effff68c4bap-28, 0x1.9f4902d55d1f9p-4, 0x1.fd5c94b43ep-1},  // 13
    {0x1.bf1b788p-4, -0x1.4be37142dcf7cp-31, 0x1.fcf0c8p-1, 0x1.d33623d47af0ep-34, 0x1.bf1b78568391dp-4, 0x1.fcf0c800e99b1p-1},  // 14
    {0x1.dee6f18p-4, -0x1.3e331a2a1f1c6p-32, 0x1.fc7d078p-1, 0x1.a3791083ae922p-30, 0x1.dee6f16c1cce6p-4, 0x1.fc7d078d1bc88p-1},  // 15
    {0x1.feaaefp-4, -0x1.7911ca35f9658p-32, 0x1.fc0155p-1, 0x1.3eade9b6d1e6ap-28, 0x1.feaaeee86ee36p-4, 0x1.fc015527d5bd3p-1},  // 16
    {0x1.0f3379p-3, -0x1.11471744f72f2p-30, 0x1.fb7db28p-1, 0x1.ff034aa43b5bfp-28, 0x1.0f3378ddd71d1p-3, 0x1.fb7db2bfe0695p-1},  // 17
    {0x1.1f0d3d8p-3, -0x1.40c5456ef950ap-33, 0x1.faf2228p-1, -0x1.c3b42d0a95671p-29, 0x1.1f0d3d7afceafp-3, 0x1.faf22263c4bd3p-1},  // 18
    {0x1.2ee286p-3, -0x1.b5477179343c1p-31, 0x1.fa5ea68p-1, -0x1.f1e486fdf64b2p-28, 0x1.2ee285e4ab88fp-3, 0x1.fa5ea641c36f2p-1},  // 19
    {0x1.3eb313p-3, -0x1.d14c9a5705333p-30, 0x1.f9c3408p-1, 0x1.3e621438b6d61p-28, 0x1.3eb312c5d66cbp-3, 0x1.f9c340a7cc428p-1},  // 20
    {0x1.4e7ea5p-3, -0x1.1d06c266b624dp-30, 0x1.f91ff4p-1, 0x1.ba6807417e059p-32, 0x1.4e7ea4dc5f27bp-3, 0x1.f91ff40374d01p-1},  // 21
    {0x1.5e44fdp-3, -0x1.7b64356f44306p-33, 0x1.f874c3p-1, -0x1.e1130a7194538p-29, 0x1.5e44fcfa126f3p-3, 0x1.f874c2e1eecf6p-1},  // 22
    {0x1.6e05dcp-3, 0x1.69352fff669d2p-33, 0x1.f7c1bp-1, -0x1.0021dc31eab79p-29, 0x1.6e05dc05a4d4cp-3, 0x1.f7c1afeffde24p-1},  // 23
    {0x1.7dc103p-3, -0x1.14352ba952bc7p-33, 0x1.f706bep-1, -0x1.84c791698c80cp-31, 0x1.7dc102fbaf2b5p-3, 0x1.f706bdf9ece1cp-1},  // 24
    {0x1.8d7633p-3, -0x1.0556bc483e899p-31, 0x1.f643fp-1, -0x1.47d532d29fea8p-29, 0x1.8d7632efaa944p-3, 0x1.f643efeb82acdp-1},  // 25
    {0x1.9d252dp-3, 0x1.9d86246710f6p-32, 0x1.f57949p-1, -0x1.804c3470e2f96p-28, 0x1.9d252d0cec312p-3, 0x1.f57948cff6797p-1},  // 26
    {0x1.accdb28p-3, 0x1.7a0764ccef895p-31, 0x1.f4a6ccp-1, -0x1.70e2c35d841e2p-28, 0x1.accdb297a0765p-3, 0x1.f4a6cbd1e3a79p-1},  // 27
    {0x1.bc6f85p-3, -0x1.239e6698f96a5p-31, 0x1.f3cc7cp-1, 0x1.d9e8b6f6f2e29p-28, 0x1.bc6f84edc6199p-3, 0x1.f3cc7c3b3d16ep-1},  // 28
    {0x1.cc0a658p-3, 0x1.0513453cb97b2p-32, 0x1.f2ea5d8p-1, -0x1.58002519def5p-30, 0x1.cc0a6588289a3p-3, 0x1.f2ea5d753ffedp-1},  // 29
    {0x1.db9e16p-3, -0x1.2968c132e20d7p-33, 0x1.f20073p-1, 0x1.0cc93e6e50106p-30, 0x1.db9e15fb5a5dp-3, 0x1.f20073086649fp-1},  // 30
    {0x1.eb2a58p-3, -0x1.d469750be06afp-33, 0x1.f10ec08p-1, 0x1.c5873b7641c9ep-29, 0x1.eb2a57f8ae5a3p-3, 0x1.f10ec09c5873bp-1},  // 31
    {0x1.faaeed8p-3, -0x1.867544a2bb10ap-30, 0x1.f0154ap-1, -0x1.0422bd161f0b3p-30, 0x1.faaeed4f31577p-3, 0x1.f01549f7deea1p-1},  // 32
    {0x1.0515ccp-2, -0x1.35d548cdc614fp-31, 0x1.ef1413p-1, 0x1.a5e4b6aaf27b9p-34, 0x1.0515cbf65155cp-2, 0x1.ef141300d2f26p-1},  // 33
    {0x1.0cd00dp-2, -0x1.0c9bca67ec283p-30, 0x1.ee0b1f8p-1, 0x1.e0788dfc805b9p-28, 0x1.0cd00cef36436p-2, 0x1.ee0b1fbc0f11cp-1},  // 34
    {0x1.14861a8p-2, 0x1.4a6ef564177e5p-29, 0x1.ecfa748p-1, -0x1.95082f855b429p-28, 0x1.14861aa94ddebp-2, 0x1.ecfa744d5efa1p-1},  // 35
    {0x1.1c37d68p-2, -0x1.9ca3c4d73f12p-29, 0x1.ebe215p-1, -0x1.1220b0817cf89p-30, 0x1.1c37d64c6b876p-2, 0x1.ebe214f76efa8p-1},  // 36
    {0x1.23e521p-2, 0x1.1aaf35ac3dff3p-30, 0x1.eac206p-1, 0x1.bbaf4f12c1d54p-29, 0x1.23e52111aaf36p-2, 0x1.eac2061bbaf4fp-1},  // 37
    {0x1.2b8ddc8p-2, -0x1.e0a5b06eaac76p-29, 0x1.e99a4cp-1, 0x1.d3e6c15bb369dp-28, 0x1.2b8ddc43eb49fp-2, 0x1.e99a4c3a7cd83p-1},  // 38
    {0x1.3331e98p-2, -0x1.fdb03c43e6929p-29, 0x1.e86aecp-1, -0x1.acac253634281p-30, 0x1.3331e94049f87p-2, 0x1.e86aebf29a9edp-1},  // 39
    {0x1.3ad1298p-2, -0x1.2c584ffefc2abp-31, 0x1.e733eap-1, 0x1.93d3fa6f5d32bp-33, 0x1.3ad129769d3d8p-2, 0x1.e733ea0193d4p-1},  // 40
    {0x1.426b7e8p-2, -0x1.6119697c271d6p-30, 0x1.e5f54b8p-1, -0x1.e48b17d029e06p-28, 0x1.426b7e69ee697p-2, 0x1.e5f54b436e9dp-1},  // 41
    {0x1.4a00c98p-2, 0x1.879e90304774dp-29, 0x1.e4af148p-1, 0x1.95224dd2e6bfap-28, 0x1.4a00c9b0f3d2p-2, 0x1.e4af14b2a449cp-1},  // 42
    {0x1.5190edp-2, -0x1.2eb10b2654755p-31, 0x1.e3614b8p-1, -0x1.7f295b24ef275p-29, 0x1.5190ecf68a77ap-2, 0x1.e3614b680d6a5p-1},  // 43
    {0x1.591bcap-2, -0x1.7429a341c5a2ap-32, 0x1.e20bf48p-1, 0x1.acd6c0f4cfa8ap-29, 0x1.591bc9fa2f597p-2, 0x1.e20bf49acd6c1p-1},  // 44
    {0x1.60a1428p-2, 0x1.0787751b1fd81p-30, 0x1.e0af158p-1, 0x1.01ede707fa39cp-28, 0x1.60a1429078775p-2, 0x1.e0af15a03dbcep-1},  // 45
    {0x1.6821388p-2, 0x1.1c6bfb44eedcp-29, 0x1.df4ab4p-1, -0x1.4278a278b62ap-29, 0x1.682138a38d7f7p-2, 0x1.df4ab3ebd875ep-1},  // 46
    {0x1.6f9b8ep-2, 0x1.9d012aa85782ap-29, 0x1.ddded5p-1, 0x1.e451abc2fe6e5p-30, 0x1.6f9b8e33a0255p-2, 0x1.ddded50f228d6p-1},  // 47
    {0x1.7710258p-2, -0x1.44def616ead73p-29, 0x1.dc6b7e8p-1, 0x1.ccac89052cd92p-28, 0x1.7710255764214p-2, 0x1.dc6b7eb995912p-1},  // 48
    {0x1.7e7eep-2, 0x1.e436a6c938865p-29, 0x1.daf0b68p-1, 0x1.c44741b4493c5p-28, 0x1.7e7ee03c86d4ep-2, 0x1.daf0b6b888e83p-1},  // 49
    {0x1.85e7a1p-2, 0x1.4134a4b1481d3p-29, 0x1.d96e83p-1, -0x1.1cac47004f215p-30, 0x1.85e7a12826949p-2, 0x1.d96e82f71a9dcp-1},  // 50
    {0x1.8d4a4a8p-2, -0x1.16cda15dafe8bp-31, 0x1.d7e4e98p-1, -0x1.e84b613b77035p-33, 0x1.8d4a4a774992fp-2, 0x1.d7e4e97e17b4ap-1},  // 51
    {0x1.94a6be8p-2, 0x1.f546c4a58c7bp-30, 0x1.d653f08p-1, -0x1.837f80bb11b22p-30, 0x1.94a6be9f546c5p-2, 0x1.d653f073e404p-1},  // 52
    {0x1.9bfcep-2, 0x1.740288213c734p-29, 0x1.d4bb9ep-1, 0x1.c619e07cd2edep-29, 0x1.9bfce02e8051p-2, 0x1.d4bb9e1c619ep-1},  // 53
    {0x1.a34c92p-2, -0x1.9d799b0d18872p-29, 0x1.d31bf9p-1, -0x1.3941fce19f22dp-28, 0x1.a34c91cc50ccap-2, 0x1.d31bf8d8d7c06p-1},  // 54
    {0x1.aa95b6p-2, 0x1.d0493b69d6c15p-29, 0x1.d17507p-1, 0x1.3eca7821aa564p-28, 0x1.aa95b63a09277p-2, 0x1.d1750727d94fp-1},  // 55
    {0x1.b1d8308p-2, -0x1.66f4f4b5c4859p-29, 0x1.cfc6cf8p-1, 0x1.2956cfb16b6aap-28, 0x1.b1d8305321617p-2, 0x1.cfc6cfa52ad9fp-1},  // 56
    {0x1.b913e3p-2, 0x1.b758850e3a968p-31, 0x1.ce1159p-1, 0x1.3505ca8f89cdep-30, 0x1.b913e30dbac43p-2, 0x1.ce115909a82e5p-1},  // 57
    {0x1.c048b18p-2, -0x1.3afd737300cc5p-32, 0x1.cc54aap-1, 0x1.594b970a770b1p-28, 0x1.c048b17b140a3p-2, 0x1.cc54aa2b2972ep-1},  // 58
    {0x1.c7767fp-2, -0x1.c017310f58a69p-29, 0x1.ca90cap-1, -0x1.cc17a8a3540a4p-32, 0x1.c7767ec7fd19ep-2, 0x1.ca90c9fc67d0bp-1},  // 59
    {0x1.ce9d2ep-2, 0x1.ea528f6d0375fp-29, 0x1.c8c5bf8p-1, 0x1.9c35086acf468p-30, 0x1.ce9d2e3d4a51fp-2, 0x1.c8c5bf8ce1a84p-1},  // 60
    {0x1.d5bca38p-2, -0x1.fdc4cf5aeb76bp-29, 0x1.c6f392p-1, 0x1.17ca7545f1202p-30, 0x1.d5bca34047661p-2, 0x1.c6f39208be53bp-1},  // 61
    {0x1.dcd4c18p-2, -0x1.66b1b2de56724p-29, 0x1.c51a488p-1, 0x1.c58baef72225ep-28, 0x1.dcd4c15329c9ap-2, 0x1.c51a48b8b175ep-1},  // 62
    {0x1.e3e56cp-2, 0x1.582a68ef5b7dfp-30, 0x1.c339ebp-1, 0x1.ddd808d542846p-33, 0x1.e3e56c1582a69p-2, 0x1.c339eb01ddd81p-1},  // 63
    {0x1.eaee878p-2, -0x1.da7d080bc4da2p-29, 0x1.c152808p-1, -0x1.a482b06248445p-29, 0x1.eaee8744b05fp-2, 0x1.c1528065b7d5p-1},  // 64
    {0x1.f1eff68p-2, 0x1.e27cbda2e425fp-29, 0x1.bf64108p-1, 0x1.e75366def5c59p-33, 0x1.f1eff6bc4f97bp-2, 0x1.bf641081e7536p-1},  // 65
    {0x1.f8e99e8p-2, -0x1.2a86d1cc4d5eap-31, 0x1.bd6ea3p-1, 0x1.0294f52637799p-29, 0x1.f8e99e76abc97p-2, 0x1.bd6ea310294f5p-1},  // 66
    {0x1.ffdb628p-2, 0x1.a5eaf47d2a64cp-31, 0x1.bb724p-1, -0x1.9cf0cdd1a85b7p-29, 0x1.ffdb628d2f57ap-2, 0x1.bb723fe630f32p-1},  // 67
    {0x1.0362938p-1, 0x1.c69954b49cca2p-29, 0x1.b96eefp-1, -0x1.4ef7e3eba5c34p-30, 0x1.0362939c69955p-1, 0x1.b96eeef58840ep-1},  // 68
    {0x1.06d3688p-1, -0x1.6b91a4b02946fp-29, 0x1.b764b88p-1, -0x1.a47d9f3eb0918p-28, 0x1.06d3686946e5bp-1, 0x1.b764b84b704c2p-1},  // 69
    {0x1.0a4022p-1, -0x1.61efff5bd90e8p-29, 0x1.b553a4p-1, 0x1.0c104e0c7fbcap-29, 0x1.0a4021e9e1001p-1, 0x1.b553a410c104ep-1},  // 70
    {0x1.0da8b28p-1, -0x1.4a98d269637bcp-29, 0x1.b33bba8p-1, 0x1.391290f53528fp-30, 0x1.0da8b26b5672ep-1, 0x1.b33bba89c8948p-1},  // 71
    {0x1.110d0c8p-1, -0x1.a4b1e244dcecdp-28, 0x1.b11d04p-1, 0x1.62a4c623baac4p-29, 0x1.110d0c4b69c3bp-1, 0x1.b11d04162a4c6p-1},  // 72
    {0x1.146d22p-1, -0x1.d201f72035651p-31, 0x1.aef789p-1, 0x1.85e93a607c9d8p-28, 0x1.146d21f8b7f82p-1, 0x1.aef78930bd275p-1},  // 73
    {0x1.17c8e6p-1, -0x1.a2249fd94351ep-30, 0x1.accb528p-1, -0x1.09621a9c1255dp-29, 0x1.17c8e5f2eedbp-1, 0x1.accb526f69de5p-1},  // 74
    {0x1.1b204bp-1, -0x1.a7e81187c6432p-28, 0x1.aa98688p-1, 0x1.844897fc8f854p-32, 0x1.1b204acb02fddp-1, 0x1.aa98688308913p-1},  // 75
    {0x1.1e7343p-1, 0x1.1b2ba6122a3fap-28, 0x1.a85ed4p-1, 0x1.b9f0168cdf032p-28, 0x1.1e7343236574cp-1, 0x1.a85ed4373e02dp-1},  // 76
    {0x1.21c1c18p-1, 0x1.81ca678796cc9p-28, 0x1.a61e9e8p-1, -0x1.b4f2a153e678fp-30, 0x1.21c1c1b0394cfp-1, 0x1.a61e9e72586afp-1},  // 77
    {0x1.250bb9p-1, 0x1.bc45dd9ea3d02p-28, 0x1.a3d7dp-1, 0x1.a95ee752e48a2p-28, 0x1.250bb93788bbbp-1, 0x1.a3d7d0352bdcfp-1},  // 78
    {0x1.28511c8p-1, 0x1.17a066bf8838ap-29, 0x1.a18a728p-1, 0x1.aee445032bc4bp-29, 0x1.28511c917a067p-1, 0x1.a18a729aee445p-1},  // 79
    {0x1.2b91de8p-1, 0x1.44210ec0b91c5p-28, 0x1.9f368fp-1, -0x1.37683da3a4019p-28, 0x1.2b91dea88421ep-1, 0x1.9f368ed912f85p-1},  // 80
    {0x1.2ecdf28p-1, -0x1.973df62caa81fp-31, 0x1.9cdc2ep-1, 0x1.f92f2e27f3222p-28, 0x1.2ecdf279a3082p-1, 0x1.9cdc2e3f25e5cp-1},  // 81
    {0x1.32054bp-1, 0x1.48bc4f7dad082p-29, 0x1.9a7b5ap-1, 0x1.b5328a2e459fap-28, 0x1.32054b148bc4fp-1, 0x1.9a7b5a36a6514p-1},  // 82
    {0x1.3537db8p-1, 0x1.be03671b327e8p-29, 0x1.98141c8p-1, -0x1.e8f677c5c00ffp-28, 0x1.3537db9be0367p-1, 0x1.98141c42e131p-1},  // 83
    {0x1.3865978p-1, -0x1.d4ebea910fadbp-28, 0x1.95a67ep-1, 0x1.963f97a0812efp-34, 0x1.386597456282bp-1, 0x1.95a67e00cb1fdp-1},  // 84
    {0x1.3b8e718p-1, -0x1.2ebdfb197653ap-28, 0x1.933289p-1, 0x1.36cf48c8912p-28, 0x1.3b8e715a2840ap-1, 0x1.93328926d9e92p-1},  // 85
    {0x1.3eb25dp-1, 0x1.b66a9cf906a3cp-28, 0x1.90b8478p-1, 0x1.376bdb780a77bp-31, 0x1.3eb25d36cd53ap-1, 0x1.90b84784ddaf7p-1},  // 86
    {0x1.41d14e8p-1, -0x1.a2cc37d73ee06p-28, 0x1.8e37c3p-1, 0x1.ecd6875ce2da5p-32, 0x1.41d14e4ba679p-1, 0x1.8e37c303d9ad1p-1},  // 87
    {0x1.44eb38p-1, 0x1.cf386ab04a4f8p-29, 0x1.8bb1058p-1, 0x1.2ee48030c7c08p-28, 0x1.44eb381cf386bp-1, 0x1.8bb105a5dc9p-1},  // 88
    {0x1.48000e8p-1, -0x1.e77530b63294fp-28, 0x1.8924198p-1, 0x1.761c7dc48d9c4p-31, 0x1.48000e431159fp-1, 0x1.89241985d871fp-1},  // 89
    {0x1.4b0fc48p-1, -0x1.55489efef25fbp-29, 0x1.869109p-1, -0x1.442c9cecc7002p-28, 0x1.4b0fc46aab761p-1, 0x1.869108d77a6c6p-1},  // 90
    {0x1.4e1a4e8p-1, -0x1.589572b4925f1p-28, 0x1.83f7dep-1, -0x1.8fe3600454b3ep-29, 0x1.4e1a4e54ed51bp-1, 0x1.83f7dde701cap-1},  // 91
    {0x1.511fap-1, -0x1.4265722b81d0cp-28, 0x1.8158a3p-1, 0x1.916d5ce21746fp-29, 0x1.511f9fd7b351cp-1, 0x1.8158a31916d5dp-1},  // 92
    {0x1.541fadp-1, -0x1.12246dedcd3d8p-28, 0x1.7eb363p-1, -0x1.55eb77f2f14d3p-29, 0x1.541facddbb724p-1, 0x1.7eb362eaa1488p-1},  // 93
    {0x1.571a698p-1, -0x1.92a64cf1bde26p-29, 0x1.7c0828p-1, -0x1.ec356238e7adbp-30, 0x1.571a6966d59b3p-1, 0x1.7c0827f09e54fp-1},  // 94
    {0x1.5a0fc98p-1, 0x1.02742313e8ea4p-30, 0x1.7956fdp-1, -0x1.404d5eb564eddp-28, 0x1.5a0fc98813a12p-1, 0x1.7956fcd7f6543p-1},  // 95
    {0x1.5cffc18p-1, -0x1.4070f29a4d324p-29, 0x1.769fec8p-1, -0x1.aadee11827d5dp-29, 0x1.5cffc16bf8f0dp-1, 0x1.769fec655211fp-1},  // 96
    {0x1.5fea458p-1, -0x1.6ab0d45e92621p-28, 0x1.73e3018p-1, -0x1.6208be2ba75c8p-30, 0x1.5fea4552a9e57p-1, 0x1.73e30174efba1p-1},  // 97
    {0x1.62cf498p-1, 0x1.21ac7884899ebp-29, 0x1.712047p-1, -0x1.62261ebda4f5bp-31, 0x1.62cf49921ac79p-1, 0x1.712046fa77678p-1},  // 98
    {0x1.65aec28p-1, 0x1.63e755449be5bp-29, 0x1.6e57c8p-1, 0x1.9eabcb01436f7p-34, 0x1.65aec2963e755p-1, 0x1.6e57c800cf55ep-1},  // 99
    {0x1.6888a5p-1, -0x1.ecb4d15adf4dep-29, 0x1.6b898f8p-1, 0x1.4f7dae915ac78p-28, 0x1.6888a4e134b2fp-1, 0x1.6b898fa9efb5dp-1},  // 100
    {0x1.6b5ce5p-1, 0x1.6f0433d455d4ep-30, 0x1.68b5a9p-1, 0x1.75b1294cadca5p-28, 0x1.6b5ce50b7821ap-1, 0x1.68b5a92eb6253p-1},  // 101
};

// The nodes k = -101 .. 101 at index k + 101: sin x_-k = -sin x_k (every part negated),
// cos x_-k = cos x_k. The kernel takes the node nearest the signed r.hi from it, so it needs no
// |r|, no sign transfer to the low word and none to the sine (one bit operation and two
// integer/floating moves each at run time); every operation on the negated values is the
// negation of the one on the positive values (RN(-a) = -RN(a), and the 2^-35 split rounds -d to
// -split(d): 1.5 * 2^17 is even on its grid), so the results are bit for bit those of sign
// transfer. Built from trig_nodes once per translation unit (203 copies).
inline constexpr std::size_t trig_signed_node_count = 2 * trig_node_count - 1;
// The kernel's shifters (see sincos_core, which writes them as literals tied to these):
// a + trig_node_shifter rounds a to a multiple of 2^-7, d + trig_split_shifter d to one of 2^-35.
inline constexpr double trig_node_shifter = 0x1.8p45, trig_split_shifter = 0x1.8p17;
// bits(u) - trig_node_index_bias = bits(u) - bits(trig_node_shifter) + 101: the table index k + 101.
inline constexpr std::uint64_t trig_node_index_bias = __builtin_bit_cast(std::uint64_t, trig_node_shifter) - (trig_node_count - 1);
struct trig_signed_node_table {
  trig_node v[trig_signed_node_count];
};
constexpr trig_signed_node_table make_trig_signed_nodes() noexcept {
  trig_signed_node_table t{};
  for (std::size_t k = 0; k < trig_node_count; ++k) {
    const trig_node& n = trig_nodes[k];
    t.v[trig_node_count - 1 + k] = n;
    t.v[trig_node_count - 1 - k] = {-n.sin_hi, -n.sin_lo, n.cos_hi, n.cos_lo, -n.sin, n.cos};
  }
  t.v[trig_node_count - 1] = trig_nodes[0];  // node 0 once, with sin = +0
  return t;
}
inline constexpr trig_signed_node_table trig_signed_nodes = make_trig_signed_nodes();

template <>
struct trig_coefficients<float> {
  // Taylor: sin r = r - r^3/3! + ..., cos r = 1 - r^2/2! + r^4/4! - ...; every n! here is exact in
  // float, so each coefficient is correctly rounded.
  static constexpr float sin[5] = {-1.0f / 6.0f, 1.0f / 120.0f, -1.0f / 5040.0f, 1.0f / 362880.0f,
                                   -1.0f / 39916800.0f};
  static constexpr float cos[5] = {1.0f / 24.0f, -1.0f / 720.0f, 1.0f / 40320.0f,
                                   -1.0f / 3628800.0f, 1.0f / 479001600.0f};
  static constexpr float tiny = 0x1p-13f;
};

template <class T, std::size_t N>
constexpr T horner(const T (&c)[N], std::size_t first, T z) noexcept {
  T p = c[N - 1];
  for (std::size_t i = N - 1; i-- > first;) p = c[i] + ROTKIT_MUL(z, p);
  return p;
}

// Float polynomials for |r| <= pi/4 (+ 2^-17, the reductions' rounding of k): Taylor's
// coefficients rounded to float, to r^9 for sin and r^10 for cos. The next terms, r^11/11! and
// r^12/12!, are below 2^-28.6 and 2^-32.8 of the result, while rounding 1/6 and 1/24 to float
// already leaves 2^-28.2 and 2^-30.5 (the maximum relative error of each polynomial with these
// float coefficients, evaluated exactly: 2^-29.0 for sin, 2^-30.9 for cos; mpmath at 200 bits
// on 3000 points): one more term would not make either more accurate. (trig_coefficients<float>
// keeps the longer lists for math/tan.hpp.) Float arithmetic only.
struct trig_poly_float {
  static constexpr float s1 = -1.0f / 6.0f, s2 = 1.0f / 120.0f, s3 = -1.0f / 5040.0f, s4 = 1.0f / 362880.0f;
  static constexpr float c1 = 1.0f / 24.0f, c2 = -1.0f / 720.0f, c3 = 1.0f / 40320.0f, c4 = -1.0f / 3628800.0f;
};

// sin(r.hi + r.lo), float, without the tiny-argument test of sin_kernel: for |r.hi| >= 2^-42
// nothing here underflows, and every reduced float argument is above 2^-29.3 (detail/reduce.hpp).
// Precondition: r finite, |r| <= pi/4 plus rounding, |r.lo| <= 2^-24 |r.hi| + 2^-38 (normalised,
// or as reduce_beyond_pi_4 leaves it). The low word enters to first order, r.lo (1 - z/2); what
// that leaves out, r.lo (cos r.hi - 1 + z/2) <= r.lo r.hi^4 / 24 and r.lo^2 r.hi / 2, is below
// 2^-29 of the result for such an r.lo (the first is at most 2^-24 * 2^-6 relative, or 2^-38
// times r.hi^3 / 24 absolute).
//
// LowWord = false (sin_poly and cos_poly of a plain float, r.lo = 0, 2^-13 <= |r.hi| <= pi/4):
// the same expressions without the low word's terms, and the same bits. With r.lo = 0 those
// terms are +-0 (sin: 0 - (0.5 z) * 0 = +0, z being positive; cos: r.hi * 0), and adding a zero
// to a nonzero value changes nothing: v (z p) is at least 2^-39 * 2^-33 and z z p at least
// 2^-52 * 2^-22 in magnitude, both normal, for |r.hi| >= 2^-13.
template <bool LowWord = true>
constexpr float sin_poly(dword<float> r) noexcept {
  using k = trig_poly_float;
  const float z = ROTKIT_MUL(r.hi, r.hi), v = ROTKIT_MUL(z, r.hi), p = k::s2 + ROTKIT_MUL(z, k::s3 + ROTKIT_MUL(z, k::s4)),
              t = ROTKIT_MUL(v, z * p);
  // sin(r + e) = sin r + e cos r; with cos r ~ 1 - z/2 the low word contributes e - e*z/2.
  if constexpr (LowWord) {
    return r.hi + (ROTKIT_MUL(k::s1, v) + (t + (r.lo - ROTKIT_MUL(0.5f * z, r.lo))));
  } else {
    return r.hi + (ROTKIT_MUL(k::s1, v) + t);
  }
}

// cos(r.hi + r.lo), float; same precondition, the same absence of a tiny test and the same
// LowWord. r.hi^2 = a + b: h is r.hi with the low 12 bits of its significand cleared (a bit mask:
// cheaper than Veltkamp's split), l = r.hi - h exact, a = h^2 exact (at most 24 significant
// bits), b = l (h + r.hi) = 2hl + l^2 with one rounding of h + r.hi (relative 2^-24 of b, and
// |b| <= 2^-11 a: below 2^-34 of the result). w = RN(1 - a/2) and its error (1 - w) - a/2 is
// exact (Sterbenz: w >= 1/2), so the leading term loses nothing.
template <bool LowWord = true>
constexpr float cos_poly(dword<float> r) noexcept {
  using k = trig_poly_float;
  const float h = __builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, r.hi) & 0xfffff000u), l = r.hi - h,
              a = ROTKIT_MUL(h, h), b = ROTKIT_MUL(l, h + r.hi), z = a + b, w = fma_exact_product(-0.5f, a, 1.0f),
              p = k::c1 + ROTKIT_MUL(z, k::c2 + ROTKIT_MUL(z, k::c3 + ROTKIT_MUL(z, k::c4))),
              // (1 - w) - a/2 and its difference with b/2: products by 1/2 are exact (a and b are normal).
              e = fma_exact_product(-0.5f, b, fma_exact_product(-0.5f, a, 1.0f - w)), t = ROTKIT_MUL(z * z, p);
  if constexpr (LowWord) {
    return w + (e + (t - ROTKIT_MUL(r.hi, r.lo)));
  } else {
    return w + (e + t);
  }
}

// sin_poly and cos_poly behind the tiny-argument test: below 2^-13 sin r rounds to r.hi and cos r
// to 1 (returned without arithmetic, so a tiny or subnormal argument raises no underflow).
// (Float; the double specialisations below use the table kernel.)
template <class T>
constexpr T sin_kernel(dword<T> r) noexcept {
  return abs(r.hi) < trig_coefficients<T>::tiny ? r.hi : sin_poly(r);
}

template <class T>
constexpr T cos_kernel(dword<T> r) noexcept {
  return abs(r.hi) < trig_coefficients<T>::tiny ? T(1) : cos_poly(r);
}

// ---- the double table kernel ----------------------------------------------------------------
//
// r = x_k + D, D = dh + dl + t: x_k the node nearest r.hi (k = -101 .. 101; the nodes of negative
// k are those of |k| with the sine negated, trig_signed_nodes), d = r.hi - x_k exact (Sterbenz),
// dh = d rounded to a multiple of 2^-35 for k != 0 (|dh| <= 2^-8, so at most 27 bits:
// C_hi * dh and S_hi * dh are exact, C_hi and S_hi having 26 bits) and dh = d for k = 0 (C_hi = 1,
// S_hi = 0: exact anyway), dl = d - dh exact (|dl| <= 2^-36), t = the low word. The analysis
// below is written for k >= 0; for k < 0 every value is the negation of the one for -r (which
// FastTwoSum's conditions do not depend on). The polynomials take dd = RN(d + t) (their relative
// error, 2^-52, is far below what they feed). Then
//   sin(x_k + D) = [S_hi + C_hi dh] + (S_lo + S (cos D - 1) + C_lo dh + C (dl + t + sin D - D)),
//   cos(x_k + D) = [C_hi - S_hi dh] + (C_lo + C (cos D - 1) - S_lo dh - S (dl + t + sin D - D)),
// with S = RN(sin x_k), C = RN(cos x_k) in the small terms. Each bracket is summed error-free
// (FastTwoSum: |S_hi| >= 2^-8 >= |C_hi dh| for k >= 1 and S_hi = 0 for k = 0; C_hi >= 0.7 >
// |S_hi dh|), its error term added
// to the parenthesis (below 2^-26 of the result, so each of its roundings is below 2^-79 of the
// result), and the result rounded once. Error bound: 0.5 ULP + about 2^-16 ULP (the rounding of
// cos D - 1, about 2^-17 with relative error 2^-52, times S) + the table's 2^-80 relative.
//
// One function computes both, so that math::sin, math::cos and math::sincos evaluate the same
// expressions (sincos equals sin and cos bit for bit); Out = 0 (sin) and 1 (cos) return only the
// half that is asked for, so at run time the other one is not computed (in constant evaluation a
// lone sin still costs nearly as much as a sincos). It is written with few declarations and few
// calls because constant evaluation is metered per statement (Clang) and per expression (GCC),
// see the top of the file; a call costs GCC about as much as four floating-point additions, and
// each parameter more.
//
// Plain = false: (rh, rl) is a reduced argument r = r.hi + r.lo of quadrant 0 (the dword kernels
// sin_kernel, cos_kernel, sincos_kernel).
// Precondition: r finite and normalised (|r.lo| <= ulp(r.hi)/2), |r| <= pi/4 plus rounding, and
// |r.hi| >= 2^-61 when r.lo != 0; the node index is clamped to the table, so no input
// reads outside the table.
// Below |r.hi| = 2^-27 with r.lo = 0 it returns {r.hi, 1} without arithmetic, so nothing
// underflows.
//
// Soft-float targets: libgcc's ARM double addition (__aeabi_dadd / __aeabi_dsub, arm/ieee754-df.S,
// as in GCC 12's arm-none-eabi libgcc; the Cortex-M4F has no double FPU) is not correctly rounded
// for x - y, |x| >= |y|, when the exponents differ by exactly 33 and the difference falls into the
// binade below x's (x within 2^-32 above a power of two): it keeps only the guard bit and a
// sticky bit of y's low word, loses the round bit and so truncates (1 - 0x1.f011d38990315p-33
// gives 0x1.fffffffe0fee2p-1 instead of ...ee3p-1; 1.2 % of such operands). A power of two as
// the larger operand is where the kernel meets it: cos at node 0 is 1 + (cos D - 1) and the
// polynomial for cos D - 1 adds d^2 (c4 + ...) to c2 = -1/2. Both are written so that the
// larger operand is 0.75 or 0.375 (no binade below to fall into) and the rest is added exactly:
// RN(1 + c) = RN(0.75 + c) + 0.25 for -2^-17 <= c <= 0 (both round on the grid 2^-53 of
// [0.5, 1) and the shift by 2^51 grid steps keeps ties-to-even) and RN(-0.5 + p) =
// RN(-0.375 + p) - 0.125 for 0 <= p <= 2^-20 (grid 2^-54 of [0.25, 0.5)). Same bits as before
// wherever addition is correctly rounded (constant evaluation, hardware double), so run time on
// such targets equals constant evaluation again.
//
//
// Plain = true: rh = x is the plain argument (rl = 0; math::sin, cos, sincos), reduced here:
// |x| <= pi/4 is r itself (a tiny x returns {x, 1} first), pi/4 < |x| < 2^6 takes reduce_half_pi's
// Cody-Waite branch for that range written out (the same expressions, so the same r and quadrant;
// tests/sincos_table_test.cpp compares the two), larger x cody_waite or payne_hanek as in
// reduce_half_pi, and the result is rotated by the quadrant q: sin and cos of r + q pi/2. One
// function instead of math::sincos -> reduce_half_pi -> kernel: a table over a turn makes one
// call per value instead of three. The reduced r then skips the tiny-argument test: every reduced
// |r.hi| is at least 2^-62, and a tiny r with r.lo = 0 (only |x| <= pi/4, which returned before)
// would give the same bits through node 0 anyway: with a = |r.hi| < 2^-27, sin is +-RN(a + lin),
// |lin| < a^3/6 < ulp(a)/2, so r.hi, and cos is RN(0.75 + cm1) + 0.25 with |cm1| < a^2/2 < 2^-55 <
// ulp(0.75)/2, so 1; every term stays normal (a^3 / 5040 >= 2^-199).
//
// The cosine's FastTwoSum error term enters as ct = R - (mc + (hc - C_hi)) instead of
// (-mc - (hc - C_hi)) + R: RN(-a - b) = -RN(a + b) and R + (-F) = R - F, so the same bits with one
// negation fewer.

// What sincos_core returns: Out = 0 sin, 1 cos (a double), 2 both (a sincos_result<double>).
template <int Out>
using sincos_out_t = std::conditional_t<Out == 2, sincos_result<double>, double>;

template <int Out>
constexpr sincos_out_t<Out> sincos_pick(double s, double c) noexcept {
  if constexpr (Out == 0) {
    return s;
  } else if constexpr (Out == 1) {
    return c;
  } else {
    return {s, c};
  }
}

// sincos_core writes its constants as literals instead of naming them: GCC's constant
// evaluation reads a namespace-scope or static member constant anew at every use (and
// `trig_node_count - 1` is a read and a subtraction), and the 25 such reads per value were 7 %
// of the compile time of a table (cc1plus instructions, docs/performance.md). Each literal is
// tied to the constant it stands for, bit for bit, here.
constexpr bool same_bits_as(double literal, double named) noexcept {
  return __builtin_bit_cast(std::uint64_t, literal) == __builtin_bit_cast(std::uint64_t, named);
}
static_assert(same_bits_as(0x1.45f306dc9c883p-1, constants<double>::two_over_pi) && same_bits_as(0x1.8p52, round_shifter<double>) &&
                  same_bits_as(0x1.921fb54442dp+0, cody_waite_small_pi_2[0]) &&
                  same_bits_as(-0x1.8469898cc514p-48, cody_waite_small_neg_pi_2_1) &&
                  same_bits_as(0x1.80dc1cd129025p-95, cody_waite_small_pi_2[2]),
              "sincos_core: the Cody-Waite literals are reduce_half_pi's constants");
static_assert(same_bits_as(-0x1.5555555555555p-3, trig_coefficients<double>::s3) &&
                  same_bits_as(0x1.1111111111111p-7, trig_coefficients<double>::s5) &&
                  same_bits_as(-0x1.a01a01a01a01ap-13, trig_coefficients<double>::s7) &&
                  same_bits_as(0x1.5555555555555p-5, trig_coefficients<double>::c4) &&
                  same_bits_as(-0x1.6c16c16c16c17p-10, trig_coefficients<double>::c6) &&
                  same_bits_as(0x1.8p45, trig_node_shifter) && same_bits_as(0x1.8p17, trig_split_shifter),
              "sincos_core: the kernel literals are trig_coefficients<double>'s and the shifters");
static_assert(0x7fffffffffffffffu == abs_mask<double> && 0x3fe921fb54442d18u == pi_4_bits<double> &&
                  0x3e40000000000000u == (trig_tiny_bits >> 1) && 0x4050000000000000u == cody_waite_small_limit_bits &&
                  0x42c7ffffffffff9bu == trig_node_index_bias && 203u == trig_signed_node_count && 101u == trig_node_count - 1,
              "sincos_core: the bit-pattern and index literals are the named thresholds");

template <bool Plain, int Out>
constexpr sincos_out_t<Out> sincos_core(double rh, double rl) noexcept {
  // The quadrant, set by the reductions of the Plain branch (0 otherwise; the Plain = false
  // instantiation never changes it, hence the NOLINT).
  unsigned q = 0;  // NOLINT(misc-const-correctness)
  if constexpr (Plain) {
    // rh = x, rl = 0. |x| <= pi/4 goes to the kernel as it is (a tiny x is its own sine); below
    // 2^6 x is reduced here by reduce_half_pi's Cody-Waite branch (the same expressions, so the
    // same r and quadrant); above, by cody_waite or payne_hanek as in reduce_half_pi. The
    // thresholds are bit-pattern literals (|x| <= pi/4, 2^-27, 2^6; checked above), so no cast of
    // a constant is evaluated per call.
    const std::uint64_t ax = __builtin_bit_cast(std::uint64_t, rh) & 0x7fffffffffffffffu;
    if (ax <= 0x3fe921fb54442d18u) {
      if (ax < 0x3e40000000000000u) return sincos_pick<Out>(rh, 1.0);
    } else if (ax < 0x4050000000000000u) {  // below 2^6: reduce_half_pi's branch for it, see there
      const double kq = (ROTKIT_MUL(rh, 0x1.45f306dc9c883p-1) + 0x1.8p52) - 0x1.8p52,
                   h0 = rh - ROTKIT_MUL(kq, 0x1.921fb54442dp+0), m1 = ROTKIT_MUL(kq, -0x1.8469898cc514p-48), s1 = h0 + m1,
                   l = (m1 - (s1 - h0)) - ROTKIT_MUL(kq, 0x1.80dc1cd129025p-95), s = s1 + l;
      q = static_cast<unsigned>(static_cast<std::int32_t>(kq) & 3), rl = l - (s - s1), rh = s;
    } else if (ax < exponent_mask<double>) {
      const quadrant_reduced<double> red = ax < cody_waite_limit_bits<double> ? cody_waite(rh) : payne_hanek(rh);
      q = red.quadrant, rl = red.r.lo, rh = red.r.hi;
    } else {  // sin and cos of NaN are that NaN, of +-Inf a quiet NaN
      return ax > exponent_mask<double> ? sincos_pick<Out>(rh, rh) : sincos_pick<Out>(quiet_nan<double>(), quiet_nan<double>());
    }
  } else {
    // A tiny plain argument (no low word): sin x rounds to x (x^2/6 < 2^-56.5 < half the relative
    // spacing) and cos x to 1. A tiny reduced argument keeps its low word: rh alone would be up to
    // 0.58 ULP off (the low word and r^3/6 together can cross a rounding boundary), so it takes the
    // node k = 0 below, whose terms stay normal for every |r| >= 2^-61 that reductions produce.
    if ((__builtin_bit_cast(std::uint64_t, rh) << 1) < trig_tiny_bits && (__builtin_bit_cast(std::uint64_t, rl) << 1) == 0) return sincos_pick<Out>(rh, 1.0);
  }
  // a + 0x1.8p45 (trig_node_shifter) rounds a to a multiple of 2^-7 (the ulp of 1.5 * 2^45; the
  // sum stays in that binade for a < 2^44); d + 0x1.8p17 (trig_split_shifter) likewise rounds d
  // to a multiple of 2^-35. Node 0
  // (C_hi = 1, S_hi = 0) needs no split: there dh = d and dl = 0, so that nothing of a small r
  // (or of its low word) is rounded before the final sum.
  // u - 0x1.8p45 = x_k (k = round(rh * 128), signed: u stays in the binade of the shifter),
  // and the index j = k + 101 is the difference of the bit patterns (two's complement in the
  // unsigned subtraction) plus 101, one subtraction of trig_node_index_bias.
  const double u = rh + 0x1.8p45;
  const std::uint64_t j = __builtin_bit_cast(std::uint64_t, u) - 0x42c7ffffffffff9bu;
  // j <= 202 for every input within the precondition; the clamp (a compare-and-select, not a
  // modulo: that is a 64-bit multiply, shift, multiply and subtract on the path to the loads)
  // keeps any other input inside the table. The node is copied, not referenced: GCC evaluates
  // member reads of a local object with fewer operations.
  const trig_node n = trig_signed_nodes.v[j < 203u ? j : 101u];
  const double d = rh - (u - 0x1.8p45),
               dh = j == 101u ? d : (d + 0x1.8p17) - 0x1.8p17, dd = d + rl, d2 = ROTKIT_MUL(dd, dd),
               lin = (d - dh) + (rl + ROTKIT_MUL(dd * d2, -0x1.5555555555555p-3 + ROTKIT_MUL(d2, 0x1.1111111111111p-7 + ROTKIT_MUL(d2, -0x1.a01a01a01a01ap-13)))),  // dl + t + sin D - D
               cm1 = ROTKIT_MUL(d2, (-0.375 + ROTKIT_MUL(d2, 0x1.5555555555555p-5 + ROTKIT_MUL(d2, -0x1.6c16c16c16c17p-10))) - 0.125),          // cos D - 1, c2 = -0.375 - 0.125
               ms = ROTKIT_MUL(n.cos_hi, dh), hs = n.sin_hi + ms,
               mc = ROTKIT_MUL(n.sin_hi, dh), hc = n.cos_hi - mc,
               ct = (n.cos_lo + (ROTKIT_MUL(n.cos, cm1) - (ROTKIT_MUL(n.sin_lo, dh) + ROTKIT_MUL(n.sin, lin)))) - (mc + (hc - n.cos_hi));
  if constexpr (Out == 2) {
    const double sn = hs + ((ms - (hs - n.sin_hi)) + (n.sin_lo + (ROTKIT_MUL(n.sin, cm1) + (ROTKIT_MUL(n.cos_lo, dh) + ROTKIT_MUL(n.cos, lin))))),
                 cs = j == 101u ? (0.75 + ct) + 0.25 : hc + ct;  // node 0: hc = 1, ct < 0 (see above)
    switch (q) {  // rotate_quadrant written out
      case 0: return {sn, cs};
      case 1: return {cs, -sn};
      case 2: return {-sn, -cs};
      default: return {-cs, sn};
    }
  } else {
    // cos(r + q pi/2) = sin(r + (q + 1) pi/2). Only the half that is returned is evaluated (the
    // same expressions as above, so the same bits as sincos).
    const unsigned p = q + Out;
    const double v = (p & 1u) != 0 ? (j == 101u ? (0.75 + ct) + 0.25 : hc + ct)
                                    : hs + ((ms - (hs - n.sin_hi)) + (n.sin_lo + (ROTKIT_MUL(n.sin, cm1) + (ROTKIT_MUL(n.cos_lo, dh) + ROTKIT_MUL(n.cos, lin)))));
    return (p & 2u) != 0 ? -v : v;
  }
}

template <>
constexpr double sin_kernel<double>(dword<double> r) noexcept {
  return sincos_core<false, 0>(r.hi, r.lo);
}

template <>
constexpr double cos_kernel<double>(dword<double> r) noexcept {
  return sincos_core<false, 1>(r.hi, r.lo);
}

template <class T>
constexpr sincos_result<T> rotate_quadrant(T s, T c, unsigned quadrant) noexcept {
  switch (quadrant & 3u) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

// Both kernels at once; each member equal to what sin_kernel / cos_kernel return (the double
// path shares the node look-up, which evaluates the same expressions).
template <class T>
constexpr sincos_result<T> sincos_kernel(dword<T> r) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    return sincos_core<false, 2>(r.hi, r.lo);
  } else {
    return {sin_kernel(r), cos_kernel(r)};
  }
}

// ---- float entry points -------------------------------------------------------------------
//
// math::sin, math::cos and math::sincos of a float: the |x| <= pi/4 test first (tiny x returned
// without arithmetic), then reduce_beyond_pi_4 and the polynomials without a second tiny test.
// cos x = sin(x + pi/2) takes the quadrant plus one; the quadrant's sign is a sign-bit flip.
// Both members of sincos_float equal what sin_cos_float<0> and <1> return, bit for bit.
template <unsigned Phase>  // 0: sin, 1: cos
constexpr float sin_cos_float(float x) noexcept {
  const std::uint32_t ax = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
  if (ax <= __builtin_bit_cast(std::uint32_t, constants<float>::pi_4.hi)) {
    if (ax < __builtin_bit_cast(std::uint32_t, trig_coefficients<float>::tiny)) return Phase == 0 ? x : 1.0f;
    return Phase == 0 ? sin_poly<false>({x, 0.0f}) : cos_poly<false>({x, 0.0f});
  }
  if (ax >= 0x7f800000u) return is_nan(x) ? x : quiet_nan<float>();
  dword<float> r{0.0f, 0.0f};
  const unsigned q = reduce_beyond_pi_4(x, r) + Phase;
  const float v = (q & 1u) != 0 ? cos_poly(r) : sin_poly(r);
  // The quadrant's sign as a product by +-1 (exact, so the same bits as flipping the sign bit):
  // the factor is made from q while the polynomial runs, and the product stays in the floating
  // registers, where a sign-bit flip would move v to an integer register and back (x86-64).
  return ROTKIT_MUL(v, __builtin_bit_cast(float, 0x3f800000u | ((q & 2u) << 30)));
}

constexpr sincos_result<float> sincos_float(float x) noexcept {
  const std::uint32_t ax = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
  if (ax >= 0x7f800000u) {
    const float n = is_nan(x) ? x : quiet_nan<float>();
    return {n, n};
  }
  if (ax <= __builtin_bit_cast(std::uint32_t, constants<float>::pi_4.hi)) {
    if (ax < __builtin_bit_cast(std::uint32_t, trig_coefficients<float>::tiny)) return {x, 1.0f};
    return {sin_poly<false>({x, 0.0f}), cos_poly<false>({x, 0.0f})};
  }
  dword<float> r{0.0f, 0.0f};
  const unsigned q = reduce_beyond_pi_4(x, r);
  const float s = sin_poly(r), c = cos_poly(r), so = (q & 1u) != 0 ? c : s, co = (q & 1u) != 0 ? s : c;
  return {ROTKIT_MUL(so, __builtin_bit_cast(float, 0x3f800000u | ((q & 2u) << 30))),
          ROTKIT_MUL(co, __builtin_bit_cast(float, 0x3f800000u | (((q + 1u) & 2u) << 30)))};
}

}  // namespace detail

namespace math {

/// sin(x), x in radians. T is float or double. Below 1 ULP for every finite x.
/// Example: `static_assert(rotkit::math::sin(0.0) == 0.0);`
template <class T>
constexpr T sin(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sin takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 0>(x, 0.0);
  } else {
    return detail::sin_cos_float<0>(x);
  }
}

/// cos(x), x in radians. T is float or double. Below 1 ULP for every finite x.
/// Example: `static_assert(rotkit::math::cos(0.0) == 1.0);`
template <class T>
constexpr T cos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::cos takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 1>(x, 0.0);
  } else {
    return detail::sin_cos_float<1>(x);
  }
}

/// {sin(x), cos(x)} with one reduction; each equal to what sin(x) and cos(x) return.
/// Example: `static_assert(rotkit::math::sincos(0.0).cos == 1.0);`
template <class T>
constexpr sincos_result<T> sincos(T x) noexcept {
  static_assert(detail::is_supported_float_v<T>, "rotkit: math::sincos takes float or double");
  if constexpr (std::is_same_v<T, double>) {
    return detail::sincos_core<true, 2>(x, 0.0);
  } else {
    return detail::sincos_float(x);
  }
}

}  // namespace math
}  // namespace rotkit

#endif  // ROTKIT_MATH_SINCOS_HPP
