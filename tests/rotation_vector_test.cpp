// Run-time tests of rotation_vector<T>, exp and log (include/rotkit/rotation_vector.hpp) against
// MPFR (tests/mpfr_oracle.hpp), float and double, on sampled inputs: random axes (uniform on the
// sphere) with angles uniform in [0, pi], log-uniform near 0 (10^-30 ... 10^-1 rad; float 10^-30
// ... 10^-1 too, all normal), near pi (pi - 10^-k, k log-uniform up to 10^-15 / 10^-7), and
// large (uniform in [pi, 100], exp only). The worst errors are printed (docs/accuracy.md,
// "Rotation vectors", gives them with the command) and checked against bounds derived from the
// operation counts (u = eps/2; derivations next to each bound).
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "catch.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"
#include "test_tools.hpp"

namespace {

using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_vector;
using rotkit::vec3;
using rotkit_test::mp;
using rotkit_test::opaque;
using rng = rotkit_test::seeded_rng<0x16e4b7c1d2a3f509ULL>;

constexpr long samples = 20000;  // per range and type

enum class range { uniform, near_zero, near_pi, large };
const char* name(range r) {
  switch (r) {
    case range::uniform: return "angle uniform in [0, pi]";
    case range::near_zero: return "angle 1e-30 ... 1e-1";
    case range::near_pi: return "angle pi - (1e-15 (float 1e-7) ... 1e-1)";
    case range::large: return "angle uniform in [pi, 100]";
  }
  return "";
}

// A rotation vector of the range, exactly representable in T (the components are rounded once;
// the reference is computed from the rounded components).
template <class T>
vec3<T> sample(rng& g, range r) {
  double x = 0, y = 0, z = 0, n = 0;
  do {
    x = 2 * g.unit() - 1, y = 2 * g.unit() - 1, z = 2 * g.unit() - 1, n = std::sqrt(x * x + y * y + z * z);
  } while (!(n > 0.1 && n <= 1));
  const double kmax = std::is_same_v<T, float> ? 7 : 15;
  double a = 0;
  switch (r) {
    case range::uniform: a = M_PI * g.unit(); break;
    case range::near_zero: a = std::pow(10.0, -1 - 29 * g.unit()); break;
    case range::near_pi: a = M_PI - std::pow(10.0, -1 - (kmax - 1) * g.unit()); break;
    case range::large: a = M_PI + (100 - M_PI) * g.unit(); break;
  }
  return {static_cast<T>(a * x / n), static_cast<T>(a * y / n), static_cast<T>(a * z / n)};
}

// |computed - exact| / eps (T's epsilon), in MPFR.
template <class T>
double err_eps(T computed, mpfr_srcptr exact) {
  mp d;
  rotkit_test::set_exact(d, computed);
  mpfr_sub(d, d, exact, MPFR_RNDN);
  mpfr_abs(d, d, MPFR_RNDN);
  return mpfr_get_d(d, MPFR_RNDN) / static_cast<double>(std::numeric_limits<T>::epsilon());
}

// The exact exp of the (exact) vector v: (cos(t/2), sin(t/2) v / t), t = |v|.
template <class T>
void exact_exp(const vec3<T>& v, mp (&q)[4]) {
  mp t, s, h, k;
  mpfr_set_zero(t, 1);
  for (std::size_t i = 0; i < 3; ++i) {
    rotkit_test::set_exact(s, v[i]);
    mpfr_fma(t, s, s, t, MPFR_RNDN);
  }
  mpfr_sqrt(t, t, MPFR_RNDN);
  mpfr_div_2ui(h, t, 1, MPFR_RNDN);
  mpfr_sin_cos(s, q[0], h, MPFR_RNDN);
  if (mpfr_zero_p(t)) {
    mpfr_set_d(k, 0.5, MPFR_RNDN);
  } else {
    mpfr_div(k, s, t, MPFR_RNDN);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    rotkit_test::set_exact(s, v[i]);
    mpfr_mul(q[i + 1], k, s, MPFR_RNDN);
  }
}

// The exact log of the (exact, not necessarily unit) quaternion q on the canonical branch:
// theta u / |u| with theta = 2 atan2(|u|, w) for the representative with w >= 0.
template <class T>
void exact_log(const quaternion<T>& q_in, mp (&v)[3]) {
  const quaternion<T> q = q_in.canonical();  // exact (a sign change)
  mp n, s, w, th;
  mpfr_set_zero(n, 1);
  const T u[3] = {q.x(), q.y(), q.z()};
  for (const T c : u) {
    rotkit_test::set_exact(s, c);
    mpfr_fma(n, s, s, n, MPFR_RNDN);
  }
  mpfr_sqrt(n, n, MPFR_RNDN);
  rotkit_test::set_exact(w, q.w());
  mpfr_atan2(th, n, w, MPFR_RNDN);
  mpfr_mul_2ui(th, th, 1, MPFR_RNDN);
  for (std::size_t i = 0; i < 3; ++i) {
    rotkit_test::set_exact(s, u[i]);
    if (mpfr_zero_p(n)) {
      mpfr_set_zero(v[i], 1);
    } else {
      mpfr_mul(v[i], th, s, MPFR_RNDN);
      mpfr_div(v[i], v[i], n, MPFR_RNDN);
    }
  }
}

template <class T>
double norm(const vec3<T>& v) {
  const double x = static_cast<double>(v[0]), y = static_cast<double>(v[1]), z = static_cast<double>(v[2]);
  return std::sqrt(x * x + y * y + z * z);
}

struct worst {
  double err = 0;
  std::string where;
  void take(double e, const std::string& w) {
    if (e > err) {
      err = e;
      where = w;
    }
  }
};

// exp: each component within (4 + |v|/2) eps of the exact value; near 0 (the series branch and
// just above it) each component within 2 eps of itself (relative). Derivation: h = |v|/2 from the
// scaled sum of three squares (3 roundings) and a square root (1): relative <= 2.5u; the axis
// c_i / n adds 1 rounding to n's: 3.5u; sin/cos below 1 ULP (2u at most) plus the propagated
// error of h (<= 2.5u h absolute); the product sin h * axis_i one more (u): at most
// (2 + 3.5 + 1) u + 2.5 u h = 3.25 eps + 0.625 eps |v|. The series branch (h <= 2^-8) has at
// most 2 roundings that matter in k (the truncation is below u/128, exp_series_limit), 1 in
// k v_i, and cos h below 1 ULP: 3u relative, within 2 eps.
template <class T>
void check_exp(range r) {
  rng g(static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 100 : 200));
  worst wc;
  double bound_ratio = 0;
  const bool relative = r == range::near_zero;
  for (long i = 0; i < samples; ++i) {
    const vec3<T> v = sample<T>(g, r);
    const quaternion<T> q = rotkit::exp(rotation_vector<T>{vec3<T>{opaque(v[0]), v[1], v[2]}});
    mp e[4];
    exact_exp(v, e);
    const T c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (std::size_t k = 0; k < 4; ++k) {
      // relative to the component near 0 (none is 0 there: the axis is random), else absolute
      const double err = relative ? err_eps(c[k], e[k]) / std::fabs(mpfr_get_d(e[k], MPFR_RNDN)) : err_eps(c[k], e[k]);
      const double bound = relative ? 2 : 4 + norm(v) / 2;
      wc.take(err, rotkit_test::hex(v[0]) + " " + rotkit_test::hex(v[1]) + " " + rotkit_test::hex(v[2]));
      bound_ratio = std::fmax(bound_ratio, err / bound);
    }
  }
  std::printf("rotation_vector_test: exp, %s, %s: max %.3g eps%s (%.2f of the bound)\n",
              std::is_same_v<T, float> ? "float" : "double", name(r), wc.err, relative ? " relative" : "", bound_ratio);
  INFO(name(r) << ": worst " << wc.err << " eps at " << wc.where);
  CHECK(bound_ratio <= 1);
}

// log of a quaternion: each component within 4 eps |v| + 2 eps of the exact log of the given
// quaternion (absolute), and near 0 within 8 eps |v| (relative to |v|). Derivation: |u| carries
// 2.5u and the axis 3.5u (as exp); atan2 below 1 ULP (2u relative) and the propagated error of
// |u|, w / (|u|^2 + w^2) * 2.5u |u| <= 1.25u absolute, doubled for theta: 2u theta + 2.5u;
// theta * axis_i adds u + 3.5u relative: (2 + 4.5) u |v| + 2.5u = 3.25 eps |v| + 1.25 eps. Near
// 0 the propagated part is relative (atan2(|u|, w) ~ |u|/w): 2 + 2.5 + 4.5 = 9u = 4.5 eps |v|.
template <class T>
void check_log(range r) {
  rng g(static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 300 : 400));
  worst wa;
  double bound_ratio = 0;
  for (long i = 0; i < samples; ++i) {
    const vec3<T> v0 = sample<T>(g, r);
    // the input: exp of the sample (any unit quaternion; the reference is that quaternion's log)
    const quaternion<T> q = opaque(rotkit::exp(rotation_vector<T>{v0}));
    const vec3<T> v = rotkit::log(q).vector();
    mp e[3];
    exact_log(q, e);
    const double len = norm(v0);
    const bool relative = r == range::near_zero;  // relative to |v|
    const double bound = relative ? 8 : 4 * len + 2;
    for (std::size_t k = 0; k < 3; ++k) {
      const double err = relative ? err_eps(v[k], e[k]) / len : err_eps(v[k], e[k]);
      wa.take(err, rotkit_test::hex(q.w()) + " " + rotkit_test::hex(q.x()) + " " + rotkit_test::hex(q.y()) + " " +
                       rotkit_test::hex(q.z()));
      bound_ratio = std::fmax(bound_ratio, err / bound);
    }
  }
  std::printf("rotation_vector_test: log(quaternion), %s, %s: max %.3g eps%s (%.2f of the bound)\n",
              std::is_same_v<T, float> ? "float" : "double", name(r), wa.err,
              r == range::near_zero ? " relative to |v|" : "", bound_ratio);
  INFO(name(r) << ": worst " << wa.err << " eps at " << wa.where);
  CHECK(bound_ratio <= 1);
}

// log of a rotation3: the matrix is the exact rotation matrix of v rounded once per entry (MPFR,
// from the exact quaternion), and the result is compared with v itself (the round trip through a
// correctly rounded matrix). Bound 16 eps per component, absolute, and near 0 relative to |v|.
// Derivation: rounding the entries moves the rotation by at most about 3u (their errors of <= u/2,
// projected on the skew part; near 0 the skew entries are ~|v| and their errors relative); the
// skew differences add 1 rounding, Shepperd's pivot (t_i: 3 roundings, the square root, the
// division: 5u) and the products 1 each: the quaternion within about 10u; log adds 9u near 0
// (6.5u elsewhere): about 19u, below 16 eps.
template <class T>
void check_log_matrix(range r) {
  rng g(static_cast<std::uint64_t>(r) + (std::is_same_v<T, float> ? 500 : 600));
  worst wa;
  for (long i = 0; i < samples; ++i) {
    const vec3<T> v = sample<T>(g, r);
    mp e[4];
    exact_exp(v, e);  // the exact quaternion of v, then its exact matrix
    mp m[9], a, b;
    const auto prod = [&](mpfr_ptr out, int x, int y) { mpfr_mul(out, e[x], e[y], MPFR_RNDN); };
    // R = (w^2 + x^2 - y^2 - z^2, 2(xy - wz), 2(xz + wy); ...) of the unit quaternion e
    mp ww, xx, yy, zz;
    prod(ww, 0, 0), prod(xx, 1, 1), prod(yy, 2, 2), prod(zz, 3, 3);
    mpfr_add(m[0], ww, xx, MPFR_RNDN), mpfr_sub(m[0], m[0], yy, MPFR_RNDN), mpfr_sub(m[0], m[0], zz, MPFR_RNDN);
    mpfr_sub(m[4], ww, xx, MPFR_RNDN), mpfr_add(m[4], m[4], yy, MPFR_RNDN), mpfr_sub(m[4], m[4], zz, MPFR_RNDN);
    mpfr_sub(m[8], ww, xx, MPFR_RNDN), mpfr_sub(m[8], m[8], yy, MPFR_RNDN), mpfr_add(m[8], m[8], zz, MPFR_RNDN);
    const auto off = [&](int out, int p, int q, int s, int t, bool plus) {
      prod(a, p, q), prod(b, s, t);
      if (plus) {
        mpfr_add(m[out], a, b, MPFR_RNDN);
      } else {
        mpfr_sub(m[out], a, b, MPFR_RNDN);
      }
      mpfr_mul_2ui(m[out], m[out], 1, MPFR_RNDN);
    };
    off(1, 1, 2, 0, 3, false), off(3, 1, 2, 0, 3, true);
    off(2, 1, 3, 0, 2, true), off(6, 1, 3, 0, 2, false);
    off(5, 2, 3, 0, 1, false), off(7, 2, 3, 0, 1, true);
    rotkit::mat3<T> rm;
    for (std::size_t k = 0; k < 9; ++k) rm(k / 3, k % 3) = rotkit_test::round_to<T>(m[k]);
    const std::optional<rotation3<T>> R = rotation3<T>::try_make(opaque(rm));
    REQUIRE(R.has_value());
    const vec3<T> got = rotkit::log(*R).vector();
    // v itself, or -v wrapped: near pi the branch may pick the other sign of the same rotation
    mp ref[3];
    // near pi the rounded matrix may lie on the other side of the branch: compare with v and with
    // the same rotation reflected through it, and take the nearer
    double best = 0;
    for (int sgn = 0; sgn < 2; ++sgn) {
      double m_err = 0;
      const double scale = r == range::near_zero ? norm(v) : 1;
      for (std::size_t k = 0; k < 3; ++k) {
        rotkit_test::set_exact(ref[k], v[k]);
        if (sgn == 1) {
          // -v (2 pi - |v|) / |v|: the same rotation on the other side of the branch
          mp len, f;
          mpfr_set_zero(len, 1);
          for (std::size_t j = 0; j < 3; ++j) {
            rotkit_test::set_exact(f, v[j]);
            mpfr_fma(len, f, f, len, MPFR_RNDN);
          }
          mpfr_sqrt(len, len, MPFR_RNDN);
          mpfr_const_pi(f, MPFR_RNDN);
          mpfr_mul_2ui(f, f, 1, MPFR_RNDN);
          mpfr_sub(f, f, len, MPFR_RNDN);
          mpfr_div(f, f, len, MPFR_RNDN);
          mpfr_mul(ref[k], ref[k], f, MPFR_RNDN);
          mpfr_neg(ref[k], ref[k], MPFR_RNDN);
        }
        m_err = std::fmax(m_err, err_eps(got[k], ref[k]) / scale);
      }
      best = sgn == 0 ? m_err : std::fmin(best, m_err);
    }
    wa.take(best, rotkit_test::hex(v[0]) + " " + rotkit_test::hex(v[1]) + " " + rotkit_test::hex(v[2]));
  }
  std::printf("rotation_vector_test: log(rotation3), %s, %s: max %.3g eps%s\n",
              std::is_same_v<T, float> ? "float" : "double", name(r), wa.err,
              r == range::near_zero ? " relative to |v|" : "");
  INFO(name(r) << ": worst " << wa.err << " eps at " << wa.where);
  CHECK(wa.err <= 16);
}

template <class T>
void check_bad_input() {
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const T b : {nan, inf, -inf})
    for (std::size_t i = 0; i < 3; ++i) {
      vec3<T> v{T(0.5), T(-1), T(2)};
      v[i] = opaque(b);
      const rotation_vector<T> r{v};
      CHECK((std::isnan(r.vector()[0]) && std::isnan(r.vector()[1]) && std::isnan(r.vector()[2])));
      CHECK(!rotation_vector<T>::try_make(v).has_value());
      const quaternion<T> q = rotkit::exp(r);
      CHECK((std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z())));
      CHECK(rotkit_test::all_nan(rotkit::exp<rotation3<T>>(r).matrix()));
      CHECK(rotkit_test::all_nan(r.matrix()));
      CHECK(std::isnan(rotkit::log(q).vector()[0]));
      CHECK(std::isnan(rotkit::log(rotkit::exp<rotation3<T>>(r)).vector()[2]));
      CHECK(!rotkit::try_rotation_cast<quaternion<T>>(r).has_value());
    }
  const vec3<T> good{opaque(T(0.5)), T(-1), T(2)};  // control
  CHECK(rotation_vector<T>::try_make(good).has_value());
  CHECK(!std::isnan(rotkit::log(rotkit::exp<rotation3<T>>(rotation_vector<T>{good})).vector()[2]));
}

// The exact cases of static_tests/rotation_vector.cpp, at run time (inputs hidden from the
// optimiser): the same bits.
template <class T>
void check_exact_at_run_time() {
  const T pi_2 = rotkit::detail::constants<T>::pi_2.hi, pi = rotkit::detail::constants<T>::pi.hi;
  const rotation3<T> rz{opaque(rotkit::rot_z(rotkit::degrees<T>{T(90)}).matrix())};
  CHECK(rotkit_test::same_bits(rotkit::log(rz).vector(), vec3<T>{0, 0, pi_2}));
  const rotation3<T> rx{opaque(rotkit::rot_x(rotkit::degrees<T>{T(-180)}).matrix())};
  CHECK(rotkit_test::same_bits(rotkit::log(rx).vector(), vec3<T>{pi, 0, 0}));
  CHECK(rotkit::exp(rotation_vector<T>{vec3<T>{opaque(T(0)), T(0), T(0)}}) == quaternion<T>{});
  const quaternion<T> b = rotkit::exp(rotation_vector<T>{vec3<T>{opaque(T(4)), 0, 0}});
  CHECK((b.w() < 0 && b.y() == T(0) && b.z() == T(0)));
  // value casts: a vector beyond pi is reduced first, one within is rounded once
  const rotation_vector<double> big{vec3<double>{opaque(1e300), 0, 0}};
  CHECK(std::abs(rotkit::rotation_cast<rotation_vector<float>>(big).vector()[0]) <=
        rotkit::detail::constants<float>::pi.hi);
  const rotation_vector<double> small{vec3<double>{opaque(0.1), 0.2, 0.3}};
  CHECK(rotkit_test::same_bits(rotkit::rotation_cast<rotation_vector<float>>(small).vector(),
                               vec3<float>{0.1f, 0.2f, 0.3f}));
}

}  // namespace

TEST_CASE("rotation_vector: bad input poisons at run time, try_make is empty, exp and log keep the poison",
          "[rotation_vector][REQ-RV-1][REQ-BAD-12]") {
  check_bad_input<float>();
  check_bad_input<double>();
}

TEST_CASE("rotation_vector: exact quarter and half turns and exp(0) at run time", "[rotation_vector][REQ-RV-3]") {
  check_exact_at_run_time<float>();
  check_exact_at_run_time<double>();
}

TEST_CASE("rotation_vector: exp against MPFR, float and double, near 0, near pi and large",
          "[rotation_vector][REQ-RV-2]") {
  for (const range r : {range::uniform, range::near_zero, range::near_pi, range::large}) {
    check_exp<double>(r);
    check_exp<float>(r);
  }
}

TEST_CASE("rotation_vector: log of a quaternion against MPFR, float and double, near 0 and near pi",
          "[rotation_vector][REQ-RV-3]") {
  for (const range r : {range::uniform, range::near_zero, range::near_pi}) {
    check_log<double>(r);
    check_log<float>(r);
  }
}

TEST_CASE("rotation_vector: log of a correctly rounded rotation matrix, float and double, near 0 and near pi",
          "[rotation_vector][REQ-RV-3]") {
  for (const range r : {range::uniform, range::near_zero, range::near_pi}) {
    check_log_matrix<double>(r);
    check_log_matrix<float>(r);
  }
}
