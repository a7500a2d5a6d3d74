// rotkit/checks.hpp — is a matrix orthonormal, is it a rotation? constexpr, with stated tolerance.
//
//   static_assert(rotkit::is_rotation(rotkit::rot_z(30_deg).matrix()));
//   static_assert(!rotkit::is_rotation(rotkit::mat3<double>{-1, 0, 0, 0, 1, 0, 0, 0, 1}));  // reflection
//
// Tolerance policy (docs/conventions.md): M is orthonormal within tol when every entry of
// M M^T - I is at most tol in magnitude; a rotation also has |det M - 1| <= tol. The default,
// default_tolerance<T> = 64 * epsilon, allows entries that each carry up to about 30 ULP of
// relative error (e.g. a product of ten rotations made from rotkit's < 1 ULP sin/cos: each
// product adds at most 3 roundings per entry, gamma_3), plus the 3-term dot products of the
// check itself (gamma_3). Past that, re-orthonormalise or pass a tolerance that you can justify.
// Non-finite entries fail every check.
#ifndef ROTKIT_CHECKS_HPP
#define ROTKIT_CHECKS_HPP

#include "config.hpp"

#include <cstddef>
#include <limits>

#include "detail/float_bits.hpp"
#include "detail/rsqrt.hpp"
#include "mat.hpp"

namespace rotkit {

/// 64 * epsilon: double 1.42e-14, float 7.63e-6. See the tolerance policy above.
template <class T>
inline constexpr T default_tolerance = T(64) * std::numeric_limits<T>::epsilon();

/// Largest |(M M^T - I)(i, j)|, or NaN if M has a non-finite entry.
/// Flags: every entry is checked to be finite before any product (no invalid from 0 * Inf), and
/// on the diagonal the squares below the smallest normal are not formed (no underflow): each
/// diagonal s is then 2^(2P+6) m-close to the full sum (detail/rsqrt.hpp (A)-(D)), so |s - 1| has
/// the same bits, and the result is unchanged. Off-diagonal products are all formed (a tiny one
/// can be the result); overflow happens where the result is +Inf.
/// Example: orthonormality_error(rot_z(30_deg).matrix()) <= 4 * epsilon.
template <class T, std::size_t N>
constexpr T orthonormality_error(const mat<T, N, N>& m) noexcept {
  if (!detail::all_finite(m)) return detail::quiet_nan<T>();
  T worst = T(0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      T s = T(0);
      for (std::size_t k = 0; k < N; ++k)
        s += i == j ? detail::square_unless_negligible(m(i, k)) : ROTKIT_MUL(m(i, k), m(j, k));
      const T e = detail::abs(s - (i == j ? T(1) : T(0)));
      if (e > worst) worst = e;
    }
  return worst;
}

namespace detail {

// a * b for |a|, |b| <= 8, or 0 when |a b| < 2 m (m = smallest normal); raises no underflow.
// When one factor is below sqrt_min and the other is not, the small one is scaled up by 2^K
// (exact) so that the scaled product is a normal number: with K = P - emin/2 (564, 87),
// 2^(emin/2 + 1) <= |small| 2^K < 2^P and 2^(emin/2) <= |other| <= 8, so the scaled product is in
// [2m, 2^(P+3)). It is RN(|a b| 2^K); below 2^(emin+1+K) it proves |a b| < 2m (RN is monotone and
// the bound is a float), otherwise |a b| >= 2m (1 - 2^-P) > m and a * b itself is normal.
// Example: product_unless_negligible(0x1p-600, 0x1p-500) == 0, (0x1p-600, 1.0) == 0x1p-600.
template <class T>
constexpr T product_unless_negligible(T a, T b) noexcept {
  constexpr T r = sqrt_min<T>;
  const T aa = abs(a), ab = abs(b);
  if (aa >= r && ab >= r) return ROTKIT_MUL(a, b);  // >= m: normal
  if (aa < r && ab < r) return T(0);                // < m
  constexpr int k = float_format<T>::digits - float_format<T>::min_exponent / 2;
  const T small = aa < r ? aa : ab, other = aa < r ? ab : aa;
  if ((small * pow2<T>(k)) * other < pow2<T>(float_format<T>::min_exponent + 1 + k)) return T(0);
  return ROTKIT_MUL(a, b);
}

enum class orthonormal_verdict { non_finite, not_orthonormal, wrong_determinant, ok };

template <bool Careful, class T>
constexpr T check_product(T a, T b) noexcept {
  if constexpr (Careful) {
    return product_unless_negligible(a, b);
  } else {
    return ROTKIT_MUL(a, b);
  }
}

template <bool Careful, class T>
constexpr T outer_product(T a, T c) noexcept {
  if (Careful || magnitude_bits(c) < to_bits(sqrt_min<T>)) return product_unless_negligible(a, c);
  return ROTKIT_MUL(a, c);
}

// Entries of M M^T - I within tol, and, if want_det, |det M - 1| within tol, for a matrix with
// finite entries of magnitude <= 2, with the products formed in the same order as
// orthonormality_error and determinant. Careful: products go through product_unless_negligible.
// Careful is false only when no entry is in (0, sqrt_min): then every product of two entries is
// 0 or >= m (normal) and only the determinant's outer products need care (a cross-product
// component may cancel to a subnormal, exactly).
template <bool Careful, class T, std::size_t N>
constexpr orthonormal_verdict orthonormal_verdict_bounded(const mat<T, N, N>& m, T tol, bool want_det) noexcept {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      T s = T(0);
      for (std::size_t k = 0; k < N; ++k) s += check_product<Careful>(m(i, k), m(j, k));
      if (!(abs(s - (i == j ? T(1) : T(0))) <= tol)) return orthonormal_verdict::not_orthonormal;
    }
  if (!want_det) return orthonormal_verdict::ok;
  T d = T(0);
  if constexpr (N == 2) {
    d = check_product<Careful>(m(0, 0), m(1, 1)) - check_product<Careful>(m(0, 1), m(1, 0));
  } else {
    const T c0 = check_product<Careful>(m(1, 1), m(2, 2)) - check_product<Careful>(m(1, 2), m(2, 1));
    const T c1 = check_product<Careful>(m(1, 2), m(2, 0)) - check_product<Careful>(m(1, 0), m(2, 2));
    const T c2 = check_product<Careful>(m(1, 0), m(2, 1)) - check_product<Careful>(m(1, 1), m(2, 0));
    // |c_k| <= 8. Without Careful, m(0, k) is 0 or >= sqrt_min, so m(0, k) c_k is normal (or 0)
    // whenever |c_k| >= sqrt_min: only a smaller c_k (rare: cancellation) needs the careful product.
    d = outer_product<Careful>(m(0, 0), c0);
    d += outer_product<Careful>(m(0, 1), c1);
    d += outer_product<Careful>(m(0, 2), c2);
  }
  if (!(abs(d - T(1)) <= tol)) return orthonormal_verdict::wrong_determinant;
  return orthonormal_verdict::ok;
}

// The verdict of the checks below, equal for every input to the plain formulas
// (orthonormality_error(m) <= tol, then |determinant(m) - 1| <= tol) and, for the tolerances
// that make sense, tol in [sqrt_min<T>, 3) (2^-511 / 2^-63 up to 3) and N <= 3, computed
// without spurious floating-point exceptions:
//   * Overflow (and inf - inf): an entry above 2 in magnitude makes a diagonal entry of the
//     computed M M^T >= 4 (its square rounds to >= 4, the other terms are >= 0), so its error is
//     >= 3 > tol: not orthonormal, decided before any product.
//   * Underflow: with every entry in [-2, 2], a product is dropped only when it is below 2m
//     (then it is 2m-close, see detail/rsqrt.hpp (A)-(D)), and every product formed is normal.
//     M M^T entry (3 additions, the first 0 + p exact): 2^(2P+7) m-close by (B), i.e. 2^-909
//     (double), 2^-71 (float). Diagonal: both values <= 2^-(P+1), so |s - 1| = 1 in both (D).
//     Off-diagonal: both values <= 2^-71 < sqrt_min <= tol, so both pass. Determinant: the
//     cross-product components are 2^(P+4) m-close (one subtraction), the three outer products
//     2^(P+5) m-close (factor <= 2, or dropped: <= 2m), d after two additions 2^(3P+11) m-close:
//     2^-852 (double), 2^-43 (float), below 2^-(P+1), so |d - 1| agrees by (D).
//     Sums of normal numbers with a subnormal result are exact (no underflow); s - 1, d - 1 and
//     the comparisons raise nothing.
// Outside that tolerance range the plain formulas are evaluated (tol < sqrt_min asks about
// values at the underflow level, where a tiny product may decide; tol >= 3 accepts entries
// beyond 2, whose squares may overflow).
template <class T, std::size_t N>
constexpr orthonormal_verdict check_orthonormal(const mat<T, N, N>& m, T tol, bool want_det) noexcept {
  // One pass over the bits (magnitudes order like their bit patterns; NaN > Inf > finite): the
  // largest magnitude says non-finite / above 2, the smallest of (magnitude - 1), in which 0
  // wraps around to the top, says whether an entry is in (0, sqrt_min).
  using B = bits_t<T>;
  B big = 0, small = static_cast<B>(~B{0});
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      const B a = magnitude_bits(m(i, j));
      const B a1 = static_cast<B>(a - 1u);
      big = a > big ? a : big;
      small = a1 < small ? a1 : small;
    }
  if (big >= exponent_mask<T>) return orthonormal_verdict::non_finite;  // every check fails
  if (N > 3 || !(tol >= sqrt_min<T> && tol < T(3))) {
    if (!(orthonormality_error(m) <= tol)) return orthonormal_verdict::not_orthonormal;
    if constexpr (N == 2 || N == 3) {
      if (want_det && !(abs(determinant(m) - T(1)) <= tol)) return orthonormal_verdict::wrong_determinant;
    }
    return orthonormal_verdict::ok;
  }
  if (big > to_bits(T(2))) return orthonormal_verdict::not_orthonormal;
  if constexpr (N <= 3) {
    return small < static_cast<B>(to_bits(sqrt_min<T>) - 1u) ? orthonormal_verdict_bounded<true>(m, tol, want_det)
                                                             : orthonormal_verdict_bounded<false>(m, tol, want_det);
  } else {
    return orthonormal_verdict::ok;  // not reached (N > 3 takes the plain path)
  }
}

}  // namespace detail

/// M M^T = I within tol (rows, and so columns, are orthogonal unit vectors). The same answer as
/// orthonormality_error(m) <= tol; for tol in [sqrt_min, 3) and N <= 3 it raises no
/// floating-point exception but inexact (detail::check_orthonormal).
/// Example: is_orthonormal(mat3<double>{0, 1, 0, -1, 0, 0, 0, 0, 1}, 0x1p-40) is true.
template <class T, std::size_t N>
constexpr bool is_orthonormal(const mat<T, N, N>& m, T tol) noexcept {
  return detail::check_orthonormal(m, tol, false) == detail::orthonormal_verdict::ok;  // false for NaN
}
template <class T, std::size_t N>
constexpr bool is_orthonormal(const mat<T, N, N>& m) noexcept {
  return is_orthonormal(m, default_tolerance<T>);
}

/// Orthonormal and det M = +1 within tol: a proper rotation (no reflection).
template <class T, std::size_t N>
constexpr bool is_rotation(const mat<T, N, N>& m, T tol) noexcept {
  static_assert(N == 2 || N == 3, "rotkit: is_rotation is defined for 2x2 and 3x3 matrices");
  // = is_orthonormal(m, tol) && |determinant(m) - 1| <= tol, see detail::check_orthonormal
  return detail::check_orthonormal(m, tol, true) == detail::orthonormal_verdict::ok;
}
template <class T, std::size_t N>
constexpr bool is_rotation(const mat<T, N, N>& m) noexcept {
  return is_rotation(m, default_tolerance<T>);
}

}  // namespace rotkit

#endif  // ROTKIT_CHECKS_HPP
