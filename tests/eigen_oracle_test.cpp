// Eigen 3.4 as an independent oracle for rotkit's representations: Quaterniond (component order,
// toRotationMatrix, from Matrix3d, products, apply, slerp), AngleAxisd, Matrix3d products, the
// 3-axis Euler constructions as AngleAxis products for all 12 sequences, intrinsic and extrinsic,
// Eigen's eulerAngles and its ranges, and JacobiSVD for nearest_rotation. Each documented
// convention difference (docs/conventions.md, last section, "Differences from Eigen 3.4") is
// tested as a mapping here.
//
// Eigen is found by the build (tests/CMakeLists.txt links Eigen3::Eigen and defines
// ROTKIT_TEST_EIGEN); without it this file only reports that the oracle was not run.
//
// Tolerances: u = epsilon/2; each bound is the sum of rotkit's and Eigen's rounding counts for
// the two computations (k roundings on quantities bounded by 1: gamma_k ~ k u), stated next to
// the check and rounded up to a power-of-two multiple of epsilon.
#if defined(ROTKIT_TEST_EIGEN) || __has_include(<Eigen/Core>)
#define ROTKIT_EIGEN_ORACLE 1
#endif

#ifdef ROTKIT_EIGEN_ORACLE
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
static_assert(EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION >= 4, "the oracle is Eigen 3.4");
#endif

#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_between.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

#include "catch.hpp"
#include "euler_sequences.hpp"

#ifndef ROTKIT_EIGEN_ORACLE

TEST_CASE("eigen oracle: not run (Eigen 3.4 not on the include path)", "[eigen]") {
  WARN("Eigen 3.4 headers not found: link Eigen3::Eigen into rotkit_tests (see tests/eigen_oracle_test.cpp)");
}

#else

namespace {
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
constexpr double pi = 3.141592653589793;
constexpr int samples = 100000;  // per property

// rotkit is row-major, Eigen's Matrix3d column-major: always convert element by element.
Eigen::Matrix3d to_eigen(const mat3<double>& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = m(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  return e;
}
Eigen::Vector3d to_eigen(const vec3<double>& v) { return {v[0], v[1], v[2]}; }
Eigen::Quaterniond to_eigen(const quaternion<double>& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
double max_abs_diff(const mat3<double>& a, const Eigen::Matrix3d& b) {
  double w = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      w = std::max(w, std::abs(a(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) - b(i, j)));
  return w;
}
double max_abs_diff(const vec3<double>& a, const Eigen::Vector3d& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
double max_abs_diff(const quaternion<double>& a, const Eigen::Quaterniond& b) {
  return std::max({std::abs(a.w() - b.w()), std::abs(a.x() - b.x()), std::abs(a.y() - b.y()), std::abs(a.z() - b.z())});
}
Eigen::Vector3d unit_vector(int i) { return Eigen::Vector3d::Unit(i); }

struct random_source {
  std::mt19937_64 gen;
  std::normal_distribution<double> normal{0.0, 1.0};
  explicit random_source(std::uint64_t seed) : gen(seed) {}
  quaternion<double> rotation() {
    for (;;) {
      const double w = normal(gen), x = normal(gen), y = normal(gen), z = normal(gen);
      if (w * w + x * x + y * y + z * z > 1e-6) return quaternion<double>::from_unnormalized(w, x, y, z);
    }
  }
  vec3<double> vector() { return {normal(gen), normal(gen), normal(gen)}; }
};

}  // namespace

TEST_CASE("eigen oracle: quaternion component order and the mapping to Eigen",
          "[eigen][conventions][REQ-REP-1][REQ-REP-12]") {
  const quaternion<double> q{0.5, -0.5, 0.5, 0.5};
  const Eigen::Quaterniond e(0.5, -0.5, 0.5, 0.5);  // Eigen's constructor is w first, like rotkit's
  CHECK(e.w() == q.w());
  CHECK(e.x() == q.x());
  // ... but Eigen STORES x, y, z, w: coeffs() and Map<Quaterniond> are x first
  CHECK((e.coeffs() == Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())));
  const double stored[4] = {q.x(), q.y(), q.z(), q.w()};
  CHECK(Eigen::Map<const Eigen::Quaterniond>(stored).w() == q.w());
  // and the 4-vector constructor takes x, y, z, w (not w first)
  CHECK(Eigen::Quaterniond(Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())).w() == q.w());
  // rotkit::quaternion::wxyz() is w first: reorder before handing it to Eigen
  const auto v = q.wxyz();
  CHECK((Eigen::Quaterniond(v[0], v[1], v[2], v[3]).coeffs() == e.coeffs()));
  // Eigen accepts a non-unit quaternion and returns a scaled, non-orthogonal "rotation" matrix;
  // rotkit refuses it (compile error / try_make empty) and offers from_unnormalized
  const Eigen::Matrix3d scaled = Eigen::Quaterniond(1, 1, 0, 0).toRotationMatrix();
  CHECK(std::abs(scaled.determinant() - 1) > 0.5);
  CHECK_FALSE(quaternion<double>::try_make(1, 1, 0, 0).has_value());
  CHECK(max_abs_diff(quaternion<double>::from_unnormalized(1, 1, 0, 0).matrix(),
                     Eigen::Quaterniond(1, 1, 0, 0).normalized().toRotationMatrix()) <= 2 * eps);
  // the same Hamilton convention: i j = k
  CHECK(((Eigen::Quaterniond(0, 1, 0, 0) * Eigen::Quaterniond(0, 0, 1, 0)).coeffs() == Eigen::Vector4d(0, 0, 1, 0)));
  // row-major (rotkit) vs column-major (Eigen) storage: the comma initializer is row by row, as
  // rotkit's brace list; a raw Map needs RowMajor
  const mat3<double> m{0, -1, 0, 1, 0, 0, 0, 0, 1};
  Eigen::Matrix3d em;
  em << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  CHECK((to_eigen(m) == em));
  CHECK((Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> >(&m(0, 0)) == em));
  CHECK((Eigen::Map<const Eigen::Matrix3d>(&m(0, 0)) == em.transpose()));  // the trap
}

TEST_CASE("eigen oracle: Quaterniond <-> Matrix3d, products and apply",
          "[eigen][property][REQ-REP-2][REQ-REP-6][REQ-REP-12]") {
  random_source rnd(42);
  // q -> matrix: rotkit 12 u (tests/representations_test.cpp), Eigen's toRotationMatrix 1 - (a + b)
  // and a +- b of doubled products: 4 u; apart by < 16 u = 8 eps.
  const double tol_matrix = 8 * eps;
  // matrix -> q: both Shepperd-type (one sqrt, products): rotkit 4 u, Eigen 4 u (its trace branch
  // is less accurate when the trace is near -1 but still takes the largest available
  // denominator above 1): < 8 u = 4 eps... taken as 8 eps to cover Eigen's 0.5/t division.
  const double tol_from_matrix = 8 * eps;
  // products: 4 products + 3 sums per component, both (Eigen's SSE product sums in another order):
  // < 8 u = 4 eps; the matrix product: 3 products + 2 sums, the same order: bit-identical here
  const double tol_product = 4 * eps;
  // apply: both use p + 2w (u x p) + 2u x (u x p): < 8 u each, relative to |p|
  const double tol_apply = 8 * eps;
  double w_matrix = 0, w_from = 0, w_prod = 0, w_apply = 0, w_mprod = 0, w_mapply = 0;
  int eigen_negative_w = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<double> q = rnd.rotation(), r = rnd.rotation();
    const Eigen::Quaterniond eq = to_eigen(q), er = to_eigen(r);
    w_matrix = std::max(w_matrix, max_abs_diff(q.matrix(), eq.toRotationMatrix()));
    // from a matrix: Eigen may return either sign (w < 0 in its non-trace branches); rotkit the
    // canonical w >= 0 one. Map Eigen's to canonical before comparing.
    const rotation3<double> R = rotation_cast<rotation3<double> >(q);
    Eigen::Quaterniond from(to_eigen(R.matrix()));
    if (from.w() < 0) {
      ++eigen_negative_w;
      from.coeffs() = -from.coeffs();
    }
    w_from = std::max(w_from, max_abs_diff(rotation_cast<quaternion<double> >(R), from));
    w_prod = std::max(w_prod, max_abs_diff(q * r, eq * er));
    const vec3<double> p = rnd.vector();
    const double np = rotkit::norm(p);
    w_apply = std::max(w_apply, max_abs_diff(q * p, eq * to_eigen(p)) / np);
    const rotation3<double> S = rotation_cast<rotation3<double> >(r);
    w_mprod = std::max(w_mprod, max_abs_diff((R * S).matrix(), to_eigen(R.matrix()) * to_eigen(S.matrix())));
    w_mapply = std::max(w_mapply, max_abs_diff(R * p, to_eigen(R.matrix()) * to_eigen(p)) / np);
  }
  INFO("toRotationMatrix " << w_matrix / eps << " eps, from Matrix3d " << w_from / eps << " eps, product "
                           << w_prod / eps << " eps, apply " << w_apply / eps << " eps, Matrix3d product "
                           << w_mprod / eps << " eps, Matrix3d apply " << w_mapply / eps << " eps; Eigen's w < 0 in "
                           << eigen_negative_w << " of " << samples);
  CHECK(w_matrix <= tol_matrix);
  CHECK(w_from <= tol_from_matrix);
  CHECK(w_prod <= tol_product);
  CHECK(w_apply <= tol_apply);
  CHECK(w_mprod <= 2 * eps);  // same operations in the same order, up to Eigen's evaluation order
  CHECK(w_mapply <= 2 * eps);
  CHECK(eigen_negative_w > 0);  // the documented difference is real
}

TEST_CASE("eigen oracle: AngleAxisd", "[eigen][property][REQ-REP-6][REQ-REP-12]") {
  random_source rnd(43);
  std::uniform_real_distribution<double> angle(-2 * pi, 2 * pi);
  // Rodrigues both (rotkit: 8 u after a < 1 ULP sincos; Eigen: sin/cos from glibc < 1 ULP, then
  // c I + s [n]x + (1 - c) n n^T: 5 u): < 16 u = 8 eps
  const double tol_matrix = 8 * eps;
  // from a quaternion, both 2 atan2(|v|, |w|) and v / |v|: angle < 4 u each; the axis 3 u each
  // (for angles > 1e-6, where the axis is well defined)
  const double tol_angle = 8 * eps, tol_axis = 8 * eps;
  double w_matrix = 0, w_angle = 0, w_axis = 0;
  for (int i = 0; i < samples; ++i) {
    const axis_angle<double> a{rnd.vector(), rotkit::radians<double>{angle(rnd.gen)}};
    const Eigen::AngleAxisd ea(a.angle().value(), to_eigen(a.axis()));  // Eigen needs a unit axis: rotkit's
    w_matrix = std::max(w_matrix, max_abs_diff(a.matrix(), ea.toRotationMatrix()));
    const quaternion<double> q = rnd.rotation();
    const Eigen::AngleAxisd from(to_eigen(q));  // angle in [0, pi], axis sign from w, (1,0,0) at 0
    const auto r = rotation_cast<axis_angle<double> >(q);
    w_angle = std::max(w_angle, std::abs(r.angle().value() - from.angle()));
    if (from.angle() > 1e-6) w_axis = std::max(w_axis, max_abs_diff(r.axis(), from.axis()));
  }
  INFO("AngleAxis matrix " << w_matrix / eps << " eps, angle " << w_angle / eps << " eps, axis " << w_axis / eps
                           << " eps");
  CHECK(w_matrix <= tol_matrix);
  CHECK(w_angle <= tol_angle);
  CHECK(w_axis <= tol_axis);
  // the same conventions at the edges: identity -> axis (1, 0, 0), angle 0
  const Eigen::AngleAxisd id(Eigen::Quaterniond::Identity());
  const auto rid = rotation_cast<axis_angle<double> >(quaternion<double>{});
  CHECK(id.angle() == rid.angle().value());
  CHECK(max_abs_diff(rid.axis(), id.axis()) == 0);
  // Eigen does not normalise the axis (a non-unit axis gives a non-rotation); rotkit does
  const Eigen::Matrix3d not_rot = Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 0, 2)).toRotationMatrix();
  CHECK(std::abs(not_rot.determinant() - 1) > 0.1);
  CHECK(max_abs_diff(axis_angle<double>{vec3<double>{0, 0, 2}, 1_rad}.matrix(),
                     Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 0, 1)).toRotationMatrix()) <= 2 * eps);
}

namespace {

// Eigen's 3-axis Euler construction as a product of AngleAxis rotations: for intrinsic A1 A2 A3,
// AngleAxis(a1, A1) * AngleAxis(a2, A2) * AngleAxis(a3, A3); for extrinsic the reversed product.
// Eigen's eulerAngles(i, j, k) returns intrinsic angles with e0 in [0, pi], e1 and e2 in [-pi, pi];
// rotkit's first angle is in [-pi, pi] and its middle one in [-pi/2, pi/2] (Tait-Bryan) or [0, pi]:
// when rotkit's a1 < 0, Eigen's set is (a1 + pi, pi - a2, a3 + pi) (Tait-Bryan) or
// (a1 + pi, -a2, a3 + pi) (proper Euler), wrapped to [-pi, pi].
struct euler_oracle_worst {
  double product = 0, angles = 0;
  int compared = 0;
};
double wrap(double a) { return std::remainder(a, 2 * pi); }

template <class E>
euler_oracle_worst euler_against_eigen(std::uint64_t seed, int n) {
  random_source rnd(seed);
  std::uniform_real_distribution<double> angle(-pi, pi);
  constexpr int i1 = static_cast<int>(E::first_axis::index), i2 = static_cast<int>(E::second_axis::index),
                i3 = static_cast<int>(E::third_axis::index);
  constexpr bool intrinsic = std::is_same_v<typename E::order, rotkit::intrinsic>;
  euler_oracle_worst w;
  for (int i = 0; i < n; ++i) {
    const double a1 = angle(rnd.gen), a2 = angle(rnd.gen), a3 = angle(rnd.gen);
    const E e{rotkit::radians<double>{a1}, rotkit::radians<double>{a2}, rotkit::radians<double>{a3}};
    const Eigen::AngleAxisd r1(a1, unit_vector(i1)), r2(a2, unit_vector(i2)), r3(a3, unit_vector(i3));
    const Eigen::Matrix3d em = intrinsic ? Eigen::Matrix3d(r1 * r2 * r3) : Eigen::Matrix3d(r3 * r2 * r1);
    w.product = std::max(w.product, max_abs_diff(e.matrix(), em));
    if constexpr (intrinsic) {
      // eulerAngles on the same (rotkit) matrix, compared through the documented mapping, away
      // from the lock and from Eigen's branch boundary e0 = 0 / pi
      const mat3<double> m = e.matrix();
      const E r = rotation_cast<E>(m);
      const double cond = E::is_tait_bryan ? std::cos(r.second().value()) : std::sin(r.second().value());
      double b1 = r.first().value(), b2 = r.second().value(), b3 = r.third().value();
      if (std::abs(cond) < 1e-3 || std::abs(std::sin(b1)) < 1e-3) continue;
      if (b1 < 0) {
        b1 = wrap(b1 + pi);
        b2 = E::is_tait_bryan ? wrap(pi - b2) : -b2;
        b3 = wrap(b3 + pi);
      }
      const Eigen::Vector3d ee = to_eigen(m).eulerAngles(i1, i2, i3);
      const double d = std::max({std::abs(wrap(ee[0] - b1)), std::abs(wrap(ee[1] - b2)), std::abs(wrap(ee[2] - b3))});
      w.angles = std::max(w.angles, d * std::abs(cond));
      ++w.compared;
    }
  }
  return w;
}

template <class... E>
void check_against_eigen(int n) {
  std::uint64_t seed = 500;
  (
      [&] {
        const euler_oracle_worst w = euler_against_eigen<E>(seed++, n);
        INFO("convention #" << seed - 500 << ": AngleAxis product " << w.product / eps << " eps, eulerAngles x cond "
                            << w.angles / eps << " eps over " << w.compared);
        // rotkit: 3 sincos (< 1 ULP) and 2 matrix products (3 u per entry each, on entries
        // carrying 1 u): < 10 u; Eigen: 3 AngleAxis matrices (Rodrigues: 5 u) and 2 products: < 16 u.
        CHECK(w.product <= 16 * eps);
        // both extract with atan2 (< 2 ULP) from entries carrying < 8 u; the outer angles are
        // amplified by 1/cond (weighted out here): < 32 eps.
        CHECK(w.angles <= 32 * eps);
        if (std::is_same_v<typename E::order, rotkit::intrinsic>) CHECK(w.compared > n / 2);
      }(),
      ...);
}

template <class... E>
void check_list_against_eigen(rotkit_test::type_list<E...>, int n) {
  check_against_eigen<E...>(n);
}

template <class O>
void check_sequences_against_eigen(int n) {
  check_list_against_eigen(rotkit_test::all_euler_sequences<O, double>{}, n);
}

}  // namespace

TEST_CASE("eigen oracle: intrinsic Euler = AngleAxis products, and eulerAngles through the range mapping",
          "[eigen][euler][property][REQ-REP-5][REQ-REP-12]") {
  check_sequences_against_eigen<rotkit::intrinsic>(samples);
}

TEST_CASE("eigen oracle: extrinsic Euler = reversed AngleAxis products",
          "[eigen][euler][property][REQ-REP-5][REQ-REP-12]") {
  check_sequences_against_eigen<rotkit::extrinsic>(samples);
}

TEST_CASE("eigen oracle: eulerAngles ranges and gimbal lock differ from rotkit's",
          "[eigen][euler][conventions][REQ-REP-6][REQ-REP-12]") {
  using ypr = rotkit::yaw_pitch_roll<double>;
  // yaw -90 deg: rotkit keeps (-90, 0, 0); Eigen's first angle must be in [0, pi]: (90, 180, 180)
  const ypr e{rotkit::radians<double>{-pi / 2}, 0_rad, 0_rad};
  const Eigen::Vector3d ee = to_eigen(e.matrix()).eulerAngles(2, 1, 0);
  const ypr r = rotation_cast<ypr>(e.matrix());
  CHECK(std::abs(r.first().value() + pi / 2) <= 2 * eps);
  CHECK(std::abs(ee[0] - pi / 2) <= 2 * eps);
  CHECK(std::abs(std::abs(ee[1]) - pi) <= 2 * eps);  // Eigen's pitch is outside [-pi/2, pi/2]
  CHECK(std::abs(std::abs(ee[2]) - pi) <= 2 * eps);
  // gimbal lock, exactly (pitch 90 deg in degrees: cos = 0 exactly): R depends on yaw - roll only.
  // rotkit sets roll = 0 and yaw = yaw - roll; Eigen's eulerAngles returns its first angle 0 and
  // the rotation in its third: (0, pi/2, roll - yaw). Both reproduce R to a few epsilon.
  using ypr_deg = rotkit::yaw_pitch_roll<double, rotkit::degree>;
  const mat3<double> lock = ypr_deg{40_deg, 90_deg, 11_deg}.matrix();
  const ypr rl = rotation_cast<ypr>(lock);
  CHECK(rl.third().value() == 0);
  CHECK(std::abs(rl.first().value() - 29 * pi / 180) <= 4 * eps);
  const Eigen::Vector3d el = to_eigen(lock).eulerAngles(2, 1, 0);
  CHECK(el[0] == 0);
  CHECK(std::abs(el[2] + rl.first().value()) <= 4 * eps);  // the mapping at the lock: e2 = -a1, e0 = a3 = 0
  const Eigen::Matrix3d back = Eigen::Matrix3d(Eigen::AngleAxisd(el[0], Eigen::Vector3d::UnitZ()) *
                                               Eigen::AngleAxisd(el[1], Eigen::Vector3d::UnitY()) *
                                               Eigen::AngleAxisd(el[2], Eigen::Vector3d::UnitX()));
  CHECK(max_abs_diff(lock, back) <= 4 * eps);
  CHECK(max_abs_diff(rl.matrix(), to_eigen(lock)) <= 4 * eps);
  // Eigen has no extrinsic eulerAngles: extrinsic x-y-z (roll, pitch, yaw) = eulerAngles(2, 1, 0) reversed
  using rpy = rotkit::roll_pitch_yaw<double>;
  const rpy f{0.3_rad, 0.2_rad, 0.1_rad};
  const Eigen::Vector3d ef = to_eigen(f.matrix()).eulerAngles(2, 1, 0);
  CHECK(std::abs(ef[0] - 0.1) <= 4 * eps);
  CHECK(std::abs(ef[2] - 0.3) <= 4 * eps);
}

TEST_CASE("eigen oracle: nearest_rotation = the SVD's U diag(1, 1, det) V^T", "[eigen][nearest][property][REQ-REP-9]") {
  random_source rnd(44);
  std::uniform_real_distribution<double> expo(-12, -3), unif(-1, 1), sv(0.5, 2);
  // Near rotations: both backward stable, < 16 eps per entry. General matrices M = U S V^T with
  // singular values in [0.5, 2]: for det M > 0 the polar factor's condition number is
  // 2 / (s2 + s3) <= 2; for det M < 0 the nearest rotation flips the smallest singular direction
  // and its condition number is 2 / (s2 - |s3|), unbounded when s2 ~ |s3|: that error is weighted
  // by (s2 - |s3|) / 2. Both within 64 eps (Jacobi and SVD each take ~10 sweeps of rotations).
  double w_near = 0, w_positive = 0, w_negative = 0;
  for (int i = 0; i < samples; ++i) {
    const int kind = i % 4;  // 0, 2: near a rotation; 1: det > 0; 3: det < 0
    mat3<double> M = rotation_cast<rotation3<double> >(rnd.rotation()).matrix();
    if (kind % 2 == 1) {
      const mat3<double> U = rotation_cast<rotation3<double> >(rnd.rotation()).matrix();
      const double s3 = (kind == 3 ? -1 : 1) * sv(rnd.gen);
      const mat3<double> S{sv(rnd.gen), 0, 0, 0, sv(rnd.gen), 0, 0, 0, s3};
      M = U * S * M;
    } else {
      const double size = std::pow(10.0, expo(rnd.gen));
      for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) M(r, c) += size * unif(rnd.gen);
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(to_eigen(M), Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    const bool flip = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0;
    D(2, 2) = flip ? -1 : 1;
    const Eigen::Matrix3d oracle = svd.matrixU() * D * svd.matrixV().transpose();
    const double d = max_abs_diff(rotkit::nearest_rotation(M).matrix(), oracle);
    const Eigen::Vector3d s = svd.singularValues();  // descending
    if (kind % 2 == 0) w_near = std::max(w_near, d);
    else if (!flip) w_positive = std::max(w_positive, d);
    else w_negative = std::max(w_negative, d * (s[1] - s[2]) / 2);
  }
  INFO("nearest_rotation vs JacobiSVD: near rotations " << w_near / eps << " eps, det > 0 " << w_positive / eps
                                                        << " eps, det < 0 (weighted) " << w_negative / eps << " eps");
  CHECK(w_near <= 16 * eps);
  CHECK(w_positive <= 64 * eps);
  CHECK(w_negative <= 64 * eps);
}

TEST_CASE("eigen oracle: slerp", "[eigen][slerp][property][REQ-REP-10][REQ-REP-12]") {
  random_source rnd(45);
  std::uniform_real_distribution<double> unit(0, 1);
  // Eigen: q0.slerp(t, q1) (t first, a member); rotkit: slerp(q0, q1, t). Both take the shorter arc.
  // Eigen's arc angle is acos(|d|), ill-conditioned for small arcs (error ~ eps / angle); rotkit's
  // is 2 atan2(|a - b|, |a + b|). Compared on arcs above 0.1 rad: < 32 eps.
  double worst = 0;
  int compared = 0;
  for (int i = 0; i < samples; ++i) {
    const quaternion<double> a = rnd.rotation(), b = rnd.rotation();
    const double t = unit(rnd.gen);
    if (std::abs(rotkit::dot(a, b)) > std::cos(0.05)) continue;
    const Eigen::Quaterniond es = to_eigen(a).slerp(t, to_eigen(b));
    const quaternion<double> s = rotkit::slerp(a, b, t);
    const double d = std::min(max_abs_diff(s, es), max_abs_diff(-s, es));
    worst = std::max(worst, d);
    ++compared;
  }
  INFO("slerp vs Eigen " << worst / eps << " eps over " << compared);
  CHECK(worst <= 32 * eps);
  CHECK(compared > samples / 2);
}

// Eigen's Quaterniond::FromTwoVectors(a, b) is the same rotation (the shortest arc, q a q* along b).
// Its w is sqrt((1 + c) / 2) from c = A.B, whose rounding error (about eps) gives errors of about
// eps / (1 + c) in the components; rotkit's are within 8 eps (1 + 1 / |A + B|) of the exact arc
// (tests/rotation_between_test.cpp). Bound: 16 eps + 4 eps / (1 + c). Antiparallel within 1e-8
// (1 + c below Eigen's 1e-12 threshold): Eigen takes the axis from an SVD, determined up to its
// sign; both axes are the null direction of [A; B] to about eps / delta (delta = pi - angle), so
// the unit axes agree up to sign within 16 eps / delta.
TEST_CASE("eigen oracle: rotation_between = Quaterniond::FromTwoVectors", "[eigen][rotation_between][REQ-BTW-1]") {
  random_source r(1616);
  double worst = 0, worst_anti = 0;
  for (int i = 0; i < samples / 10; ++i) {
    const vec3<double> a = r.vector(), b = r.vector();
    const quaternion<double> q = rotkit::rotation_between(a, b);
    Eigen::Quaterniond e = Eigen::Quaterniond::FromTwoVectors(to_eigen(a), to_eigen(b));
    if (e.w() < 0) e.coeffs() = -e.coeffs();
    const double c = rotkit::dot(a, b) / (rotkit::norm(a) * rotkit::norm(b));
    const double bound = 16 * eps + 4 * eps / (1 + c);
    worst = std::max(worst, max_abs_diff(q, e) / bound);
    REQUIRE(max_abs_diff(q, e) <= bound);
    // b' antiparallel to a within delta = 1e-8 rad: -a turned by delta about a random axis
    const double delta = 1e-8;
    const vec3<double> n = rotkit::cross(a, r.vector());
    const vec3<double> anti =
        rotation_cast<rotation3<double> >(axis_angle<double>{n, rotkit::radians<double>{delta}}) * (-1.0 * a);
    const quaternion<double> qa = rotkit::rotation_between(a, anti);
    const Eigen::Quaterniond ea = Eigen::Quaterniond::FromTwoVectors(to_eigen(a), to_eigen(anti));
    const Eigen::Vector3d ev = ea.vec().normalized();
    const vec3<double> rv = qa.vector_part() * (1.0 / rotkit::norm(qa.vector_part()));
    const double d = std::min(max_abs_diff(rv, ev), max_abs_diff(rv, Eigen::Vector3d(-ev)));
    worst_anti = std::max(worst_anti, d / (16 * eps / delta));
    REQUIRE(d <= 16 * eps / delta);
    REQUIRE(std::abs(qa.w()) <= 1e-8);  // cos((pi - delta) / 2) = sin(delta / 2)
  }
  INFO("worst fraction of the bound: " << worst << ", antiparallel " << worst_anti);
  CHECK(worst < 1);
}

#endif  // ROTKIT_EIGEN_ORACLE
