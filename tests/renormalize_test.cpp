// tests/renormalize_test.cpp — normalized() of same-axis axis_rotation and rotation2: long chains
// of same-axis products drift off the unit circle, and normalized() brings them back.
//
// Bound (u = epsilon/2): normalized() computes (c, s) * rsqrt(c^2 + s^2) on a scaled pair
// (detail::normalize_into). The sum of two rounded squares is within 2u relative (gamma_2), the
// correctly rounded rsqrt of it adds u (and halves the 2u: u), one product per component u: the
// computed |(c, s)| is within 3u of 1, so c^2 + s^2 - 1 within 6u; the test's own c^2 + s^2 in T
// adds 2u: 8u = 4 eps.
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;

template <class R>
double circle_error(const R& r) {
  return std::abs(static_cast<double>(r.cos() * r.cos() + r.sin() * r.sin()) - 1.0);
}

// 10^6 same-axis products of the step 2^-10 degree, normalized() every 1000 steps: c^2 + s^2 - 1
// after every renormalisation, and at the end with and without.
template <class R>
void check_chain(R step, double& worst_renormalised, double& plain_end, double& renorm_end) {
  R plain = step, renorm = step;
  worst_renormalised = 0;
  for (long n = 2; n <= 1000000; ++n) {
    plain = plain * step;
    renorm = renorm * step;
    if (n % 1000 == 0) {
      renorm = renorm.normalized();
      worst_renormalised = std::max(worst_renormalised, circle_error(renorm));
    }
  }
  plain_end = circle_error(plain);
  renorm_end = circle_error(renorm);
}

template <class T>
void check_type() {
  constexpr double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  const rotkit::degrees<T> step{opaque(T(0x1p-10))};
  double w1 = 0, p1 = 0, r1 = 0, w2 = 0, p2 = 0, r2 = 0;
  check_chain<rotkit::axis_rotation<rotkit::axis::x, T>>(rotkit::rot_x(step), w1, p1, r1);
  check_chain<rotkit::rotation2<T>>(rotkit::rotation2<T>(step), w2, p2, r2);
  INFO("10^6 steps of 2^-10 degree: |c^2 + s^2 - 1| plain "
       << p1 / eps << " eps, renormalised every 1000 steps " << r1 / eps << " eps (worst after a renormalisation "
       << w1 / eps << " eps); rotation2 " << p2 / eps << " / " << r2 / eps << " / " << w2 / eps << " eps");
  CHECK(w1 <= 4 * eps);
  CHECK(w2 <= 4 * eps);
  CHECK(p1 == p2);                                                 // the same arithmetic
  if constexpr (std::is_same_v<T, double>) CHECK(p1 > 1e4 * eps);  // the drift the renormalisation removes
}

template <class T>
void check_random_pairs() {
  constexpr double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  std::mt19937_64 gen(23);
  std::uniform_real_distribution<double> ang(-4, 4), drift(-1e4, 1e4);
  double worst_circle = 0, worst_angle = 0;
  for (int i = 0; i < 100000; ++i) {
    const rotkit::rotation2<T> r(rotkit::radians<T>{static_cast<T>(ang(gen))});
    // a drifted pair: the same angle, scaled by 1 + k eps (as a chain of products leaves it)
    const T k = static_cast<T>(1.0 + drift(gen) * eps);
    const rotkit::rotation2<T> d = rotkit::detail::access::from_cos_sin<rotkit::rotation2<T>>(r.cos() * k, r.sin() * k);
    const rotkit::rotation2<T> n = d.normalized();
    worst_circle = std::max(worst_circle, circle_error(n));
    const double da = std::abs(static_cast<double>(n.angle().value()) - static_cast<double>(d.angle().value()));
    worst_angle = std::max(worst_angle, da);
  }
  INFO("100,000 pairs scaled by 1 + k eps, |k| <= 10^4: |c^2 + s^2 - 1| " << worst_circle / eps << " eps, angle moved "
                                                                          << worst_angle / eps << " eps");
  CHECK(worst_circle <= 4 * eps);
  // the angle: atan2 of the scaled and of the normalised pair, each < 1 ULP of |angle| <= pi (2 eps
  // per ULP at most), and the normalisation moves each component by <= 2u relative: 8 eps
  CHECK(worst_angle <= 8 * eps);
}

}  // namespace

TEST_CASE("renormalisation: same-axis chains come back to the unit circle (double)",
          "[renormalize][drift][REQ-API-20]") {
  check_type<double>();
}
TEST_CASE("renormalisation: same-axis chains come back to the unit circle (float)",
          "[renormalize][drift][REQ-API-20]") {
  check_type<float>();
}
TEST_CASE("renormalisation: drifted pairs keep their angle", "[renormalize][REQ-API-20]") {
  check_random_pairs<double>();
  check_random_pairs<float>();
}
TEST_CASE("renormalisation: non-finite pairs give NaN, quarter turns are unchanged", "[renormalize][REQ-API-20]") {
  const auto bad =
      rotkit::rot_z(rotkit::radians<double>{opaque(std::numeric_limits<double>::quiet_NaN())}).normalized();
  CHECK((std::isnan(bad.cos()) && std::isnan(bad.sin())));
  const auto inf =
      rotkit::rotation2<float>(rotkit::radians<float>{opaque(std::numeric_limits<float>::infinity())}).normalized();
  CHECK((std::isnan(inf.cos()) && std::isnan(inf.sin())));
  for (int k = -4; k <= 4; ++k) {
    const auto q = rotkit::rot_y(rotkit::degrees<double>{opaque(90.0 * k)});
    CHECK(q.normalized() == q);
    const rotkit::rotation2<float> p(rotkit::degrees<float>{opaque(90.0f * static_cast<float>(k))});
    CHECK(p.normalized() == p);
  }
}
