// rotkit/rotation_vector.hpp — rotation vectors theta n (the zero vector included), the
// exponential map exp(v) and the logarithm log(q), log(R): rotation_vector<T>.
//
//   using namespace rotkit::literals;
//   constexpr rotkit::rotation_vector<double> v =
//   rotkit::log(rotkit::rotation3<double>{rotkit::rot_z(90_deg).matrix()}); static_assert(v.vector() ==
//   rotkit::vec3<double>{0, 0, 0x1.921fb54442d18p+0});  // (0, 0, RN(pi/2)), exact
//   static_assert(rotkit::exp(rotkit::rotation_vector<double>{}) == rotkit::quaternion<double>{});  // exp(0) = 1
//   static_assert(rotkit::same_rotation(rotkit::exp<rotkit::rotation3<double>>(v), rotkit::rot_z(90_deg), 4e-16));
//   // rotkit::rotation_vector<double>{rotkit::vec3<double>{NaN, 0, 0}} in a constant expression does not
//   // compile: "rotation_vector_error_components_are_not_finite"
//
// Conventions: v = theta n is the rotation by theta radians about the unit axis n, right-hand
// rule (as axis_angle, docs/conventions.md); active, p' = R p. The zero vector is the identity
// (the axis is then undefined and never needed). Any finite v is a rotation (|v| > pi too: then
// it is the rotation by |v| mod 2 pi); rotation_cast to rotation_vector and log return the
// canonical branch |v| <= RN(pi) (docs/representations.md, "Rotation vectors").
//
// exp(v) = (cos(theta/2), sin(theta/2) n), the unit quaternion of the rotation (the quaternion
// exponential of the pure quaternion (0, v/2)); w < 0 when theta > pi (exp is not canonical:
// exp(v) * exp(w) is the composition, term by term). exp<rotation3<T>>(v) is its matrix.
// log(q) and log(R) invert it onto |v| <= RN(pi); at exactly pi (w = 0) the vector whose first
// non-zero component is positive (the sign quaternion::canonical() picks).
//
// Invariant: every component is finite, or, only when made at RUN TIME from a non-finite
// component, the poisoned state whose three components are NaN (in a constant expression that
// input is a compile error; use try_make at run time).
//
// Error bounds (u = eps/2; derived in tests/rotation_vector_test.cpp from the operation counts and
// checked there against MPFR, the measured maxima in docs/accuracy.md, "Rotation vectors"):
// each component of exp(v) is within (4 + |v|/2) eps of the exact quaternion, and within 2 eps of
// itself near 0 (the |v|/2 is the rounding of a large angle: |v| carries about 2.5u, which moves
// the half angle by 1.25u |v|); each component of log(q) is within (4 |v| + 2) eps of the exact
// log of the given quaternion, within 8 eps |v| near 0; log(R) of a correctly rounded rotation
// matrix is within 16 eps of the vector it was made from, near pi too.
//
// References: J. Sola, "Quaternion kinematics for the error-state Kalman filter", arXiv:1711.02508
// (2017), the exponential and logarithmic maps of unit quaternions and rotation vectors; the
// truncation bound is the remainder of the alternating series of sin(h)/h.
#ifndef ROTKIT_ROTATION_VECTOR_HPP
#define ROTKIT_ROTATION_VECTOR_HPP

#include "config.hpp"

#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "detail/constants.hpp"
#include "detail/fence.hpp"
#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "math/atan.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rotation3.hpp"
#include "rotation_base.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

// Reaching it in a constant expression is the compile error; the name is the message.
inline void rotation_vector_error_components_are_not_finite() noexcept {}

template <class T>
constexpr bool all_finite3(const vec3<T>& c) noexcept {
  return is_finite(c[0]) && is_finite(c[1]) && is_finite(c[2]);
}

}  // namespace detail

/// rotation_vector<T>: the rotation by |v| radians about v / |v| (right-hand rule); the zero
/// vector is the identity. Stores v unchanged.
///
/// Preconditions: none (every finite v is a rotation). Invariant: the components are finite, or
/// all NaN (the poisoned value, only from bad input at run time).
///
///   rotkit::rotation_vector<float> v{rotkit::vec3<float>{0, 0, 0.5f}};  // 0.5 rad about z
///   rotkit::quaternion<float> q = rotkit::exp(v);                        // (cos 0.25, 0, 0, sin 0.25)
template <class T>
class rotation_vector : public rotation_base<rotation_vector<T>> {
  static_assert(detail::is_supported_float_v<T>, "rotkit: rotation_vector<T> needs float or double");

 public:
  using value_type = T;

  /// The zero vector: the identity.
  constexpr rotation_vector() noexcept = default;

  /// theta n, in radians. Checked: a non-finite component is a compile error in a constant
  /// expression (rotation_vector_error_components_are_not_finite) and the poisoned value (all
  /// NaN) at run time.
  constexpr explicit rotation_vector(const vec3<T>& theta_n) noexcept : v_(theta_n) {
    if (detail::all_finite3(theta_n)) return;
    detail::rotation_vector_error_components_are_not_finite();
    v_ = poisoned().v_;
  }

  /// The run-time form: empty for a non-finite component.
  [[nodiscard]] static constexpr std::optional<rotation_vector> try_make(const vec3<T>& theta_n) noexcept {
    if (!detail::all_finite3(theta_n)) return std::nullopt;
    return rotation_vector{detail::unchecked_t{}, theta_n};
  }

  /// theta n, as stored.
  [[nodiscard]] constexpr const vec3<T>& vector() const noexcept { return v_; }

  /// The rotation matrix: exp(v).matrix() (p' = M p, rows = the rotated frame's axes).
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept;
  // row(i), col(i), transpose(), ==, !=: rotation_base.

  /// The inverse: -v (exact); transpose() returns the same.
  [[nodiscard]] constexpr rotation_vector inverse() const noexcept {
    return rotation_vector{detail::unchecked_t{}, vec3<T>{-v_[0], -v_[1], -v_[2]}};
  }

  /// p' = R p, equal to matrix() * p (exp is evaluated on each call: convert to rotation3 or
  /// quaternion once when rotating many vectors).
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept { return matrix() * p; }

  /// Composition is not closed on rotation vectors (the BCH series): the product is the rotation3
  /// of the matrix product, as for axis_angle (rotation_cast.hpp).
  constexpr rotation3<T> operator*(const rotation_vector& b) const noexcept {
    return detail::access::unchecked(detail::rotation_matrix_product(matrix(), b.matrix()));
  }

 private:
  friend struct detail::access;
  constexpr rotation_vector(detail::unchecked_t, const vec3<T>& theta_n) noexcept : v_(theta_n) {}
  static constexpr rotation_vector poisoned() noexcept {
    const T n = detail::quiet_nan<T>();
    return rotation_vector{detail::unchecked_t{}, vec3<T>{n, n, n}};
  }
  // == (rotation_base): exact equality of the stored vectors (v and a vector 2 pi longer are the
  // same rotation and different values: see same_rotation).
  constexpr bool stored_equal(const rotation_vector& b) const noexcept { return v_ == b.v_; }

  vec3<T> v_{T(0), T(0), T(0)};
};

namespace detail {

template <class T>
constexpr bool is_poisoned(const rotation_vector<T>& r) noexcept {
  return !all_finite3(r.vector());
}

// The largest half angle h = theta/2 at which exp uses the series for sin(h)/h: 2^-8. The series
// 1 - h^2/6 + h^4/120 is alternating with decreasing terms, so the remainder is below the first
// omitted term, h^6/5040 <= 2^-48/5040 < 2^-60, i.e. below u/128 (double) and far below float's u:
// the truncation adds nothing measurable to the two roundings of the evaluation.
template <class T>
inline constexpr T exp_series_limit = T(0x1p-8);

// A vector as |v| = n 2^lead (n in [1, 2 sqrt 3)) and its unit axis v / |v|, scaled so that
// nothing overflows or underflows (|v| itself may exceed the largest T; |v| / 2 never does).
// zero: v = 0.
template <class T>
struct half_angle_axis {
  T n;
  int lead;
  T axis[3];
  bool zero;
  /// |v| 2^k, rounded once (exact unless it is subnormal or overflows).
  [[nodiscard]] constexpr T norm_times_pow2(int k) const noexcept { return scale2(n, lead + k); }
};
template <class T>
constexpr half_angle_axis<T> split_rotation_vector(const vec3<T>& theta_n) noexcept {
  const T in[3] = {theta_n[0], theta_n[1], theta_n[2]};
  const scaled_components<T, 3> s = scale_to_unit_range(in);  // precondition: v finite
  half_angle_axis<T> r{T(0), 0, {T(0), T(0), T(0)}, true};
  if (s.status != scaled_status::ok) return r;
  T big = T(0);
  for (const T c : in) big = abs(c) > big ? abs(c) : big;
  const int lead = decompose(big).e + float_format<T>::digits - 1;
  // the largest scaled component is in [1, 2): the sum is in [1, 12) and no square that is
  // dropped can change it (normalize_into's argument)
  r.n = math::sqrt((square_unless_negligible(s.c[0]) + square_unless_negligible(s.c[1])) +
                   square_unless_negligible(s.c[2]));  // in [1, 2 sqrt 3)
  r.lead = lead;
  for (std::size_t i = 0; i < 3; ++i) r.axis[i] = s.c[i] / r.n;
  r.zero = false;
  return r;
}

// exp(v) for a finite v (see the header comment).
//   h <= 2^-8: (cos h, k v) with k = sin(h)/(2h) = (1 - h^2/6 + h^4/120) / 2 (truncation below
//     u/128, see exp_series_limit): no division by a tiny |v|, and v = 0 gives exactly (1, 0, 0, 0).
//   h > 2^-8: (cos h, sin(h) axis): a principal-axis vector keeps its zero components exactly.
template <class T>
constexpr quaternion<T> exp_finite(const vec3<T>& theta_n) noexcept {
  const half_angle_axis<T> a = split_rotation_vector(theta_n);
  if (a.zero) return quaternion<T>{};
  const T h = a.norm_times_pow2(-1);
  if (h <= exp_series_limit<T>) {
    // h^2 below the smallest normal is dropped (no spurious FE_UNDERFLOW; negligible against 1)
    const T h2 = product_unless_tiny(h, h);
    const T poly = T(1) - ROTKIT_MUL(h2, T(1) / T(6) - ROTKIT_MUL(h2, T(1) / T(120)));
    const T k = ROTKIT_MUL(poly, T(0.5));
    return access::unchecked(math::cos(h), ROTKIT_MUL(k, theta_n[0]), ROTKIT_MUL(k, theta_n[1]),
                             ROTKIT_MUL(k, theta_n[2]));
  }
  const sincos_result<T> sc = math::sincos(h);
  return access::unchecked(sc.cos, ROTKIT_MUL(sc.sin, a.axis[0]), ROTKIT_MUL(sc.sin, a.axis[1]),
                           ROTKIT_MUL(sc.sin, a.axis[2]));
}

// log(q) for a finite unit quaternion: theta axis with theta = 2 atan2(|u|, w) on the canonical
// quaternion (w >= 0; at w = 0 the first non-zero component positive), u the vector part, the
// axis u / |u| scaled (a one-component u gives exactly +-1, so quarter and half turns about a
// principal axis come out as exactly (0, 0, RN(pi/2)) etc.).
template <class T>
constexpr rotation_vector<T> log_finite(const quaternion<T>& q_in) noexcept {
  const quaternion<T> q = q_in.canonical();
  const half_angle_axis<T> a = split_rotation_vector(q.vector_part());
  if (a.zero) return rotation_vector<T>{};
  const T theta = ROTKIT_MUL(T(2), math::atan2(a.norm_times_pow2(0), q.w()));  // in [0, RN(pi)]
  return access::unchecked(
      vec3<T>{ROTKIT_MUL(theta, a.axis[0]), ROTKIT_MUL(theta, a.axis[1]), ROTKIT_MUL(theta, a.axis[2])});
}

template <class T>
constexpr rotation_vector<T> poisoned_rotation_vector() noexcept {
  return access::poisoned<rotation_vector<T>>();
}

template <class To>
struct exp_target {
  static_assert(std::disjunction_v<is_quaternion<To>, std::is_same<To, rotation3<typename To::value_type>>>,
                "rotkit: exp<To>(v): To must be quaternion<T> or rotation3<T>");
};

}  // namespace detail

/// exp(v): the unit quaternion (cos(theta/2), sin(theta/2) n) of the rotation vector v = theta n
/// (the quaternion exponential of (0, v/2)); exp(0) is exactly the identity. Not canonical: w < 0
/// for theta > pi. exp<rotation3<T>>(v) returns its matrix as a rotation3.
/// Error (docs/accuracy.md, "Rotation vectors"): components within (4 + |v|/2) eps of the exact
/// values, float and double. A poisoned v gives the poisoned result (no
/// floating-point exception: the test is on the bits).
///   rotkit::exp(rotkit::rotation_vector<double>{rotkit::vec3<double>{0, 0, 1e-9}})  // (1, 0, 0, 5e-10)
template <class To = void, class T>
[[nodiscard]] constexpr auto exp(const rotation_vector<T>& r_vec) noexcept {
  using R = std::conditional_t<std::is_void_v<To>, quaternion<T>, To>;
  static_assert(std::is_same_v<typename R::value_type, T>, "rotkit: exp<To>(v): To must have v's value type");
  static_cast<void>(detail::exp_target<R>{});
  if (detail::is_poisoned(r_vec)) return detail::access::poisoned<R>();
  const quaternion<T> q = detail::exp_finite(r_vec.vector());
  if constexpr (detail::is_quaternion<R>::value) {
    return q;
  } else {
    return detail::access::unchecked(q.matrix());
  }
}

/// log(q): the rotation vector of q on the canonical branch |v| <= RN(pi): theta = 2 atan2(|u|, w)
/// of the canonical quaternion (w >= 0), so q and -q give the same vector; at exactly pi (w = 0)
/// the vector whose first non-zero component is positive. Accurate near 0 (relative) and near pi
/// (absolute: no acos). Precondition: q unit (every quaternion<T> is, see quaternion.hpp); a
/// poisoned q gives the poisoned vector.
///   rotkit::log(rotkit::quaternion<double>{0, 0, 0, -1})  // (0, 0, RN(pi)): the sign rule at pi
template <class T>
[[nodiscard]] constexpr rotation_vector<T> log(const quaternion<T>& q) noexcept {
  if (detail::is_poisoned(q)) return detail::poisoned_rotation_vector<T>();
  return detail::log_finite(q);
}

/// log(R): the rotation vector of R on the canonical branch (as log(q)), through Shepperd's
/// quaternion (the largest of the trace and the diagonal picks the pivot: accurate near pi, where
/// acos of the trace is not). Exact quarter and half turns about a principal axis give exactly
/// (+-RN(pi/2) or RN(pi)) e_i. A poisoned R gives the poisoned vector.
template <class T>
[[nodiscard]] constexpr rotation_vector<T> log(const rotation3<T>& r) noexcept {
  if (!detail::all_finite(r.matrix())) return detail::poisoned_rotation_vector<T>();
  return detail::log_finite(detail::quaternion_from_rotation_matrix(r.matrix()));
}

template <class T>
constexpr mat3<T> rotation_vector<T>::matrix() const noexcept {
  return exp(*this).matrix();
}

/// The hub's registration (representation.hpp): to_quaternion is exp (canonical), from_quaternion
/// log; a change of value type rounds the components once, after reducing a vector longer than
/// RN(pi) onto the canonical branch (so no finite vector overflows).
template <class T>
struct representation_traits<rotation_vector<T>> {
  using value_type = T;
  template <class T2>
  using rebind = rotation_vector<T2>;
  static constexpr quaternion<T> to_quaternion(const rotation_vector<T>& r) noexcept { return exp(r).canonical(); }
  static constexpr mat3<T> to_matrix(const rotation_vector<T>& r) noexcept { return r.matrix(); }
  static constexpr rotation_vector<T> from_quaternion(const quaternion<T>& q) noexcept { return log(q); }
  static constexpr rotation_vector<T> poisoned() noexcept { return detail::poisoned_rotation_vector<T>(); }
  static constexpr bool has_non_finite(const rotation_vector<T>& r) noexcept { return detail::is_poisoned(r); }
  static constexpr rotation_vector<T> reduced(const rotation_vector<T>& r) noexcept {
    const T in[3] = {r.vector()[0], r.vector()[1], r.vector()[2]};
    if (detail::scaled_norm(in) <= detail::constants<T>::pi.hi) return r;
    return log(exp(r));
  }
  template <class T2>
  static constexpr rotation_vector<T2> value_cast(const rotation_vector<T>& r) noexcept {
    const vec3<T>& c = r.vector();
    return detail::access::unchecked(vec3<T2>{static_cast<T2>(c[0]), static_cast<T2>(c[1]), static_cast<T2>(c[2])});
  }
};

}  // namespace rotkit

#endif  // ROTKIT_ROTATION_VECTOR_HPP
