// Run-time properties of the rotation representations (quaternion, axis_angle, euler,
// rotation_cast, nearest_rotation, slerp/nlerp) on >= 100,000 random rotations per property,
// the run-time behaviour on bad input (poisoned values, empty optionals), compile-time = run-time
// bits, and the accuracy of the internal reciprocal square root against MPFR.
//
// Tolerances: u = epsilon/2 is the unit roundoff. Each check states the operation count behind
// its bound: k roundings on quantities bounded by 1 give at most gamma_k ~ k u (Higham, Accuracy
// and Stability of Numerical Algorithms, 2nd ed., Lemma 3.1); the bound used is rounded up to a
// power-of-two multiple of epsilon. The worst observed error is printed (INFO) next to it.
// Independent oracles: tests/eigen_oracle_test.cpp (Eigen 3.4).
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <type_traits>

#include "catch.hpp"
#include "euler_sequences.hpp"
#include "mpfr_oracle.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::all_nan;
using rotkit_test::max_abs_diff;
using rotkit_test::opaque;
using namespace rotkit::literals;
using rotkit::axis_angle;
using rotkit::euler;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;
namespace ax = rotkit::axis;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double epsf = static_cast<double>(std::numeric_limits<float>::epsilon());
constexpr int samples = 100000;  // per property
constexpr double pi = 3.141592653589793;

// Component distance between two quaternions as rotations: the smaller of |a - b| and |a + b|.
template <class T>
T quat_distance(const quaternion<T>& a, const quaternion<T>& b) {
  T dm = 0, dp = 0;
  const auto p = a.wxyz(), q = b.wxyz();
  for (std::size_t i = 0; i < 4; ++i) {
    dm = std::max(dm, std::abs(p[i] - q[i]));
    dp = std::max(dp, std::abs(p[i] + q[i]));
  }
  return std::min(dm, dp);
}
// The rotation angle between two unit quaternions, computed with libm (test-side oracle).
double rotation_angle_between(const quaternion<double>& a, const quaternion<double>& b) {
  const auto p = a.wxyz();
  auto q = b.wxyz();
  if (rotkit::dot(p, q) < 0) q = -q;
  double d2 = 0, s2 = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    d2 += (p[i] - q[i]) * (p[i] - q[i]);
    s2 += (p[i] + q[i]) * (p[i] + q[i]);
  }
  return 4 * std::atan2(std::sqrt(d2), std::sqrt(s2));
}

// Uniform random rotations (Haar measure): a normalised 4D Gaussian vector is uniform on S^3.
template <class T>
struct random_rotations {
  std::mt19937_64 gen;
  std::normal_distribution<double> normal{0.0, 1.0};
  explicit random_rotations(std::uint64_t seed) : gen(seed) {}
  quaternion<T> next() {
    for (;;) {
      const double w = normal(gen), x = normal(gen), y = normal(gen), z = normal(gen);
      const double n = std::sqrt(w * w + x * x + y * y + z * z);
      if (n < 1e-3) continue;
      return quaternion<T>::from_unnormalized(static_cast<T>(w / n), static_cast<T>(x / n), static_cast<T>(y / n),
                                              static_cast<T>(z / n));
    }
  }
  vec3<T> unit_vector() {
    for (;;) {
      const double x = normal(gen), y = normal(gen), z = normal(gen);
      const double n = std::sqrt(x * x + y * y + z * z);
      if (n > 1e-3) return {static_cast<T>(x / n), static_cast<T>(y / n), static_cast<T>(z / n)};
    }
  }
};

}  // namespace

TEST_CASE("representations: rotation3 <-> quaternion (Shepperd) on random rotations",
          "[representations][property][REQ-REP-6]") {
  random_rotations<double> rnd(20261214);
  // q -> R: each entry is 1 - s (a + b) or s (a +- b) with products of unit components (1 rounding
  // each), the sum (1), s = 2/|q|^2 (|q|^2: 4 products + 3 sums, then the division: 8), the
  // product by s (1) and the subtraction from 1 (1): at most 12 u = 6 eps per entry. R R^T - I then
  // carries (2k + 3) u with k = 12 (docs/conventions.md): 27 u < 16 eps.
  const double tol_orth = 16 * eps;
  // R -> q: t = 1 + trace (3 roundings on |entries| <= 1, t >= 1: 4u relative), rsqrt (0.5u), one
  // product: the largest component to (4/2 + 0.5 + 1) u; the others d * h with d a sum of two
  // entries (1 rounding) and h = rsqrt/2: about 4 u. With the entries' own 6 eps error (above), a
  // quaternion round trip q -> R -> q stays within 6 eps + 4 u < 8 eps per component.
  const double tol_q = 8 * eps;
  // R -> q -> R: the Shepperd error (4 u per component) doubles through the quadratic map, plus the
  // map's own 6 eps: < 16 eps per entry.
  const double tol_R = 16 * eps;
  double worst_orth = 0, worst_q = 0, worst_R = 0, worst_norm = 0;
  int not_canonical = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<double> q = rnd.next();
    const rotation3<double> R = rotation_cast<rotation3<double>>(q);
    worst_orth = std::max(worst_orth, rotkit::orthonormality_error(R.matrix()));
    const quaternion<double> q2 = rotation_cast<quaternion<double>>(R);
    if (!(q2.w() >= 0)) ++not_canonical;
    worst_norm = std::max(worst_norm, std::abs(rotkit::dot(q2, q2) - 1));
    worst_q = std::max(worst_q, quat_distance(q, q2));
    worst_R = std::max(worst_R, max_abs_diff(rotation_cast<rotation3<double>>(q2).matrix(), R.matrix()));
  }
  INFO("worst |R R^T - I| = " << worst_orth / eps << " eps, q round trip " << worst_q / eps << " eps, R round trip "
                              << worst_R / eps << " eps, ||q|^2 - 1| " << worst_norm / eps << " eps");
  CHECK(worst_orth <= tol_orth);
  CHECK(worst_q <= tol_q);
  CHECK(worst_R <= tol_R);
  CHECK(worst_norm <= rotkit::default_tolerance<double>);  // the invariant
  CHECK(not_canonical == 0);
}

TEST_CASE("representations: quaternion product = matrix product, apply = matrix apply",
          "[representations][property][REQ-REP-2]") {
  random_rotations<double> rnd(11);
  std::uniform_real_distribution<double> coord(-10, 10);
  // (q1 q2).matrix() vs q1.matrix() q2.matrix(): the Hamilton product has 4 products and 3 sums per
  // component (gamma_4 = 4u on a sum of |terms| <= 1), the map to a matrix 12 u (above); the matrix
  // product 3 u per entry on entries carrying 12 u each, rows and columns of unit length:
  // 8 u + 12 u + (12 + 12 + 3) u = 47 u < 32 eps.
  const double tol_compose = 32 * eps;
  // q * p (18 products, t = 2 u x p then p + w t + u x t: 4 roundings deep on the largest term)
  // vs R * p (R's 12 u, then 3 products + 2 sums): < 16 eps relative to |p|.
  const double tol_apply = 16 * eps;
  double worst_c = 0, worst_a = 0, worst_chain = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<double> q1 = rnd.next(), q2 = rnd.next();
    worst_c = std::max(worst_c, max_abs_diff((q1 * q2).matrix(), q1.matrix() * q2.matrix()));
    const vec3<double> p{coord(rnd.gen), coord(rnd.gen), coord(rnd.gen)};
    const double np = rotkit::norm(p);
    worst_a = std::max(worst_a, max_abs_diff(q1 * p, q1.matrix() * p) / np);
    worst_chain = std::max(worst_chain, max_abs_diff((q1 * q2) * p, q1 * (q2 * p)) / np);
  }
  INFO("worst compose " << worst_c / eps << " eps, apply " << worst_a / eps << " eps, (q1 q2) p vs q1 (q2 p) "
                        << worst_chain / eps << " eps");
  CHECK(worst_c <= tol_compose);
  CHECK(worst_a <= tol_apply);
  CHECK(worst_chain <= 2 * tol_apply);  // two applies against one apply of the product
}

TEST_CASE("representations: axis_angle <-> rotation3 / quaternion on random rotations",
          "[representations][property][REQ-REP-6]") {
  random_rotations<double> rnd(7);
  std::uniform_real_distribution<double> rad(-4 * pi, 4 * pi), deg(-720, 720);
  // Rodrigues (sincos < 1 ULP; v = 1 - c or s^2/(1 + c): 3 roundings; entries c + v n_i n_j +- s n_k:
  // 4 roundings more) against the half-angle quaternion (sincos of a/2, 1 product) mapped to a matrix
  // (12 u): two independent routes, < 8 u + 14 u = 22 u < 16 eps apart.
  const double tol_routes = 16 * eps;
  // R -> axis-angle -> R: Shepperd (4 u), atan2 (< 2 ULP) and the axis division (3 roundings),
  // then Rodrigues (8 u): < 16 eps per entry.
  const double tol_round = 16 * eps;
  double worst_routes = 0, worst_round = 0, worst_axis_norm = 0;
  int out_of_range = 0;
  for (int i = 0; i < samples; ++i) {
    const vec3<double> n = rnd.unit_vector();
    const axis_angle<double> a{n, rotkit::radians<double>{rad(rnd.gen)}};
    const axis_angle<double, rotkit::degree> b{n, rotkit::degrees<double>{deg(rnd.gen)}};
    worst_routes = std::max(worst_routes, max_abs_diff(a.matrix(), rotation_cast<quaternion<double>>(a).matrix()));
    worst_routes = std::max(worst_routes, max_abs_diff(b.matrix(), rotation_cast<quaternion<double>>(b).matrix()));
    const rotation3<double> R = rotation_cast<rotation3<double>>(rnd.next());
    const auto back = rotation_cast<axis_angle<double>>(R);
    if (!(back.angle().value() >= 0 && back.angle().value() <= pi)) ++out_of_range;
    worst_axis_norm = std::max(worst_axis_norm, std::abs(rotkit::norm(back.axis()) - 1));
    worst_round = std::max(worst_round, max_abs_diff(back.matrix(), R.matrix()));
  }
  INFO("worst Rodrigues vs quaternion " << worst_routes / eps << " eps, R -> aa -> R " << worst_round / eps
                                        << " eps, ||n| - 1| " << worst_axis_norm / eps << " eps");
  CHECK(worst_routes <= tol_routes);
  CHECK(worst_round <= tol_round);
  CHECK(worst_axis_norm <= 2 * eps);
  CHECK(out_of_range == 0);
}

TEST_CASE("representations: axis_angle accurate near the identity and near a half turn",
          "[representations][property][REQ-ACC-13]") {
  random_rotations<double> rnd(5);
  std::uniform_real_distribution<double> expo(-12, -2);
  // Near 0: the angle 2 atan2(|v|, w) has a relative error of a few u (|v| from Shepperd's d * h:
  // 3 roundings; atan2 < 2 ULP; the doubling is exact): < 8 eps relative. The axis v / |v| is
  // ill-conditioned (an entry error e moves it by e / angle): each matrix entry carries < 4 eps, so
  // the axis is within 8 eps / angle.
  // Near pi: the axis comes from the largest component (well conditioned): < 8 eps; the angle
  // within 8 eps absolute (atan2 of a small w: pi - 2w).
  double worst_small_angle = 0, worst_small_axis = 0, worst_half_angle = 0, worst_half_axis = 0;
  for (int i = 0; i < samples; ++i) {
    const vec3<double> n = rnd.unit_vector();
    const double theta = std::pow(10.0, expo(rnd.gen));
    const auto small = rotation_cast<axis_angle<double>>(
        rotation_cast<rotation3<double>>(axis_angle<double>{n, rotkit::radians<double>{theta}}));
    worst_small_angle = std::max(worst_small_angle, std::abs(small.angle().value() - theta) / theta);
    worst_small_axis = std::max(worst_small_axis, max_abs_diff(small.axis(), n) * theta);
    const double near_pi = pi - theta;
    const auto half = rotation_cast<axis_angle<double>>(
        rotation_cast<rotation3<double>>(axis_angle<double>{n, rotkit::radians<double>{near_pi}}));
    worst_half_angle = std::max(worst_half_angle, std::abs(half.angle().value() - near_pi));
    worst_half_axis = std::max(worst_half_axis, max_abs_diff(half.axis(), n));
  }
  INFO("near 0: angle " << worst_small_angle / eps << " eps relative, axis * angle " << worst_small_axis / eps
                        << " eps; near pi: angle " << worst_half_angle / eps << " eps, axis " << worst_half_axis / eps
                        << " eps");
  CHECK(worst_small_angle <= 8 * eps);
  CHECK(worst_small_axis <= 8 * eps);
  CHECK(worst_half_angle <= 8 * eps);
  CHECK(worst_half_axis <= 8 * eps);
}

namespace {

// For one Euler convention, n samples: angles drawn uniformly in the output ranges (every fourth
// sample with the middle angle within 1e-14 .. 1e-4 rad of the gimbal lock), R = E.matrix(),
// g = rotation_cast<E>(R). Checked: g is in the documented ranges, g.matrix() reproduces R (any
// rotation, lock or not: Day's method), and g's angles equal the drawn ones, weighted by the
// conditioning (the outer angles' error grows as 1/|cos a2| for Tait-Bryan, 1/|sin a2| for
// proper Euler; the middle angle's as its square root). Returns the worst errors in eps.
struct euler_worst {
  double round_trip = 0, angles = 0, near_lock = 0;
  int range = 0;
};
template <class E>
euler_worst euler_property(std::uint64_t seed, int n) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> outer(-pi, pi), tb(-pi / 2, pi / 2), proper(0, pi), tiny(-14, -4);
  const auto wrap = [](double d) { return std::abs(std::remainder(d, 2 * pi)); };
  euler_worst w;
  for (int i = 0; i < n; ++i) {
    const bool lock_sample = i % 4 == 3;
    double b = E::is_tait_bryan ? tb(gen) : proper(gen);
    if (lock_sample) {
      const double lock = E::is_tait_bryan ? (i % 8 == 3 ? pi / 2 : -pi / 2) : (i % 8 == 3 ? 0.0 : pi);
      const double off = std::pow(10.0, tiny(gen));
      b = lock > 0 ? lock - off : lock + off;
    }
    const E f{rotkit::radians<double>{outer(gen)}, rotkit::radians<double>{b}, rotkit::radians<double>{outer(gen)}};
    const mat3<double> R = f.matrix();
    const E g = rotation_cast<E>(R);
    const double a2 = g.second().value();
    const bool in_range = E::is_tait_bryan ? (a2 >= -pi / 2 && a2 <= pi / 2) : (a2 >= 0 && a2 <= pi);
    if (!in_range || !(std::abs(g.first().value()) <= pi) || !(std::abs(g.third().value()) <= pi)) ++w.range;
    const double err = max_abs_diff(g.matrix(), R) / eps;
    (lock_sample ? w.near_lock : w.round_trip) = std::max(lock_sample ? w.near_lock : w.round_trip, err);
    if (!lock_sample) {
      const double cond = E::is_tait_bryan ? std::abs(std::cos(b)) : std::abs(std::sin(b));
      const double da = std::max({wrap(g.first().value() - f.first().value()) * cond,
                                  std::abs(g.second().value() - f.second().value()) * std::sqrt(cond),
                                  wrap(g.third().value() - f.third().value()) * cond});
      w.angles = std::max(w.angles, da / eps);
    }
  }
  return w;
}

template <class O, class... E>
void check_euler_conventions(int n) {
  std::uint64_t seed = 100;
  (
      [&] {
        const euler_worst w = euler_property<E>(seed++, n);
        INFO("convention #" << seed - 100 << (std::is_same_v<O, rotkit::intrinsic> ? " intrinsic" : " extrinsic")
                            << ": round trip " << w.round_trip << " eps, angles x cond " << w.angles
                            << " eps, near lock " << w.near_lock << " eps");
        // R -> E: row i (2 products + 1 sum) and sqrt (1 ULP), atan2 (2 ULP) for each angle, the
        // normalised cos/sin of c (2 roundings), the combination for a (2 products + 1 sum each);
        // E -> R: 3 sincos (< 1 ULP), 2 matrix products (3 u per entry each): < 16 eps per entry,
        // and the same near the lock (the lock tolerance, 2 eps, adds at most 4 eps there).
        CHECK(w.round_trip <= 16);
        // angles back: the same counts, amplified by 1/cond for the outer angles: < 16 eps * 1/cond
        CHECK(w.angles <= 16);
        CHECK(w.near_lock <= 16);
        CHECK(w.range == 0);
      }(),
      ...);
}

template <class O, class... E>
void check_list(rotkit_test::type_list<E...>, int n) {
  check_euler_conventions<O, E...>(n);
}

template <class O>
void check_all_sequences(int n) {
  check_list<O>(rotkit_test::all_euler_sequences<O, double>{}, n);
}

}  // namespace

TEST_CASE("representations: every intrinsic Euler sequence on random rotations",
          "[representations][euler][property][REQ-REP-5][REQ-REP-6]") {
  check_all_sequences<rotkit::intrinsic>(samples);
}

TEST_CASE("representations: every extrinsic Euler sequence on random rotations",
          "[representations][euler][property][REQ-REP-5][REQ-REP-6]") {
  check_all_sequences<rotkit::extrinsic>(samples);
}

TEST_CASE("representations: nearest_rotation projects drifted matrices",
          "[representations][nearest][property][REQ-REP-9]") {
  random_rotations<double> rnd(3);
  std::uniform_real_distribution<double> expo(-12, -3), unif(-1, 1);
  // Oracle: the polar factor by Newton's iteration X <- (X + X^-T)/2 (Higham), in double, run to
  // convergence; independent of rotkit's quaternion eigen-method. Both are backward stable: for
  // matrices within 1e-3 of a rotation they agree to < 16 eps per entry.
  const auto polar = [](mat3<double> X) {
    for (int it = 0; it < 50; ++it) {
      const double det = rotkit::determinant(X);
      mat3<double> cof;  // cofactor matrix: X^-T = cof / det
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
          const std::size_t i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
          cof(i, j) = X(i1, j1) * X(i2, j2) - X(i1, j2) * X(i2, j1);
        }
      mat3<double> next;
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) next(i, j) = 0.5 * (X(i, j) + cof(i, j) / det);
      const double change = max_abs_diff(next, X);
      X = next;
      if (change < 1e-17) break;
    }
    return X;
  };
  double worst_orth = 0, worst_polar = 0, worst_excess = 0;
  for (int i = 0; i < samples; ++i) {
    const rotation3<double> R = rotation_cast<rotation3<double>>(rnd.next());
    const double size = std::pow(10.0, expo(rnd.gen));
    mat3<double> M = R.matrix();
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) M(r, c) += size * unif(rnd.gen);
    const rotation3<double> N = rotkit::nearest_rotation(M);
    worst_orth = std::max(worst_orth, rotkit::orthonormality_error(N.matrix()));
    worst_polar = std::max(worst_polar, max_abs_diff(N.matrix(), polar(M)));
    // optimality: N is at least as near to M (Frobenius) as R, to rounding
    double dn = 0, dr = 0;
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) {
        dn += (N.matrix()(r, c) - M(r, c)) * (N.matrix()(r, c) - M(r, c));
        dr += (R.matrix()(r, c) - M(r, c)) * (R.matrix()(r, c) - M(r, c));
      }
    worst_excess = std::max(worst_excess, std::sqrt(dn) - std::sqrt(dr));
  }
  INFO("worst |N N^T - I| " << worst_orth / eps << " eps, vs Newton polar " << worst_polar / eps
                            << " eps, |N - M| - |R - M| " << worst_excess / eps << " eps");
  CHECK(worst_orth <= 16 * eps);  // the quaternion-to-matrix map, as above
  CHECK(worst_polar <= 16 * eps);
  CHECK(worst_excess <= 16 * eps);
}

TEST_CASE("representations: slerp is uniform in the angle, nlerp stays on the arc",
          "[representations][slerp][property][REQ-REP-10]") {
  random_rotations<double> rnd(9);
  std::uniform_real_distribution<double> unit(0, 1);
  // angle(a, slerp(a, b, t)) = t angle(a, b): the arc angle (2 sqrt + atan2: 3 ULP), the weights
  // (2 sin and 2 divisions: 4 ULP each) and the combination (2 products, 1 sum): < 16 eps in angle.
  double worst_slerp = 0, worst_nlerp_arc = 0, worst_norm = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<double> a = rnd.next(), b = rnd.next();
    const double t = unit(rnd.gen);
    const quaternion<double> s = rotkit::slerp(a, b, t);
    const double total = rotation_angle_between(a, b);
    worst_slerp = std::max(worst_slerp, std::abs(rotation_angle_between(a, s) - t * total));
    worst_slerp = std::max(worst_slerp, std::abs(rotation_angle_between(s, b) - (1 - t) * total));
    worst_norm = std::max(worst_norm, std::abs(rotkit::dot(s, s) - 1));
    const quaternion<double> l = rotkit::nlerp(a, b, t);
    // on the same arc: the angles from a and to b add up to the whole
    worst_nlerp_arc =
        std::max(worst_nlerp_arc, std::abs(rotation_angle_between(a, l) + rotation_angle_between(l, b) - total));
  }
  INFO("slerp angle error " << worst_slerp / eps << " eps, nlerp off the arc " << worst_nlerp_arc / eps
                            << " eps, slerp ||q|^2 - 1| " << worst_norm / eps << " eps");
  // the test-side oracle itself: atan2 and sqrt of sums of 4 squares, ~4 ULP of the angle
  CHECK(worst_slerp <= 32 * eps);
  CHECK(worst_nlerp_arc <= 32 * eps);
  CHECK(worst_norm <= rotkit::default_tolerance<double>);
}

TEST_CASE("representations: float round trips on random rotations", "[representations][float][property][REQ-REP-11]") {
  random_rotations<float> rnd(13);
  double worst_q = 0, worst_R = 0, worst_e = 0, worst_orth = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<float> q = rnd.next();
    const rotation3<float> R = rotation_cast<rotation3<float>>(q);
    worst_orth = std::max(worst_orth, static_cast<double>(rotkit::orthonormality_error(R.matrix())));
    const quaternion<float> q2 = rotation_cast<quaternion<float>>(R);
    worst_q = std::max(worst_q, static_cast<double>(quat_distance(q, q2)));
    worst_R = std::max(worst_R, static_cast<double>(max_abs_diff(q2.matrix(), R.matrix())));
    const auto e = rotation_cast<rotkit::yaw_pitch_roll<float>>(R);
    worst_e = std::max(worst_e, static_cast<double>(max_abs_diff(e.matrix(), R.matrix())));
  }
  INFO("float: orth " << worst_orth / epsf << " eps, q " << worst_q / epsf << " eps, R " << worst_R / epsf
                      << " eps, Euler " << worst_e / epsf << " eps");
  // the same operation counts as for double, in float's epsilon
  CHECK(worst_orth <= 16 * epsf);
  CHECK(worst_q <= 8 * epsf);
  CHECK(worst_R <= 16 * epsf);
  CHECK(worst_e <= 16 * epsf);
}

TEST_CASE("representations: internal rsqrt against MPFR", "[representations][accuracy][mpfr][REQ-ACC-13]") {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> mant(1, 2);
  std::uniform_int_distribution<int> expo(-100, 100);
  double worst_d = 0, worst_f = 0;
  long not_cr_d = 0;
  rotkit_test::mp exact;
  for (int i = 0; i < samples; ++i) {
    const double x = std::ldexp(mant(gen), expo(gen));
    rotkit_test::exact_rsqrt(exact, x);
    const double r = rotkit::detail::rsqrt(x);
    worst_d = std::max(worst_d, rotkit_test::ulp_error(r, exact));
    if (!rotkit_test::correctly_rounded(r, exact)) ++not_cr_d;
    const float xf = static_cast<float>(std::ldexp(mant(gen), expo(gen) / 4));
    rotkit_test::exact_rsqrt(exact, xf);
    worst_f = std::max(worst_f, rotkit_test::ulp_error(rotkit::detail::rsqrt(xf), exact));
  }
  INFO("rsqrt: double worst " << worst_d << " ULP (" << not_cr_d << " of " << samples
                              << " not correctly rounded), float worst " << worst_f << " ULP");
  CHECK(worst_d <= 0.5 + 1.0 / 1024);
  CHECK(worst_f <= 0.51);
  CHECK(rotkit::detail::rsqrt(opaque(2.0)) == 0x1.6a09e667f3bcdp-1);
  CHECK(rotkit::detail::rsqrt(opaque(4.0)) == 0.5);
  CHECK(rotkit::detail::rsqrt(opaque(1.0f)) == 1.0f);
  CHECK(rotkit::detail::rsqrt(opaque(2.0f)) == 0x1.6a09e6p-1f);
}

TEST_CASE("representations: bad input at run time: poisoned values and empty optionals",
          "[representations][bad-input][REQ-BAD-4][REQ-REP-3]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // quaternion: the checked constructor poisons, try_ is empty
  const quaternion<double> bad{opaque(1.0), opaque(1.0), 0, 0};
  CHECK(std::isnan(bad.w()));
  CHECK(std::isnan(bad.matrix()(0, 0)));
  CHECK_FALSE(quaternion<double>::try_make(opaque(1.0), 1, 0, 0).has_value());
  CHECK_FALSE(quaternion<double>::try_make(opaque(nan), 0, 0, 0).has_value());
  CHECK_FALSE(quaternion<double>::try_from_unnormalized(opaque(0.0), 0, 0, 0).has_value());
  CHECK(std::isnan(quaternion<double>::from_unnormalized(opaque(0.0), 0, 0, 0).x()));
  CHECK(quaternion<double>::try_make(opaque(0.5), 0.5, 0.5, 0.5).has_value());
  CHECK_FALSE(rotkit::try_rotation_cast<rotation3<double>>(bad).has_value());
  CHECK_FALSE(rotkit::same_rotation(bad, bad));                             // NaN is equal to nothing
  CHECK(std::isnan(rotation_cast<rotation3<double>>(bad).matrix()(1, 1)));  // poison propagates, documented
  CHECK(std::isnan(rotkit::slerp(quaternion<double>{}, quaternion<double>{}, opaque(nan)).w()));
  // a drifted quaternion is refused by try_rotation_cast
  quaternion<double> p = rotation_cast<quaternion<double>>(rotkit::rot_x(rotkit::radians<double>{opaque(0.1)}));
  for (int i = 0; i < 10; ++i) p = rotkit::detail::access::unchecked(p.w() * 1.01, p.x() * 1.01, p.y(), p.z());
  CHECK_FALSE(rotkit::try_rotation_cast<rotation3<double>>(p).has_value());
  CHECK(rotkit::try_rotation_cast<rotation3<double>>(p.normalized()).has_value());
  // axis_angle
  const axis_angle<double> zero_axis{vec3<double>{opaque(0.0), 0, 0}, 1_rad};
  CHECK(std::isnan(zero_axis.axis()[0]));
  CHECK(std::isnan(zero_axis.matrix()(0, 0)));
  CHECK_FALSE(axis_angle<double>::try_make(vec3<double>{opaque(0.0), 0, 0}, 1_rad).has_value());
  CHECK_FALSE(axis_angle<double>::try_make(vec3<double>{opaque(nan), 0, 1}, 1_rad).has_value());
  CHECK_FALSE(axis_angle<double>::try_make(vec3<double>{0, 0, 1}, rotkit::radians<double>{opaque(nan)}).has_value());
  CHECK_FALSE(rotkit::try_rotation_cast<quaternion<double>>(zero_axis).has_value());
  CHECK(axis_angle<double>::try_make(vec3<double>{opaque(0.0), 0, 2}, 1_rad)->axis() == vec3<double>{0, 0, 1});
  // euler
  const rotkit::yaw_pitch_roll<double> bad_e{1_rad, rotkit::radians<double>{opaque(nan)}, 1_rad};
  CHECK(std::isnan(bad_e.first().value()));
  CHECK_FALSE(rotkit::try_rotation_cast<quaternion<double>>(bad_e).has_value());
  CHECK_FALSE(rotkit::yaw_pitch_roll<double>::try_make(1_rad, 1_rad, rotkit::radians<double>{opaque(nan)}).has_value());
  // matrices
  const mat3<double> skew{1, opaque(0.01), 0, 0, 1, 0, 0, 0, 1};
  CHECK_FALSE(rotkit::try_rotation_cast<quaternion<double>>(skew).has_value());
  CHECK_FALSE(
      rotkit::try_rotation_cast<rotkit::yaw_pitch_roll<double>>(mat3<double>{opaque(-1.0), 0, 0, 0, 1, 0, 0, 0, 1})
          .has_value());
  CHECK(std::isnan(rotation_cast<quaternion<double>>(skew).w()));  // through rotation3(m): poisoned
  CHECK_FALSE(rotkit::try_nearest_rotation(mat3<double>{opaque(nan), 0, 0, 0, 1, 0, 0, 0, 1}).has_value());
  CHECK(std::isnan(rotkit::nearest_rotation(mat3<double>{opaque(nan), 0, 0, 0, 1, 0, 0, 0, 1}).matrix()(2, 2)));
  CHECK(rotkit::try_nearest_rotation(skew).has_value());
  // a drifted rotation3 is refused by try_rotation_cast, its projection accepted
  const rotation3<double> drifted = rotkit::detail::access::unchecked(skew);
  CHECK_FALSE(rotkit::try_rotation_cast<quaternion<double>>(drifted).has_value());
  CHECK(rotkit::try_rotation_cast<quaternion<double>>(rotkit::nearest_rotation(drifted.matrix())).has_value());
}

TEST_CASE("representations: run time gives the compile-time bits", "[representations][bits][REQ-DET-3]") {
  constexpr auto e = rotkit::yaw_pitch_roll<double>{0.3_rad, -1.1_rad, 2.5_rad};
  constexpr auto Rc = rotation_cast<rotation3<double>>(e);
  constexpr auto qc = rotation_cast<quaternion<double>>(Rc);
  constexpr auto ac = rotation_cast<axis_angle<double, rotkit::degree>>(qc);
  constexpr auto ec = rotation_cast<euler<ax::z, ax::x, ax::z, rotkit::extrinsic, double>>(qc);
  constexpr auto nc = rotkit::nearest_rotation(Rc.matrix() * 1.5);
  constexpr auto sc = rotkit::slerp(qc, quaternion<double>{0.5, -0.5, 0.5, 0.5}, 0.3);
  const auto er =
      rotkit::yaw_pitch_roll<double>{rotkit::radians<double>{opaque(0.3)}, rotkit::radians<double>{opaque(-1.1)},
                                     rotkit::radians<double>{opaque(2.5)}};
  const auto Rr = rotation_cast<rotation3<double>>(er);
  const auto qr = rotation_cast<quaternion<double>>(Rr);
  CHECK(Rr == Rc);
  CHECK(qr == qc);
  CHECK(rotation_cast<axis_angle<double, rotkit::degree>>(qr) == ac);
  CHECK(rotation_cast<euler<ax::z, ax::x, ax::z, rotkit::extrinsic, double>>(qr) == ec);
  CHECK(rotkit::nearest_rotation(Rr.matrix() * opaque(1.5)) == nc);
  CHECK(rotkit::slerp(qr, quaternion<double>{opaque(0.5), -0.5, 0.5, 0.5}, opaque(0.3)) == sc);
}

// ---- run-time outcomes the other cases leave untaken (found with tools/analysis.sh coverage) ----

namespace {
// R = R_A1(a1) R_A2(a2) R_A3(a3) (intrinsic) from euler, back to euler: the same rotation, and at
// gimbal lock (the middle angle at its lock value) the third angle is 0 (the documented rule).
template <class E>
void check_euler_sequence(double lock_b) {
  using D = rotkit::degrees<double>;
  const E e{D{20}, D{-35}, D{50}};
  const rotkit::rotation3<double> r = rotkit::rotation_cast<rotkit::rotation3<double>>(e);
  const E back = rotkit::rotation_cast<E>(r);
  CHECK(rotkit::same_rotation(back, e, 64 * std::numeric_limits<double>::epsilon()));
  const auto p = e * rotkit::vec3<double>{1, 2, 3};
  const auto q = r * rotkit::vec3<double>{1, 2, 3};
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::fabs(p[i] - q[i]) < 1e-14);
  CHECK(rotkit::is_rotation((e * e.inverse()).matrix()));
  const E locked{D{30}, D{lock_b}, D{40}};
  const E lb = rotkit::rotation_cast<E>(rotkit::rotation_cast<rotkit::rotation3<double>>(locked));
  INFO("locked: " << lb.first().value() << " " << lb.second().value() << " " << lb.third().value());
  // The intrinsic sequence's last angle is 0 at lock; an extrinsic <A1, A2, A3> is the intrinsic
  // <A3, A2, A1> with the angles reversed, so there the first angle is 0.
  if constexpr (std::is_same_v<typename E::order, rotkit::intrinsic>) {
    CHECK(lb.third().value() == 0);
  } else {
    CHECK(lb.first().value() == 0);
  }
  CHECK(rotkit::same_rotation(lb, locked, 64 * std::numeric_limits<double>::epsilon()));
  CHECK(e != locked);
}
}  // namespace

TEST_CASE("representations: euler == compares all three angles", "[coverage][euler][REQ-REP-5][REQ-ASR-3]") {
  using E = rotkit::yaw_pitch_roll<double, rotkit::degree>;
  using D = rotkit::degrees<double>;
  const E e{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(30.0)}};
  CHECK(e == E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(30.0)}});
  CHECK_FALSE(e == E{D{opaque(11.0)}, D{opaque(20.0)}, D{opaque(30.0)}});  // first differs
  CHECK_FALSE(e == E{D{opaque(10.0)}, D{opaque(21.0)}, D{opaque(30.0)}});  // second differs
  CHECK_FALSE(e == E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(31.0)}});  // third differs
  CHECK(e != E{D{opaque(10.0)}, D{opaque(20.0)}, D{opaque(31.0)}});
}

TEST_CASE("representations: same_rotation says no beyond tol, try_rotation_cast of a valid matrix",
          "[coverage][rotation_cast][REQ-REP-6][REQ-REP-7][REQ-ASR-3]") {
  using R3 = rotkit::rotation3<double>;
  using Q = rotkit::quaternion<double>;
  const R3 a = rotkit::rot_z(rotkit::degrees<double>{opaque(30.0)});
  const R3 b = rotkit::rot_z(rotkit::degrees<double>{opaque(31.0)});
  // Entries differ by sin 31 - sin 30 = 0.0150 and cos 30 - cos 31 = 0.0089 (in [0, 1] otherwise).
  CHECK_FALSE(rotkit::same_rotation(a, b, opaque(1e-3)));
  CHECK_FALSE(rotkit::same_rotation(b, a, opaque(0.0149)));
  CHECK(rotkit::same_rotation(a, b, opaque(0.016)));
  CHECK(rotkit::same_rotation(a, a, opaque(0.0)));
  CHECK_FALSE(rotkit::same_rotation(a, R3{}, opaque(std::numeric_limits<double>::quiet_NaN())));  // NaN: false

  // A valid matrix: try_rotation_cast gives what rotation_cast of the checked rotation3 gives.
  const rotkit::mat3<double> m = opaque(a.matrix());
  const std::optional<Q> q = rotkit::try_rotation_cast<Q>(m);
  REQUIRE(q.has_value());
  CHECK(*q == rotkit::rotation_cast<Q>(a));
  CHECK(rotkit::same_rotation(*q, a, 4 * std::numeric_limits<double>::epsilon()));
  const auto e = rotkit::try_rotation_cast<rotkit::yaw_pitch_roll<double>>(m);
  REQUIRE(e.has_value());
  CHECK(std::abs(e->first().value() - rotkit::radians<double>(rotkit::degrees<double>{30.0}).value()) <=
        4 * std::numeric_limits<double>::epsilon());
  // One entry off by 1e-3: not a rotation, empty.
  rotkit::mat3<double> off = m;
  off(0, 0) = opaque(off(0, 0) + 1e-3);
  CHECK_FALSE(rotkit::try_rotation_cast<Q>(off).has_value());
}

TEST_CASE("representations: nearest_rotation of the zero matrix is the identity (documented)",
          "[coverage][nearest_rotation][REQ-REP-9][REQ-ASR-3]") {
  const rotkit::mat3<double> zero = opaque(rotkit::mat3<double>{});
  CHECK(rotkit::nearest_rotation(zero).matrix() == rotkit::identity<double, 3>());
  const auto t = rotkit::try_nearest_rotation(opaque(rotkit::mat3<float>{}));
  REQUIRE(t.has_value());
  CHECK(t->matrix() == rotkit::identity<float, 3>());
}

TEST_CASE("representations: run-time identity and half-turn conversions, normalized() of a poisoned quaternion",
          "[coverage][quaternion][axis_angle][REQ-REP-4][REQ-REP-6][REQ-ASR-3]") {
  using Q = rotkit::quaternion<double>;
  using A = rotkit::axis_angle<double, rotkit::radian>;
  // The identity has no axis: the documented (1, 0, 0) and angle 0.
  const A id = rotkit::rotation_cast<A>(Q{opaque(1.0), opaque(0.0), opaque(0.0), opaque(0.0)});
  CHECK(id.axis() == rotkit::vec3<double>{1, 0, 0});
  CHECK(id.angle().value() == 0);
  // A half turn about z from its matrix: w = 0, so the sign is that of the first non-zero
  // component (canonical form): (0, 0, 0, +1). sin(180 deg) is exactly 0 in degrees.
  const rotkit::rotation3<double> half = rotkit::rot_z(rotkit::degrees<double>{opaque(180.0)});
  CHECK(half.matrix() == rotkit::mat3<double>{-1, 0, 0, 0, -1, 0, 0, 0, 1});
  const Q qh = rotkit::rotation_cast<Q>(half);
  CHECK(qh.w() == 0);
  CHECK(qh.x() == 0);
  CHECK(qh.y() == 0);
  CHECK(qh.z() == 1);
  const Q qx =
      rotkit::rotation_cast<Q>(rotkit::rotation3<double>(rotkit::rot_x(rotkit::degrees<double>{opaque(-180.0)})));
  CHECK(qx.w() == 0);
  CHECK(qx.x() == 1);  // -180 deg and +180 deg are one rotation: the canonical sign is +
  // normalized() keeps a poisoned quaternion poisoned (NaN stays NaN).
  const Q bad{opaque(std::numeric_limits<double>::quiet_NaN()), 0, 0, 0};
  const Q n = bad.normalized();
  CHECK(std::isnan(n.w()));
  CHECK(std::isnan(n.x()));
  CHECK(std::isnan(n.y()));
  CHECK(std::isnan(n.z()));
}

TEST_CASE("representations: quaternion defects, canonical half turns, interpolation edge cases",
          "[coverage][quaternion][REQ-BAD-4][REQ-REP-3][REQ-REP-10][REQ-ASR-3]") {
  using Q = rotkit::quaternion<double>;
  const double n = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  // The checked constructor at run time: each defect, each component position, gives the poison.
  const double comps[4][4] = {{n, 0, 0, 0}, {1, inf, 0, 0}, {1, 0, -inf, 0}, {1, 0, 0, n}};
  for (const auto& c : comps) {
    const Q q{c[0], c[1], c[2], c[3]};
    CHECK(rotkit::detail::is_poisoned(q));
    CHECK(std::isnan(q.w()));
    CHECK_FALSE(Q::try_make(c[0], c[1], c[2], c[3]).has_value());
  }
  CHECK(rotkit::detail::is_poisoned(Q{0, 0, 0, 0}));  // zero
  CHECK(rotkit::detail::is_poisoned(Q{1, 1, 0, 0}));  // not unit
  CHECK(rotkit::detail::is_poisoned(Q::from_unnormalized(0, 0, 0, 0)));
  CHECK(rotkit::detail::is_poisoned(Q::from_unnormalized(1, n, 0, 0)));
  CHECK_FALSE(Q::try_from_unnormalized(0, -0.0, 0, 0).has_value());
  CHECK(Q::try_make(0, 0, 0, 1).has_value());
  CHECK_FALSE(rotkit::detail::is_poisoned(Q{}));
  // canonical(): w > 0, or for w = 0 the first non-zero component positive; zeros are +0.
  const double v[8][4] = {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 1, 0, 0},       {0, 0, -1, 0},
                          {0, 0, 1, 0},  {0, 0, 0, -1}, {0, -0.0, -0.0, 1}, {-0.6, 0, 0.8, 0}};
  for (const auto& c : v) {
    const Q q = Q{c[0], c[1], c[2], c[3]}.canonical();
    INFO(c[0] << " " << c[1] << " " << c[2] << " " << c[3]);
    CHECK(rotkit::same_rotation(q, Q{c[0], c[1], c[2], c[3]}));
    const double first = q.w() != 0 ? q.w() : q.x() != 0 ? q.x() : q.y() != 0 ? q.y() : q.z();
    CHECK(first > 0);
    CHECK_FALSE(std::signbit(q.w()));
  }
  // same_rotation: a == -b is the same rotation; within a tolerance, each sign.
  const Q a{0.6, 0.8, 0, 0};
  CHECK(rotkit::same_rotation(a, -a));
  CHECK_FALSE(rotkit::same_rotation(a, Q{0.8, 0.6, 0, 0}));
  CHECK(rotkit::same_rotation(a, -a, 1e-12));
  CHECK_FALSE(rotkit::same_rotation(a, Q{0.8, 0.6, 0, 0}, 1e-12));
  // slerp/nlerp: non-finite t poisons; equal ends return a; opposite signs take the short arc.
  CHECK(rotkit::detail::is_poisoned(rotkit::slerp(a, a, n)));
  CHECK(rotkit::detail::is_poisoned(rotkit::nlerp(a, a, inf)));
  CHECK(rotkit::slerp(a, a, 0.5) == a);
  const Q b = -Q{0.8, 0.6, 0, 0};  // the same rotation as (0.8, 0.6, 0, 0), far side
  const Q h = rotkit::slerp(a, b, 0.5), g = rotkit::nlerp(a, b, 0.5);
  CHECK(h.w() > 0);  // short arc: between a and -b, both with w > 0
  CHECK(std::fabs(h.w() - h.x()) < 1e-15);
  CHECK(rotkit::same_rotation(h, g, 1e-15));
}

TEST_CASE("representations: axis_angle defects and comparisons at run time",
          "[coverage][axis_angle][REQ-BAD-4][REQ-REP-4][REQ-ASR-3]") {
  using A = rotkit::axis_angle<double, rotkit::degree>;
  const double n = std::numeric_limits<double>::quiet_NaN();
  const A zero_axis{{0, 0, 0}, rotkit::degrees<double>{30}};
  const A nan_axis{{0, n, 1}, rotkit::degrees<double>{30}};
  const A nan_angle{{0, 0, 1}, rotkit::degrees<double>{n}};
  for (const A* p : {&zero_axis, &nan_axis, &nan_angle}) {
    CHECK(rotkit::detail::is_poisoned(*p));
    CHECK(all_nan(p->matrix()));
  }
  const A r{{0, 0, 2}, rotkit::degrees<double>{30}};
  CHECK_FALSE(rotkit::detail::is_poisoned(r));
  CHECK(r == A{{0, 0, 1}, rotkit::degrees<double>{30}});
  CHECK(r != A{{0, 1, 0}, rotkit::degrees<double>{30}});  // axis differs
  CHECK(r != A{{0, 0, 1}, rotkit::degrees<double>{31}});  // angle differs
  CHECK(r.inverse() == A{{0, 0, 1}, rotkit::degrees<double>{-30}});
  // The identity quaternion has no axis: the documented (1, 0, 0), angle 0.
  const auto id = rotkit::detail::axis_angle_from_quaternion(rotkit::quaternion<double>{});
  CHECK(id.axis() == rotkit::vec3<double>{1, 0, 0});
  CHECK(id.angle().value() == 0);
  CHECK(rotkit::vec3<double>{1, 0, 0} != rotkit::vec3<double>{1, 0, n});
}

TEST_CASE("representations: every Euler sequence, intrinsic and extrinsic, away from and at gimbal lock",
          "[coverage][euler][REQ-REP-5][REQ-REP-6][REQ-ASR-3]") {
  using namespace rotkit;
  using x = axis::x;
  using y = axis::y;
  using z = axis::z;
  // Tait-Bryan: locked at +-90 degrees; proper Euler: at 0 and 180.
  check_euler_sequence<euler<x, y, z, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<x, z, y, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<y, x, z, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<y, z, x, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<z, x, y, intrinsic, double, degree>>(90);
  check_euler_sequence<euler<z, y, x, intrinsic, double, degree>>(-90);
  check_euler_sequence<euler<x, y, x, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<x, z, x, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<y, x, y, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<y, z, y, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<z, x, z, intrinsic, double, degree>>(0);
  check_euler_sequence<euler<z, y, z, intrinsic, double, degree>>(180);
  check_euler_sequence<euler<x, y, z, extrinsic, double, degree>>(90);
  check_euler_sequence<euler<z, y, x, extrinsic, double, degree>>(-90);
  check_euler_sequence<euler<z, x, z, extrinsic, double, degree>>(180);
  check_euler_sequence<euler<y, x, y, extrinsic, double, degree>>(0);
}
