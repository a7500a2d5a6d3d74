// Casts that change the value type round the rotation, not the angle (issue 19), and the cases
// of the issue that turned bad input into a rotation.
//
// Bounds, with u = eps_f / 2 (float's unit roundoff; every double-side error is below 2^-50 and
// is absorbed in the rounding up of the bound):
//   * axis_angle<double> -> axis_angle<float>: the angle is reduced into [-half turn, half turn]
//     in double (exact in degrees, turns and gradians; one double rounding in radians), then
//     rounded once to float: |da| <= u |a| <= u pi rad = 1.57 eps_f. Each axis component is rounded
//     once: |dn| <= u |n| = eps_f / 2. An entry of Rodrigues' R(n, a) moves by at most |da|
//     (dR/da has unit 2-norm) plus |dn| (|sin a| + 2 (1 - cos a)) <= 4.24 |dn| = 2.12 eps_f.
//     Total 3.69 eps_f: bound 4 eps_f against the source rotation.
//   * euler<double> -> euler<float> (same convention): three angles, each |da_i| <= u pi; a
//     product of rotations moves by at most the sum: 4.71 eps_f, bound 8 eps_f.
//   * quaternion<double> -> quaternion<float>: each component rounded once (u relative): an
//     entry of the matrix (s = 2 / |q|^2 form, exact to first order in the norm) moves by at most
//     about 4 |dq| <= 4 u = 2 eps_f, bound 4 eps_f; and the result is canonical.
//   * against the matrix route (rotation_cast<rotation3<double>>, then to the target), which
//     carries the same rounding of the same rotation: twice the bound.
// Measured on the angles and 20,000 random axes and angles each (the worst is printed).
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::max_abs_diff;
using rotkit_test::opaque;

using namespace rotkit::literals;
using rotkit::axis_angle;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::try_rotation_cast;
using rotkit::vec3;

constexpr double epsf = static_cast<double>(std::numeric_limits<float>::epsilon());

// The float result's rotation, in double (widening is exact for angles and re-normalises the axis).
template <class R>
mat3<double> as_double_matrix(const R& r) {
  return rotation_cast<rotation3<double>>(r).matrix();
}

struct errors {
  double vs_source = 0, vs_route = 0;
};

// Casts src (double) to To (float), directly and by the matrix route, and measures both against
// the source rotation; requires a finite result from try_rotation_cast.
template <class To, class From>
void measure(const From& src, errors& e) {
  const std::optional<To> r = try_rotation_cast<To>(src);
  REQUIRE(r.has_value());
  const mat3<double> exact = as_double_matrix(src);
  const To route = rotation_cast<To>(rotation_cast<rotation3<double>>(src));
  e.vs_source = std::max(e.vs_source, max_abs_diff(as_double_matrix(*r), exact));
  e.vs_route = std::max(e.vs_route, max_abs_diff(as_double_matrix(*r), as_double_matrix(route)));
}

}  // namespace

TEST_CASE("narrowing casts: axis_angle and Euler angles of any size round the rotation", "[narrowing][REQ-REP-14]") {
  // the angles (94, 446 and 3.8e6 float eps off before), beyond FLT_MAX, and huge ones
  const double radians_in[] = {1000.3, 1e10, -1e10, 3.4e38, 1e39, -1e300, 1.7976931348623157e308, 0.5, -3.0};
  const double degrees_in[] = {123456.7, -123456.7, 1e39, 1e300, -1.7976931348623157e308, 180.0, -540.0};
  const vec3<double> axes[] = {{0, 0, 1}, {1, 2, 3}, {-0.3, 0.9, 0.1}};
  errors aa, eu;
  for (const vec3<double>& n : axes) {
    for (const double a : radians_in) {
      const axis_angle<double> src{n, rotkit::radians<double>{opaque(a)}};
      measure<axis_angle<float>>(src, aa);
      measure<axis_angle<float, rotkit::degree>>(src, aa);
      measure<rotkit::yaw_pitch_roll<float>>(rotkit::yaw_pitch_roll<double>{src.angle(), -src.angle(), src.angle()},
                                             eu);
    }
    for (const double a : degrees_in) {
      const axis_angle<double, rotkit::degree> src{n, rotkit::degrees<double>{opaque(a)}};
      measure<axis_angle<float, rotkit::degree>>(src, aa);
      measure<axis_angle<float>>(src, aa);
      using e3 =
          rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::extrinsic, double, rotkit::degree>;
      using f3 =
          rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::extrinsic, float, rotkit::degree>;
      measure<f3>(e3{src.angle(), src.angle(), -src.angle()}, eu);
    }
  }
  std::mt19937_64 gen(190);
  std::uniform_real_distribution<double> u(-1, 1), big(-12, 12);
  for (int i = 0; i < 20000; ++i) {
    const vec3<double> n{u(gen), u(gen), u(gen)};
    if (rotkit::norm(n) < 0.1) continue;
    const double a = std::copysign(std::pow(10.0, big(gen)), u(gen));
    measure<axis_angle<float>>(axis_angle<double>{n, rotkit::radians<double>{a}}, aa);
    measure<rotkit::roll_pitch_yaw<float>>(
        rotkit::roll_pitch_yaw<double>{rotkit::radians<double>{a}, rotkit::radians<double>{-0.5 * a},
                                       rotkit::radians<double>{3 * u(gen)}},
        eu);
  }
  std::printf("narrowing casts: axis_angle %.3g eps vs source, %.3g eps vs matrix route; Euler %.3g, %.3g\n",
              aa.vs_source / epsf, aa.vs_route / epsf, eu.vs_source / epsf, eu.vs_route / epsf);
  INFO("axis_angle " << aa.vs_source / epsf << " / " << aa.vs_route / epsf << " eps; Euler " << eu.vs_source / epsf
                     << " / " << eu.vs_route / epsf << " eps");
  CHECK(aa.vs_source <= 4 * epsf);
  CHECK(aa.vs_route <= 8 * epsf);
  CHECK(eu.vs_source <= 8 * epsf);
  CHECK(eu.vs_route <= 16 * epsf);
}

TEST_CASE("narrowing casts: quaternion double -> float is canonical and rounds the rotation",
          "[narrowing][REQ-REP-14][REQ-REP-6]") {
  std::mt19937_64 gen(191);
  std::normal_distribution<double> g(0, 1);
  double worst = 0;
  int flipped = 0;
  for (int i = 0; i < 20000; ++i) {
    const quaternion<double> q = quaternion<double>::from_unnormalized(g(gen), g(gen), g(gen), g(gen));
    const quaternion<double> src = i % 2 == 0 ? q : -q;  // either sheet of the double cover
    if (src.w() < 0) ++flipped;
    const quaternion<float> f = rotation_cast<quaternion<float>>(src);
    CHECK(f.w() >= 0);
    worst = std::max(worst, max_abs_diff(as_double_matrix(f), src.matrix()));
  }
  // w = 0 in float although w != 0 in double: the sign goes to the first non-zero component
  const quaternion<float> h =
      rotation_cast<quaternion<float>>(quaternion<double>::from_unnormalized(opaque(1e-60), -1, 0, 0));
  CHECK(h.w() == 0.0f);
  CHECK(h.x() == 1.0f);
  INFO("worst " << worst / epsf << " eps over 20000, " << flipped << " with w < 0 in double");
  CHECK(flipped > 5000);
  CHECK(worst <= 4 * epsf);
}

TEST_CASE("unit conversions of the same value type reduce huge angles first", "[narrowing][REQ-REP-14]") {
  // 1e308 turns is a finite axis_angle; multiplied into radians it overflowed (an infinite angle,
  // returned by try_rotation_cast as a success). Reduced in turns first, it is the identity.
  const axis_angle<double, rotkit::turn> huge{vec3<double>{0, 0, 1}, rotkit::turns<double>{opaque(1e308)}};
  const auto r = try_rotation_cast<axis_angle<double>>(huge);
  REQUIRE(r.has_value());
  CHECK(r->angle().value() == 0.0);
  // found by fuzz/cast_oracle.cpp: 6.4e11 degrees (float) to turns in float kept no fraction of a
  // turn (0.88 off); now within the narrowing bound of the source rotation
  const axis_angle<float, rotkit::degree> big{vec3<float>{0x1.cc0e76p-13f, -0x1.cc0e76p-1f, 0x1.c168ap-2f},
                                              rotkit::degrees<float>{opaque(0x1.2a05f2p+39f)}};
  errors e;
  const auto t = try_rotation_cast<axis_angle<float, rotkit::turn>>(big);
  REQUIRE(t.has_value());
  e.vs_source = max_abs_diff(as_double_matrix(*t), as_double_matrix(big));
  // degrees -> turns of an angle within a half turn: one rounding of the angle (u pi) and none of
  // the axis: within 2 eps_f
  INFO("error " << e.vs_source / epsf << " eps");
  CHECK(e.vs_source <= 2 * epsf);
  // within a half turn: the plain unit conversion, unchanged (+180 degrees stays +pi)
  const auto half =
      rotation_cast<axis_angle<double>>(axis_angle<double, rotkit::degree>{vec3<double>{1, 0, 0}, 180_deg});
  CHECK(half.angle().value() == rotkit::radians<double>{180_deg}.value());
  const auto e180 = rotation_cast<rotkit::yaw_pitch_roll<double>>(
      rotkit::yaw_pitch_roll<double, rotkit::degree>{180_deg, 90_deg, -180_deg});
  CHECK(e180.first().value() == -e180.third().value());
  CHECK(e180.first().value() > 3.14);
}

TEST_CASE("casts: the issue-19 poison cases give the poisoned axis_angle and all-NaN Euler angles",
          "[poison][REQ-BAD-12]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto poisoned_aa = [](const auto& a) {
    return std::isnan(a.angle().value()) && std::isnan(a.axis()[0]) && std::isnan(a.axis()[1]) &&
           std::isnan(a.axis()[2]);
  };
  const auto all_nan_euler = [](const auto& e) {
    return std::isnan(e.first().value()) && std::isnan(e.second().value()) && std::isnan(e.third().value());
  };
  // a bad mat3 through rotation3(m) at run time ({1, ..., 9} became the identity)
  const rotation3<double> bad = rotation3<double>{mat3<double>{1, 2, 3, 4, 5, 6, 7, 8, opaque(9.0)}};
  CHECK(poisoned_aa(rotation_cast<axis_angle<double>>(bad)));
  CHECK(poisoned_aa(rotation_cast<axis_angle<float>>(bad)));
  CHECK(all_nan_euler(rotation_cast<rotkit::yaw_pitch_roll<double>>(bad)));  // was (NaN, NaN, 0)
  CHECK(all_nan_euler(rotation_cast<rotkit::roll_pitch_yaw<float>>(bad)));
  // poisoned quaternion, Euler angles, axis_angle, float <-> double
  const quaternion<double> q{opaque(nan), 0, 0, 0};
  CHECK(poisoned_aa(rotation_cast<axis_angle<double>>(q)));
  CHECK(poisoned_aa(rotation_cast<axis_angle<float>>(q)));
  const quaternion<float> qf{opaque(std::numeric_limits<float>::quiet_NaN()), 0, 0, 0};
  CHECK(poisoned_aa(rotation_cast<axis_angle<double, rotkit::degree>>(qf)));
  const rotkit::yaw_pitch_roll<double> e{rotkit::radians<double>{0}, rotkit::radians<double>{opaque(nan)},
                                         rotkit::radians<double>{0}};
  CHECK(poisoned_aa(rotation_cast<axis_angle<float>>(e)));
  CHECK(all_nan_euler(
      rotation_cast<rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::intrinsic, float>>(e)));
  // rot_x(NaN) (g++ constant-evaluated it to the identity)
  CHECK(poisoned_aa(rotation_cast<axis_angle<double>>(rotkit::rot_x(rotkit::radians<double>{opaque(nan)}))));
  CHECK(poisoned_aa(rotation_cast<axis_angle<float>>(rotkit::rot_x(rotkit::radians<double>{opaque(nan)}))));
  // and the control: a rotation still converts
  CHECK_FALSE(poisoned_aa(rotation_cast<axis_angle<double>>(rotkit::rot_x(rotkit::radians<double>{opaque(0.5)}))));
}
