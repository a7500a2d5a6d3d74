// tests/ranges_test.cpp — wrapped angles in the documented closed range in every type, and
// angle_cast overflow at run time.
//
// The range (docs/conventions.md, "Angle units and reduction"): every wrapped or extracted angle
// in radians lies in [-RN(pi), RN(pi)], RN(pi) the T nearest pi (float 0x1.921fb6p+1 = 3.14159274,
// above pi; double 0x1.921fb54442d18p+1, below pi): it is the rounding of an exact value in
// [-pi, pi], and rounding is monotone. Both ends occur (in float, -RN(pi) is below -pi: e.g.
// rotation2(-180_degf).angle()). Degrees, turns and gradians are reduced exactly into
// [-half turn, half turn).
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "euler_sequences.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;

using namespace rotkit::literals;

template <class T>
constexpr T pi_hat() {
  if constexpr (std::is_same_v<T, float>) return 0x1.921fb6p+1f;
  else return 0x1.921fb54442d18p+1;
}

template <class T>
struct range_count {
  long checked = 0;
  long outside = 0;
  long at_minus = 0;  // exactly -RN(pi)
  long at_plus = 0;   // exactly +RN(pi)
  void add(T v, T lo, T hi) {
    ++checked;
    if (!(v >= lo && v <= hi)) ++outside;
    if (v == -pi_hat<T>()) ++at_minus;
    if (v == pi_hat<T>()) ++at_plus;
  }
};

// Inputs: magnitudes log-uniform over the whole range, and the neighbours of odd multiples of
// RN(pi) (where the wrapped value is near +-pi), in both signs.
template <class T>
std::vector<T> radian_inputs(std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> lg(-3, std::is_same_v<T, float> ? 38 : 307);
  std::vector<T> v;
  for (int i = 0; i < 20000; ++i) {
    const T x = static_cast<T>(std::pow(10.0, lg(gen)));
    v.push_back(x);
    v.push_back(-x);
  }
  for (long k = 1; k < 2000000; k = k * 3 + 1) {
    T x = static_cast<T>(static_cast<double>(k) * static_cast<double>(pi_hat<T>()));
    for (int u = 0; u < 4; ++u) {
      v.push_back(x);
      v.push_back(-x);
      x = std::nextafter(x, std::numeric_limits<T>::infinity());
    }
    x = static_cast<T>(static_cast<double>(k) * static_cast<double>(pi_hat<T>()));
    for (int u = 0; u < 4; ++u) {
      x = std::nextafter(x, T(0));
      v.push_back(x);
      v.push_back(-x);
    }
  }
  return v;
}

template <class T>
void check_radians_ranges() {
  const T ph = pi_hat<T>();
  range_count<T> norm, r2, axr, atan2c;
  for (const T x : radian_inputs<T>(7)) {
    const rotkit::radians<T> a{opaque(x)};
    norm.add(a.wrapped().value(), -ph, ph);
    r2.add(rotkit::rotation2<T>(a).angle().value(), -ph, ph);
    axr.add(rotkit::rot_y(a).angle().value(), -ph, ph);
  }
  // atan2 at the edge: (+-0 or +-tiny, -1) and (+-tiny, -large)
  for (const T y : {T(0), -T(0), std::numeric_limits<T>::denorm_min(), -std::numeric_limits<T>::denorm_min(),
                    std::numeric_limits<T>::min(), -std::numeric_limits<T>::min(), T(1e-30), T(-1e-30)})
    for (const T x : {T(-1), T(-1e30), -std::numeric_limits<T>::max(), -std::numeric_limits<T>::min()})
      atan2c.add(rotkit::math::atan2(opaque(y), opaque(x)), -ph, ph);
  INFO("wrapped(): " << norm.checked << " inputs, " << norm.at_minus << " at -RN(pi), " << norm.at_plus
                     << " at +RN(pi); rotation2 angle(): " << r2.at_minus << " / " << r2.at_plus);
  CHECK(norm.outside == 0);
  CHECK(r2.outside == 0);
  CHECK(axr.outside == 0);
  CHECK(atan2c.outside == 0);
  CHECK(atan2c.at_minus > 0);  // atan2(-0, -1) = -RN(pi): the lower end is reached
  CHECK(atan2c.at_plus > 0);
}

template <class T, class Order, class... E>
void check_euler_ranges(rotkit_test::type_list<E...>, std::uint64_t seed, long& outside, long& checked) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0, 1);
  const T ph = pi_hat<T>();
  const T half = ph / T(2);  // RN(pi/2) = RN(pi)/2 exactly
  auto one = [&](auto tag) {
    using Eu = decltype(tag);
    for (int i = 0; i < 3000; ++i) {
      rotkit::quaternion<T> q{};
      if (i < 8) {
        // half turns and the identity: exact +-pi candidates
        const T c[8][4] = {{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {1, 0, 0, 0},
                           {0, 1, 1, 0}, {0, 0, 1, 1}, {0, 1, 0, 1}, {1, 1, 0, 0}};
        q = rotkit::quaternion<T>::from_unnormalized(c[i][0], c[i][1], c[i][2], c[i][3]);
      } else {
        q = rotkit::quaternion<T>::from_unnormalized(static_cast<T>(normal(gen)), static_cast<T>(normal(gen)),
                                                     static_cast<T>(normal(gen)), static_cast<T>(normal(gen)));
      }
      const Eu e = rotkit::rotation_cast<Eu>(q);
      const T a1 = e.first().value(), a2 = e.second().value(), a3 = e.third().value();
      const bool proper = std::is_same_v<typename Eu::first_axis, typename Eu::third_axis>;
      checked += 3;
      if (!(a1 >= -ph && a1 <= ph)) ++outside;
      if (!(a3 >= -ph && a3 <= ph)) ++outside;
      if (proper ? !(a2 >= T(0) && a2 <= ph) : !(a2 >= -half && a2 <= half)) ++outside;
    }
  };
  (one(E{}), ...);
}

template <class T>
void check_representation_ranges() {
  const T ph = pi_hat<T>();
  std::mt19937_64 gen(3);
  std::normal_distribution<double> normal(0, 1);
  long outside = 0, checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto q = rotkit::quaternion<T>::from_unnormalized(static_cast<T>(normal(gen) * (i % 5 == 0 ? 1e-6 : 1)),
                                                            static_cast<T>(normal(gen)), static_cast<T>(normal(gen)),
                                                            static_cast<T>(normal(gen)));
    const auto aa = rotkit::rotation_cast<rotkit::axis_angle<T>>(q);
    ++checked;
    if (!(aa.angle().value() >= T(0) && aa.angle().value() <= ph)) ++outside;
  }
  check_euler_ranges<T, rotkit::intrinsic>(rotkit_test::all_euler_sequences<rotkit::intrinsic, T>{}, 5, outside,
                                           checked);
  check_euler_ranges<T, rotkit::extrinsic>(rotkit_test::all_euler_sequences<rotkit::extrinsic, T>{}, 6, outside,
                                           checked);
  INFO(checked << " extracted angles (axis_angle, 24 Euler conventions)");
  CHECK(outside == 0);
}

template <class T>
void check_periodic_ranges() {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> lg(-3, std::is_same_v<T, float> ? 38 : 307);
  long outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const T x = static_cast<T>(std::pow(10.0, lg(gen))) * (i % 2 == 0 ? T(1) : T(-1));
    const T d = rotkit::degrees<T>{opaque(x)}.wrapped().value();
    const T g = rotkit::gradians<T>{opaque(x)}.wrapped().value();
    const T t = rotkit::turns<T>{opaque(x)}.wrapped().value();
    if (!(d >= T(-180) && d < T(180))) ++outside;
    if (!(g >= T(-200) && g < T(200))) ++outside;
    if (!(t >= T(-0.5) && t < T(0.5))) ++outside;
  }
  CHECK(outside == 0);
  CHECK(rotkit::degrees<T>{opaque(T(180))}.wrapped().value() == T(-180));
}

}  // namespace

TEST_CASE("ranges: wrapped radians lie between -RN(pi) and RN(pi) (float)", "[ranges][REQ-API-18]") {
  check_radians_ranges<float>();
  // the cases: -RN(pi) is below -pi in float, and in the documented range
  CHECK(rotkit::rotation2<float>(rotkit::degrees<float>{opaque(-180.0f)}).angle().value() == -pi_hat<float>());
  CHECK(static_cast<double>(-pi_hat<float>()) < -3.14159265358979323846);
}
TEST_CASE("ranges: wrapped radians lie between -RN(pi) and RN(pi) (double)", "[ranges][REQ-API-18]") {
  check_radians_ranges<double>();
  CHECK(rotkit::rotation2<double>(rotkit::degrees<double>{opaque(-180.0)}).angle().value() == -pi_hat<double>());
}
TEST_CASE("ranges: extracted angles (axis_angle, Euler) are in their closed ranges",
          "[ranges][REQ-API-18][REQ-REP-6]") {
  check_representation_ranges<float>();
  check_representation_ranges<double>();
}
TEST_CASE("ranges: degrees, gradians and turns are reduced exactly, below a half turn in magnitude",
          "[ranges][REQ-API-18]") {
  check_periodic_ranges<float>();
  check_periodic_ranges<double>();
}

TEST_CASE("ranges: angle_cast overflow gives +-Inf at run time, with no floating-point exception",
          "[ranges][REQ-API-19]") {
  const double mid = 0x1.ffffffp+127;  // FLT_MAX + ulp/2: rounds to Inf
  const double below = 0x1.fffffefffffffp+127;
  std::feclearexcept(FE_ALL_EXCEPT);
  const float a = rotkit::angle_cast<rotkit::radians<float>>(rotkit::radians<double>{opaque(mid)}).value();
  const float b = rotkit::angle_cast<rotkit::radians<float>>(rotkit::radians<double>{opaque(-1e300)}).value();
  const double c = rotkit::angle_cast<rotkit::degrees<double>>(rotkit::radians<double>{opaque(DBL_MAX)}).value();
  const float d = rotkit::angle_cast<rotkit::degrees<float>>(rotkit::radians<double>{opaque(1e37)}).value();
  const int flags = std::fetestexcept(FE_ALL_EXCEPT & ~FE_INEXACT);
  CHECK(std::isinf(a));
  CHECK(a > 0);
  CHECK(std::isinf(b));
  CHECK(b < 0);
  CHECK(std::isinf(c));
  CHECK(std::isinf(d));  // 5.7e38 degrees: beyond FLT_MAX
  CHECK(flags == 0);
  CHECK(rotkit::angle_cast<rotkit::radians<float>>(rotkit::radians<double>{opaque(below)}).value() == FLT_MAX);
  CHECK(rotkit::angle_cast<rotkit::radians<float>>(rotkit::radians<double>{opaque(-below)}).value() == -FLT_MAX);
  // implicit unit conversions use the same path
  CHECK(std::isinf(rotkit::degrees<double>(rotkit::radians<double>{opaque(DBL_MAX)}).value()));
  CHECK(std::isfinite(rotkit::radians<double>(rotkit::degrees<double>{opaque(DBL_MAX)}).value()));
}
