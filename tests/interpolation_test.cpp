// tests/interpolation_test.cpp — slerp and nlerp for every finite t, with poisoned ends, and the
// bits of the t in [0, 1] path against the plain formulas.
//
// Tolerances (u = epsilon/2, operation counts next to each check, rounded up to a power-of-two
// multiple of epsilon; the worst observed value is printed with INFO):
//   * unit: the result is normalised by detail::normalize_into (a sum of 4 squares: 3 additions
//     and 4 roundings, 2u relative in the norm; the correctly rounded rsqrt, u; one product per
//     component, u): |r|^2 - 1 <= 2 (2u + u + u) = 8u. The test's own sum of squares in T adds 4u:
//     12u = 6 eps, checked against 8 eps.
//   * on the great circle: the result minus its projection on the plane of the two ends (an
//     orthonormal basis computed in double: a few u of double). Outside [0, 1] the tangent e has
//     the rounding of b - a (u) and of its normalisation (2u), the combination cos(phi) a +
//     sin(phi) e two products and a sum (3u), the normalisation 2u: 8u = 4 eps, checked against
//     8 eps (the basis and the residual in double add a few u of double, negligible for float).
//   * angle from a, |t| <= 10^6: the arc angle w carries about 4u relative (2 scaled square
//     roots and atan2), the test's reference angle the same, so t w differs by up to 8u |t w|;
//     RN(t w) adds u |t w|, sin/cos and the combination about 8u: |t w| 9u + 8u, checked against
//     (5 |t w| + 8) eps.
#include <rotkit/quaternion.hpp>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;
using rotkit_test::same_bits;

using rotkit::quaternion;

template <class T>
quaternion<T> random_rotation(std::mt19937_64& gen) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (;;) {
    const double w = normal(gen), x = normal(gen), y = normal(gen), z = normal(gen);
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    if (n < 1e-3) continue;
    return quaternion<T>::from_unnormalized(static_cast<T>(w / n), static_cast<T>(x / n), static_cast<T>(y / n),
                                            static_cast<T>(z / n));
  }
}

template <class T>
double norm2_minus_1(const quaternion<T>& q) {
  const T n2 = (q.w() * q.w() + q.x() * q.x()) + (q.y() * q.y() + q.z() * q.z());
  return std::abs(static_cast<double>(n2) - 1.0);
}

// The plane of a and b (b on a's side), as an orthonormal basis in double, and the arc angle.
struct plane {
  double p[4];
  double e[4];
  double omega;
};
template <class T>
plane plane_of(const quaternion<T>& a, const quaternion<T>& b) {
  plane pl{};
  double q[4] = {static_cast<double>(b.w()), static_cast<double>(b.x()), static_cast<double>(b.y()),
                 static_cast<double>(b.z())};
  const double p[4] = {static_cast<double>(a.w()), static_cast<double>(a.x()), static_cast<double>(a.y()),
                       static_cast<double>(a.z())};
  double pq = 0, pp = 0;
  for (int i = 0; i < 4; ++i) {
    pq += p[i] * q[i];
    pp += p[i] * p[i];
  }
  if (pq < 0)
    for (double& c : q) c = -c;
  double d2 = 0, s2 = 0;
  for (int i = 0; i < 4; ++i) {
    d2 += (p[i] - q[i]) * (p[i] - q[i]);
    s2 += (p[i] + q[i]) * (p[i] + q[i]);
  }
  pl.omega = 2 * std::atan2(std::sqrt(d2), std::sqrt(s2));
  const double np = std::sqrt(pp);
  for (int i = 0; i < 4; ++i) pl.p[i] = p[i] / np;
  double g[4], gp = 0, gn = 0;
  for (int i = 0; i < 4; ++i) g[i] = q[i] - p[i];
  for (int i = 0; i < 4; ++i) gp += g[i] * pl.p[i];
  for (int i = 0; i < 4; ++i) g[i] -= gp * pl.p[i];
  for (int i = 0; i < 4; ++i) gn += g[i] * g[i];
  gn = std::sqrt(gn);
  for (int i = 0; i < 4; ++i) pl.e[i] = g[i] / gn;
  return pl;
}

// The distance of r from the plane, and its angle from a within the plane, in (-pi, pi].
template <class T>
void in_plane(const plane& pl, const quaternion<T>& r, double& off, double& angle) {
  const double v[4] = {static_cast<double>(r.w()), static_cast<double>(r.x()), static_cast<double>(r.y()),
                       static_cast<double>(r.z())};
  double cp = 0, ce = 0;
  for (int i = 0; i < 4; ++i) {
    cp += v[i] * pl.p[i];
    ce += v[i] * pl.e[i];
  }
  double o2 = 0;
  for (int i = 0; i < 4; ++i) {
    const double res = v[i] - cp * pl.p[i] - ce * pl.e[i];
    o2 += res * res;
  }
  off = std::sqrt(o2);
  angle = std::atan2(ce, cp);
}

double wrap_pi(double x) {
  const double two_pi = 6.283185307179586;
  double r = std::fmod(x, two_pi);
  if (r > 3.141592653589793) r -= two_pi;
  if (r <= -3.141592653589793) r += two_pi;
  return r;
}

template <class T>
std::vector<T> extrapolation_parameters() {
  using L = std::numeric_limits<T>;
  std::vector<T> v = {T(-1e-3), T(1.0001), T(1.5),     T(-1.5),  T(2),      T(-3),           T(10),
                      T(1000),  T(-1000),  T(12345.5), T(1e6),   T(-1e6),   T(1e7),          T(1e16),
                      T(-1e16), T(1e30),   T(-1e30),   L::max(), -L::max(), L::max() / T(3), T(1e38)};
  return v;
}

template <class T>
void check_every_t(std::uint64_t seed) {
  constexpr double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> log10t(0.0, std::is_same_v<T, float> ? 38.0 : 308.0);
  double worst_unit_s = 0, worst_unit_n = 0, worst_off_s = 0, worst_off_n = 0, worst_angle = 0;
  long checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const quaternion<T> a = random_rotation<T>(gen), b = random_rotation<T>(gen);
    std::vector<T> ts = extrapolation_parameters<T>();
    for (int k = 0; k < 8; ++k) {
      const T t = static_cast<T>(std::pow(10.0, log10t(gen)));
      ts.push_back(std::isfinite(t) ? t : std::numeric_limits<T>::max());
      ts.push_back(-ts.back());
    }
    const plane pl = plane_of(a, b);
    for (const T t : ts) {
      const quaternion<T> s = rotkit::slerp(a, b, opaque(t));
      const quaternion<T> n = rotkit::nlerp(a, b, opaque(t));
      worst_unit_s = std::max(worst_unit_s, norm2_minus_1(s));
      worst_unit_n = std::max(worst_unit_n, norm2_minus_1(n));
      double off = 0, ang = 0;
      in_plane(pl, s, off, ang);
      worst_off_s = std::max(worst_off_s, off);
      if (std::abs(static_cast<double>(t)) <= 1e6) {
        const double tw = static_cast<double>(t) * pl.omega;
        const double err = std::abs(wrap_pi(ang - tw));
        worst_angle = std::max(worst_angle, err / (5 * std::abs(tw) + 8));
      }
      in_plane(pl, n, off, ang);
      worst_off_n = std::max(worst_off_n, off);
      ++checked;
    }
  }
  INFO(checked << " (a, b, t) triples; | |r|^2 - 1 |: slerp " << worst_unit_s / eps << " eps, nlerp "
               << worst_unit_n / eps << " eps; off the great circle: slerp " << worst_off_s / eps << " eps, nlerp "
               << worst_off_n / eps << " eps; angle error / (5 |t w| + 8) " << worst_angle / eps << " eps");
  CHECK(worst_unit_s <= 8 * eps);
  CHECK(worst_unit_n <= 8 * eps);
  CHECK(worst_off_s <= 8 * eps);
  CHECK(worst_off_n <= 8 * eps);
  CHECK(worst_angle <= eps);
}

// The formulas slerp and nlerp used before extrapolation was supported, written plainly: for
// t in [0, 1] and ends whose components and products are normal numbers, the library must give
// the same bits (its products below 2 m and its scaled norms change nothing there), except that
// nlerp of equal ends (b == +-a) now returns a itself.
template <class T>
quaternion<T> plain_slerp(const quaternion<T>& a, const quaternion<T>& b, T t) {
  const rotkit::vec<T, 4> p = a.wxyz();
  rotkit::vec<T, 4> q = b.wxyz();
  if (rotkit::dot(p, q) < T(0)) q = -q;
  const rotkit::vec<T, 4> d = p - q, s = p + q;
  const T omega =
      T(2) * rotkit::math::atan2(rotkit::math::sqrt(rotkit::dot(d, d)), rotkit::math::sqrt(rotkit::dot(s, s)));
  const T so = rotkit::math::sin(omega);
  if (!(so > T(0))) return a;
  const T ca = rotkit::math::sin((T(1) - t) * omega) / so;
  const T cb = rotkit::math::sin(t * omega) / so;
  const rotkit::vec<T, 4> r = p * ca + q * cb;
  return rotkit::detail::access::unchecked(r[0], r[1], r[2], r[3]);
}
template <class T>
quaternion<T> plain_nlerp(const quaternion<T>& a, const quaternion<T>& b, T t) {
  const rotkit::vec<T, 4> p = a.wxyz();
  rotkit::vec<T, 4> q = b.wxyz();
  if (rotkit::dot(p, q) < T(0)) q = -q;
  const rotkit::vec<T, 4> r = p * (T(1) - t) + q * t;
  return quaternion<T>::from_unnormalized(r[0], r[1], r[2], r[3]);
}

template <class T>
void check_unchanged_bits(std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_real_distribution<double> small(std::is_same_v<T, float> ? -6 : -12, -1);
  long differ_s = 0, differ_n = 0, n = 0, equal = 0, wrong_equal = 0;
  for (int i = 0; i < 100000; ++i) {
    const quaternion<T> a = random_rotation<T>(gen);
    // half the pairs far apart, half within 10^-12 (float 10^-6) .. 10^-1 rad (tiny arcs)
    quaternion<T> b = random_rotation<T>(gen);
    if ((i & 1) != 0) {
      const T h = static_cast<T>(std::pow(10.0, small(gen)));
      b = (a * quaternion<T>::from_unnormalized(T(1), h, T(0.5) * h, T(-0.25) * h)).normalized();
    }
    T t = static_cast<T>(unit(gen));
    if (i % 7 == 0) t = T(0);
    if (i % 11 == 0) t = T(1);
    differ_s += same_bits(rotkit::slerp(a, b, opaque(t)), plain_slerp(a, b, t)) ? 0 : 1;
    if (b == a || b == -a) {
      // the one deliberate change: equal ends give a itself (the plain formula renormalised it)
      ++equal;
      wrong_equal += same_bits(rotkit::nlerp(a, b, opaque(t)), a) ? 0 : 1;
    } else {
      differ_n += same_bits(rotkit::nlerp(a, b, opaque(t)), plain_nlerp(a, b, t)) ? 0 : 1;
    }
    ++n;
  }
  INFO(n << " random (a, b, t), t in [0, 1]: slerp differs in " << differ_s << ", nlerp in " << differ_n << " ("
         << equal << " pairs with b == +-a, where nlerp is not a in " << wrong_equal << ")");
  CHECK(differ_s == 0);
  CHECK(differ_n == 0);
  CHECK(wrong_equal == 0);
}

}  // namespace

TEST_CASE("interpolation: a poisoned end or a non-finite t gives the poisoned quaternion",
          "[interpolation][slerp][REQ-REP-13][REQ-BAD-4]") {
  using Q = quaternion<double>;
  const Q a = Q::from_unnormalized(0.3, 0.2, -0.5, 0.7), b = Q::from_unnormalized(-0.1, 0.9, 0.2, 0.3);
  const Q bad = rotkit::detail::access::poisoned<rotkit::quaternion<double>>();
  const Q half_bad = rotkit::detail::access::unchecked(opaque(1.0), std::nan(""), 0.0, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (const double t : {0.0, 0.5, 1.0, 2.0, -1e300}) {
    // the case: slerp(a, poisoned, t) returned a
    CHECK(rotkit::detail::is_poisoned(rotkit::slerp(a, bad, opaque(t))));
    CHECK(rotkit::detail::is_poisoned(rotkit::slerp(bad, a, opaque(t))));
    CHECK(rotkit::detail::is_poisoned(rotkit::slerp(a, half_bad, opaque(t))));
    CHECK(rotkit::detail::is_poisoned(rotkit::nlerp(a, bad, opaque(t))));
    CHECK(rotkit::detail::is_poisoned(rotkit::nlerp(half_bad, b, opaque(t))));
    // every component NaN, not just one
    const Q s = rotkit::slerp(a, half_bad, opaque(t));
    CHECK((std::isnan(s.w()) && std::isnan(s.x()) && std::isnan(s.y()) && std::isnan(s.z())));
  }
  for (const double t : {std::nan(""), inf, -inf}) {
    CHECK(rotkit::detail::is_poisoned(rotkit::slerp(a, b, opaque(t))));
    CHECK(rotkit::detail::is_poisoned(rotkit::nlerp(a, b, opaque(t))));
  }
  // poison also with equal ends (the path that used to return a before any check)
  CHECK(rotkit::detail::is_poisoned(rotkit::slerp(bad, bad, opaque(0.5))));
  const quaternion<float> fa = quaternion<float>::from_unnormalized(0.3f, 0.2f, -0.5f, 0.7f);
  CHECK(rotkit::detail::is_poisoned(
      rotkit::slerp(fa, rotkit::detail::access::poisoned<rotkit::quaternion<float>>(), opaque(0.25f))));
  CHECK(rotkit::detail::is_poisoned(
      rotkit::nlerp(rotkit::detail::access::poisoned<rotkit::quaternion<float>>(), fa, opaque(0.25f))));
}

TEST_CASE("interpolation: every finite t gives a unit quaternion on the great circle, double",
          "[interpolation][slerp][property][REQ-REP-13]") {
  check_every_t<double>(31);
}

TEST_CASE("interpolation: every finite t gives a unit quaternion on the great circle, float",
          "[interpolation][slerp][property][REQ-REP-13]") {
  check_every_t<float>(37);
}

TEST_CASE("interpolation: the cases of issue 19 (t = 1000, nlerp(q, q, t) for t >= 1e16)",
          "[interpolation][slerp][REQ-REP-13]") {
  using Q = quaternion<double>;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const Q one{};
  const Q z90 = Q::from_unnormalized(1, 0, 0, 1);
  // slerp at t = 1000 was -280 eps off unit
  const Q s = rotkit::slerp(one, z90, opaque(1000.0));
  INFO("| |slerp(1, z90, 1000)|^2 - 1 | = " << norm2_minus_1(s) / eps << " eps");
  CHECK(norm2_minus_1(s) <= 8 * eps);
  // 1000 * 90 deg = 250 turns: the identity (w = +-1) to the rounding of the angle
  CHECK(std::abs(std::abs(s.w()) - 1) <= 8 * eps);
  const Q q = Q::from_unnormalized(0.3, 0.2, -0.5, 0.7);
  for (const double t : {1e16, 1e17, 1e300, -1e16, std::numeric_limits<double>::max()}) {
    CHECK(rotkit::nlerp(q, q, opaque(t)) == q);  // was the poisoned value for t >= 1e16
    CHECK(rotkit::slerp(q, q, opaque(t)) == q);
    CHECK(rotkit::nlerp(q, -q, opaque(t)) == q);  // -q is the same rotation, on q's side
  }
}

TEST_CASE("interpolation: t from 0 to 1 keeps the bits of the plain formulas",
          "[interpolation][slerp][determinism][REQ-REP-13]") {
  check_unchanged_bits<double>(41);
  check_unchanged_bits<float>(43);
}

TEST_CASE("interpolation: poisoned input to slerp, nlerp and canonical raises no floating-point exception",
          "[interpolation][fenv][REQ-REP-13][REQ-BAD-11]") {
  // They test the ends on the bits before any arithmetic, so the poisoned result comes without
  // FE_INVALID (the general policy only promises "at most FE_INVALID": tests/fe_flags_test.cpp).
  using Q = quaternion<double>;
  const Q bad = rotkit::detail::access::poisoned<rotkit::quaternion<double>>();
  const Q a = Q::from_unnormalized(0.3, 0.2, -0.5, 0.7);
  std::feclearexcept(FE_ALL_EXCEPT);
  const Q s1 = rotkit::slerp(a, bad, opaque(0.5));
  const Q s2 = rotkit::slerp(bad, a, opaque(2.0));
  const Q n1 = rotkit::nlerp(a, bad, opaque(0.5));
  const Q n2 = rotkit::nlerp(bad, bad, opaque(-7.0));
  const Q c1 = rotkit::detail::access::unchecked(opaque(std::nan("")), 0.0, 0.0, 0.0).canonical();
  const Q s3 = rotkit::slerp(a, a, opaque(std::nan("")));
  const int flags = std::fetestexcept(FE_ALL_EXCEPT);
  for (const Q& q : {s1, s2, n1, n2, c1, s3}) CHECK(rotkit::detail::is_poisoned(q));
  CHECK(flags == 0);
}
