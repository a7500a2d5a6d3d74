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

#include <cstddef>
#include <limits>

#include "detail/float_bits.hpp"
#include "mat.hpp"

namespace rotkit {

/// 64 * epsilon: double 1.42e-14, float 7.63e-6. See the tolerance policy above.
template <class T>
inline constexpr T default_tolerance = T(64) * std::numeric_limits<T>::epsilon();

/// Largest |(M M^T - I)(i, j)|, or NaN if M has a non-finite entry.
template <class T, std::size_t N>
constexpr T orthonormality_error(const mat<T, N, N>& m) noexcept {
  T worst = T(0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      if (!detail::is_finite(m(i, j))) return detail::quiet_nan<T>();
      T s = T(0);
      for (std::size_t k = 0; k < N; ++k) s += m(i, k) * m(j, k);
      const T e = detail::abs(s - (i == j ? T(1) : T(0)));
      if (e > worst) worst = e;
    }
  return worst;
}

/// M M^T = I within tol (rows, and so columns, are orthogonal unit vectors).
template <class T, std::size_t N>
constexpr bool is_orthonormal(const mat<T, N, N>& m, T tol) noexcept {
  return orthonormality_error(m) <= tol;  // false for NaN
}
template <class T, std::size_t N>
constexpr bool is_orthonormal(const mat<T, N, N>& m) noexcept {
  return is_orthonormal(m, default_tolerance<T>);
}

/// Orthonormal and det M = +1 within tol: a proper rotation (no reflection).
template <class T, std::size_t N>
constexpr bool is_rotation(const mat<T, N, N>& m, T tol) noexcept {
  static_assert(N == 2 || N == 3, "rotkit: is_rotation is defined for 2x2 and 3x3 matrices");
  return is_orthonormal(m, tol) && detail::abs(determinant(m) - T(1)) <= tol;
}
template <class T, std::size_t N>
constexpr bool is_rotation(const mat<T, N, N>& m) noexcept {
  return is_rotation(m, default_tolerance<T>);
}

}  // namespace rotkit

#endif  // ROTKIT_CHECKS_HPP
