// Compile-time suite: Q15/Q31 fixed point, fixed_rotation2, Clarke / Park / inverse Park.
// covers: REQ-ACC-10, REQ-ACC-11, REQ-FW-1, REQ-FW-3
#include <rotkit/clarke_park.hpp>
#include <rotkit/fixed.hpp>

#include <cstdint>
#include <limits>
#include <type_traits>

namespace {
using rotkit::q15;
using rotkit::q31;
using R15 = rotkit::fixed_rotation2<q15>;
using R31 = rotkit::fixed_rotation2<q31>;
constexpr q15 h(double x) { return q15::from_double(x); }
constexpr q31 w(double x) { return q31::from_double(x); }

// ---------------------------------------------------------------------------------------------
// Representation: one integer, trivially copyable, no conversions from plain numbers
// ---------------------------------------------------------------------------------------------
static_assert(sizeof(q15) == 2 && sizeof(q31) == 4);
static_assert(std::is_trivially_copyable_v<q15> && std::is_trivially_copyable_v<q31>);
static_assert(!std::is_convertible_v<double, q15> && !std::is_convertible_v<int, q31>);
static_assert(!std::is_convertible_v<q15, q31> && !std::is_convertible_v<q31, q15>);
static_assert(q15{}.raw() == 0 && q15::lsb().raw() == 1 && q15::max().raw() == 32767 && q15::min().raw() == -32768);

// ---------------------------------------------------------------------------------------------
// Conversion from double/float: round to nearest, ties to even, saturate (+1 -> max)
// ---------------------------------------------------------------------------------------------
static_assert(h(0.5).raw() == 16384 && h(-0.5).raw() == -16384 && h(-1.0).raw() == -32768);
static_assert(h(1.0).raw() == 32767 && h(2.0).raw() == 32767 && h(-3.0).raw() == -32768);
static_assert(w(1.0).raw() == 2147483647 && w(-1.0).raw() == -2147483647 - 1);
static_assert(h(0x1p-16).raw() == 0 && h(3 * 0x1p-16).raw() == 2 && h(-3 * 0x1p-16).raw() == -2);  // ties to even
static_assert(h(5 * 0x1p-16).raw() == 2 && h(-5 * 0x1p-16).raw() == -2);                           // ties to even
static_assert(h(0x1.8p-16).raw() == 1 && h(-0x1.8p-16).raw() == -1);                               // 0.75 LSB -> 1
static_assert(h(1.0 - 0x1p-16).raw() == 32767 && h(-1.0 + 0x1p-16).raw() == -32768);  // -32767.5: tie to even
static_assert(w(0x1p-32).raw() == 0 && w(3 * 0x1p-32).raw() == 2 && w(0x1p-31).raw() == 1);
static_assert(h(std::numeric_limits<double>::quiet_NaN()).raw() == 0);
static_assert(q15::from_float(0.25f).raw() == 8192 && q31::from_float(-0.25f).raw() == -536870912);
static_assert(h(0.3).to_double() == 9830 * 0x1p-15 && w(-1.0).to_double() == -1.0);
static_assert(q31::max().to_float() == 1.0f && q15::max().to_float() == 32767 * 0x1p-15f);  // q31 to float rounds

// ---------------------------------------------------------------------------------------------
// Saturating +, -, unary -; rounding, saturating *
// ---------------------------------------------------------------------------------------------
static_assert((h(0.75) + h(0.75)) == q15::max() && (h(-0.75) + h(-0.75)) == q15::min());
static_assert((h(0.25) + h(0.5)).raw() == 24576 && (h(0.25) - h(0.5)).raw() == -8192);
static_assert((q15::min() - q15::lsb()) == q15::min() && (q15::max() - q15::min()) == q15::max());
static_assert(-q15::min() == q15::max() && -q31::min() == q31::max() && (-h(0.5)).raw() == -16384);
static_assert((q15::min() * q15::min()) == q15::max() && (q31::min() * q31::min()) == q31::max());
static_assert((q15::min() * q15::max()).raw() == -32767 && (q15::max() * q15::max()).raw() == 32766);
static_assert((h(0.5) * h(0.5)).raw() == 8192 && (h(-0.5) * h(0.5)).raw() == -8192);
static_assert((q15::lsb() * h(0.5)).raw() == 0);  // 0.5 LSB: tie to even 0
static_assert((q15::from_raw(3) * h(0.5)).raw() == 2 && (q15::from_raw(-3) * h(0.5)).raw() == -2);  // 1.5 -> 2
static_assert((q15::from_raw(5) * h(0.5)).raw() == 2 && (q15::from_raw(-5) * h(0.5)).raw() == -2);  // 2.5 -> 2
static_assert((q31::from_raw(3) * w(0.5)).raw() == 2 && (q31::max() * q31::max()).raw() == 2147483646);
static_assert(rotkit::fixed_cast<q31>(h(-0.5)).raw() == -1073741824 &&
              rotkit::fixed_cast<q31>(q15::min()) == q31::min());
static_assert(rotkit::fixed_cast<q15>(q31::max()) == q15::max() &&
              rotkit::fixed_cast<q15>(q31::from_raw(0x8000)).raw() == 0);
static_assert(rotkit::fixed_cast<q15>(q31::from_raw(0x18000)).raw() == 2 &&
              rotkit::fixed_cast<q15>(q31::from_raw(-0x18000)).raw() == -2);

// ---------------------------------------------------------------------------------------------
// The rounding helpers do not rely on >> of negatives: floor division, ties to even
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::detail::round_shift(-3, 1) == -2 && rotkit::detail::round_shift(-1, 1) == 0);
static_assert(rotkit::detail::round_shift(-5, 2) == -1 && rotkit::detail::round_shift(-6, 2) == -2);
static_assert(rotkit::detail::round_shift_sum(std::int64_t{1} << 62, std::int64_t{1} << 62, 31) == std::int64_t{1}
                                                                                                       << 32);
static_assert(rotkit::detail::mul_round_shift(-3, 1, 1) == -2 &&
              rotkit::detail::mul_round_shift(7, std::uint64_t{1} << 62, 64) == 2);
static_assert(rotkit::detail::mul_round_shift(5, std::uint64_t{1} << 62, 65) == 1 &&
              rotkit::detail::mul_round_shift(-6, std::uint64_t{1} << 62, 65) == -1);

// ---------------------------------------------------------------------------------------------
// fixed_rotation2: quarter turns, the identity, saturation edges, compile time == run time code
// ---------------------------------------------------------------------------------------------
constexpr rotkit::vec2<q15> ex{h(0.5), q15{}};
constexpr R15 quarter = R15::from_cos_sin(q15{}, q15::max());                     // +1 saturated
static_assert((quarter * ex)[0].raw() == 0 && (quarter * ex)[1].raw() == 16384);  // 0.5 * 32767/32768 rounds to 16384
static_assert((R15{} * ex)[0] == h(0.5) && (R15{} * ex)[1] == q15{});
constexpr R15 minus = R15::from_cos_sin(q15{}, q15::min());  // sin = -1 exactly
static_assert((minus * ex)[1].raw() == -16384 && (minus * rotkit::vec2<q15>{q15{}, h(0.5)})[0].raw() == 16384);
constexpr R31 worst = R31::from_cos_sin(q31::min(), q31::min());  // not a rotation, but no UB
static_assert((worst * rotkit::vec2<q31>{q31::min(), q31::min()})[1] == q31::max());
static_assert((worst * rotkit::vec2<q31>{q31::min(), q31::min()})[0] == q31{});
static_assert(R15{rotkit::turns<double>{0.25}}.sin() == q15::max() && R15{rotkit::turns<double>{0.25}}.cos() == q15{});
static_assert(R31{rotkit::turns<double>{0.125}}.cos().raw() == 1518500250);  // RN(2^31 / sqrt 2)

// ---------------------------------------------------------------------------------------------
// Clarke, Park, inverse Park
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::clarke(h(0.5), h(-0.25)).alpha == h(0.5) && rotkit::clarke(h(0.5), h(-0.25)).beta.raw() == 0);
static_assert(rotkit::clarke(q15{}, h(0.5)).beta.raw() == 18919);          // RN(32768 / sqrt 3) = 18918.6
static_assert(rotkit::clarke(q15::max(), q15::max()).beta == q15::max());  // 1.73: saturates
static_assert(rotkit::clarke(q31{}, w(0.5)).beta.raw() == 1239850262);     // RN(2^31 / sqrt 3)
static_assert(rotkit::clarke(q31::min(), q31::min()).beta == q31::min());
constexpr rotkit::alpha_beta<q15> ab{h(0.5), h(0.25)};
static_assert(rotkit::park(ab, R15{}).d == h(0.5) && rotkit::park(ab, R15{}).q == h(0.25));
static_assert(rotkit::park(ab, quarter).d.raw() == 8192 && rotkit::park(ab, quarter).q.raw() == -16384);
static_assert(rotkit::park(ab, minus).d.raw() == -8192 &&
              rotkit::park(ab, minus).q.raw() == 16384);  // no saturated -sin
static_assert(rotkit::inverse_park(rotkit::park(ab, R15{}), R15{}).alpha == h(0.5));
static_assert(rotkit::inverse_park(rotkit::dq<q15>{h(0.5), h(0.25)}, quarter).alpha.raw() == -8192);

}  // namespace
