// rotkit/quaternion.hpp — unit quaternions (Hamilton convention), quaternion<T>.
//
//   using namespace rotkit::literals;
//   constexpr rotkit::quaternion<double> q{0.5, 0.5, 0.5, 0.5};     // w first: 120 deg about (1,1,1)
//   static_assert(q * rotkit::vec3<double>{1, 0, 0} == rotkit::vec3<double>{0, 1, 0});
//   static_assert(q.matrix() == rotkit::mat3<double>{0, 0, 1, 1, 0, 0, 0, 1, 0});
//   static_assert(rotkit::same_rotation(q, -q) && q != -q);       // the double cover
//   // rotkit::quaternion<double>{1, 1, 0, 0} in a constant expression does not compile:
//   // "quaternion_error_components_are_not_unit_norm_use_from_unnormalized"
//
// Conventions (docs/conventions.md, "Rotation representations"):
//   * q = w + x i + y j + z k with i^2 = j^2 = k^2 = ijk = -1 (Hamilton; not JPL's ijk = +1).
//   * Components are given, stored and returned w first: quaternion<T>{w, x, y, z}, wxyz().
//     (Eigen's Quaterniond(w, x, y, z) is w first too, but it STORES x, y, z, w: coeffs() and
//     Map<Quaterniond> are x first. GLM's dquat(w, x, y, z) likewise stores x, y, z, w.)
//   * Active rotation of column vectors, p' = q p q*, and q.matrix() is the rotation3 matrix of
//     the same rotation, so products agree: (q1 * q2).matrix() == q1.matrix() * q2.matrix()
//     (to rounding), and (q1 * q2) * p == q1 * (q2 * p). q and -q are the same rotation.
//
// Invariant: a quaternion is unit, |q|^2 = 1 within default_tolerance<T> (64 epsilon), at the
// moment it is made: checked constructor, normalising factories, conversions, slerp and nlerp
// (for every finite t) all guarantee it; a product adds a few roundings (renormalise long chains with normalized()).
// The one exception is the documented poisoned state: a checked constructor or factory that
// receives bad components at RUN TIME returns a quaternion whose four components are NaN. Every
// check rejects it, try_rotation_cast refuses it, and it cannot arise in a constant expression
// (there bad input is a compile error naming the problem). Use try_make / try_from_unnormalized
// to get an empty std::optional instead.
#ifndef ROTKIT_QUATERNION_HPP
#define ROTKIT_QUATERNION_HPP

#include "config.hpp"

#include <limits>
#include <optional>

#include "checks.hpp"
#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "math/atan.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

// Reaching one of these in a constant expression is the compile error; the name is the message.
inline void quaternion_error_components_are_not_finite() noexcept {}
inline void quaternion_error_components_are_all_zero() noexcept {}
inline void quaternion_error_components_are_not_unit_norm_use_from_unnormalized() noexcept {}
inline void slerp_error_parameter_t_is_not_finite() noexcept {}
inline void slerp_error_end_is_not_finite() noexcept {}

enum class quaternion_defect { none, non_finite, zero, not_unit };

template <class B>
constexpr B max_of(B a, B b) noexcept {
  return a > b ? a : b;
}

template <class T>
constexpr quaternion_defect classify_quaternion(T w, T x, T y, T z, T tol) noexcept {
  // The largest magnitude, as bits (ordered like the magnitudes; NaN above Inf above finite):
  // it is non-finite iff a component is, 0 iff all are (+-0).
  const bits_t<T> big =
      max_of(max_of(magnitude_bits(w), magnitude_bits(x)), max_of(magnitude_bits(y), magnitude_bits(z)));
  if (big >= exponent_mask<T>) return quaternion_defect::non_finite;
  if (big == 0) return quaternion_defect::zero;
  // No spurious overflow: a component above 2 in magnitude makes the computed |q|^2 >= 4 (its
  // square rounds to >= 4, the other terms are >= 0), so |n2 - 1| >= 3 and the answer is
  // "not unit" for every tol < 3 (and NaN): decided here, before any square is formed. For tol
  // >= 3 the squares are formed as below (such a tolerance accepts |q|^2 up to 4; a component
  // beyond 2^511 (double) / 2^63 (float) may then overflow, as the formula itself does).
  if (big > to_bits(T(2)) && !(tol >= T(3))) return quaternion_defect::not_unit;
  // No spurious underflow, same answer: squares of components below sqrt_min<T> are dropped
  // (detail/rsqrt.hpp, (A)-(D)). The two pair sums are 2^(P+3) m-close and n2 is
  // 2^(2P+6) m-close (B): 2^-910 (double), 2^-72 (float), both below 2^-(P+1). So either n2 is
  // bit-identical to the sum of all four squares, or both are at most 2^-(P+1) and |n2 - 1| = 1
  // in both (D): the comparison with tol agrees for every tol.
  // Each square carries one rounding and the sum three: |computed - exact| <= 4u |q|^2.
  const T n2 = (square_unless_negligible(w) + square_unless_negligible(x)) +
               (square_unless_negligible(y) + square_unless_negligible(z));
  if (!(abs(n2 - T(1)) <= tol)) return quaternion_defect::not_unit;
  return quaternion_defect::none;
}

template <class T>
constexpr void report_quaternion_defect(quaternion_defect d) noexcept {
  switch (d) {
    case quaternion_defect::none: break;
    case quaternion_defect::non_finite: quaternion_error_components_are_not_finite(); break;
    case quaternion_defect::zero: quaternion_error_components_are_all_zero(); break;
    case quaternion_defect::not_unit: quaternion_error_components_are_not_unit_norm_use_from_unnormalized(); break;
  }
}

}  // namespace detail

/// quaternion<T>: a unit quaternion w + xi + yj + zk (Hamilton), the rotation p' = q p q*.
///
/// Construction: `quaternion<T>{w, x, y, z}` checks that the components are finite and of unit
/// norm within default_tolerance<T>; it stores them unchanged (no hidden renormalisation, so
/// exact inputs stay exact). Bad components are a compile error in a constant expression (the
/// error names non-finite / all-zero / not-unit-norm) and give the poisoned all-NaN quaternion at
/// run time (see the header comment). For components that are not unit, use from_unnormalized.
template <class T>
class quaternion : public rotation_base<quaternion<T>> {
  static_assert(detail::is_supported_float_v<T>, "rotkit: quaternion<T> needs float or double");

 public:
  using value_type = T;

  /// The identity, {1, 0, 0, 0}.
  constexpr quaternion() noexcept = default;

  /// {w, x, y, z}, w first; checked (see the class comment).
  constexpr quaternion(T w, T x, T y, T z) noexcept : w_(w), x_(x), y_(y), z_(z) {
    const detail::quaternion_defect d = detail::classify_quaternion(w, x, y, z, default_tolerance<T>);
    if (d == detail::quaternion_defect::none) return;
    detail::report_quaternion_defect<T>(d);
    poison();
  }

  /// The run-time form of the checked constructor: empty unless finite and unit within tol.
  [[nodiscard]] static constexpr std::optional<quaternion> try_make(T w, T x, T y, T z,
                                                                    T tol = default_tolerance<T>) noexcept {
    if (detail::classify_quaternion(w, x, y, z, tol) != detail::quaternion_defect::none) return std::nullopt;
    return quaternion{detail::unchecked_t{}, w, x, y, z};
  }

  /// (w, x, y, z) / |(w, x, y, z)|: any finite, non-zero components (scaled by a power of two
  /// first, so huge and tiny inputs neither overflow nor underflow). Zero or non-finite input:
  /// a compile error in a constant expression, the poisoned quaternion at run time.
  [[nodiscard]] static constexpr quaternion from_unnormalized(T w, T x, T y, T z) noexcept {
    const T in[4] = {w, x, y, z};
    T out[4] = {};
    switch (detail::normalize_into(in, out)) {
      case detail::scaled_status::ok: return quaternion{detail::unchecked_t{}, out[0], out[1], out[2], out[3]};
      case detail::scaled_status::zero: detail::quaternion_error_components_are_all_zero(); break;
      case detail::scaled_status::non_finite: detail::quaternion_error_components_are_not_finite(); break;
    }
    return poisoned();
  }

  /// from_unnormalized, or empty for zero or non-finite components.
  [[nodiscard]] static constexpr std::optional<quaternion> try_from_unnormalized(T w, T x, T y, T z) noexcept {
    const T in[4] = {w, x, y, z};
    T out[4] = {};
    if (detail::normalize_into(in, out) != detail::scaled_status::ok) return std::nullopt;
    return quaternion{detail::unchecked_t{}, out[0], out[1], out[2], out[3]};
  }

  [[nodiscard]] constexpr T w() const noexcept { return w_; }
  [[nodiscard]] constexpr T x() const noexcept { return x_; }
  [[nodiscard]] constexpr T y() const noexcept { return y_; }
  [[nodiscard]] constexpr T z() const noexcept { return z_; }
  /// The four components, w first (the storage order).
  [[nodiscard]] constexpr vec<T, 4> wxyz() const noexcept { return {w_, x_, y_, z_}; }
  /// The vector part (x, y, z) = sin(angle/2) * axis.
  [[nodiscard]] constexpr vec3<T> vector_part() const noexcept { return {x_, y_, z_}; }

  /// The rotation matrix (rotation3's convention: p' = M p, rows = rotated frame axes).
  /// Computed with s = 2/|q|^2 (one division) instead of 2, so a quaternion a few roundings off
  /// unit still gives an orthonormal matrix (to first order in |q|^2 - 1), and the quarter-turn
  /// quaternions, e.g. {RN(sqrt(1/2)), 0, 0, RN(sqrt(1/2))} or the same one ulp off, give the
  /// exact 0/+-1 matrices in float and double (static_tests/representations.cpp proves it for
  /// all 24).
  ///
  /// Flags: products below twice the smallest normal are dropped (detail::product_unless_tiny), so
  /// a rotation by a tiny angle (components like 1e-160) raises no spurious FE_UNDERFLOW. The
  /// components are bounded by 1+: only an off-diagonal entry within 2^(P+5) m of zero (2^-964
  /// double, 2^-97 float) can change, by at most 2^-1016 (double) / 2^-120 (float) absolute;
  /// every other entry has the plain formula's bits ((A) in detail/rsqrt.hpp).
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept {
    const T n2 = (detail::square_unless_negligible(w_) + detail::square_unless_negligible(x_)) +
                 (detail::square_unless_negligible(y_) + detail::square_unless_negligible(z_));
    const T s = T(2) / n2;
    const T xx = detail::square_unless_negligible(x_), yy = detail::square_unless_negligible(y_),
            zz = detail::square_unless_negligible(z_);
    const T xy = detail::product_unless_tiny(x_, y_), xz = detail::product_unless_tiny(x_, z_),
            yz = detail::product_unless_tiny(y_, z_);
    const T wx = detail::product_unless_tiny(w_, x_), wy = detail::product_unless_tiny(w_, y_),
            wz = detail::product_unless_tiny(w_, z_);
    const auto sm = [s](T v) { return detail::product_unless_tiny(s, v); };
    return {T(1) - sm(yy + zz), sm(xy - wz), sm(xz + wy), sm(xy + wz),       T(1) - sm(xx + zz),
            sm(yz - wx),        sm(xz - wy), sm(yz + wx), T(1) - sm(xx + yy)};
  }
  // row(i), col(i), transpose(), ==, !=: rotation_base.

  /// The conjugate (w, -x, -y, -z): the inverse rotation (exact, no arithmetic).
  [[nodiscard]] constexpr quaternion conjugate() const noexcept {
    return quaternion{detail::unchecked_t{}, w_, -x_, -y_, -z_};
  }
  /// The inverse rotation: conjugate(); transpose() returns the same.
  [[nodiscard]] constexpr quaternion inverse() const noexcept { return conjugate(); }

  /// -q: the same rotation, the other sheet of the double cover (exact).
  constexpr quaternion operator-() const noexcept { return quaternion{detail::unchecked_t{}, -w_, -x_, -y_, -z_}; }

  /// q / |q|: restores |q| = 1 to rounding after long chains of products. NaN stays NaN.
  [[nodiscard]] constexpr quaternion normalized() const noexcept {
    const T in[4] = {w_, x_, y_, z_};
    T out[4] = {};
    if (detail::normalize_into(in, out) != detail::scaled_status::ok) return poisoned();
    return quaternion{detail::unchecked_t{}, out[0], out[1], out[2], out[3]};
  }

  /// The representative with w > 0, or, for w = 0 (half turns), whose first non-zero component
  /// is positive; zeros are +0. rotation_cast to quaternion returns this form.
  /// A poisoned quaternion stays poisoned, with no floating-point exception (the components are
  /// tested on their bits first: an ordered comparison with NaN would raise FE_INVALID).
  [[nodiscard]] constexpr quaternion canonical() const noexcept {
    if (detail::is_nan(w_) || detail::is_nan(x_) || detail::is_nan(y_) || detail::is_nan(z_)) return poisoned();
    bool flip = w_ < T(0);
    if (detail::exactly_equal(w_, T(0)))
      flip = x_ < T(0) ||
             (detail::exactly_equal(x_, T(0)) && (y_ < T(0) || (detail::exactly_equal(y_, T(0)) && z_ < T(0))));
    const T s = flip ? T(-1) : T(1);
    return quaternion{detail::unchecked_t{}, ROTKIT_MUL(s, w_) + T(0), ROTKIT_MUL(s, x_) + T(0),
                      ROTKIT_MUL(s, y_) + T(0), ROTKIT_MUL(s, z_) + T(0)};
  }

  /// p' = q p q*, as p + 2 (w c + u x c) with u = (x, y, z) and c = u x p (18 multiplications;
  /// assumes |q| = 1, like Eigen's and GLM's).
  /// Flags: the products go through detail::product_unless_tiny (dropped below twice the
  /// smallest normal m), so a tiny vector part raises no spurious FE_UNDERFLOW (u x c is then
  /// of order |u|^2 |p|). A result component changes by at most 16 m (2^-1018 double, 2^-122
  /// float) absolute, below the formula's own rounding error for every |p| >= 2^-960 (double) /
  /// 2^-94 (float); the bits are the plain formula's wherever no product is that small.
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept {
    const T w = w_, x = x_, y = y_, z = z_;
    const auto m = [](T a, T b) { return detail::product_unless_tiny(a, b); };
    const T cx = m(y, p[2]) - m(z, p[1]), cy = m(z, p[0]) - m(x, p[2]), cz = m(x, p[1]) - m(y, p[0]);
    const T vx = m(y, cz) - m(z, cy), vy = m(z, cx) - m(x, cz), vz = m(x, cy) - m(y, cx);
    return {p[0] + ROTKIT_MUL(T(2), m(w, cx) + vx), p[1] + ROTKIT_MUL(T(2), m(w, cy) + vy),
            p[2] + ROTKIT_MUL(T(2), m(w, cz) + vz)};
  }

  /// Composition, the Hamilton product: (a * b) p = a (b p), and (a * b).matrix() equals
  /// a.matrix() * b.matrix() to rounding.
  /// Flags: products below twice the smallest normal are dropped (detail::product_unless_tiny):
  /// no spurious FE_UNDERFLOW for rotations by tiny angles; a component changes by at most 8 m
  /// absolute, and only where it is within 2^(P+6) m of zero (the bits are the plain formula's
  /// elsewhere).
  constexpr quaternion operator*(const quaternion& b) const noexcept {
    const T aw = w_, ax = x_, ay = y_, az = z_, bw = b.w_, bx = b.x_, by = b.y_, bz = b.z_;
    const auto m = [](T u, T v) { return detail::product_unless_tiny(u, v); };
    return quaternion{detail::unchecked_t{}, m(aw, bw) - m(ax, bx) - m(ay, by) - m(az, bz),
                      m(aw, bx) + m(ax, bw) + m(ay, bz) - m(az, by), m(aw, by) + m(ay, bw) + m(az, bx) - m(ax, bz),
                      m(aw, bz) + m(az, bw) + m(ax, by) - m(ay, bx)};
  }

 private:
  friend struct detail::access;
  constexpr quaternion(detail::unchecked_t, T w, T x, T y, T z) noexcept : w_(w), x_(x), y_(y), z_(z) {}
  static constexpr quaternion poisoned() noexcept {
    const T n = detail::quiet_nan<T>();
    return quaternion{detail::unchecked_t{}, n, n, n, n};
  }
  // == (rotation_base): exact equality of the four components. q and -q are different
  // quaternions but the same rotation: compare rotations with same_rotation.
  constexpr bool stored_equal(const quaternion& b) const noexcept { return wxyz() == b.wxyz(); }
  constexpr void poison() noexcept { w_ = x_ = y_ = z_ = detail::quiet_nan<T>(); }

  T w_{1};
  T x_{0};
  T y_{0};
  T z_{0};
};

namespace detail {

template <class T>
constexpr bool is_poisoned(const quaternion<T>& q) noexcept {
  return !is_finite(q.w()) || !is_finite(q.x()) || !is_finite(q.y()) || !is_finite(q.z());
}

// Shepperd's method (S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control
// 1(3), 1978): of t_w = 4w^2 = 1 + tr, t_x = 4x^2 = 1 + 2 m00 - tr, t_y, t_z, take the largest
// (>= 1, since they sum to 4), get that component from a square root and the other three from
// sums or differences of symmetric off-diagonal pairs divided by it. Every quantity is then well
// conditioned: no cancellation near the identity or near half turns. Row k of the table below is
// 4 q_k (w, x, y, z); the quaternion is row_k * h with h = 1 / (2 sqrt(t_k)) (math::sqrt: the
// instruction at run time, the same correctly rounded value at compile time; one division).
// The row is chosen by an integer index and the sign (w >= 0, canonical) is folded into h, so
// there are no data-dependent branches but the rare w = 0 one: on random input, branches would be
// mispredicted and serialise the square roots of successive calls. Ties go to the lower index
// (w, x, y, z). For the quarter turns every t and entry is in {0, +-1, +-2, 4}, the components come
// out as 0, 1/2, 1 or 2 RN(1/(2 RN(sqrt 2))) (one ulp below RN(sqrt(1/2))) in equal pairs, and
// matrix() maps them back to the exact matrix. Precondition: m is a rotation.
template <class T>
constexpr quaternion<T> quaternion_from_rotation_matrix(const mat3<T>& m) noexcept {
  const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
  const T tr = (m00 + m11) + m22;
  const T s1 = m(2, 1) - m(1, 2), s2 = m(0, 2) - m(2, 0), s3 = m(1, 0) - m(0, 1);
  const T p1 = m(0, 1) + m(1, 0), p2 = m(0, 2) + m(2, 0), p3 = m(1, 2) + m(2, 1);
  const T t0 = T(1) + tr;
  const T t1 = (T(1) + m00) - (m11 + m22);
  const T t2 = (T(1) + m11) - (m00 + m22);
  const T t3 = (T(1) + m22) - (m00 + m11);
  const T rows[4][4] = {{t0, s1, s2, s3}, {s1, t1, p1, p2}, {s2, p1, t2, p3}, {s3, p2, p3, t3}};
  const int d01 = static_cast<int>(t1 > t0);
  const int d23 = static_cast<int>(t3 > t2);
  const T v01 = t1 > t0 ? t1 : t0;
  const T v23 = t3 > t2 ? t3 : t2;
  const int c = static_cast<int>(v23 > v01);
  const auto& row = rows[c * (2 + d23) + (1 - c) * d01];
  const T t = c != 0 ? v23 : v01;
  // w = row[0] * h: give h the sign of row[0], so that w >= 0
  const T half = from_bits<T>(static_cast<bits_t<T>>(to_bits(T(0.5)) | (to_bits(row[0]) & sign_mask<T>)));
  const T h = half / math::sqrt(t);
  quaternion<T> q =
      access::unchecked(ROTKIT_MUL(row[0], h), ROTKIT_MUL(row[1], h), ROTKIT_MUL(row[2], h), ROTKIT_MUL(row[3], h));
  // Shepperd's formula passes the matrix's own defect on to |q|: a matrix accepted at the edge of
  // default_tolerance (orthonormality and det within 64 eps) can give |q|^2 - 1 = -67.5 eps
  // (double; fuzz/findings/try_construct-quaternion-not-unit-*). For a matrix within a few
  // ulps of a rotation |q|^2 - 1 stays within a few eps (4 roundings in the norm, about 3 in each
  // component), so q is kept bit for bit below 8 eps — exact quarter turns stay exact — and
  // renormalised above it, which restores |q|^2 = 1 to about 3 eps.
  // Either way the result satisfies the unit invariant with an eightfold margin.
  // Squares below the smallest normal are dropped (no spurious FE_UNDERFLOW for tiny angles); n2 is
  // only used as |n2 - 1|, which keeps its bits (detail/rsqrt.hpp (A)-(D), as in
  // classify_quaternion).
  const T n2 = (square_unless_negligible(q.w()) + square_unless_negligible(q.x())) +
               (square_unless_negligible(q.y()) + square_unless_negligible(q.z()));
  if (!(abs(n2 - T(1)) <= T(8) * std::numeric_limits<T>::epsilon())) q = q.normalized();
  return exactly_equal(row[0], T(0)) ? q.canonical() : q;  // a half turn: the first non-zero component positive
}

}  // namespace detail

// same_rotation (the double cover: q and -q are the same rotation): rotation_base.hpp.

/// The 4D dot product w1 w2 + x1 x2 + y1 y2 + z1 z2 = cos(half the angle between the rotations)
/// up to the sign of the double cover.
template <class T>
[[nodiscard]] constexpr T dot(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return dot(a.wxyz(), b.wxyz());
}

namespace detail {

// slerp and nlerp check their three inputs the same way: a non-finite t or a non-finite
// (poisoned) end is a compile error in a constant expression and the poisoned quaternion at run
// time. The checks are on the bits (is_finite), so they raise no floating-point exception.
template <class T>
constexpr bool interpolation_inputs_ok(const quaternion<T>& a, const quaternion<T>& b, T t) noexcept {
  if (!is_finite(t)) {
    slerp_error_parameter_t_is_not_finite();
    return false;
  }
  if (is_poisoned(a) || is_poisoned(b)) {
    slerp_error_end_is_not_finite();
    return false;
  }
  return true;
}

// The ends as 4-vectors, b negated if needed so that it lies on a's side (the shorter arc). The
// sign test uses dot_unless_tiny: no spurious FE_UNDERFLOW from tiny components, and the
// same decision as the plain dot product unless |a . b| < 2^-1018 (double) / 2^-122 (float),
// where both arcs are a quarter circle to within that amount.
template <class T>
struct interpolation_ends {
  T p[4];
  T q[4];
};
template <class T>
constexpr interpolation_ends<T> shorter_arc_ends(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  interpolation_ends<T> e{{a.w(), a.x(), a.y(), a.z()}, {b.w(), b.x(), b.y(), b.z()}};
  if (dot_unless_tiny(e.p, e.q) < T(0))
    for (T& c : e.q) c = -c;
  return e;
}

// v / |v| as a quaternion (normalize_into: scaled, so no overflow or underflow), or `fallback`
// when v is exactly zero.
template <class T>
constexpr quaternion<T> normalized_or(const T (&v)[4], const quaternion<T>& fallback) noexcept {
  T out[4] = {};
  if (normalize_into(v, out) != scaled_status::ok) return fallback;
  return access::unchecked(out[0], out[1], out[2], out[3]);
}

}  // namespace detail

/// Spherical linear interpolation along the shorter arc: slerp(a, b, 0) == a exactly and
/// slerp(a, b, 1) is b or -b (the same rotation); the rotation angle from a grows linearly with
/// t, and t outside [0, 1] extrapolates along the same great circle. Every finite t is supported.
/// The arc angle w = 2 atan2(|a - b|, |a + b|) is accurate for tiny and for large arcs (no acos).
///   * t in [0, 1]: the weights sin((1 - t) w) / sin w and sin(t w) / sin w.
///   * t outside [0, 1]: the angle phi = RN(t w) is formed once and the result is
///     cos(phi) a + sin(phi) e, with e the unit vector of b - a orthogonal to a, normalised: unit
///     to rounding for any finite t (two sin/cos of the same phi; math::sin/cos reduce any
///     finite argument accurately). Its angle from a is t w to within |t w| times a few ulp
///     (the rounding of w, times t: the problem's own condition), mod 2 pi. For |t| >= 2^(emax-1)
///     (t w could overflow) phi is RN((t/4) w): there |t w| ulp exceeds 2 pi, so every angle
///     on the great circle is within that bound.
/// Bounds (tests/interpolation_test.cpp): | |r|^2 - 1 | <= 8 eps for every finite t.
/// Bad input: a non-finite t is the error slerp_error_parameter_t_is_not_finite, a poisoned or
/// non-finite end slerp_error_end_is_not_finite, in a constant expression; the poisoned
/// quaternion at run time, with no floating-point exception raised.
/// Example: `slerp(quaternion<double>{}, q, 0.5)` is the rotation halfway from the identity to q.
template <class T>
[[nodiscard]] constexpr quaternion<T> slerp(const quaternion<T>& a, const quaternion<T>& b, T t) noexcept {
  if (!detail::interpolation_inputs_ok(a, b, t)) return detail::access::poisoned<quaternion<T>>();
  const detail::interpolation_ends<T> e = detail::shorter_arc_ends(a, b);
  T d[4] = {}, s[4] = {};
  for (std::size_t i = 0; i < 4; ++i) {
    d[i] = e.p[i] - e.q[i];
    s[i] = e.p[i] + e.q[i];
  }
  // |d|, |s| scaled (detail::scaled_norm): the bits of sqrt(d . d), sqrt(s . s) where those
  // neither underflow nor overflow, and no spurious FE_UNDERFLOW for tiny arcs.
  const T nd = detail::scaled_norm(d);
  const T ns = detail::scaled_norm(s);
  const T omega = ROTKIT_MUL(T(2), math::atan2(nd, ns));  // in [0, pi/2]: the shorter arc
  const T so = math::sin(omega);
  if (!(so > T(0))) return a;  // omega = 0: the same quaternion (both ends are finite here)
  if (t >= T(0) && t <= T(1)) {
    const T ca = math::sin(ROTKIT_MUL(T(1) - t, omega)) / so;
    // t w below 2 m (a tiny t on a tiny arc): sin(t w) = t w to far below an ulp, and
    // t (w / sin w) gives it without forming the subnormal product t w (no FE_UNDERFLOW).
    const bool tiny_tw = detail::leading_exponent_bound(t) + detail::leading_exponent_bound(omega) <
                         detail::float_format<T>::min_exponent;
    const T cb = tiny_tw ? ROTKIT_MUL(t, omega / so) : math::sin(ROTKIT_MUL(t, omega)) / so;
    // Products below 2 m are dropped (detail::product_unless_tiny): the same bits as the plain
    // products wherever the other term of the sum is >= 2^(P+3) m, and no spurious FE_UNDERFLOW.
    T r[4] = {};
    for (std::size_t i = 0; i < 4; ++i)
      r[i] = detail::product_unless_tiny(e.p[i], ca) + detail::product_unless_tiny(e.q[i], cb);
    return detail::access::unchecked(r[0], r[1], r[2], r[3]);
  }
  // e = (b - a) - ((b - a) . a) a, normalised: the unit tangent at a towards b. The correction
  // ((b - a) . a) a ~ (w^2 / 2) a is skipped where it is below 2^-(P+3) |b - a|, i.e. for arcs
  // below about 2^-(P+2) rad (no product of two tiny numbers is then formed).
  T g[4] = {};
  for (std::size_t i = 0; i < 4; ++i) g[i] = -d[i];  // b - a
  const T c = detail::dot_unless_tiny(g, e.p);
  T gmax = T(0);
  for (const T gi : g) gmax = detail::abs(gi) > gmax ? detail::abs(gi) : gmax;
  if (detail::abs(c) > gmax * detail::pow2<T>(-(std::numeric_limits<T>::digits + 3)))
    for (std::size_t i = 0; i < 4; ++i) g[i] -= detail::product_unless_tiny(c, e.p[i]);
  T u[4] = {};
  if (detail::normalize_into(g, u) != detail::scaled_status::ok) return a;  // b - a parallel to a: one rotation
  const bool huge = detail::abs(t) >= detail::pow2<T>(std::numeric_limits<T>::max_exponent - 2);
  const T phi = ROTKIT_MUL(huge ? ROTKIT_MUL(t, T(0.25)) : t, omega);
  const sincos_result<T> sc = math::sincos(phi);
  T r[4] = {};
  for (std::size_t i = 0; i < 4; ++i)
    r[i] = detail::product_unless_tiny(sc.cos, e.p[i]) + detail::product_unless_tiny(sc.sin, u[i]);
  return detail::normalized_or(r, a);
}

/// Normalised linear interpolation along the shorter arc: (1 - t) a + t b' renormalised, with
/// b' = +-b on a's side. Cheaper than slerp; the same path, but the angle is not linear in t
/// (the error is largest at t = 1/2: about w^3/32 radians for an arc of w radians). Every finite
/// t is supported: for t in [0, 1] the formula above; outside it a + t (b' - a) (|t| >=
/// 2^(emax-3): both terms scaled by 2^-4 first, so nothing overflows); nlerp(q, +-q, t) == q for
/// every t. The result is unit to rounding (| |r|^2 - 1 | <= 8 eps) for every finite
/// t; far outside [0, 1] it tends to +-(b' - a) / |b' - a|, the exact extrapolation of the
/// components given. Bad input: as slerp.
template <class T>
[[nodiscard]] constexpr quaternion<T> nlerp(const quaternion<T>& a, const quaternion<T>& b, T t) noexcept {
  if (!detail::interpolation_inputs_ok(a, b, t)) return detail::access::poisoned<quaternion<T>>();
  const detail::interpolation_ends<T> e = detail::shorter_arc_ends(a, b);
  bool equal = true;
  for (std::size_t i = 0; i < 4; ++i) equal = equal && detail::exactly_equal(e.p[i], e.q[i]);
  if (equal) return a;  // b == +-a: one rotation, for every t
  T r[4] = {};
  if (t >= T(0) && t <= T(1)) {
    for (std::size_t i = 0; i < 4; ++i)
      r[i] = detail::product_unless_tiny(e.p[i], T(1) - t) + detail::product_unless_tiny(e.q[i], t);
    return detail::normalized_or(r, a);
  }
  // Outside [0, 1]: |t| > 1, so t (q - p) is at least as large as q - p, and a product of tiny
  // numbers is dropped where it is below 2 m (product_unless_tiny).
  const bool huge = detail::abs(t) >= detail::pow2<T>(std::numeric_limits<T>::max_exponent - 3);
  const T k = huge ? T(0.0625) : T(1);
  const T tk = ROTKIT_MUL(t, k);  // exact: t is a large normal number when huge
  for (std::size_t i = 0; i < 4; ++i) {
    const T pk = huge ? detail::product_unless_tiny(e.p[i], k) : e.p[i];
    r[i] = pk + detail::product_unless_tiny(tk, e.q[i] - e.p[i]);
  }
  return detail::normalized_or(r, a);
}

}  // namespace rotkit

#endif  // ROTKIT_QUATERNION_HPP
