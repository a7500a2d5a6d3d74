// Run-time tests of rotation_between and align (rotation_between.hpp), of nearest_rotation's
// reflection policy and residual (nearest_rotation.hpp), and of Euler casts that change the unit
// or the value type (representation.hpp).
//
// Bounds for rotation_between, with u = eps / 2 and A = a / |a|, B = b / |b| the exact directions.
//   * The computed directions A', B' (detail::normalize_into: three squares and two additions,
//     a correctly rounded rsqrt in the tested range, one product per component) have components
//     within 4u of A, B (3u from the sum, u/2 from rsqrt, u/2 from the product, u of margin).
//   * h = A' + B', d = A' - B' add one rounding per component; the orthogonalisation, |h|^2 and
//     d x h add a few more, each relative to the size of the quantity (|h|, |d| <= 2), and
//     from_unnormalized adds about 4u. So q is the exact shortest arc from A' to B' to within
//     about 16u = 8 eps per component, at every angle.
//   * q is a unit quaternion; the image q * A' is B' to within the same 8 eps per component
//     (the map q -> q p q* is Lipschitz with constant 2 per component of q for |p| = 1, so 16 eps,
//     plus the 18-multiplication apply, about 6 eps relative: bound 32 eps against B, adding
//     A' - A and B' - B). The axis d x h is orthogonal to A' and B' to rounding: |v . A'| <= 16 eps.
//   * Against the exact shortest arc from A to B (MPFR, 200 bits): the shortest arc's
//     derivative with respect to B has norm 1 / (2 cos(t/2)) = 1 / |A + B|, so the 4u moves of
//     A' and B' (|dA|, |dB| <= 4u sqrt 3 in 2-norm) move the exact answer by at most
//     (|dA| + |dB|) / |A + B| <= 7 eps / |A + B|: the bound is 8 eps + 8 eps / |A + B| per
//     component. Near a half turn that is the problem's condition (a change of b by e turns the
//     answer by e / |A + B|), not the method's. Inputs within the antiparallel threshold (every
//     component of the orthogonalised h at most 4 eps) take the documented axis; the MPFR
//     comparison skips them (the bound there exceeds 1 anyway).
// The measured worst cases are printed (docs/accuracy.md, "Rotation between directions").
#include <rotkit/rotation_between.hpp>
#include <rotkit/rotkit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::mp;
using rotkit_test::opaque;
using rotkit_test::same_bits;

using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;
namespace axis = rotkit::axis;

template <class T>
constexpr double eps_of = static_cast<double>(std::numeric_limits<T>::epsilon());

// The exact shortest arc from a / |a| to b / |b| (a, b exact in MPFR), as double components, and
// |A + B| for the bound. (1 + A.B, A x B) normalised; 1 + A.B = |A + B|^2 / 2 is formed from the
// 200-bit directions, so it keeps about 200 - 2 log2(1 / |A + B|) bits.
struct exact_arc {
  double q[4];
  double h_norm;
};
template <class T>
exact_arc exact_shortest_arc(const vec3<T>& a, const vec3<T>& b) {
  mp A[3], B[3], na, nb, t, w, v[3], n, h;
  mpfr_set_zero(na, 1);
  mpfr_set_zero(nb, 1);
  for (int i = 0; i < 3; ++i) {
    rotkit_test::set_exact(A[i], a[static_cast<std::size_t>(i)]);
    rotkit_test::set_exact(B[i], b[static_cast<std::size_t>(i)]);
    mpfr_fma(na, A[i], A[i], na, MPFR_RNDN);
    mpfr_fma(nb, B[i], B[i], nb, MPFR_RNDN);
  }
  mpfr_sqrt(na, na, MPFR_RNDN);
  mpfr_sqrt(nb, nb, MPFR_RNDN);
  mpfr_set_zero(h, 1);
  for (int i = 0; i < 3; ++i) {
    mpfr_div(A[i], A[i], na, MPFR_RNDN);
    mpfr_div(B[i], B[i], nb, MPFR_RNDN);
    mpfr_add(t, A[i], B[i], MPFR_RNDN);
    mpfr_fma(h, t, t, h, MPFR_RNDN);  // |A + B|^2
  }
  mpfr_div_2ui(w, h, 1, MPFR_RNDN);  // 1 + A.B
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    mpfr_mul(v[i], A[j], B[k], MPFR_RNDN);
    mpfr_mul(t, A[k], B[j], MPFR_RNDN);
    mpfr_sub(v[i], v[i], t, MPFR_RNDN);
  }
  mpfr_mul(n, w, w, MPFR_RNDN);
  for (auto& vi : v) mpfr_fma(n, vi, vi, n, MPFR_RNDN);
  mpfr_sqrt(n, n, MPFR_RNDN);
  exact_arc r{};
  mpfr_div(t, w, n, MPFR_RNDN);
  r.q[0] = mpfr_get_d(t, MPFR_RNDN);
  for (int i = 0; i < 3; ++i) {
    mpfr_div(t, v[i], n, MPFR_RNDN);
    r.q[i + 1] = mpfr_get_d(t, MPFR_RNDN);
  }
  mpfr_sqrt(h, h, MPFR_RNDN);
  r.h_norm = mpfr_get_d(h, MPFR_RNDN);
  return r;
}

template <class T>
vec3<T> opaque_vec(const vec3<T>& v) {
  return {opaque(v[0]), opaque(v[1]), opaque(v[2])};
}

template <class T>
vec3<double> widen(const vec3<T>& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}
template <class T>
vec3<double> unit_in_double(const vec3<T>& v) {
  const vec3<double> w = widen(v);
  return w * (1.0 / rotkit::norm(w));
}

struct worst {
  double vs_exact = 0;  // |q - q_exact| / (eps (1 + 1 / |A + B|))
  double image = 0;     // |q A - B| / eps
  double axis = 0;      // |v . A|, |v . B| / eps
  double norm = 0;      // | |q|^2 - 1 | / eps
};

// Checks one pair against every bound of the header comment and records the worst errors.
template <class T>
void check_pair(const vec3<T>& a, const vec3<T>& b, worst& w) {
  const double eps = eps_of<T>;
  const quaternion<T> q = rotkit::rotation_between(opaque_vec(a), opaque_vec(b));
  const double qd[4] = {static_cast<double>(q.w()), static_cast<double>(q.x()), static_cast<double>(q.y()),
                        static_cast<double>(q.z())};
  REQUIRE(qd[0] >= 0);
  const double n2 = qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2] + qd[3] * qd[3];
  w.norm = std::max(w.norm, std::abs(n2 - 1) / eps);
  REQUIRE(std::abs(n2 - 1) <= 8 * eps);
  // The image and the axis, evaluated in double (errors of order eps_double, negligible for float
  // and counted in the margin for double).
  const vec3<double> A = unit_in_double(a), B = unit_in_double(b);
  const quaternion<double> qq = rotkit::detail::access::unchecked(qd[0], qd[1], qd[2], qd[3]);
  const double image = rotkit_test::max_abs_diff(qq * A, B);
  w.image = std::max(w.image, image / eps);
  REQUIRE(image <= 32 * eps);
  const vec3<double> v{qd[1], qd[2], qd[3]};
  const double ortho = std::max(std::abs(rotkit::dot(v, A)), std::abs(rotkit::dot(v, B)));
  w.axis = std::max(w.axis, ortho / eps);
  REQUIRE(ortho <= 16 * eps);
  const exact_arc e = exact_shortest_arc(a, b);
  if (e.h_norm > 16 * eps) {
    const double bound = 8 * eps + 8 * eps / e.h_norm;
    double err = 0;
    for (int i = 0; i < 4; ++i) err = std::max(err, std::abs(qd[i] - e.q[i]));
    w.vs_exact = std::max(w.vs_exact, err / (eps * (1 + 1 / e.h_norm)));
    INFO("a = " << a[0] << ' ' << a[1] << ' ' << a[2] << ", b = " << b[0] << ' ' << b[1] << ' ' << b[2]);
    REQUIRE(err <= bound);
  }
}

template <class T>
vec3<T> random_direction(rotkit_test::rng& g) {
  for (;;) {
    const double x = (2 * g.unit() - 1), y = (2 * g.unit() - 1), z = (2 * g.unit() - 1);
    const double r2 = x * x + y * y + z * z;
    if (r2 > 1e-4 && r2 <= 1) {
      const double s = std::ldexp(1.0, static_cast<int>(g.unit() * 40) - 20);  // any length
      return {static_cast<T>(x * s), static_cast<T>(y * s), static_cast<T>(z * s)};
    }
  }
}

template <class T>
void print(const char* what, const worst& w) {
  std::printf("rotation_between %s %s: vs MPFR %.3g eps (1 + 1/|A+B|), image %.3g eps, axis %.3g eps, norm %.3g eps\n",
              sizeof(T) == 4 ? "float" : "double", what, w.vs_exact, w.image, w.axis, w.norm);
}

template <class T>
void random_pairs() {
  rotkit_test::rng g(16, sizeof(T));
  worst w;
  for (int i = 0; i < 20000; ++i) check_pair(random_direction<T>(g), random_direction<T>(g), w);
  print<T>("random pairs", w);
}

// b = +-a + t p with p a fixed direction and t = 2^-k: from a quarter turn down to far below
// the rounding level, on both sides of parallel and antiparallel.
template <class T>
void sweeps() {
  rotkit_test::rng g(17, sizeof(T));
  worst par, anti;
  for (int trial = 0; trial < 200; ++trial) {
    const vec3<T> a = random_direction<T>(g);
    const vec3<T> p = random_direction<T>(g);
    const T na = rotkit::norm(a), np = rotkit::norm(p);
    for (int k = 0; k <= std::numeric_limits<T>::digits + 8; ++k) {
      const T t = static_cast<T>(std::ldexp(1.0, -k)) * (na / np);
      check_pair(a, a + t * p, par);
      check_pair(a, -a + t * p, anti);
      check_pair(a, static_cast<T>(-3) * a + t * p, anti);
    }
    check_pair(a, -a, anti);
    check_pair(a, static_cast<T>(-3) * a, anti);
    check_pair(a, a, par);
  }
  print<T>("near parallel", par);
  print<T>("near antiparallel", anti);
}

template <class T>
bool all_nan(const quaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}

template <class T>
void bad_input() {
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const vec3<T> good{opaque(T(1)), T(2), T(3)};
  const vec3<T> bad[] = {vec3<T>{opaque(T(0)), T(0), T(0)}, vec3<T>{opaque(inf), T(0), T(0)},
                         vec3<T>{T(1), opaque(nan), T(0)}, vec3<T>{T(0), T(0), opaque(-inf)}};
  for (const vec3<T>& v : bad) {
    CHECK(all_nan(rotkit::rotation_between(v, good)));
    CHECK(all_nan(rotkit::rotation_between(good, v)));
    CHECK(all_nan(rotkit::rotation_between(v, v)));
    CHECK_FALSE(rotkit::try_rotation_between(v, good).has_value());
    CHECK_FALSE(rotkit::try_rotation_between(good, v).has_value());
    CHECK(all_nan(rotkit::align<axis::x>(v)));
    CHECK(all_nan(rotkit::align<axis::y>(v)));
    CHECK(all_nan(rotkit::align<axis::z>(v)));
    CHECK_FALSE(rotkit::try_align<axis::x>(v).has_value());
    CHECK_FALSE(rotkit::try_align<axis::z>(v).has_value());
  }
  // Huge and tiny lengths are scaled, not squared: no overflow, no underflow.
  const T big = static_cast<T>(std::ldexp(1.0, std::numeric_limits<T>::max_exponent - 1)),
          tiny = std::numeric_limits<T>::denorm_min();  // powers of two: normalised exactly to 1
  CHECK(same_bits(rotkit::rotation_between(vec3<T>{opaque(big), T(0), T(0)}, vec3<T>{T(0), opaque(tiny), T(0)}),
                  rotkit::rotation_between(vec3<T>{T(1), T(0), T(0)}, vec3<T>{T(0), T(1), T(0)})));
}

// Compile time = run time, bit for bit, on a few pairs of each kind.
template <class T>
void determinism() {
  constexpr vec3<T> a{T(0.3), T(-0.5), T(0.8)};
  constexpr vec3<T> b{T(-0.3), T(0.5), T(-0.79)};
  constexpr vec3<T> c{T(2), T(1), T(-1)};
  constexpr quaternion<T> q1 = rotkit::rotation_between(a, b);
  constexpr quaternion<T> q2 = rotkit::rotation_between(a, c);
  constexpr quaternion<T> q3 = rotkit::rotation_between(a, -a);
  constexpr quaternion<T> q4 = rotkit::align<axis::y>(c);
  CHECK(same_bits(rotkit::rotation_between(opaque_vec(a), opaque_vec(b)), q1));
  CHECK(same_bits(rotkit::rotation_between(opaque_vec(a), opaque_vec(c)), q2));
  CHECK(same_bits(rotkit::rotation_between(opaque_vec(a), opaque_vec(-a)), q3));
  CHECK(same_bits(rotkit::align<axis::y>(opaque_vec(c)), q4));
  CHECK(same_bits(rotkit::try_rotation_between(opaque_vec(a), opaque_vec(b)).value(), q1));
  CHECK(same_bits(rotkit::try_align<axis::y>(opaque_vec(c)).value(), q4));
}

// align<Axis>(v): row Axis of the matrix is v / |v| (within the bounds above), and it is the
// shortest arc from v to e_Axis, bit for bit.
template <class T, class Axis>
void align_frames() {
  rotkit_test::rng g(18, sizeof(T) + Axis::index);
  double worst_row = 0;
  for (int i = 0; i < 5000; ++i) {
    const vec3<T> v = random_direction<T>(g);
    const quaternion<T> q = rotkit::align<Axis>(opaque_vec(v));
    vec3<T> e{};
    e[Axis::index] = T(1);
    REQUIRE(same_bits(q, rotkit::rotation_between(v, e)));
    // the column form (Drake's): the conjugate, equal component by component (the conjugate of a
    // +0 component is -0, rotation_between's is +0)
    REQUIRE(q.inverse() == rotkit::rotation_between(e, v));
    const mat3<T> m = q.matrix();
    const vec3<double> row{static_cast<double>(m(Axis::index, 0)), static_cast<double>(m(Axis::index, 1)),
                           static_cast<double>(m(Axis::index, 2))};
    // matrix() adds about 4 eps per entry (docs/representations.md: R R^T - I within 5 eps)
    const double err = rotkit_test::max_abs_diff(row, unit_in_double(v));
    worst_row = std::max(worst_row, err / eps_of<T>);
    REQUIRE(err <= 64 * eps_of<T>);
  }
  std::printf("align<%c> %s: row vs v/|v| %.3g eps\n", "xyz"[Axis::index], sizeof(T) == 4 ? "float" : "double",
              worst_row);
}

}  // namespace

TEST_CASE("rotation_between: random pairs against MPFR, image and axis bounds", "[rotation_between][REQ-BTW-1]") {
  random_pairs<float>();
  random_pairs<double>();
}

TEST_CASE("rotation_between: sweeps towards parallel and antiparallel, float and double",
          "[rotation_between][REQ-BTW-1]") {
  sweeps<float>();
  sweeps<double>();
}

TEST_CASE("rotation_between: the documented antiparallel axis at run time", "[rotation_between][REQ-BTW-1]") {
  // e_k least aligned with a, ties to the lower index; canonical.
  CHECK(same_bits(rotkit::rotation_between(vec3<double>{opaque(1.0), 0, 0}, vec3<double>{-1, 0, 0}),
                  quaternion<double>{0, 0, 0, 1}));
  CHECK(same_bits(rotkit::rotation_between(vec3<float>{0, 0, opaque(2.0f)}, vec3<float>{0, 0, -5}),
                  quaternion<float>{0, 0, 1, 0}));
  // (1, 1, 1): ties everywhere, e_x: (1, 1, 1) x e_x = (0, 1, -1).
  const quaternion<double> q = rotkit::rotation_between(vec3<double>{opaque(1.0), 1, 1}, vec3<double>{-1, -1, -1});
  CHECK(q.w() == 0);
  CHECK(q.x() == 0);
  CHECK(q.y() > 0);
  CHECK(q.z() == -q.y());
}

TEST_CASE("rotation_between, align: bad input is poisoned, try_ is empty", "[rotation_between][REQ-BTW-3]") {
  bad_input<float>();
  bad_input<double>();
}

TEST_CASE("rotation_between, align: run time equals compile time bit for bit", "[rotation_between][REQ-BTW-1]") {
  determinism<float>();
  determinism<double>();
}

TEST_CASE("align: the rotated frame's axis along v, shortest arc", "[rotation_between][REQ-BTW-2]") {
  align_frames<float, axis::x>();
  align_frames<float, axis::y>();
  align_frames<float, axis::z>();
  align_frames<double, axis::x>();
  align_frames<double, axis::y>();
  align_frames<double, axis::z>();
}

namespace {

// A random rotation (a random unit quaternion's matrix).
template <class T>
rotation3<T> random_rotation(rotkit_test::rng& g) {
  const vec3<T> v = random_direction<T>(g);
  const T w = static_cast<T>(2 * g.unit() - 1);
  return rotation_cast<rotation3<T>>(quaternion<T>::from_unnormalized(w, v[0], v[1], v[2]));
}

template <class T>
void nearest_rotation_policy() {
  using rotkit::if_reflection;
  rotkit_test::rng g(19, sizeof(T));
  const double eps = eps_of<T>;
  double worst_distance = 0;
  for (int i = 0; i < 5000; ++i) {
    const mat3<T> r = random_rotation<T>(g).matrix();
    // A drifted rotation, s r with s in [0.5, 2]: det > 0, accepted under both policies and equal
    // to the one-argument try_nearest_rotation, bit for bit.
    const T s = static_cast<T>(0.5 + 1.5 * g.unit());
    mat3<T> m = r;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) m(a, b) = s * r(a, b);
    const std::optional<rotation3<T>> kept = rotkit::try_nearest_rotation(opaque(m), if_reflection::refuse);
    REQUIRE(kept.has_value());
    REQUIRE(same_bits(kept->matrix(), rotkit::try_nearest_rotation(m)->matrix()));
    REQUIRE(same_bits(rotkit::try_nearest_rotation(opaque(m), if_reflection::flip)->matrix(), kept->matrix()));
    // The residual: |s r - R|_F = |s - 1| sqrt 3 for the exact R = r; the computed R is within
    // 9 eps per entry of r (docs/representations.md), each difference adds one rounding (<= eps
    // for entries <= 2): 3 * 10 eps in the Frobenius norm, plus 6u relative from the sum and the
    // square root of a value <= 2 sqrt 3: bound 40 eps.
    const double d = static_cast<double>(rotkit::frobenius_distance(m, *kept));
    const double exact = std::abs(static_cast<double>(s) - 1) * std::sqrt(3.0);
    worst_distance = std::max(worst_distance, std::abs(d - exact) / eps);
    REQUIRE(std::abs(d - exact) <= 40 * eps);
    // The same matrix with one row negated is a reflection: refused, and flipped otherwise.
    const auto row = static_cast<std::size_t>(i % 3);
    for (std::size_t b = 0; b < 3; ++b) m(row, b) = -m(row, b);
    REQUIRE_FALSE(rotkit::try_nearest_rotation(opaque(m), if_reflection::refuse).has_value());
    const std::optional<rotation3<T>> flipped = rotkit::try_nearest_rotation(opaque(m), if_reflection::flip);
    REQUIRE(flipped.has_value());
    REQUIRE(rotkit::is_rotation(flipped->matrix()));
  }
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK_FALSE(rotkit::try_nearest_rotation(mat3<T>{opaque(nan), 0, 0, 0, 1, 0, 0, 0, 1}, if_reflection::flip));
  CHECK_FALSE(rotkit::try_nearest_rotation(mat3<T>{opaque(nan), 0, 0, 0, 1, 0, 0, 0, 1}, if_reflection::refuse));
  CHECK_FALSE(rotkit::try_nearest_rotation(mat3<T>{opaque(T(0)), 0, 0, 0, 0, 0, 0, 0, 0}, if_reflection::refuse));
  CHECK(std::isnan(rotkit::frobenius_distance(mat3<T>{opaque(nan), 0, 0, 0, 1, 0, 0, 0, 1}, rotation3<T>{})));
  CHECK(rotkit::frobenius_distance(mat3<T>{opaque(T(1)), 0, 0, 0, 1, 0, 0, 0, 1}, rotation3<T>{}) == 0);
  std::printf("frobenius_distance %s: |d - |s - 1| sqrt 3| %.3g eps\n", sizeof(T) == 4 ? "float" : "double",
              worst_distance);
}

// Euler angles in [-4, 4] half turns: a cast to another unit or value type of the same
// convention lands in the target's ranges; out of range, it has the bits of the cast through
// the matrix of the reduced source (same value type, or narrowing); widening with a unit change is within 8 eps of it
// (the two routes round the same canonical angles in different units: each angle 2 roundings
// apart at most, 3 angles, bound 8 eps of the narrower type, docs/representations.md).
template <class E>
bool in_ranges(const E& e) {
  using T = typename E::value_type;
  const double half = static_cast<double>(rotkit::detail::half_turn<T, typename E::unit>());
  const double a1 = static_cast<double>(e.first().value()), a2 = static_cast<double>(e.second().value()),
               a3 = static_cast<double>(e.third().value());
  const bool middle = E::is_tait_bryan ? std::abs(a2) <= half / 2 : (a2 >= 0 && a2 <= half);
  return std::abs(a1) <= half && std::abs(a3) <= half && middle;
}

template <class E>
E opaque_euler(const E& e) {
  using A = typename E::angle_type;
  return E{A{opaque(e.first().value())}, A{opaque(e.second().value())}, A{opaque(e.third().value())}};
}

template <class From, class To>
void euler_unit_casts(std::uint64_t seed, double& worst_widening) {
  using TF = typename From::value_type;
  using TT = typename To::value_type;
  using AF = typename From::angle_type;
  rotkit_test::rng g(seed, sizeof(TF) + 2 * sizeof(TT));
  const double half = rotkit::detail::half_turn<double, typename From::unit>();
  int out_of_range = 0;
  for (int i = 0; i < 4000; ++i) {
    // Multiples of an eighth turn half of the time (exact in degrees), random angles otherwise.
    const auto pick = [&] {
      const double x = (8 * g.unit() - 4) * half;
      return i % 2 == 0 ? std::round(x * 4 / half) * half / 4 : x;
    };
    const From e{AF{static_cast<TF>(pick())}, AF{static_cast<TF>(pick())}, AF{static_cast<TF>(pick())}};
    const To c = rotation_cast<To>(opaque_euler(e));
    REQUIRE(in_ranges(c));
    // The source reduced into half turns, as rotation_cast does first (exact in degrees and
    // turns, one rounding in radians beyond pi): in range, it is converted one angle at a time;
    // otherwise the result has the bits of the cast of the reduced source's matrix.
    const From r = rotkit::representation_traits<From>::reduced(e);
    const To via_matrix = rotation_cast<To>(rotation_cast<rotation3<TF>>(r));
    if (rotkit::detail::euler_in_canonical_range(r)) {
      using AT = typename To::angle_type;
      // in the wider type: the value type first when widening, the unit first when narrowing
      const auto conv = [](AF a) {
        if constexpr (sizeof(TT) > sizeof(TF)) {
          return AT{rotkit::angle_cast<rotkit::angle<TT, typename From::unit>>(a)};
        } else {
          return rotkit::angle_cast<AT>(rotkit::angle<TF, typename To::unit>{a});
        }
      };
      REQUIRE(same_bits(c.first().value(), conv(r.first()).value()));
      REQUIRE(same_bits(c.second().value(), conv(r.second()).value()));
      REQUIRE(same_bits(c.third().value(), conv(r.third()).value()));
      continue;
    }
    ++out_of_range;
    if (sizeof(TT) > sizeof(TF) && !std::is_same_v<typename From::unit, typename To::unit>) {
      const double d = rotkit_test::max_abs_diff(rotation_cast<rotation3<double>>(c).matrix(),
                                                 rotation_cast<rotation3<double>>(via_matrix).matrix());
      worst_widening = std::max(worst_widening, d / eps_of<TF>);
      REQUIRE(d <= 8 * eps_of<TF>);
    } else {
      INFO(rotkit_test::hex(e.first().value())
           << ' ' << rotkit_test::hex(e.second().value()) << ' ' << rotkit_test::hex(e.third().value()));
      REQUIRE(same_bits(c.first().value(), via_matrix.first().value()));
      REQUIRE(same_bits(c.second().value(), via_matrix.second().value()));
      REQUIRE(same_bits(c.third().value(), via_matrix.third().value()));
    }
  }
  REQUIRE(out_of_range > 1000);  // the test reaches the route it is about
}

}  // namespace

TEST_CASE("nearest_rotation: if_reflection::refuse refuses det <= 0, frobenius_distance is the residual",
          "[nearest_rotation][REQ-BTW-4]") {
  nearest_rotation_policy<float>();
  nearest_rotation_policy<double>();
}

TEST_CASE("rotation_cast between Euler types of one convention lands in the target's ranges", "[euler][REQ-BTW-5]") {
  using rotkit::degree;
  using rotkit::radian;
  using rotkit::turn;
  double widening = 0;
  using ypr_fd = rotkit::yaw_pitch_roll<float, degree>;
  using ypr_fr = rotkit::yaw_pitch_roll<float, radian>;
  using ypr_dd = rotkit::yaw_pitch_roll<double, degree>;
  using ypr_dr = rotkit::yaw_pitch_roll<double, radian>;
  using zxz_fd = rotkit::euler<axis::z, axis::x, axis::z, rotkit::extrinsic, float, degree>;
  using zxz_dr = rotkit::euler<axis::z, axis::x, axis::z, rotkit::extrinsic, double, radian>;
  using zxz_ft = rotkit::euler<axis::z, axis::x, axis::z, rotkit::extrinsic, float, turn>;
  euler_unit_casts<ypr_fd, ypr_fr>(1, widening);
  euler_unit_casts<ypr_dd, ypr_dr>(2, widening);
  euler_unit_casts<ypr_dd, ypr_fr>(3, widening);
  euler_unit_casts<ypr_fd, ypr_dr>(4, widening);
  euler_unit_casts<ypr_dd, ypr_fd>(5, widening);
  euler_unit_casts<ypr_fd, ypr_dd>(6, widening);
  euler_unit_casts<ypr_dr, ypr_fd>(7, widening);
  euler_unit_casts<zxz_fd, zxz_dr>(8, widening);
  euler_unit_casts<zxz_ft, zxz_fd>(9, widening);
  euler_unit_casts<zxz_dr, zxz_ft>(10, widening);
  std::printf("euler casts, widening with a unit change, out of range: %.3g eps against the matrix route\n", widening);
}
