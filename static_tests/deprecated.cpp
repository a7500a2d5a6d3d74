// Compile-time suite: the deprecated spellings still compile and return exactly what their
// replacements return (CHANGELOG.md, "Deprecated"). The only file of the project that uses them;
// the deprecation warnings are switched off here, for this file alone.
// covers: REQ-API-22
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
#include <rotkit/rotkit.hpp>

#include <limits>
#include <optional>

namespace {
using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::rotation3;

// rotation3::from_matrix -> the checked constructor; try_from_matrix -> try_make
constexpr mat3<double> good = (rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg)).matrix();
constexpr mat3<double> skewed{1, 0.001, 0, 0, 1, 0, 0, 0, 1};
static_assert(rotation3<double>::from_matrix(good) == rotation3<double>{good});
static_assert(rotation3<double>::from_matrix(skewed, 0.01) == rotation3<double>{skewed, 0.01});
static_assert(rotation3<double>::try_from_matrix(good) == rotation3<double>::try_make(good));
static_assert(rotation3<double>::try_from_matrix(skewed, 0.01) == rotation3<double>::try_make(skewed, 0.01));
static_assert(!rotation3<double>::try_from_matrix(skewed) && !rotation3<float>::try_from_matrix(mat3<float>{}));
static_assert(rotation3<float>::from_matrix(rotkit::rot_y(0.25_turnf).matrix()) ==
              rotation3<float>{rotkit::rot_y(0.25_turnf).matrix()});

// angle::normalized() -> wrapped()
template <class A>
constexpr bool same_wrap(A a) {
  const auto o = a.normalized().value(), n = a.wrapped().value();
  return rotkit::detail::to_bits(o) == rotkit::detail::to_bits(n);
}
static_assert(same_wrap(370_deg) && same_wrap(-0.0_deg) && same_wrap(4_rad) && same_wrap(1e17_deg) &&
              same_wrap(1.75_turnf) && same_wrap(450_grad) && same_wrap(rotkit::radians<float>{1e30f}) &&
              same_wrap(rotkit::degrees<double>{std::numeric_limits<double>::infinity()}));

// fixed_rotation2::from_angle -> the constructor
using R15 = rotkit::fixed_rotation2<rotkit::q15>;
using R31 = rotkit::fixed_rotation2<rotkit::q31>;
static_assert(R15::from_angle(0.125_turn) == R15{0.125_turn} && R15::from_angle(-30_deg) == R15{-30_deg});
static_assert(R31::from_angle(1_rad) == R31{1_rad} &&
              R31::from_angle(rotkit::turns<double>{0.25}) == R31{rotkit::turns<double>{0.25}});

// lut::sin_entry / cos_entry -> try_sin_entry / try_cos_entry
namespace lut = rotkit::lut;
static_assert(lut::sin_entry<rotkit::q15>(lut::full_turn, 1024, 256) ==
              lut::try_sin_entry<rotkit::q15>(lut::full_turn, 1024, 256));
static_assert(lut::cos_entry<double>(lut::quarter_wave, 37, 5) == lut::try_cos_entry<double>(lut::quarter_wave, 37, 5));
static_assert(lut::sin_entry<float>(lut::full_turn, 1000, 123) == lut::try_sin_entry<float>(lut::full_turn, 1000, 123));
static_assert(!lut::sin_entry<float>(lut::full_turn, 0, 0) &&
              !lut::cos_entry<rotkit::q31>(lut::turn_range{1, 1, 4}, 8, 0));
}  // namespace
