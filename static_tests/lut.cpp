// Compile-time suite: look-up tables (rotkit/lut.hpp), exact entries, symmetry, rotations, and a
// 4096-entry q15 sincos table inside the compilers' default constexpr limits.
// covers: REQ-ACC-8, REQ-ACC-9, REQ-FW-1, REQ-FW-2, REQ-BAD-6
#include <rotkit/checks.hpp>
#include <rotkit/lut.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace {
using rotkit::q15;
using rotkit::q31;
namespace lut = rotkit::lut;

// ---------------------------------------------------------------------------------------------
// Exact entries: quarter turns, 1/12 turns, Q saturation at +1 (and -1 exact)
// ---------------------------------------------------------------------------------------------
inline constexpr auto s12q = lut::sin_table<q15, 12>();
static_assert(s12q[0].raw() == 0 && s12q[3] == q15::max() && s12q[6].raw() == 0 && s12q[9].raw() == -32768);
static_assert(s12q[1].raw() == 16384 && s12q[5].raw() == 16384 && s12q[7].raw() == -16384);  // sin(30 deg) = 1/2
static_assert(s12q[2].raw() == 28378);  // RN(32768 sqrt(3)/2) = RN(28377.92)
inline constexpr auto s12d = lut::sin_table<double, 12>();
static_assert(s12d[3] == 1.0 && s12d[6] == 0.0 && s12d[9] == -1.0 && s12d[1] == 0.5 && s12d[11] == -0.5);
static_assert(s12d[2] == 0x1.bb67ae8584caap-1);  // RN(sqrt(3)/2)
inline constexpr auto c8f = lut::cos_table<float, 8>();
static_assert(c8f[0] == 1.0f && c8f[2] == 0.0f && c8f[4] == -1.0f && c8f[1] == 0x1.6a09e6p-1f &&
              c8f[3] == -0x1.6a09e6p-1f);
inline constexpr auto c4w = lut::cos_table<q31, 4>();
static_assert(c4w[0] == q31::max() && c4w[1].raw() == 0 && c4w[2] == q31::min() && c4w[3].raw() == 0);
static_assert(lut::sin_table<q31, 8>()[1].raw() == 1518500250);  // RN(2^31 / sqrt 2)
static_assert(lut::sin_table<double, 1>()[0] == 0.0 && lut::cos_table<float, 1>()[0] == 1.0f);
static_assert(lut::sin_table<double, 3>()[1] == 0x1.bb67ae8584caap-1 &&
              lut::sin_table<double, 3>()[2] == -0x1.bb67ae8584caap-1);

// ---------------------------------------------------------------------------------------------
// Symmetry and monotonicity of a quarter wave; ranges
// ---------------------------------------------------------------------------------------------
inline constexpr auto s256 = lut::sin_table<float, 256>();
inline constexpr auto c256 = lut::cos_table<float, 256>();
constexpr bool symmetric() {
  for (std::size_t k = 1; k < 256; ++k)
    if (!(s256[k] == -s256[256 - k] && c256[k] == c256[256 - k] && s256[k] == c256[(k + 192) % 256])) return false;
  return true;
}
static_assert(symmetric());
inline constexpr auto qw = lut::sin_table<q15, 256>(lut::quarter_wave);
constexpr bool monotonic() {
  for (std::size_t k = 1; k < 256; ++k)
    if (!(qw[k - 1] < qw[k])) return false;
  return qw[0].raw() == 0 && qw[255].raw() == 32767;  // cos(1/1024 turn) = 0.99998: 32767.38
}
static_assert(monotonic());
static_assert(qw[64] == lut::sin_table<q15, 1024>()[64]);  // same angle, same entry
// a general range [1/8, 3/8) of 4 entries: 1/8, 3/16, 1/4, 5/16 turn
inline constexpr auto r4 = lut::sin_table<double, 4>(lut::turn_range{1, 3, 8});
static_assert(r4[0] == 0x1.6a09e667f3bcdp-1 && r4[2] == 1.0 && r4[1] == r4[3]);
static_assert(lut::sincos_table<float, 256>()[37].sin == s256[37] &&
              lut::sincos_table<float, 256>()[37].cos == c256[37]);
static_assert(lut::sin_table<float, 360>()[30] == 0.5f && lut::sin_table<float, 360>()[210] == -0.5f);  // N % 4 == 0
static_assert(lut::sin_table<float, 6>()[1] == 0x1.bb67aep-1f);  // N % 4 != 0: direct path

// ---------------------------------------------------------------------------------------------
// Rotation tables: every entry is a rotation; quarter turns exact
// ---------------------------------------------------------------------------------------------
inline constexpr auto rot2 = lut::rotation_table<rotkit::rotation2<double>, 64>();
inline constexpr auto rotx = lut::rotation_table<rotkit::axis_rotation<rotkit::axis::x, float>, 48>();
template <class A>
constexpr bool all_rotations(const A& a) {
  for (const auto& r : a)
    if (!rotkit::is_rotation(r.matrix())) return false;
  return true;
}
static_assert(all_rotations(rot2) && all_rotations(rotx));
static_assert(rot2[16].cos() == 0.0 && rot2[16].sin() == 1.0 && rot2[32].cos() == -1.0);
static_assert(rot2[16] * rotkit::vec2<double>{1, 0} == rotkit::vec2<double>{0, 1});
static_assert(rotx[12].matrix() == rotkit::mat3<float>{1, 0, 0, 0, 0, -1, 0, 1, 0});
static_assert(rot2[5].cos() == lut::cos_table<double, 64>()[5] && rot2[5].sin() == lut::sin_table<double, 64>()[5]);
inline constexpr auto rq = lut::rotation_table<rotkit::fixed_rotation2<q15>, 16>();
static_assert(rq[4].cos().raw() == 0 && rq[4].sin() == q15::max() && rq[12].sin() == q15::min());
static_assert(std::is_trivially_copyable_v<std::remove_cv_t<decltype(rq)>>);

// ---------------------------------------------------------------------------------------------
// Interpolated look-up (constexpr too): nodes reproduce the table, wrap-around
// ---------------------------------------------------------------------------------------------
static_assert(lut::lookup_linear(s256, rotkit::turns<float>{0.25f}) == 1.0f);
static_assert(lut::lookup_nearest(s256, rotkit::turns<float>{-0.75f}) == 1.0f);
static_assert(lut::lookup_cubic(s256, rotkit::turns<float>{5.5f}) == 0.0f);
static_assert(lut::lookup_linear(s12d, rotkit::turns<double>{1.0 / 24}) == 0.25);

// ---------------------------------------------------------------------------------------------
// The 4096-entry q15 sincos table (quarter-wave evaluation: 1025 sines) in default limits
// ---------------------------------------------------------------------------------------------
inline constexpr auto big = lut::sincos_table<q15, 4096>();
static_assert(sizeof(big) == 4096 * 4);
static_assert(big[1024].sin == q15::max() && big[1024].cos.raw() == 0 && big[3072].sin.raw() == -32768);
static_assert(big[512].sin.raw() == 23170 && big[512].cos.raw() == 23170);  // RN(32768 / sqrt 2) = RN(23170.475)

// ---------------------------------------------------------------------------------------------
// The range limit, den N < 2^48, exactly as documented (den (N + 1) <= 2^48 was enforced before)
// ---------------------------------------------------------------------------------------------
constexpr std::int64_t two47 = std::int64_t{1} << 47;
static_assert(lut::is_valid_range({0, 1, two47 - 1}, 2));                                  // den N = 2^48 - 2
static_assert(lut::is_valid_range({5, 7, 3}, ((two47 << 1) - 1) / 3));                     // den N = 2^48 - 1
static_assert(!lut::is_valid_range({5, 7, 3}, ((two47 << 1) - 1) / 3 + 1));                // 2^48 + 2
static_assert(!lut::is_valid_range({0, 1, std::int64_t{1} << 24}, std::size_t{1} << 24));  // den N = 2^48
static_assert(lut::is_valid_range({0, 1, std::int64_t{1} << 24}, (std::size_t{1} << 24) - 1));
// a table at the limit compiles (it was lut_error_invalid_range): 1/(2^48 - 2) turn
inline constexpr auto at_limit = lut::sincos_table<double, 2>({1, 2, two47 - 1});
static_assert(at_limit[0].cos == 1.0 && at_limit[0].sin > 0 && at_limit[1].sin > at_limit[0].sin);
static_assert(at_limit[0].sin == *lut::try_sin_entry<double>({1, 2, two47 - 1}, 2, 0));

}  // namespace
