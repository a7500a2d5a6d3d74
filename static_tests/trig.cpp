// Compile-time suite: trigonometry of typed angles and the plain-number kernels.
// covers: REQ-ACC-3, REQ-BAD-1, REQ-DET-5, REQ-API-1
#include <rotkit/trig.hpp>

#include <limits>
#include <type_traits>

#include "test_tools.h"

namespace {
using namespace rotkit::literals;
using rotkit::degrees;
using rotkit::radians;
using rotkit::detail::is_nan;
using rotkit::detail::sign_bit;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr float inff = std::numeric_limits<float>::infinity();
constexpr double sqrt1_2 = 0x1.6a09e667f3bcdp-1;  // RN(sqrt(2)/2), MPFR
constexpr double sqrt3_2 = 0x1.bb67ae8584caap-1;  // RN(sqrt(3)/2), MPFR
constexpr float sqrt1_2f = 0x1.6a09e6p-1f;
constexpr float sqrt3_2f = 0x1.bb67aep-1f;

// ---------------------------------------------------------------------------------------------
// A plain number is not an angle: sin, cos, sincos and tan of a number resolve to deleted overloads,
// so a detection idiom sees the call as invalid (the messages: static_tests/fail/plain_number_*.cpp)
// ---------------------------------------------------------------------------------------------
ROTKIT_TEST_CALLABLE(sin_fn, rotkit::sin)
ROTKIT_TEST_CALLABLE(cos_fn, rotkit::cos)
ROTKIT_TEST_CALLABLE(sincos_fn, rotkit::sincos)
ROTKIT_TEST_CALLABLE(tan_fn, rotkit::tan)
template <class F>
constexpr bool refuses_plain_numbers =
    !std::is_invocable_v<F, double> && !std::is_invocable_v<F, float> && !std::is_invocable_v<F, int> &&
    !std::is_invocable_v<F, long double> && !std::is_invocable_v<F, unsigned char> && !std::is_invocable_v<F, bool>;
template <class F>
constexpr bool takes_angles = std::is_invocable_v<F, radians<double>> && std::is_invocable_v<F, degrees<float>> &&
                              std::is_invocable_v<F, rotkit::turns<double>>;
static_assert(refuses_plain_numbers<sin_fn> && takes_angles<sin_fn>);
static_assert(refuses_plain_numbers<cos_fn> && takes_angles<cos_fn>);
static_assert(refuses_plain_numbers<sincos_fn> && takes_angles<sincos_fn>);
static_assert(refuses_plain_numbers<tan_fn> && takes_angles<tan_fn>);
// the radian kernels take the plain numbers
static_assert(std::is_invocable_r_v<double, decltype(&rotkit::math::sin<double>), double>);

// ---------------------------------------------------------------------------------------------
// Exact and correctly rounded values at special angles (degrees, turns, gradians)
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::sin(0_deg) == 0 && rotkit::cos(0_deg) == 1);
static_assert(rotkit::sin(30_deg) == 0.5 && rotkit::cos(60_deg) == 0.5);
static_assert(rotkit::sin(150_deg) == 0.5 && rotkit::sin(-30_deg) == -0.5 && rotkit::cos(120_deg) == -0.5);
static_assert(rotkit::sin(45_deg) == sqrt1_2 && rotkit::cos(45_deg) == sqrt1_2);
static_assert(rotkit::sin(135_deg) == sqrt1_2 && rotkit::cos(135_deg) == -sqrt1_2);
static_assert(rotkit::cos(30_deg) == sqrt3_2 && rotkit::sin(60_deg) == sqrt3_2);
static_assert(rotkit::sin(30_degf) == 0.5f && rotkit::sin(45_degf) == sqrt1_2f && rotkit::cos(30_degf) == sqrt3_2f);
static_assert(rotkit::sin(0.125_turn) == sqrt1_2 && rotkit::cos(50_grad) == sqrt1_2);
// multiples of a quarter turn: exactly 0 and +-1, in every periodic unit and at any magnitude
static_assert(rotkit::sin(90_deg) == 1 && rotkit::cos(90_deg) == 0);
static_assert(rotkit::sin(180_deg) == 0 && rotkit::cos(180_deg) == -1);
static_assert(rotkit::sin(270_deg) == -1 && rotkit::cos(270_deg) == 0);
static_assert(rotkit::sin(-90_deg) == -1 && rotkit::cos(-180_deg) == -1);
static_assert(rotkit::sin(0.25_turn) == 1 && rotkit::cos(0.5_turn) == -1 && rotkit::sin(0.75_turn) == -1);
static_assert(rotkit::sin(100_grad) == 1 && rotkit::cos(200_grad) == -1 && rotkit::sin(300_grad) == -1);
static_assert(rotkit::sin(degrees<double>{0x1p52 + 74}) == 1);  // 2^52 = 16 (mod 360): 2^52 + 74 = 90
static_assert(rotkit::cos(degrees<double>{0x1p52 + 164}) == -1 && rotkit::sin(degrees<double>{0x1p52 + 164}) == 0);
static_assert(rotkit::sin(degrees<double>{1e17 + 80}) == 0 &&
              rotkit::cos(degrees<double>{1e17 + 80}) == 1);                   // 1e17 = 280
static_assert(rotkit::sin(degrees<double>{0x1p1000}) == rotkit::sin(16_deg));  // 2^1000 = 16 (mod 360)
static_assert(rotkit::sin(degrees<float>{1e30f}) == rotkit::sin(60_degf) &&
              rotkit::cos(degrees<float>{1e30f}) == -0.5f);         // 1e30f = 120
static_assert(rotkit::sin(degrees<float>{0x1p23f + 202}) == 1.0f);  // 2^23 = 248 (mod 360)
static_assert(rotkit::sin(90_degf) == 1.0f && rotkit::cos(90_degf) == 0.0f);
// the sign of zero: sin(-0) = -0, cos(+-0) = +1
static_assert(sign_bit(rotkit::sin(-0.0_deg)) && !sign_bit(rotkit::sin(0.0_deg)));
static_assert(sign_bit(rotkit::math::sin(-0.0)) && rotkit::math::cos(-0.0) == 1);
static_assert(sign_bit(rotkit::math::sin(-0.0f)));

// ---------------------------------------------------------------------------------------------
// Symmetries the kernels keep exactly: sin odd, cos even, sincos = (sin, cos)
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::sin(-1.25_rad) == -rotkit::sin(1.25_rad) && rotkit::cos(-1.25_rad) == rotkit::cos(1.25_rad));
static_assert(rotkit::sin(-17_deg) == -rotkit::sin(17_deg) && rotkit::cos(-17_deg) == rotkit::cos(17_deg));
static_assert(rotkit::sincos(1.25_rad).sin == rotkit::sin(1.25_rad) &&
              rotkit::sincos(1.25_rad).cos == rotkit::cos(1.25_rad));
static_assert(rotkit::sincos(1e22_rad).sin == rotkit::math::sin(1e22) &&
              rotkit::sincos(1e22_rad).cos == rotkit::math::cos(1e22));
static_assert(rotkit::sincos(37_deg).sin == rotkit::sin(37_deg) && rotkit::sincos(37_deg).cos == rotkit::cos(37_deg));
static_assert(rotkit::sincos(0.7_radf).sin == rotkit::sin(0.7_radf));
// complementary angles in degrees reduce to the same remainder: sin(90 - x) == cos(x) exactly
static_assert(rotkit::sin(90_deg - 17_deg) == rotkit::cos(17_deg));
static_assert(rotkit::cos(90_deg - 17_deg) == rotkit::sin(17_deg));
static_assert(rotkit::sin(17_deg + 360_deg) == rotkit::sin(17_deg));

// ---------------------------------------------------------------------------------------------
// Known values in radians (correctly rounded references, MPFR)
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::math::sin(1.0) == 0x1.aed548f090ceep-1);    // sin(1)
static_assert(rotkit::math::cos(1.0) == 0x1.14a280fb5068cp-1);    // cos(1)
static_assert(rotkit::math::sin(1e22) == -0x1.b453ab76bf397p-1);  // -0.8522008497671888017727...
static_assert(rotkit::math::sin(1.0f) == 0x1.aed548p-1f);
static_assert(rotkit::math::sin(0x1p-30) == 0x1p-30 && rotkit::math::cos(0x1p-30) == 1);
static_assert(rotkit::sin(radians<double>{0x1.921fb54442d18p+1}) ==
              0x1.1a62633145c07p-53);  // sin(RN(pi)) = pi - RN(pi)

// ---------------------------------------------------------------------------------------------
// Special values: NaN in, NaN out; sin and cos of +-Inf are NaN
// ---------------------------------------------------------------------------------------------
static_assert(is_nan(rotkit::math::sin(inf)) && is_nan(rotkit::math::sin(-inf)) && is_nan(rotkit::math::cos(inf)));
static_assert(is_nan(rotkit::math::sin(qnan)) && is_nan(rotkit::math::cos(qnan)));
static_assert(is_nan(rotkit::sin(degrees<double>{inf})) && is_nan(rotkit::cos(degrees<double>{qnan})));
static_assert(is_nan(rotkit::math::sin(inff)) && is_nan(rotkit::sincos(degrees<float>{inff}).cos));

// ---------------------------------------------------------------------------------------------
// atan2: C Annex F special cases, quadrants, radians<T> result
// ---------------------------------------------------------------------------------------------
constexpr double pi = 0x1.921fb54442d18p+1, pi_2 = 0x1.921fb54442d18p+0, pi_4 = 0x1.921fb54442d18p-1;
static_assert(std::is_same_v<decltype(rotkit::atan2(1.0, 1.0)), radians<double>>);
static_assert(std::is_same_v<decltype(rotkit::atan2(1.0f, 1.0f)), radians<float>>);
static_assert(rotkit::atan2(0.0, 1.0).value() == 0 && !sign_bit(rotkit::atan2(0.0, 1.0).value()));
static_assert(sign_bit(rotkit::atan2(-0.0, 1.0).value()) && rotkit::atan2(-0.0, 0.0).value() == 0);
static_assert(rotkit::atan2(0.0, -0.0).value() == pi && rotkit::atan2(-0.0, -0.0).value() == -pi);
static_assert(rotkit::atan2(0.0, -1.0).value() == pi && rotkit::atan2(-0.0, -1.0).value() == -pi);
static_assert(rotkit::atan2(1.0, 0.0).value() == pi_2 && rotkit::atan2(-1.0, -0.0).value() == -pi_2);
static_assert(rotkit::atan2(1.0, inf).value() == 0 && rotkit::atan2(1.0, -inf).value() == pi);
static_assert(rotkit::atan2(-1.0, -inf).value() == -pi && rotkit::atan2(inf, 1.0).value() == pi_2);
static_assert(rotkit::atan2(inf, inf).value() == pi_4 && rotkit::atan2(-inf, -inf).value() == -3 * pi_4);
static_assert(is_nan(rotkit::atan2(qnan, 1.0).value()) && is_nan(rotkit::atan2(1.0, qnan).value()));
static_assert(rotkit::atan2(1.0, 1.0).value() == pi_4 && rotkit::atan2(-1.0, -1.0).value() == -3 * pi_4);
static_assert(rotkit::atan2(1.0, -1.0).value() == 0x1.2d97c7f3321d2p+1);  // RN(3 pi / 4)
static_assert(rotkit::atan2(1e300, 1e-300).value() == pi_2 && rotkit::atan2(1e-300, 1e300).value() == 1e-300 / 1e300);
// atan2 of a rotation's (sin, cos) recovers the angle
static_assert(rotkit::atan2(rotkit::sin(0.5_rad), rotkit::cos(0.5_rad)).value() == 0.5);
static_assert(rotkit::math::atan(1.0) == pi_4 && rotkit::math::atan(inf) == pi_2 && sign_bit(rotkit::math::atan(-0.0)));

// ---------------------------------------------------------------------------------------------
// sqrt (correctly rounded) and hypot (no spurious overflow)
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::math::sqrt(4.0) == 2 && rotkit::math::sqrt(2.0) == 0x1.6a09e667f3bcdp+0);
static_assert(rotkit::math::sqrt(2.0f) == 0x1.6a09e6p+0f);
static_assert(rotkit::math::sqrt(0x1p-1074) == 0x1p-537);  // smallest subnormal
static_assert(rotkit::math::sqrt(std::numeric_limits<double>::max()) == 0x1.fffffffffffffp+511);
static_assert(sign_bit(rotkit::math::sqrt(-0.0)) && rotkit::math::sqrt(inf) == inf && is_nan(rotkit::math::sqrt(-1.0)));
static_assert(rotkit::math::hypot(3.0, 4.0) == 5 && rotkit::math::hypot(3.0f, -4.0f) == 5);
static_assert(rotkit::math::hypot(3e300, 4e300) == 5e300 && rotkit::math::hypot(3e-300, 4e-300) == 5e-300);
static_assert(rotkit::math::hypot(inf, qnan) == inf && is_nan(rotkit::math::hypot(1.0, qnan)));
static_assert(rotkit::math::hypot(1.0, 0x1p-60) == 1);

}  // namespace
