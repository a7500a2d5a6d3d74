// Compile-time suite: tan of typed angles and plain numbers, asin and acos. Every reference value
// is MPFR's (mpfr_tan, mpfr_tanu, mpfr_asin, mpfr_acos, mpfr_const_pi at 200 bits) rounded once to
// nearest; tests/inverse_trig_test.cpp recomputes the ones marked "MPFR" at run time.
#include <rotkit/trig.hpp>

#include <limits>

namespace {
using namespace rotkit::literals;
using rotkit::degrees;
using rotkit::gradians;
using rotkit::turns;
using rotkit::detail::is_nan;
using rotkit::detail::sign_bit;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr float inff = std::numeric_limits<float>::infinity();
constexpr double pi = 0x1.921fb54442d18p+1;    // RN(pi), MPFR
constexpr double pi_2 = 0x1.921fb54442d18p+0;  // RN(pi/2)
constexpr double pi_3 = 0x1.0c152382d7366p+0;  // RN(pi/3), MPFR
constexpr double pi_6 = 0x1.0c152382d7366p-1;  // RN(pi/6), MPFR
constexpr float pif = 0x1.921fb6p+1f;
constexpr float pi_2f = 0x1.921fb6p+0f;
constexpr float pi_6f = 0x1.0c1524p-1f;             // MPFR
constexpr double sqrt3 = 0x1.bb67ae8584caap+0;      // RN(sqrt 3) = mpfr_tanu(60, 360)
constexpr double inv_sqrt3 = 0x1.279a74590331cp-1;  // RN(1/sqrt 3) = mpfr_tanu(30, 360)
constexpr bool is_pos_zero(double v) { return v == 0 && !sign_bit(v); }
constexpr bool is_neg_zero(double v) { return v == 0 && sign_bit(v); }

// ---------------------------------------------------------------------------------------------
// tan of degrees, turns, gradians: exact values at special angles, reduced exactly
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::tan(45_deg) == 1 && rotkit::tan(-45_deg) == -1 && rotkit::tan(135_deg) == -1);
static_assert(rotkit::tan(225_deg) == 1 && rotkit::tan(-135_deg) == 1 && rotkit::tan(315_deg) == -1);
static_assert(rotkit::tan(0.125_turn) == 1 && rotkit::tan(50_grad) == 1 && rotkit::tan(150_grad) == -1);
static_assert(rotkit::tan(45_degf) == 1.0f && rotkit::tan(0.375_turnf) == -1.0f);
static_assert(rotkit::tan(30_deg) == inv_sqrt3 && rotkit::tan(60_deg) == sqrt3);
static_assert(rotkit::tan(-30_deg) == -inv_sqrt3 && rotkit::tan(120_deg) == -sqrt3 &&
              rotkit::tan(210_deg) == inv_sqrt3);
static_assert(rotkit::tan(30_degf) == 0x1.279a74p-1f && rotkit::tan(60_degf) == 0x1.bb67aep+0f);
static_assert(is_pos_zero(rotkit::tan(degrees<double>{1e17 + 80})));           // 1e17 = 280 (mod 360): 360 = 0
static_assert(rotkit::tan(degrees<double>{0x1p1000}) == rotkit::tan(16_deg));  // 2^1000 = 16 (mod 360)
// the poles: C23 tanpi's infinities (the values mpfr_tanu returns): +Inf at 90 + 360 n degrees
static_assert(rotkit::tan(90_deg) == inf && rotkit::tan(-90_deg) == -inf);
static_assert(rotkit::tan(270_deg) == -inf && rotkit::tan(-270_deg) == inf && rotkit::tan(450_deg) == inf);
static_assert(rotkit::tan(0.25_turn) == inf && rotkit::tan(-0.25_turn) == -inf && rotkit::tan(100_grad) == inf);
static_assert(rotkit::tan(90_degf) == inff && rotkit::tan(degrees<double>{0x1p52 + 74}) == inf);  // 2^52+74 = 90
// zeros at whole half turns, signed as tanpi: +0 for even, -0 for odd counts, mirrored for a < 0
static_assert(is_pos_zero(rotkit::tan(0_deg)) && is_neg_zero(rotkit::tan(-0.0_deg)));
static_assert(is_neg_zero(rotkit::tan(180_deg)) && is_pos_zero(rotkit::tan(-180_deg)));
static_assert(is_pos_zero(rotkit::tan(360_deg)) && is_neg_zero(rotkit::tan(-360_deg)) &&
              is_neg_zero(rotkit::tan(540_deg)));
static_assert(is_neg_zero(rotkit::tan(0.5_turn)) && is_neg_zero(rotkit::tan(200_grad)) &&
              is_pos_zero(rotkit::tan(400_grad)));
// symmetries kept exactly: odd, period of a half turn, complement
static_assert(rotkit::tan(-17_deg) == -rotkit::tan(17_deg) && rotkit::tan(17_deg + 180_deg) == rotkit::tan(17_deg));
static_assert(rotkit::tan(197_deg) == rotkit::tan(17_deg) && rotkit::tan(-163_deg) == rotkit::tan(17_deg));

// ---------------------------------------------------------------------------------------------
// tan in radians
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::math::tan(0.5) == 0x1.17b4f5bf3474ap-1);  // MPFR
static_assert(rotkit::math::tan(1.0) == 0x1.8eb245cbee3a6p+0);  // MPFR
static_assert(rotkit::math::tan(1.0f) == 0x1.8eb246p+0f);       // MPFR
static_assert(rotkit::tan(0.5_rad) == rotkit::math::tan(0.5) && rotkit::tan(1.0_radf) == rotkit::math::tan(1.0f));
static_assert(rotkit::math::tan(-0.5) == -rotkit::math::tan(0.5) &&
              rotkit::math::tan(-1e22) == -rotkit::math::tan(1e22));
static_assert(rotkit::math::tan(0x1p-30) == 0x1p-30 && rotkit::math::tan(0x1p-1074) == 0x1p-1074);
static_assert(is_pos_zero(rotkit::math::tan(0.0)) && is_neg_zero(rotkit::math::tan(-0.0)));
static_assert(sign_bit(rotkit::math::tan(-0.0f)));
// next to the pole: tan(RN(pi/2)) = 1/(pi/2 - RN(pi/2)) - ..., large and finite, MPFR
static_assert(rotkit::math::tan(pi_2) == 0x1.d02967c31cdb5p+53 && rotkit::math::tan(-pi_2) == -0x1.d02967c31cdb5p+53);
static_assert(rotkit::math::tan(pi_2f) == -0x1.5d1494p+24f);
// tan(RN(pi)) = -(pi - RN(pi)) to working precision
static_assert(rotkit::math::tan(pi) == -0x1.1a62633145c07p-53);
static_assert(is_nan(rotkit::math::tan(inf)) && is_nan(rotkit::math::tan(-inf)) && is_nan(rotkit::math::tan(qnan)));
static_assert(is_nan(rotkit::math::tan(inff)) && is_nan(rotkit::tan(degrees<double>{inf})) &&
              is_nan(rotkit::tan(turns<float>{-inff})));
static_assert(is_nan(rotkit::tan(gradians<double>{qnan})));

// ---------------------------------------------------------------------------------------------
// asin and acos
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::math::asin(1.0) == pi_2 && rotkit::math::asin(-1.0) == -pi_2);
static_assert(rotkit::math::asin(0.5) == pi_6 && rotkit::math::asin(-0.5) == -pi_6);
static_assert(rotkit::math::asin(1.0f) == pi_2f && rotkit::math::asin(0.5f) == pi_6f);
static_assert(rotkit::math::acos(-1.0) == pi && rotkit::math::acos(-1.0f) == pif);
static_assert(rotkit::math::acos(0.0) == pi_2 && rotkit::math::acos(-0.0) == pi_2 && rotkit::math::acos(0.0f) == pi_2f);
static_assert(rotkit::math::acos(0.5) == pi_3 && rotkit::math::acos(-0.5) == 0x1.0c152382d7366p+1);  // 2pi/3, MPFR
static_assert(is_pos_zero(rotkit::math::acos(1.0)) && rotkit::math::acos(1.0f) == 0.0f &&
              !sign_bit(rotkit::math::acos(1.0f)));
static_assert(is_pos_zero(rotkit::math::asin(0.0)) && is_neg_zero(rotkit::math::asin(-0.0)) &&
              sign_bit(rotkit::math::asin(-0.0f)));
static_assert(rotkit::math::asin(0x1p-1074) == 0x1p-1074 && rotkit::math::asin(-0x1p-30) == -0x1p-30);
static_assert(rotkit::math::acos(0x1p-1074) == pi_2);
// acos(1 - 2^-53) = 2 asin(2^-27) = 2^-26 (1 + 2^-54/6 + ...): RN is 2^-26; float 1 - 2^-23 gives 2^-11
static_assert(rotkit::math::acos(1.0 - 0x1p-53) == 0x1p-26 && rotkit::math::acos(1.0f - 0x1p-23f) == 0x1p-11f);
static_assert(rotkit::math::asin(-0.75) == -rotkit::math::asin(0.75));
static_assert(is_nan(rotkit::math::asin(1.0000000000000002)) && is_nan(rotkit::math::acos(-1.0000000000000002)));
static_assert(is_nan(rotkit::math::asin(inf)) && is_nan(rotkit::math::acos(-inf)) && is_nan(rotkit::math::asin(qnan)));
static_assert(is_nan(rotkit::math::acos(qnan)) && is_nan(rotkit::math::asin(1.0000001f)) &&
              is_nan(rotkit::math::acos(inff)));
// the radians<T> wrappers
static_assert(rotkit::asin(0.5).value() == pi_6 && rotkit::acos(-1.0).value() == pi);
static_assert(rotkit::sin(rotkit::asin(1.0)) == 1.0);
static_assert(rotkit::asin(0.5f).value() == pi_6f);

}  // namespace
