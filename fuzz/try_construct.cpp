// fuzz/try_construct.cpp — libFuzzer target rotkit_fuzz_try_construct: every run-time `try_`
// constructor of rotkit's rotations, fed values decoded from raw bytes (NaN, +-Inf, subnormals,
// huge, tiny, and matrices/quaternions a few to a few thousand epsilon off a rotation, where the
// tolerance decides). Each must return nothing or an object satisfying its documented invariant:
//
//   rotation3<T>::try_make(m[, tol])  returned: the matrix stored unchanged (bits) and
//       finite; empty: a non-finite entry, or not a rotation within tol. Checked against the
//       exact M M^T - I and det M (MPFR, 256 bits): a matrix that is clearly a rotation within tol
//       must be accepted and one clearly outside rejected, "clearly" meaning beyond the rounding
//       error bound of the check itself (sum of three products: gamma_3 * sum |m_ik m_jk|; the
//       triple product: gamma_5 * permanent(|M|); see exact_rotation_margins).
//   quaternion<T>::try_make(w, x, y, z[, tol])  the same for |q|^2 - 1 (rounding gamma_3 |q|^2),
//       components stored unchanged.
//   quaternion<T>::try_from_unnormalized  empty exactly for zero or non-finite input; returned:
//       exact | |q|^2 - 1 | <= default_tolerance<T> (quaternion.hpp's invariant), each component of
//       the sign of the input's, and matrix() a rotation (checks.hpp's is_rotation).
//   axis_angle<T, U>::try_make(axis, a)  empty exactly for a zero or non-finite axis or a
//       non-finite angle; returned: angle unchanged, exact | |n|^2 - 1 | <= default_tolerance<T>,
//       signs kept, an axis +-2^k e_i gives exactly +-e_i, matrix() a rotation.
//   euler<...>::try_make(a1, a2, a3)  empty exactly for a non-finite angle; returned: the angles
//       unchanged, matrix() a rotation (two sequences: yaw_pitch_roll in radians, extrinsic z-x-z
//       in degrees).
//   try_nearest_rotation(m)  empty exactly for a non-finite entry; returned: a rotation within
//       default_tolerance<T> (rotation3's invariant).
//   try_rotation_cast<To>(from)  from a mat3, rotation3, quaternion, axis_angle or euler (made with
//       the checking constructors, so poisoned at run time for bad input), to rotation3, quaternion,
//       axis_angle, yaw_pitch_roll, also float <-> double: empty exactly when the source is not a
//       valid rotation (rotation_cast.hpp's list); returned: To's invariant (rotation within
//       default_tolerance of To's type; unit quaternion with w >= 0; unit axis and an angle in
//       [0, RN(pi)]; Euler angles finite and in their documented ranges).
//
// Input: byte 0 = what (bits 1..3), float or double (bit 0), decoding (bits 4..5: raw bits,
// moderate magnitudes, near a rotation), variant (bits 6..7); then the values' bytes.
// covers: REQ-BAD-8
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation3.hpp>
#include <rotkit/rotation_cast.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

#include "common.hpp"
#include "mpfr_oracle.hpp"

namespace {

using rotkit::mat3;
using rotkit::vec3;
using rotkit_fuzz::bits_of;
using rotkit_fuzz::hex_width;
using rotkit_fuzz::type_name;
using rotkit_test::mp;

constexpr mpfr_prec_t exact_prec = 256;

// The values decoded from the input, for the message.
struct inputs {
  const char* what = "";
  double v[10] = {};
  unsigned long long b[10] = {};
  int n = 0;
  int width = 16;
};
inputs g_in;

template <class T>
void record(const char* what, const T* v, int n) {
  g_in.what = what;
  g_in.n = n;
  g_in.width = hex_width<T>();
  for (int i = 0; i < n; ++i) {
    g_in.v[i] = static_cast<double>(v[i]);
    g_in.b[i] = bits_of(v[i]);
  }
}

template <class T>
[[noreturn]] void violation(const char* rule) {
  std::fprintf(stderr, "\nrotkit_fuzz_try_construct: VIOLATION in %s (checked type %s): %s\n  inputs:", g_in.what,
               type_name<T>(), rule);
  for (int i = 0; i < g_in.n; ++i) std::fprintf(stderr, "\n    %a (bits 0x%0*llx)", g_in.v[i], g_in.width, g_in.b[i]);
  std::fprintf(stderr, "\n");
  __builtin_trap();
}

template <class T>
void require(bool ok, const char* rule) {
  if (!ok) violation<T>(rule);
}

template <class T>
constexpr int digits() {
  return std::numeric_limits<T>::digits;
}

// ---- exact (MPFR) measures -----------------------------------------------------------------

template <class T>
bool all_finite(const T* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// Whether m is clearly a rotation within tol / clearly not, beyond the rounding of checks.hpp's
// own evaluation in T. With u = 2^-p:
//   entry (i, j) of M M^T - I: computed as a sum of three rounded products, then minus 1/0 and
//   abs, so |computed - exact| <= gamma_3 a_ij (1 + u) + u e_ij <= 4.01 u a_ij + u e_ij, with
//   a_ij = sum_k |m_ik m_jk|, e_ij the exact |entry|;
//   det: row0 . (row1 x row2), each term of the permanent of |M| goes through two products, one
//   subtraction and a three-term dot product: |computed - exact| <= gamma_5 P (1 + u), then
//   minus 1: + u |det - 1|. Underflow adds at most a few times the smallest subnormal per product.
template <class T>
struct rotation_verdict {
  bool clearly_inside;
  bool clearly_outside;
};

template <class T>
rotation_verdict<T> exact_rotation_verdict(const mat3<T>& m, T tol) {
  const double u = std::ldexp(1.0, -digits<T>());
  const double tiny = 64.0 * static_cast<double>(std::numeric_limits<T>::denorm_min());
  mp t(exact_prec), a(exact_prec), e(exact_prec), p(exact_prec), margin(exact_prec), tolm(exact_prec);
  mp mm[3][3];
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      mpfr_set_prec(mm[i][j], exact_prec);
      rotkit_test::set_exact(mm[i][j], m(i, j));
    }
  rotkit_test::set_exact(tolm, tol);
  bool inside = true, outside = false;
  mp big(exact_prec);  // the largest a_ij and permanent: how close the check comes to overflow
  mpfr_set_zero(big, 1);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      mpfr_set_si(e, i == j ? -1 : 0, MPFR_RNDN);
      mpfr_set_zero(a, 1);
      for (std::size_t k = 0; k < 3; ++k) {
        mpfr_mul(p, mm[i][k], mm[j][k], MPFR_RNDN);  // exact: 2 * 53 bits
        mpfr_add(e, e, p, MPFR_RNDN);
        mpfr_abs(p, p, MPFR_RNDN);
        mpfr_add(a, a, p, MPFR_RNDN);
      }
      mpfr_abs(e, e, MPFR_RNDN);
      mpfr_max(big, big, a, MPFR_RNDN);
      mpfr_max(big, big, e, MPFR_RNDN);
      mpfr_mul_d(margin, a, 4.01 * u, MPFR_RNDU);
      mpfr_mul_d(t, e, u, MPFR_RNDU);
      mpfr_add(margin, margin, t, MPFR_RNDU);
      mpfr_add_d(margin, margin, tiny, MPFR_RNDU);
      mpfr_add(t, e, margin, MPFR_RNDN);
      if (!(mpfr_cmp(t, tolm) <= 0)) inside = false;
      mpfr_sub(t, e, margin, MPFR_RNDN);
      if (mpfr_cmp(t, tolm) > 0) outside = true;
    }
  // det and the permanent of |M|, over the six permutations.
  static constexpr int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  mpfr_set_si(e, -1, MPFR_RNDN);
  mpfr_set_zero(a, 1);
  for (int s = 0; s < 6; ++s) {
    mpfr_mul(p, mm[0][perm[s][0]], mm[1][perm[s][1]], MPFR_RNDN);
    mpfr_mul(p, p, mm[2][perm[s][2]], MPFR_RNDN);  // exact: 3 * 53 bits
    if (s < 3) {
      mpfr_add(e, e, p, MPFR_RNDN);
    } else {
      mpfr_sub(e, e, p, MPFR_RNDN);
    }
    mpfr_abs(p, p, MPFR_RNDN);
    mpfr_add(a, a, p, MPFR_RNDN);
  }
  mpfr_abs(e, e, MPFR_RNDN);
  mpfr_max(big, big, a, MPFR_RNDN);
  mpfr_mul_d(margin, a, 5.02 * u, MPFR_RNDU);
  mpfr_mul_d(t, e, u, MPFR_RNDU);
  mpfr_add(margin, margin, t, MPFR_RNDU);
  mpfr_add_d(margin, margin, tiny, MPFR_RNDU);
  mpfr_add(t, e, margin, MPFR_RNDN);
  if (!(mpfr_cmp(t, tolm) <= 0)) inside = false;
  mpfr_sub(t, e, margin, MPFR_RNDN);
  if (mpfr_cmp(t, tolm) > 0) outside = true;
  if (std::isnan(tol)) return {false, true};  // every comparison with NaN fails: must reject
  // The bounds above assume no overflow in the check's products and sums; near T's largest
  // values (only reachable with a huge tol) they say nothing about acceptance.
  if (mpfr_cmp_d(big, static_cast<double>(std::numeric_limits<T>::max()) / 16) > 0) inside = false;
  return {inside, outside};
}

// Exact | sum v_i^2 - 1 | as a double (rounded up), for n components.
template <class T>
double exact_norm2_error(const T* v, int n) {
  mp s(exact_prec), p(exact_prec), x(64);
  mpfr_set_si(s, -1, MPFR_RNDN);
  for (int i = 0; i < n; ++i) {
    rotkit_test::set_exact(x, v[i]);
    mpfr_sqr(p, x, MPFR_RNDN);
    mpfr_add(s, s, p, MPFR_RNDN);
  }
  mpfr_abs(s, s, MPFR_RNDN);
  return mpfr_get_d(s, MPFR_RNDU);
}

// Exact sum v_i^2 as a double (rounded up).
template <class T>
double exact_norm2(const T* v, int n) {
  mp s(exact_prec), p(exact_prec), x(64);
  mpfr_set_zero(s, 1);
  for (int i = 0; i < n; ++i) {
    rotkit_test::set_exact(x, v[i]);
    mpfr_sqr(p, x, MPFR_RNDN);
    mpfr_add(s, s, p, MPFR_RNDN);
  }
  return mpfr_get_d(s, MPFR_RNDU);
}

template <class T>
bool is_rotation_default(const mat3<T>& m) {
  return rotkit::is_rotation(m, rotkit::default_tolerance<T>);
}

template <class T>
bool matrix_finite(const mat3<T>& m) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!std::isfinite(m(i, j))) return false;
  return true;
}

// ---- decoding ------------------------------------------------------------------------------

enum class mode : unsigned { raw, moderate, near_rotation };

template <class T>
T value(rotkit_fuzz::reader& in, mode md) {
  return rotkit_fuzz::decode<T>(
      in, md == mode::raw ? rotkit_fuzz::decode_mode::raw : rotkit_fuzz::decode_mode::moderate, T(1));
}

// A perturbation of a few to a few thousand epsilon: signed byte * eps * 2^(0..11).
template <class T>
T perturbation(rotkit_fuzz::reader& in) {
  const auto b = static_cast<std::int8_t>(in.byte());
  const int shift = in.byte() % 12;
  return static_cast<T>(b) * std::numeric_limits<T>::epsilon() * static_cast<T>(std::ldexp(1.0, shift));
}

// A unit quaternion (in double, rounded to T) from four moderate values.
template <class T>
void unit_quaternion(rotkit_fuzz::reader& in, double (&q)[4]) {
  double n = 0;
  for (double& c : q) {
    c = static_cast<double>(rotkit_fuzz::decode<T>(in, rotkit_fuzz::decode_mode::moderate, T(1)));
    n += c * c;
  }
  if (!(n > 0) || !std::isfinite(n)) {
    q[0] = 1;
    q[1] = q[2] = q[3] = 0;
    return;
  }
  n = std::sqrt(n);
  for (double& c : q) c /= n;
}

template <class T>
mat3<T> input_matrix(rotkit_fuzz::reader& in, mode md) {
  mat3<T> m{};
  if (md != mode::near_rotation) {
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = value<T>(in, md);
    return m;
  }
  double q[4];
  unit_quaternion<T>(in, q);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m(i, j) = static_cast<T>(r[i][j]) + perturbation<T>(in);
  return m;
}

template <class T>
void input_quaternion(rotkit_fuzz::reader& in, mode md, T (&c)[4]) {
  if (md != mode::near_rotation) {
    for (T& v : c) v = value<T>(in, md);
    return;
  }
  double q[4];
  unit_quaternion<T>(in, q);
  for (int i = 0; i < 4; ++i) c[i] = static_cast<T>(q[i]) + perturbation<T>(in);
}

template <class T>
T input_tolerance(rotkit_fuzz::reader& in, mode md) {
  // near_rotation: a few to a few thousand epsilon, negative ones included (nothing passes).
  return md == mode::near_rotation ? perturbation<T>(in) : value<T>(in, md);
}

// ---- the invariants of the results ---------------------------------------------------------

template <class T>
void check_unit_quaternion(const rotkit::quaternion<T>& q, const char* rule) {
  const T c[4] = {q.w(), q.x(), q.y(), q.z()};
  require<T>(all_finite(c, 4), rule);
  require<T>(exact_norm2_error(c, 4) <= static_cast<double>(rotkit::default_tolerance<T>), rule);
  require<T>(is_rotation_default(q.matrix()), "quaternion::matrix() of a valid quaternion is not a rotation");
}

template <class T, class U>
void check_axis_angle(const rotkit::axis_angle<T, U>& r, const char* rule) {
  const T n[3] = {r.axis()[0], r.axis()[1], r.axis()[2]};
  require<T>(all_finite(n, 3) && std::isfinite(r.angle().value()), rule);
  require<T>(exact_norm2_error(n, 3) <= static_cast<double>(rotkit::default_tolerance<T>), rule);
  require<T>(is_rotation_default(r.matrix()), "axis_angle::matrix() of a valid axis_angle is not a rotation");
}

template <class E>
void check_euler(const E& e) {
  using T = typename E::value_type;
  require<T>(std::isfinite(e.first().value()) && std::isfinite(e.second().value()) && std::isfinite(e.third().value()),
             "euler angles not finite");
  require<T>(is_rotation_default(e.matrix()), "euler::matrix() of valid angles is not a rotation");
}

// ---- the constructors ----------------------------------------------------------------------

template <class T>
void fuzz_from_matrix(rotkit_fuzz::reader& in, mode md, bool custom_tol) {
  const mat3<T> m = input_matrix<T>(in, md);
  const T tol = custom_tol ? input_tolerance<T>(in, md) : rotkit::default_tolerance<T>;
  T rec[10];
  for (std::size_t k = 0; k < 9; ++k) rec[k] = m(k / 3, k % 3);
  rec[9] = tol;
  record("rotation3::try_from_matrix(m, tol) [m row-major, tol]", rec, 10);
  const std::optional<rotkit::rotation3<T>> r =
      custom_tol ? rotkit::rotation3<T>::try_make(m, tol) : rotkit::rotation3<T>::try_make(m);
  if (!matrix_finite(m)) {
    require<T>(!r, "accepted a matrix with a non-finite entry");
    return;
  }
  const rotation_verdict<T> v = exact_rotation_verdict(m, tol);
  if (r) {
    for (std::size_t k = 0; k < 9; ++k)
      require<T>(bits_of(r->matrix()(k / 3, k % 3)) == bits_of(m(k / 3, k % 3)),
                 "stored matrix differs from the input");
    require<T>(!v.clearly_outside, "accepted a matrix that is clearly not a rotation within tol (exact check)");
    require<T>(rotkit::is_rotation(r->matrix(), tol), "result fails is_rotation(matrix, tol)");
  } else {
    require<T>(!v.clearly_inside, "rejected a matrix that is clearly a rotation within tol (exact check)");
  }
}

template <class T>
void fuzz_quaternion_try_make(rotkit_fuzz::reader& in, mode md, bool custom_tol) {
  T c[4];
  input_quaternion<T>(in, md, c);
  const T tol = custom_tol ? input_tolerance<T>(in, md) : rotkit::default_tolerance<T>;
  const T rec[5] = {c[0], c[1], c[2], c[3], tol};
  record("quaternion::try_make(w, x, y, z, tol)", rec, 5);
  const auto q = custom_tol ? rotkit::quaternion<T>::try_make(c[0], c[1], c[2], c[3], tol)
                            : rotkit::quaternion<T>::try_make(c[0], c[1], c[2], c[3]);
  if (!all_finite(c, 4)) {
    require<T>(!q, "accepted non-finite components");
    return;
  }
  // |q|^2 in T: (w w + x x) + (y y + z z), |computed - exact| <= gamma_3 |q|^2; then minus 1
  // (exact near 1 by Sterbenz, else one more rounding) and abs; underflow: 4 subnormals.
  const double u = std::ldexp(1.0, -digits<T>());
  const double err = exact_norm2_error(c, 4);
  const double margin =
      3.01 * u * exact_norm2(c, 4) + u * err + 8.0 * static_cast<double>(std::numeric_limits<T>::denorm_min());
  const auto tol_d = static_cast<double>(tol);
  const bool zero = c[0] == T(0) && c[1] == T(0) && c[2] == T(0) && c[3] == T(0);
  if (q) {
    require<T>(!zero, "accepted the zero quaternion");
    require<T>(bits_of(q->w()) == bits_of(c[0]) && bits_of(q->x()) == bits_of(c[1]) &&
                   bits_of(q->y()) == bits_of(c[2]) && bits_of(q->z()) == bits_of(c[3]),
               "try_make changed the components");
    require<T>(!(err - margin > tol_d), "accepted a quaternion clearly not unit within tol (exact check)");
  } else {
    require<T>(zero || !(err + margin <= tol_d), "rejected a quaternion clearly unit within tol (exact check)");
  }
}

template <class T>
void fuzz_from_unnormalized(rotkit_fuzz::reader& in, mode md) {
  T c[4];
  input_quaternion<T>(in, md, c);
  record("quaternion::try_from_unnormalized(w, x, y, z)", c, 4);
  const auto q = rotkit::quaternion<T>::try_from_unnormalized(c[0], c[1], c[2], c[3]);
  const bool zero = c[0] == T(0) && c[1] == T(0) && c[2] == T(0) && c[3] == T(0);
  require<T>(q.has_value() == (all_finite(c, 4) && !zero), "empty exactly for zero or non-finite input: not so");
  if (!q) return;
  check_unit_quaternion(*q, "try_from_unnormalized result is not unit within default_tolerance");
  const T out[4] = {q->w(), q->x(), q->y(), q->z()};
  for (int i = 0; i < 4; ++i)
    require<T>(std::signbit(out[i]) == std::signbit(c[i]), "try_from_unnormalized changed a component's sign");
}

template <class T, class U>
void fuzz_axis_angle(rotkit_fuzz::reader& in, mode md) {
  const T v[4] = {value<T>(in, md), value<T>(in, md), value<T>(in, md), value<T>(in, md)};
  record("axis_angle::try_make({x, y, z}, angle)", v, 4);
  const vec3<T> axis{v[0], v[1], v[2]};
  const auto r = rotkit::axis_angle<T, U>::try_make(axis, rotkit::angle<T, U>{v[3]});
  const bool zero = v[0] == T(0) && v[1] == T(0) && v[2] == T(0);
  require<T>(r.has_value() == (all_finite(v, 4) && !zero), "empty exactly for zero/non-finite axis or angle: not so");
  if (!r) return;
  require<T>(bits_of(r->angle().value()) == bits_of(v[3]), "try_make changed the angle");
  check_axis_angle(*r, "axis_angle axis is not unit within default_tolerance");
  int nonzero = 0;
  for (int i = 0; i < 3; ++i) {
    require<T>(std::signbit(r->axis()[static_cast<std::size_t>(i)]) == std::signbit(v[i]),
               "axis component changed sign");
    nonzero += v[i] != T(0) ? 1 : 0;
  }
  // "A unit vector with one non-zero component is kept exactly" (axis_angle.hpp); scaling by a
  // power of two is exact, so any +-2^k e_i must give exactly +-e_i. (Other single-component
  // axes, e.g. 1.5 e_x, may come back 1 ULP below 1: allowed, within the unit tolerance.)
  if (nonzero == 1)
    for (int i = 0; i < 3; ++i) {
      int ex = 0;
      if (v[i] != T(0) && std::frexp(v[i], &ex) == (v[i] < T(0) ? T(-0.5) : T(0.5)))
        require<T>(std::abs(r->axis()[static_cast<std::size_t>(i)]) == T(1),
                   "a principal axis 2^k e_i is not kept exactly");
    }
}

template <class E>
void fuzz_euler(rotkit_fuzz::reader& in, mode md, const char* name) {
  using T = typename E::value_type;
  using A = typename E::angle_type;
  const T v[3] = {value<T>(in, md), value<T>(in, md), value<T>(in, md)};
  record(name, v, 3);
  const std::optional<E> e = E::try_make(A{v[0]}, A{v[1]}, A{v[2]});
  require<T>(e.has_value() == all_finite(v, 3), "empty exactly for a non-finite angle: not so");
  if (!e) return;
  require<T>(bits_of(e->first().value()) == bits_of(v[0]) && bits_of(e->second().value()) == bits_of(v[1]) &&
                 bits_of(e->third().value()) == bits_of(v[2]),
             "try_make changed an angle");
  check_euler(*e);
}

template <class T>
void fuzz_nearest(rotkit_fuzz::reader& in, mode md) {
  const mat3<T> m = input_matrix<T>(in, md);
  T rec[9];
  for (std::size_t k = 0; k < 9; ++k) rec[k] = m(k / 3, k % 3);
  record("try_nearest_rotation(m) [row-major]", rec, 9);
  const auto r = rotkit::try_nearest_rotation(m);
  require<T>(r.has_value() == matrix_finite(m), "empty exactly for a non-finite entry: not so");
  if (!r) return;
  require<T>(matrix_finite(r->matrix()), "nearest rotation has a non-finite entry");
  const T err = rotkit::orthonormality_error(r->matrix());
  static T worst = T(0);
  if (err > worst) {
    worst = err;
    if (rotkit_fuzz::verbose())
      std::fprintf(stderr, "rotkit_fuzz_try_construct: max nearest_rotation<%s> orthonormality error %.3f eps\n",
                   type_name<T>(), static_cast<double>(err / std::numeric_limits<T>::epsilon()));
  }
  require<T>(is_rotation_default(r->matrix()), "nearest rotation is not a rotation within default_tolerance");
}

// try_rotation_cast: the To invariants.
template <class T>
void check_cast_result(const rotkit::rotation3<T>& r, bool) {
  require<T>(is_rotation_default(r.matrix()), "try_rotation_cast<rotation3>: not a rotation within default_tolerance");
}
template <class T>
void check_cast_result(const rotkit::quaternion<T>& q, bool canonical) {
  check_unit_quaternion(q, "try_rotation_cast<quaternion>: not unit within default_tolerance");
  if (canonical) require<T>(q.w() >= T(0), "try_rotation_cast<quaternion>: not canonical (w < 0)");
}
template <class T>
void check_cast_result(const rotkit::axis_angle<T>& r, bool canonical) {
  check_axis_angle(r, "try_rotation_cast<axis_angle>: axis not unit within default_tolerance");
  if (!canonical) return;
  const T pi = static_cast<T>(3.14159265358979323846);  // RN(pi) in T (RN in double, then T)
  require<T>(r.angle().value() >= T(0) && r.angle().value() <= pi,
             "try_rotation_cast<axis_angle>: angle not in [0, pi]");
}
template <class T>
void check_cast_result(const rotkit::yaw_pitch_roll<T>& e, bool canonical) {
  check_euler(e);
  if (!canonical) return;
  const T pi = static_cast<T>(3.14159265358979323846);
  const T half_pi = static_cast<T>(1.57079632679489661923);
  require<T>(std::abs(e.first().value()) <= pi && std::abs(e.third().value()) <= pi,
             "try_rotation_cast<yaw_pitch_roll>: outer angle outside [-pi, pi]");
  require<T>(std::abs(e.second().value()) <= half_pi, "try_rotation_cast<yaw_pitch_roll>: pitch outside [-pi/2, pi/2]");
}

template <class To, class From>
void cast_to(const From& from, bool valid) {
  using TT = typename To::value_type;
  const std::optional<To> r = rotkit::try_rotation_cast<To>(from);
  require<TT>(r.has_value() == valid, "try_rotation_cast: empty exactly when the source is invalid: not so");
  if (!r) return;
  if constexpr (std::is_same_v<To, From>) {
    // "Same type: returned unchanged" (rotation_cast.hpp): no canonical form, no range reduction.
    require<TT>(*r == from, "try_rotation_cast<same type>: not returned unchanged");
  } else if constexpr (rotkit::detail::kind_v<To> == rotkit::detail::kind_v<From>) {
    // Same representation, other value type or unit: converted component by component (rounded
    // once), not canonicalised, so only the representation's invariant holds.
    check_cast_result(*r, false);
  } else {
    check_cast_result(*r, true);  // a representation change: canonical form and output ranges
  }
}

template <class From>
void cast_all(const From& from, bool valid, unsigned target) {
  using T = rotkit::detail::source_value_type_t<From>;
  using O = std::conditional_t<std::is_same_v<T, float>, double, float>;
  switch (target % 6) {
    case 0: cast_to<rotkit::rotation3<T>>(from, valid); break;
    case 1: cast_to<rotkit::quaternion<T>>(from, valid); break;
    case 2: cast_to<rotkit::axis_angle<T>>(from, valid); break;
    case 3: cast_to<rotkit::yaw_pitch_roll<T>>(from, valid); break;
    case 4: cast_to<rotkit::rotation3<O>>(from, valid); break;
    default: cast_to<rotkit::quaternion<O>>(from, valid); break;
  }
}

template <class T>
void fuzz_cast(rotkit_fuzz::reader& in, mode md, unsigned variant) {
  const unsigned target = in.byte();
  switch (variant) {
    case 0: {  // a mat3 (valid when it is a rotation within default_tolerance)
      const mat3<T> m = input_matrix<T>(in, md);
      T rec[9];
      for (std::size_t k = 0; k < 9; ++k) rec[k] = m(k / 3, k % 3);
      record("try_rotation_cast<To>(mat3) [row-major]", rec, 9);
      cast_all(m, matrix_finite(m) && is_rotation_default(m), target);
      // The same matrix as a rotation3 (from_matrix: poisoned at run time when it is not one).
      const rotkit::rotation3<T> r = rotkit::rotation3<T>{m};
      cast_all(r, matrix_finite(m) && is_rotation_default(m), target + 1);
      break;
    }
    case 1: {  // the checked quaternion constructor (poisoned at run time for bad components)
      T c[4];
      input_quaternion<T>(in, md, c);
      record("try_rotation_cast<To>(quaternion{w, x, y, z})", c, 4);
      const rotkit::quaternion<T> q{c[0], c[1], c[2], c[3]};
      cast_all(q, !rotkit::detail::is_poisoned(q), target);
      break;
    }
    case 2: {  // axis_angle in degrees
      const T v[4] = {value<T>(in, md), value<T>(in, md), value<T>(in, md), value<T>(in, md)};
      record("try_rotation_cast<To>(axis_angle<T, degree>{{x, y, z}, angle})", v, 4);
      const rotkit::axis_angle<T, rotkit::degree> r{vec3<T>{v[0], v[1], v[2]}, rotkit::degrees<T>{v[3]}};
      const bool zero = v[0] == T(0) && v[1] == T(0) && v[2] == T(0);
      cast_all(r, all_finite(v, 4) && !zero, target);
      break;
    }
    default: {  // Euler angles, yaw_pitch_roll in radians
      const T v[3] = {value<T>(in, md), value<T>(in, md), value<T>(in, md)};
      record("try_rotation_cast<To>(yaw_pitch_roll<T>{a1, a2, a3})", v, 3);
      const rotkit::yaw_pitch_roll<T> e{rotkit::radians<T>{v[0]}, rotkit::radians<T>{v[1]}, rotkit::radians<T>{v[2]}};
      cast_all(e, all_finite(v, 3), target);
      break;
    }
  }
}

template <class T>
void run(rotkit_fuzz::reader& in, unsigned what, mode md, unsigned variant) {
  switch (what) {
    case 0: fuzz_from_matrix<T>(in, md, false); break;
    case 1: fuzz_from_matrix<T>(in, md, true); break;
    case 2: fuzz_quaternion_try_make<T>(in, md, (variant & 1u) != 0); break;
    case 3: fuzz_from_unnormalized<T>(in, md); break;
    case 4:
      if ((variant & 1u) != 0) {
        fuzz_axis_angle<T, rotkit::degree>(in, md);
      } else {
        fuzz_axis_angle<T, rotkit::radian>(in, md);
      }
      break;
    case 5:
      if ((variant & 1u) != 0) {
        fuzz_euler<
            rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::extrinsic, T, rotkit::degree>>(
            in, md, "euler<z, x, z, extrinsic, T, degree>::try_make");
      } else {
        fuzz_euler<rotkit::yaw_pitch_roll<T>>(in, md, "yaw_pitch_roll<T>::try_make");
      }
      break;
    case 6: fuzz_nearest<T>(in, md); break;
    default: fuzz_cast<T>(in, md, variant); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rotkit_fuzz::reader in(data, size);
  const unsigned sel = in.byte();
  const unsigned what = (sel >> 1) & 7u;
  const auto md = static_cast<mode>(((sel >> 4) & 3u) % 3u);
  const unsigned variant = (sel >> 6) & 3u;
  if ((sel & 1u) != 0) {
    run<double>(in, what, md, variant);
  } else {
    run<float>(in, what, md, variant);
  }
  return 0;
}
