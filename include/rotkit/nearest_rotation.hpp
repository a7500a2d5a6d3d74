// rotkit/nearest_rotation.hpp — the rotation nearest to any 3x3 matrix, constexpr.
//
//   constexpr rotkit::mat3<double> drifted{1, 1e-9, 0, -1e-9, 1, 0, 0, 0, 1.000000001};
//   constexpr rotkit::rotation3<double> R = rotkit::nearest_rotation(drifted);
//   static_assert(rotkit::is_rotation(R.matrix(), 4 * std::numeric_limits<double>::epsilon()));
//   static_assert(rotkit::nearest_rotation(rotkit::rot_z(90_deg).matrix()).matrix() == rotkit::rot_z(90_deg).matrix());
//
// nearest_rotation(M) is the proper rotation R minimising the Frobenius norm |R - M|, i.e.
// maximising trace(R^T M): for det M > 0 the orthogonal polar factor U V^T of M = U S V^T; for
// det M < 0 the nearest proper rotation U diag(1, 1, -1) V^T (never a reflection).
//
// Method (I. Y. Bar-Itzhack, "New method for extracting the quaternion from a rotation matrix",
// J. Guidance, Control and Dynamics 23(6), 2000; the same form as Horn's absolute orientation):
// trace(R(q)^T M) = q^T K q for the symmetric 4x4 matrix K below, so the best unit quaternion is
// the eigenvector of K's largest eigenvalue. It is found by the cyclic Jacobi method (plane
// rotations, quadratically convergent, at most 32 sweeps, no recursion), then R = R(q). M is first
// scaled by a power of two (exact; the answer does not depend on the scale).
//
// Accuracy: the result is orthonormal to the accuracy of the quaternion-to-matrix map (entries of
// R R^T - I within a few epsilon; tests/representations_test.cpp measures <= 4 eps), and for
// matrices within 1e-3 of a rotation (the re-orthonormalisation use) it agrees with the SVD polar
// factor (Eigen's JacobiSVD, in tests/eigen_oracle_test.cpp) to within 16 epsilon per entry. As
// for any method, the answer is ill-conditioned where the two smallest singular values of M
// nearly cancel (s2 + s3 * sign(det M) ~ 0); it is not unique for rank-deficient M (e.g. the zero
// matrix, for which every rotation is equally near: the identity is returned).
//
// Reflections and the residual: try_nearest_rotation(m, if_reflection::refuse) returns an empty
// optional for det m <= 0 instead of the flipped answer, and frobenius_distance(m, R) gives
// |M - R|_F, the distance the projection moved the input (a quality figure: 0 for an exact
// rotation, the size of the drift for a drifted one).
//
// Bad input: a non-finite entry is a compile error in a constant expression
// (nearest_rotation_error_matrix_has_non_finite_entries); at run time nearest_rotation returns the
// poisoned all-NaN rotation3 and try_nearest_rotation an empty optional.
#ifndef ROTKIT_NEAREST_ROTATION_HPP
#define ROTKIT_NEAREST_ROTATION_HPP

#include "config.hpp"

#include <cstddef>
#include <limits>
#include <optional>

#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"
#include "math/sqrt.hpp"
#include "quaternion.hpp"
#include "rotation3.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

inline void nearest_rotation_error_matrix_has_non_finite_entries() noexcept {}

// The unit eigenvector of the largest eigenvalue of the symmetric 4x4 matrix a (destroyed).
template <class T>
constexpr vec<T, 4> top_eigenvector(T (&a)[4][4]) noexcept {
  T v[4][4] = {{T(1), T(0), T(0), T(0)}, {T(0), T(1), T(0), T(0)}, {T(0), T(0), T(1), T(0)}, {T(0), T(0), T(0), T(1)}};
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T huge_theta = pow2<T>(float_format<T>::digits);  // theta^2 + 1 = theta^2 beyond it
  for (int sweep = 0; sweep < 32; ++sweep) {
    // Flags: no spurious FE_UNDERFLOW or FE_OVERFLOW. As the iteration converges, off-diagonal
    // entries become tiny, and their squares, their products with c, s and t, and t itself
    // (1 / (2 theta)) could be subnormal, theta could even overflow. Squares and products below
    // twice the smallest normal m are therefore dropped (square_unless_negligible,
    // product_unless_tiny), and a rotation whose t would be below 2 m is skipped (its entry
    // a[p][q] is set to 0, as the rotation would): it could change no entry by more than 2 m.
    // The convergence test compares with eps^2 diag 1e-4 >= 2^-107 (diag >= 1/4: K's largest
    // entry is at least 1/4 of M's, which is in [1, 2)), far above the dropped squares, so it
    // decides the same (the sums differ only while both are below 2^(P+3) m). The other changes
    // touch only entries within 2^(P+5) m of zero; on 10^5 random rotations and 10^5 drifted
    // matrices per type the results are bit-identical to the plain sums (tests/fe_flags_test.cpp).
    T off = T(0), diag = T(0);
    for (std::size_t p = 0; p < 4; ++p) {
      diag += square_unless_negligible(a[p][p]);
      for (std::size_t q = p + 1; q < 4; ++q) off += square_unless_negligible(a[p][q]);
    }
    if (!(off > eps * eps * diag * T(1e-4))) break;  // off-diagonal below rounding level (or all zero)
    constexpr int emin = float_format<T>::min_exponent;
    for (std::size_t p = 0; p < 4; ++p)
      for (std::size_t q = p + 1; q < 4; ++q) {
        const T apq = a[p][q];
        if (detail::exactly_equal(apq, T(0))) continue;
        const T diff = a[q][q] - a[p][p];
        const int lp = leading_exponent_bound(apq), ld = leading_exponent_bound(diff);
        // |t| < 2 m: |t| <= 1 / (2 |theta|) = |apq| / |diff| < 2^(lp + 1 - ld) <= 2^(emin + 1)
        if (lp - ld < emin) {
          a[p][q] = a[q][p] = T(0);
          continue;
        }
        // |theta| = |diff| / (2 |apq|) < 2^(ld - lp) <= 2^(-emin): no overflow. A theta below
        // 2 m (diff tiny against apq) is +-0: t = +-1 either way (1 / (tiny + 1) rounds to 1).
        const bool tiny_theta = ld - lp < emin + 1;
        const T theta = tiny_theta ? (sign_bit(diff) != sign_bit(apq) ? -T(0) : T(0)) : diff / (T(2) * apq);
        const T at = abs(theta);
        T t = T(0);
        if (at > huge_theta) {
          t = T(0.5) / theta;
        } else {
          const T mag = T(1) / (at + math::sqrt(square_unless_negligible(at) + T(1)));
          t = sign_bit(theta) ? -mag : mag;
        }
        const T c = rsqrt(square_unless_negligible(t) + T(1));
        const T s = ROTKIT_MUL(t, c);
        a[p][p] -= product_unless_tiny(t, apq);
        a[q][q] += product_unless_tiny(t, apq);
        a[p][q] = a[q][p] = T(0);
        for (std::size_t r = 0; r < 4; ++r) {
          if (r != p && r != q) {
            const T arp = a[r][p], arq = a[r][q];
            a[r][p] = a[p][r] = product_unless_tiny(c, arp) - product_unless_tiny(s, arq);
            a[r][q] = a[q][r] = product_unless_tiny(s, arp) + product_unless_tiny(c, arq);
          }
          const T vrp = v[r][p], vrq = v[r][q];
          v[r][p] = product_unless_tiny(c, vrp) - product_unless_tiny(s, vrq);
          v[r][q] = product_unless_tiny(s, vrp) + product_unless_tiny(c, vrq);
        }
      }
  }
  std::size_t k = 0;
  for (std::size_t i = 1; i < 4; ++i)
    if (a[i][i] > a[k][k]) k = i;
  return {v[0][k], v[1][k], v[2][k], v[3][k]};
}

// Precondition: every entry of m is finite.
template <class T>
constexpr quaternion<T> nearest_rotation_quaternion(const mat3<T>& m_in) noexcept {
  const T in[9] = {m_in(0, 0), m_in(0, 1), m_in(0, 2), m_in(1, 0), m_in(1, 1),
                   m_in(1, 2), m_in(2, 0), m_in(2, 1), m_in(2, 2)};
  const scaled_components<T, 9> sc = scale_to_unit_range(in);
  if (sc.status == scaled_status::zero) return quaternion<T>{};
  const auto& m = sc.c;  // row-major, max |entry| in [1, 2)
  const T m00 = m[0], m01 = m[1], m02 = m[2], m10 = m[3], m11 = m[4], m12 = m[5], m20 = m[6], m21 = m[7], m22 = m[8];
  // trace(R(q)^T M) = q^T K q, q = (w, x, y, z)
  T k[4][4] = {{(m00 + m11) + m22, m21 - m12, m02 - m20, m10 - m01},
               {m21 - m12, (m00 - m11) - m22, m01 + m10, m02 + m20},
               {m02 - m20, m01 + m10, (m11 - m00) - m22, m12 + m21},
               {m10 - m01, m02 + m20, m12 + m21, (m22 - m00) - m11}};
  const vec<T, 4> q = top_eigenvector(k);
  return quaternion<T>::from_unnormalized(q[0], q[1], q[2], q[3]).canonical();
}

}  // namespace detail

/// The proper rotation nearest to m in the Frobenius norm (see the header comment). A non-finite
/// entry: compile error in a constant expression, the poisoned (all-NaN) rotation3 at run time.
template <class T>
[[nodiscard]] constexpr rotation3<T> nearest_rotation(const mat3<T>& m) noexcept {
  if (!detail::all_finite(m)) {
    detail::nearest_rotation_error_matrix_has_non_finite_entries();
    return detail::access::poisoned<rotation3<T>>();
  }
  return detail::access::unchecked(detail::nearest_rotation_quaternion(m).matrix());
}

/// nearest_rotation, or empty if an entry of m is not finite.
template <class T>
[[nodiscard]] constexpr std::optional<rotation3<T>> try_nearest_rotation(const mat3<T>& m) noexcept {
  if (!detail::all_finite(m)) return std::nullopt;
  return detail::access::unchecked(detail::nearest_rotation_quaternion(m).matrix());
}

/// What try_nearest_rotation(m, policy) does with a matrix whose determinant is not positive
/// (a reflection, or a singular matrix): `flip` returns the nearest proper rotation, as
/// nearest_rotation does; `refuse` returns an empty optional.
enum class if_reflection { flip, refuse };

namespace detail {
// det(m) > 0, decided on m scaled by a power of two (exact) so that its largest entry is in
// [1, 2): the sign does not underflow or overflow. The determinant (cofactor expansion along row
// 0) carries an absolute error of at most about 12 u; a matrix whose scaled determinant is within
// that of 0 is as near to a reflection as to a rotation, and may be decided either way.
// Precondition: every entry of m is finite.
template <class T>
constexpr bool has_positive_determinant(const mat3<T>& m) noexcept {
  const T in[9] = {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
  const scaled_components<T, 9> sc = scale_to_unit_range(in);
  if (sc.status != scaled_status::ok) return false;  // the zero matrix
  const auto& c = sc.c;
  return determinant(mat3<T>{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]}) > T(0);
}
}  // namespace detail

/// try_nearest_rotation with a choice for reflections: with if_reflection::refuse, empty when
/// det m <= 0 (decided as detail::has_positive_determinant states) as well as for a non-finite
/// entry; with if_reflection::flip, the same as try_nearest_rotation(m).
/// Example: `try_nearest_rotation(mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}, if_reflection::refuse)`
/// is empty; `try_nearest_rotation(rot_z(90_deg).matrix(), if_reflection::refuse)` holds
/// rot_z(90_deg)'s matrix exactly.
template <class T>
[[nodiscard]] constexpr std::optional<rotation3<T>> try_nearest_rotation(const mat3<T>& m,
                                                                         if_reflection policy) noexcept {
  if (!detail::all_finite(m)) return std::nullopt;
  if (policy == if_reflection::refuse && !detail::has_positive_determinant(m)) return std::nullopt;
  return detail::access::unchecked(detail::nearest_rotation_quaternion(m).matrix());
}

/// The Frobenius distance |m - r|_F = sqrt(sum of (m_ij - r_ij)^2): for r = nearest_rotation(m),
/// the residual of the projection (0 for an exact rotation; for a matrix within e of a rotation
/// about e; sqrt(sum (s_i - 1)^2) for det m > 0 with singular values s_i, exactly, up to
/// rounding). The differences are scaled by a power of two first (exact), so the sum neither
/// overflows nor underflows; the result carries about 6 u relative error plus the rounding of the
/// nine differences. NaN if an entry of m or r is not finite.
/// Example: `frobenius_distance(mat3<double>{2, 0, 0, 0, 1, 0, 0, 0, 1}, rotation3<double>{}) == 1`.
template <class T>
[[nodiscard]] constexpr T frobenius_distance(const mat3<T>& m, const rotation3<T>& r) noexcept {
  T diff[9] = {};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) diff[3 * i + j] = m(i, j) - r.matrix()(i, j);
  const detail::scaled_components<T, 9> sc = detail::scale_to_unit_range(diff);
  if (sc.status == detail::scaled_status::zero) return T(0);
  if (sc.status == detail::scaled_status::non_finite) return detail::quiet_nan<T>();
  T big = T(0);
  for (const T x : diff) big = detail::abs(x) > big ? detail::abs(x) : big;
  const int lead = detail::decompose(big).e + detail::float_format<T>::digits - 1;
  T sum = T(0);
  for (const T x : sc.c) sum += detail::square_unless_negligible(x);
  return detail::scale2(math::sqrt(sum), lead);
}

}  // namespace rotkit

#endif  // ROTKIT_NEAREST_ROTATION_HPP
