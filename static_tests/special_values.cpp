// Compile-time suite: the special-value table (+-0, +-smallest subnormal, +-smallest normal,
// +-largest, +-Inf, NaN, neighbours of quarter turns) through rotkit's functions in constant
// evaluation, the same rows as tests/special_values_test.cpp checks at run time.
//
// Run-time only (not here), because constant evaluation refuses them:
//   * rows whose result is produced by overflowing arithmetic (hypot(max, max) = +Inf,
//     degrees(max radians), angle_cast<float> of a huge double): GCC and Clang reject an
//     overflow in a constant expression;
//   * rows whose arithmetic has a NaN result (R * p with a NaN component, or an infinite one:
//     c * Inf - s * Inf): Clang rejects every floating-point operation whose result is NaN;
//   * the floating-point exception flags themselves, which constant evaluation has not.
// Every other row is here. rotkit makes its NaNs and infinities from bits and tests NaN before
// any arithmetic, which is why sin(Inf), sqrt(-1), atan2(NaN, x), hypot(Inf, NaN), wrapped()
// of Inf and the poisoned try_ results are constant expressions at all.
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotkit.hpp>

#include <limits>
#include <type_traits>

#include "test_tools.h"

namespace {
using rotkit_test::same_bits;
using namespace rotkit;
using detail::is_nan;
using detail::sign_bit;
using L = std::numeric_limits<double>;
using Lf = std::numeric_limits<float>;
constexpr double inf = L::infinity(), nan = L::quiet_NaN(), tiny = L::denorm_min(), mn = L::min(), big = L::max();
constexpr float inff = Lf::infinity(), nanf = Lf::quiet_NaN(), tinyf = Lf::denorm_min(), bigf = Lf::max();

constexpr double pi = 0x1.921fb54442d18p+1, pi_2 = 0x1.921fb54442d18p+0, pi_4 = 0x1.921fb54442d18p-1;

// =============================================================================================
// math::sin, cos, sincos (radians): Annex F F.10.1.6, F.10.1.5
// =============================================================================================
static_assert(same_bits(math::sin(0.0), 0.0) && same_bits(math::sin(-0.0), -0.0));
static_assert(math::cos(0.0) == 1 && math::cos(-0.0) == 1);
static_assert(same_bits(math::sin(tiny), tiny) && same_bits(math::sin(-tiny), -tiny));  // sin x rounds to x
static_assert(same_bits(math::sin(mn), mn) && same_bits(math::sin(-mn), -mn));
static_assert(math::cos(tiny) == 1 && math::cos(-mn) == 1);
static_assert(math::sin(big) <= 1 && math::sin(big) >= -1 && math::cos(-big) <= 1 && math::cos(-big) >= -1);
static_assert(is_nan(math::sin(inf)) && is_nan(math::sin(-inf)) && is_nan(math::sin(nan)));
static_assert(is_nan(math::cos(inf)) && is_nan(math::cos(-inf)) && is_nan(math::cos(nan)));
static_assert(is_nan(math::sincos(inf).sin) && is_nan(math::sincos(-inf).cos));
static_assert(same_bits(math::sin(tinyf), tinyf) && is_nan(math::sin(inff)) && is_nan(math::cos(nanf)));
// neighbours of RN(pi/2) and RN(pi): sin next to 1 and 0 (cos(RN(pi/2)) = 6.1e-17, pi/2's error)
static_assert(math::sin(0x1.921fb54442d19p+0) == 1 && math::sin(0x1.921fb54442d17p+0) == 1);
static_assert(math::cos(0x1.921fb54442d19p+0) < 0 && math::cos(0x1.921fb54442d17p+0) > 0);
static_assert(math::sin(0x1.921fb54442d19p+1) < 0 && math::sin(0x1.921fb54442d17p+1) > 0);
static_assert(math::sincos(0x1.921fb54442d19p+1).sin == math::sin(0x1.921fb54442d19p+1));

// =============================================================================================
// sin, cos of degrees, turns, gradians: exact reduction; quarter-turn neighbours
// =============================================================================================
static_assert(same_bits(sin(degrees<double>{-0.0}), -0.0) && cos(degrees<double>{-0.0}) == 1);
static_assert(sin(degrees<double>{tiny}) == 0 && sin(turns<double>{tiny}) == 6 * tiny);  // RN(2 pi tiny)
static_assert(sign_bit(sin(degrees<double>{-tiny})) && cos(turns<double>{-tiny}) == 1);
static_assert(cos(degrees<double>{tiny}) == 1 && cos(gradians<double>{-mn}) == 1);
static_assert(sin(turns<double>{mn}) > mn && sin(degrees<double>{mn}) < mn);  // 2 pi mn vs pi/180 mn
static_assert(sin(degrees<double>{big}) >= -1 && sin(degrees<double>{big}) <= 1);
static_assert(is_nan(sin(degrees<double>{inf})) && is_nan(cos(turns<double>{-inf})) &&
              is_nan(sincos(gradians<double>{nan}).cos));
// 90 deg +- 1 ulp: sin rounds to 1, cos is -+ the ulp in radians (tiny, normal)
static_assert(sin(degrees<double>{0x1.6800000000001p+6}) == 1 && sin(degrees<double>{0x1.67fffffffffffp+6}) == 1);
static_assert(cos(degrees<double>{0x1.6800000000001p+6}) < 0 && cos(degrees<double>{0x1.67fffffffffffp+6}) > 0);
static_assert(cos(degrees<double>{0x1.6800000000001p+6}) == -cos(degrees<double>{0x1.67fffffffffffp+6}));  // same ulp
static_assert(sin(turns<double>{0x1.0000000000001p-2}) == 1 && cos(turns<double>{0x1.0000000000001p-2}) < 0);
static_assert(sin(turns<double>{0x1.0000000000001p-1}) < 0 && sin(turns<double>{0x1.fffffffffffffp-2}) > 0);
static_assert(sin(gradians<double>{0x1.9000000000001p+6}) == 1 && cos(gradians<double>{0x1.8ffffffffffffp+7}) == -1);
static_assert(sin(degrees<float>{0x1.680002p+6f}) == 1 && cos(degrees<float>{0x1.67fffep+6f}) > 0);
static_assert(sin(degrees<float>{tinyf}) == 0 && is_nan(cos(turns<float>{inff})) && sin(turns<float>{bigf}) == 0);

// =============================================================================================
// tan (Annex F F.10.1.7; periodic units: C23 tanpi's zeros and infinities), asin, acos (F.10.1.1-2)
// =============================================================================================
static_assert(same_bits(math::tan(0.0), 0.0) && same_bits(math::tan(-0.0), -0.0));
static_assert(same_bits(math::tan(tiny), tiny) && same_bits(math::tan(-mn), -mn));  // tan x rounds to x
static_assert(is_nan(math::tan(inf)) && is_nan(math::tan(-inf)) && is_nan(math::tan(nan)));
static_assert(math::tan(big) > -1 && math::tan(big) < 1 && math::tan(big) == -math::tan(-big));    // odd
static_assert(math::tan(0x1.921fb54442d18p+0) > 1e16 && math::tan(0x1.921fb54442d19p+0) < -1e15);  // RN(pi/2) +- ulp
static_assert(same_bits(tan(degrees<double>{-0.0}), -0.0) && same_bits(tan(degrees<double>{180}), -0.0));
static_assert(tan(degrees<double>{90}) == inf && tan(degrees<double>{-90}) == -inf && tan(turns<double>{0.75}) == -inf);
static_assert(tan(degrees<double>{0x1.6800000000001p+6}) < -1e15 && tan(degrees<double>{0x1.67fffffffffffp+6}) > 1e15);
static_assert(tan(turns<double>{0x1.0000000000001p-2}) < -1e15 && tan(gradians<double>{0x1.8ffffffffffffp+7}) < 0);
static_assert(same_bits(tan(degrees<double>{tiny}), 0.0) && sign_bit(tan(degrees<double>{-tiny})) &&
              tan(turns<double>{tiny}) == 6 * tiny);
static_assert(is_nan(tan(degrees<double>{inf})) && is_nan(tan(gradians<double>{nan})) &&
              is_nan(tan(turns<double>{-inf})));
static_assert(tan(degrees<double>{big}) >= -inf && tan(degrees<double>{45}) == 1 &&
              tan(degrees<double>{-big}) == -tan(degrees<double>{big}));
static_assert(same_bits(math::tan(tinyf), tinyf) && is_nan(math::tan(inff)) && tan(degrees<float>{90.0f}) == inff);
static_assert(tan(degrees<float>{0x1.680002p+6f}) < -1e6f && same_bits(tan(turns<float>{-0.0f}), -0.0f));
static_assert(same_bits(math::asin(0.0), 0.0) && same_bits(math::asin(-0.0), -0.0) &&
              same_bits(math::asin(-tiny), -tiny));
static_assert(same_bits(math::asin(mn), mn) && math::asin(1.0) == pi_2 && math::asin(-1.0) == -pi_2);
static_assert(is_nan(math::asin(0x1.0000000000001p+0)) && is_nan(math::asin(-big)) && is_nan(math::asin(inf)) &&
              is_nan(math::asin(nan)));
static_assert(same_bits(math::acos(1.0), 0.0) && math::acos(-1.0) == pi && math::acos(tiny) == pi_2 &&
              math::acos(-0.0) == pi_2);
static_assert(is_nan(math::acos(-0x1.0000000000001p+0)) && is_nan(math::acos(big)) && is_nan(math::acos(-inf)) &&
              is_nan(math::acos(nan)));
static_assert(math::acos(0x1.fffffffffffffp-1) > 0 && math::asin(0x1.fffffffffffffp-1) < pi_2);
static_assert(asin(0.5).value() == math::asin(0.5) && acos(-0.5).value() == math::acos(-0.5) &&
              same_bits(asin(-0.0).value(), -0.0));
static_assert(same_bits(math::asin(tinyf), tinyf) && math::acos(1.0f) == 0 && is_nan(math::acos(nanf)) &&
              is_nan(math::asin(-bigf)));

// =============================================================================================
// atan2 (Annex F F.10.1.4), atan
// =============================================================================================
static_assert(same_bits(math::atan2(0.0, 0.0), 0.0) && same_bits(math::atan2(-0.0, 0.0), -0.0));
static_assert(math::atan2(0.0, -0.0) == pi && math::atan2(-0.0, -0.0) == -pi);
static_assert(math::atan2(0.0, -tiny) == pi && same_bits(math::atan2(-0.0, tiny), -0.0));
static_assert(math::atan2(tiny, 0.0) == pi_2 && math::atan2(-big, -0.0) == -pi_2);
static_assert(math::atan2(inf, inf) == pi_4 && math::atan2(-inf, -inf) == -0x1.2d97c7f3321d2p+1);
static_assert(math::atan2(big, -inf) == pi && same_bits(math::atan2(-big, inf), -0.0));
static_assert(math::atan2(inf, -big) == pi_2 && math::atan2(-inf, tiny) == -pi_2);
static_assert(is_nan(math::atan2(nan, 1.0)) && is_nan(math::atan2(inf, nan)) && is_nan(math::atan2(nan, nan)));
static_assert(math::atan2(tiny, 1.0) == tiny && math::atan2(big, tiny) == pi_2 && math::atan2(tiny, big) == 0);
static_assert(math::atan2(tiny, -big) == pi && math::atan2(mn, mn) == pi_4);
static_assert(atan2(1.0, 0x1.0000000000001p+0).value() < pi_4 && atan2(-0.0, -1.0).value() == -pi);
static_assert(same_bits(math::atan(-0.0), -0.0) && math::atan(inf) == pi_2 && math::atan(-inf) == -pi_2);
static_assert(same_bits(math::atan(tiny), tiny) && is_nan(math::atan(nan)) && math::atan(big) == pi_2);
static_assert(math::atan2(tinyf, 0.0f) == 0x1.921fb6p+0f && is_nan(math::atan2(nanf, inff)));

// =============================================================================================
// sqrt (F.10.4.5), hypot (F.10.4.3)
// =============================================================================================
static_assert(same_bits(math::sqrt(-0.0), -0.0) && same_bits(math::sqrt(0.0), 0.0) && math::sqrt(inf) == inf);
static_assert(is_nan(math::sqrt(-tiny)) && is_nan(math::sqrt(-inf)) && is_nan(math::sqrt(nan)));
static_assert(math::sqrt(tiny) == 0x1p-537 && math::sqrt(mn) == 0x1p-511);  // exact square roots
static_assert(math::sqrt(big) == 0x1.fffffffffffffp+511);                   // RN(sqrt(max)), MPFR
static_assert(math::sqrt(tinyf) == 0x1.6a09e6p-75f && is_nan(math::sqrt(-bigf)));
static_assert(math::hypot(inf, nan) == inf && math::hypot(nan, -inf) == inf && math::hypot(-inf, 0.0) == inf);
static_assert(is_nan(math::hypot(nan, 1.0)) && is_nan(math::hypot(0.0, nan)));
static_assert(same_bits(math::hypot(-0.0, 0.0), 0.0) && math::hypot(-tiny, 0.0) == tiny &&
              math::hypot(-big, -0.0) == big);
static_assert(math::hypot(big, tiny) == big && math::hypot(mn, mn) == 0x1.6a09e667f3bcdp-1022);
static_assert(math::hypot(bigf, 1.0f) == bigf && math::hypot(-inff, nanf) == inff);

// =============================================================================================
// Unit conversions, angle_cast, wrapped(), comparisons
// =============================================================================================
static_assert(same_bits(radians<double>(degrees<double>{-0.0}).value(), -0.0));
static_assert(radians<double>(degrees<double>{inf}).value() == inf &&
              is_nan(degrees<double>(radians<double>{nan}).value()));
static_assert(radians<double>(turns<double>{tiny}).value() == 6 * tiny);    // RN(2 pi tiny)
static_assert(degrees<double>(turns<double>{tiny}).value() == 360 * tiny);  // exact
static_assert(degrees<double>(radians<double>{big / 64}).value() > big / 64);
static_assert(angle_cast<degrees<float>>(degrees<double>{tiny}).value() == 0);
static_assert(angle_cast<degrees<float>>(degrees<double>{-inf}).value() == -inff);
static_assert(is_nan(degrees<double>{inf}.wrapped().value()) && is_nan(radians<double>{-inf}.wrapped().value()));
static_assert(same_bits(degrees<double>{-0.0}.wrapped().value(), -0.0) &&
              degrees<double>{big}.wrapped().value() >= -180);
static_assert(turns<double>{0x1.0000000000001p-1}.wrapped().value() == -0x1.ffffffffffffep-2);  // exact
static_assert(radians<double>{0x1.921fb54442d19p+1}.wrapped().value() < 0);                     // just above pi wraps
static_assert(!(degrees<double>{nan} == degrees<double>{nan}) && degrees<double>{nan} != degrees<double>{nan});
static_assert(degrees<double>{-0.0} == degrees<double>{0.0} && !(degrees<double>{nan} <= degrees<double>{nan}));

// =============================================================================================
// rotation2, axis_rotation, rotation3: construction and apply
// =============================================================================================
static_assert(rotation2<double>(degrees<double>{-0.0}) == rotation2<double>{});
static_assert(same_bits(rotation2<double>(degrees<double>{-0.0}).sin(), -0.0));
// A non-finite angle is not a constant expression (rotation2_error_angle_is_not_finite,
// axis_rotation_error_angle_is_not_finite; at run time the poisoned (NaN, NaN)); the same probe on a
// finite angle is the control.
template <class Maker, class = void>
struct makes_constant : std::false_type {};
template <class Maker>
struct makes_constant<Maker, std::void_t<std::integral_constant<bool, (Maker::make(), true)>>> : std::true_type {};
template <int V>
struct plane_of {
  static constexpr double a = V == 0 ? inf : V == 1 ? -inf : V == 2 ? nan : 1.0;
  static constexpr rotation2<double> make() noexcept { return rotation2<double>(degrees<double>{a}); }
};
template <int V>
struct axis_of {
  static constexpr double a = V == 0 ? inf : V == 1 ? -inf : V == 2 ? nan : 1.0;
  static constexpr axis_rotation<axis::z, double> make() noexcept { return rot_z(radians<double>{a}); }
};
static_assert(!makes_constant<plane_of<0>>::value && !makes_constant<plane_of<1>>::value &&
              !makes_constant<plane_of<2>>::value && makes_constant<plane_of<3>>::value);
static_assert(!makes_constant<axis_of<0>>::value && !makes_constant<axis_of<1>>::value &&
              !makes_constant<axis_of<2>>::value && makes_constant<axis_of<3>>::value);
static_assert(rot_x(degrees<double>{tiny}).cos() == 1 && rot_y(turns<double>{-mn}).sin() < 0);
static_assert((rot_z(degrees<double>{90}) * vec3<double>{tiny, -tiny, big})[0] == tiny);  // exact 0/1 matrix
static_assert((rot_z(degrees<double>{90}) * vec3<double>{big, 0, 0})[1] == big);
static_assert((rotation2<double>(degrees<double>{90}) * vec2<double>{-0.0, 0.0})[1] == 0);
static_assert(!rotation3<double>::try_make(mat3<double>{nan, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(!rotation3<double>::try_make(mat3<double>{inf, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(!rotation3<double>::try_make(mat3<double>{tiny, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(!rotation3<double>::try_make(mat3<double>{-1, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(rotation3<double>::try_make(mat3<double>{1, tiny, 0, -tiny, 1, 0, 0, 0, 1}).has_value());
// Huge entries are decided before any product (|entry| > 2: not orthonormal for tol < 3), so
// these are constant expressions now (the squares used to overflow, which constant evaluation
// rejects); tiny products are dropped where they cannot change the answer.
static_assert(!rotation3<double>::try_make(mat3<double>{big, 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
static_assert(!is_rotation(mat3<double>{1, 0, 0, 0, 1, -big, 0, big, 1}) &&
              !is_orthonormal(mat3<float>{bigf, 0, 0, 0, 1, 0, 0, 0, 1}));
static_assert(is_rotation(mat3<double>{1, 0x1p-600, 0, -0x1p-600, 1, 0, 0, 0, 1}) &&
              is_rotation(mat2<float>{1, tinyf, -tinyf, 1}));
// tol below sqrt_min: the plain formulas, exact at the underflow level (tiny . 1 counts)
static_assert(!is_rotation(mat3<double>{0, -1, tiny, 1, 0, 0, 0, 0, 1}, 0.0) &&
              is_rotation(mat3<double>{0, -1, tiny, 1, 0, 0, 0, 0, 1}, tiny));
static_assert(is_rotation(mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1}, 0.0) &&
              !is_rotation(mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1}, -1.0));
static_assert(!is_rotation(mat3<double>{3, 0, 0, 0, 1, 0, 0, 0, 1}, 2.5) &&
              is_orthonormal(mat3<double>{2, 0, 0, 0, 1, 0, 0, 0, 1}, 3.0));

// =============================================================================================
// quaternion, axis_angle, euler try_ constructors
// =============================================================================================
static_assert(!quaternion<double>::try_make(nan, 0, 0, 0).has_value() &&
              !quaternion<double>::try_make(0, 0, 0, 0).has_value());
static_assert(!quaternion<double>::try_make(inf, 0, 0, 0).has_value() &&
              !quaternion<double>::try_make(tiny, 0, 0, 0).has_value());
static_assert(quaternion<double>::try_make(1, tiny, -0.0, 0).has_value());
static_assert(!quaternion<double>::try_make(big, 0, 0, 0).has_value() &&
              !quaternion<float>::try_make(0, -bigf, 0, 0).has_value());
static_assert(!quaternion<double>::try_make(3, 0, 0, 0, 2.5).has_value() &&
              quaternion<double>::try_make(2, 0, 0, 0, 3.0).has_value());
static_assert(quaternion<float>::try_make(0, 0, tinyf, 1).has_value() && quaternion<double>{1, mn, 0, 0}.x() == mn);
static_assert(quaternion<double>::try_from_unnormalized(1, big, 0, 0)->w() == 0x1p-1024);  // RN(1/max), exact here
static_assert(quaternion<double>::try_from_unnormalized(1, tiny, 0, 0)->x() == tiny);
static_assert(quaternion<double>::try_from_unnormalized(tiny, 0, 0, 0)->w() == 1);
static_assert(quaternion<double>::try_from_unnormalized(-big, 0, 0, 0)->w() < 0);
static_assert(!quaternion<double>::try_from_unnormalized(-0.0, 0, 0, 0).has_value());
static_assert(!quaternion<double>::try_from_unnormalized(1, -inf, 0, 0).has_value());
static_assert(!quaternion<double>::try_from_unnormalized(nan, 1, 0, 0).has_value());
static_assert(axis_angle<double, degree>::try_make({0, tiny, 0}, degrees<double>{30})->axis()[1] == 1);
static_assert(!axis_angle<double, degree>::try_make({0, 0, 0}, degrees<double>{30}).has_value());
static_assert(!axis_angle<double, degree>::try_make({0, nan, 1}, degrees<double>{30}).has_value());
static_assert(!axis_angle<double, degree>::try_make({0, 0, 1}, degrees<double>{-inf}).has_value());
static_assert(axis_angle<double, degree>::try_make({0, 0, 1}, degrees<double>{big}).has_value());
static_assert(!yaw_pitch_roll<double, degree>::try_make(degrees<double>{0}, degrees<double>{nan}, degrees<double>{0})
                   .has_value());
static_assert(yaw_pitch_roll<double, degree>::try_make(degrees<double>{-big}, degrees<double>{tiny},
                                                       degrees<double>{-0.0})
                  .has_value());

// =============================================================================================
// lut look-ups, fixed-point conversions
// =============================================================================================
constexpr auto sin64 = lut::sin_table<double, 64>();
static_assert(is_nan(lut::lookup_nearest(sin64, turns<double>{inf})) &&
              is_nan(lut::lookup_linear(sin64, turns<double>{nan})));
static_assert(is_nan(lut::lookup_cubic(sin64, turns<double>{-inf})));
static_assert(lut::lookup_nearest(sin64, turns<double>{tiny}) == 0 &&
              lut::lookup_nearest(sin64, turns<double>{-0.0}) == 0);
static_assert(lut::lookup_linear(sin64, turns<double>{0x1.0000000000001p-2}) == sin64[16]);
static_assert(lut::lookup_nearest(sin64, turns<double>{big}) == 0);  // big is an integer: phase 0
static_assert(q15::from_double(nan).raw() == 0 && q15::from_double(inf).raw() == 32767 &&
              q15::from_double(-big).raw() == -32768);
static_assert(q31::from_double(tiny).raw() == 0 && q31::from_double(-0.0).raw() == 0 &&
              q31::from_double(big) == q31::max());
static_assert(q15::from_float(-inff).raw() == -32768 && q15::from_float(nanf).raw() == 0 &&
              q15::from_float(bigf) == q15::max());

}  // namespace
