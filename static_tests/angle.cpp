// Compile-time suite: typed angles (units, conversions, literals, arithmetic, normalisation).
// covers: REQ-API-1, REQ-API-2, REQ-API-3, REQ-API-4, REQ-API-5
#include <rotkit/angle.hpp>

#include <type_traits>

namespace {
using namespace rotkit::literals;
using rotkit::degrees;
using rotkit::gradians;
using rotkit::radians;
using rotkit::turns;

// ---------------------------------------------------------------------------------------------
// Types: literals and aliases
// ---------------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(90_deg), degrees<double>>);
static_assert(std::is_same_v<decltype(1.5_rad), radians<double>>);
static_assert(std::is_same_v<decltype(0.25_turn), turns<double>>);
static_assert(std::is_same_v<decltype(100_grad), gradians<double>>);
static_assert(std::is_same_v<decltype(90_degf), degrees<float>>);
static_assert(std::is_same_v<decltype(1.5_radf), radians<float>>);
static_assert(std::is_same_v<decltype(0.25_turnf), turns<float>>);
static_assert(std::is_same_v<decltype(100_gradf), gradians<float>>);
static_assert(std::is_same_v<radians<double>, rotkit::angle<double, rotkit::radian>>);
static_assert(std::is_same_v<degrees<float>::value_type, float>);
static_assert(std::is_same_v<degrees<float>::unit, rotkit::degree>);

// ---------------------------------------------------------------------------------------------
// Literal values: integer and floating spellings, correctly rounded (no long double on the way)
// ---------------------------------------------------------------------------------------------
static_assert((90_deg).value() == 90.0);
static_assert((1.5_rad).value() == 1.5);
static_assert((0.1_rad).value() == 0.1);
static_assert((0.1_radf).value() == 0.1f);
static_assert((1e-3_deg).value() == 1e-3);
static_assert((1'000_deg).value() == 1000.0);
static_assert((0x10_deg).value() == 16.0);
static_assert((33.333333333333333333333_gradf).value() == 33.333333333333333333333f);

// ---------------------------------------------------------------------------------------------
// Construction: explicit from numbers, never implicit to or from plain numbers
// ---------------------------------------------------------------------------------------------
static_assert(radians<double>{1.0}.value() == 1.0);
static_assert(radians<double>{}.value() == 0.0);
static_assert(std::is_constructible_v<radians<double>, double>);
static_assert(!std::is_convertible_v<double, radians<double>>);
static_assert(!std::is_convertible_v<radians<double>, double>);
static_assert(!std::is_constructible_v<double, radians<double>>);
static_assert(!std::is_convertible_v<int, degrees<double>>);
// a wider floating type is not rounded silently into a float angle
static_assert(!std::is_constructible_v<radians<float>, double>);
static_assert(std::is_trivially_copyable_v<degrees<double>>);
static_assert(sizeof(degrees<float>) == sizeof(float));

// ---------------------------------------------------------------------------------------------
// Unit conversion: implicit for the same value type, angle_cast for another value type
// ---------------------------------------------------------------------------------------------
static_assert(std::is_convertible_v<degrees<double>, radians<double>>);
static_assert(std::is_convertible_v<turns<double>, degrees<double>>);
static_assert(!std::is_convertible_v<degrees<double>, degrees<float>>);
static_assert(!std::is_convertible_v<degrees<float>, degrees<double>>);
constexpr degrees<double> d_from_turn = 0.25_turn;
static_assert(d_from_turn.value() == 90.0);
constexpr gradians<double> g_from_deg = 90_deg;
static_assert(g_from_deg.value() == 100.0);
constexpr turns<double> t_from_grad = 100_grad;
static_assert(t_from_grad.value() == 0.25);
constexpr radians<double> r_from_deg = 180_deg;
static_assert(r_from_deg.value() == 0x1.921fb54442d18p+1);  // RN(pi)
constexpr degrees<double> d_from_rad = radians<double>{0x1.921fb54442d18p+1};
static_assert(d_from_rad.value() == 180.0);
constexpr degrees<double> d_third = gradians<double>{100.0 / 3.0};
static_assert(d_third.value() == 0x1.e000000000001p+4);  // RN(RN(100/3) * 9/10): rounded once
static_assert(rotkit::angle_cast<turns<double>>(90_deg).value() == 0.25);
static_assert(rotkit::angle_cast<degrees<float>>(0.5_turn).value() == 180.0f);
static_assert(rotkit::angle_cast<radians<double>>(1_radf).value() == 1.0);
static_assert(rotkit::angle_cast<degrees<double>>(45_degf) == 45_deg);

// ---------------------------------------------------------------------------------------------
// Arithmetic and comparisons (same unit)
// ---------------------------------------------------------------------------------------------
static_assert(30_deg + 60_deg == 90_deg);
static_assert(30_deg - 60_deg == -30_deg);
static_assert(2 * 45_deg == 90_deg && 45_deg * 2 == 90_deg && 90_deg / 2 == 45_deg);
static_assert(0.5 * 90_deg == 45_deg);
static_assert(90_deg / 45_deg == 2.0);
static_assert(-(30_deg) == degrees<double>{-30});
static_assert(+(30_deg) == 30_deg);
static_assert(30_deg < 31_deg && 31_deg > 30_deg && 30_deg <= 30_deg && 30_deg >= 30_deg && 30_deg != 31_deg);
static_assert([] {
  auto a = 10_deg;
  a += 20_deg;
  a -= 5_deg;
  a *= 2.0;
  a /= 5.0;
  return a == 10_deg;
}());
// NaN compares unequal to itself and is not ordered
constexpr degrees<double> nan_deg{std::numeric_limits<double>::quiet_NaN()};
static_assert(!(nan_deg == nan_deg) && nan_deg != nan_deg && !(nan_deg <= nan_deg));
// detection: no mixed units and no foreign scalar types
template <class A, class B, class = void>
struct can_add : std::false_type {};
template <class A, class B>
struct can_add<A, B, std::void_t<decltype(std::declval<A>() + std::declval<B>())>>
    : std::bool_constant<!std::is_void_v<decltype(std::declval<A>() + std::declval<B>())>> {};
static_assert(can_add<degrees<double>, degrees<double>>::value);
static_assert(!can_add<degrees<double>, double>::value);
static_assert(!can_add<degrees<double>, degrees<float>>::value);
template <class A, class S, class = void>
struct can_scale : std::false_type {};
template <class A, class S>
struct can_scale<A, S, std::void_t<decltype(std::declval<A>() * std::declval<S>())>> : std::true_type {};
static_assert(can_scale<degrees<float>, float>::value && can_scale<degrees<float>, int>::value);
static_assert(!can_scale<degrees<float>, double>::value);  // no silent double in float code

// ---------------------------------------------------------------------------------------------
// Normalisation into [-half turn, half turn): exact in the angle's own unit
// ---------------------------------------------------------------------------------------------
static_assert((370_deg).wrapped() == 10_deg);
static_assert((180_deg).wrapped() == -180_deg);
static_assert((-180_deg).wrapped() == -180_deg);
static_assert((540_deg).wrapped() == -180_deg);
static_assert((-190_deg).wrapped() == 170_deg);
static_assert((359.5_deg).wrapped() == -0.5_deg);
static_assert(degrees<double>{1e17}.wrapped() == degrees<double>{-80});  // 10^17 = 280 (mod 360)
static_assert(degrees<double>{1e17 + 80}.wrapped().value() == 0);
static_assert(degrees<double>{1e17 + 90}.wrapped().value() == 16);  // 1e17 + 90 rounds to 1e17 + 96
static_assert(degrees<double>{0x1p1000}.wrapped().value() == 16);   // 2^1000 mod 360 = 16
static_assert(degrees<float>{1e30f}.wrapped().value() == 120.0f);   // 1e30f = 1000000015047466219876688855040
static_assert((1.75_turn).wrapped() == -0.25_turn);
static_assert((0.5_turn).wrapped() == -0.5_turn);
static_assert((450_grad).wrapped() == 50_grad);
static_assert((-0.0_deg).wrapped().value() == 0.0);
static_assert(rotkit::detail::sign_bit((-0.0_deg).wrapped().value()));  // sign of zero kept
static_assert((3_rad).wrapped() == 3_rad);
static_assert((4_rad).wrapped().value() == -0x1.243f6a8885a31p+1);  // RN(4 - 2 pi)
static_assert((4_rad).wrapped().value() < 0 && (4_rad).wrapped().value() > -3);
static_assert(rotkit::detail::is_nan(degrees<double>{std::numeric_limits<double>::infinity()}.wrapped().value()));

}  // namespace
