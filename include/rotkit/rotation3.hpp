// rotkit/rotation3.hpp — general proper rotations of 3D space, rotation3<T>.
//
//   constexpr auto R = rotkit::rotation3<double>::from_rows({0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
//   static_assert(R * rotkit::vec3<double>{1, 0, 0} == rotkit::vec3<double>{0, -1, 0});
//   static_assert(rotkit::rotation3<double>{R.matrix()} == R);    // checked constructor
//   // rotkit::rotation3<double>{m} with a non-orthonormal m in a constant expression does not
//   // compile; the error names the problem. At run time: rotation3<double>::try_make(m).
//
// Invariant: the stored matrix is a proper rotation (orthonormal, det +1) within
// default_tolerance<T> when it was made, by construction from checked matrices, principal-axis
// rotations or products of rotations (a product adds at most a few roundings per entry).
//
// Meaning of rows and columns (the derivation, docs/derivation.md): p' = R p and
// p'_i = p . row_i. Row i is the i-th axis (x', y', z') of the derivation's rotated frame: the
// frame turned by the inverse rotation, expressed in the original frame. Column i is R e_i, the
// image of the i-th original axis. The inverse is the transpose.
#ifndef ROTKIT_ROTATION3_HPP
#define ROTKIT_ROTATION3_HPP

#include "config.hpp"

#include <optional>

#include "checks.hpp"
#include "detail/float_bits.hpp"
#include "mat.hpp"
#include "rotation_base.hpp"
#include "vec.hpp"

namespace rotkit {
namespace detail {

// Reaching one of these in a constant expression is the compile error: their names are the
// message (a throw would not compile under -fno-exceptions even when never evaluated).
inline void rotation3_from_matrix_error_matrix_has_non_finite_entries() noexcept {}
inline void rotation3_from_matrix_error_matrix_is_not_orthonormal() noexcept {}
inline void rotation3_from_matrix_error_matrix_is_a_reflection_determinant_is_minus_1() noexcept {}

enum class matrix_defect { none, non_finite, not_orthonormal, reflection };

template <class T>
constexpr matrix_defect classify_rotation_matrix(const mat3<T>& m, T tol) noexcept {
  // The same verdict as the plain formulas (finite, orthonormality_error(m) <= tol,
  // |determinant(m) - 1| <= tol), without spurious flags for tol in [sqrt_min, 3): checks.hpp.
  switch (check_orthonormal(m, tol, true)) {
    case orthonormal_verdict::non_finite: return matrix_defect::non_finite;
    case orthonormal_verdict::not_orthonormal: return matrix_defect::not_orthonormal;
    case orthonormal_verdict::wrong_determinant: return matrix_defect::reflection;
    case orthonormal_verdict::ok: break;
  }
  return matrix_defect::none;
}

// The product of two rotation matrices, in mat.hpp's order ((a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j),
// with every product below twice the smallest normal dropped (product_unless_tiny): no spurious
// FE_UNDERFLOW from rotations by tiny angles (entries like 1e-160 whose products are subnormal,
// in entries that are not). The entries are bounded by 1, so dropping changes an entry by at most
// 6 m = 2^-1019 (double) / 2^-123 (float) absolute, and only where the entry itself is within
// 2^(P+5) m of zero; elsewhere the bits are those of the plain product ((A) in detail/rsqrt.hpp).
// Entries of a rotation are bounded by 1, so a product of two can be below m only if one entry is
// below sqrt_min: without such an entry the plain product is taken (has_tiny), and the careful
// one is out of line ([[gnu::noinline]], understood by GCC and Clang), so that ordinary products
// keep the plain product's instructions (the frames zero-overhead check compares them exactly).
template <class T>
constexpr unsigned mat3_tiny_flags(const mat3<T>& a) noexcept {
  return tiny_flags(a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), a(2, 0), a(2, 1), a(2, 2));
}
template <class T>
[[gnu::noinline]] constexpr mat3<T> rotation_matrix_product_careful(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      r(i, j) = (product_unless_tiny(a(i, 0), b(0, j)) + product_unless_tiny(a(i, 1), b(1, j))) +
                product_unless_tiny(a(i, 2), b(2, j));
  return r;
}
template <class T>
constexpr mat3<T> rotation_matrix_product(const mat3<T>& a, const mat3<T>& b) noexcept {
  if ((mat3_tiny_flags(a) | mat3_tiny_flags(b)) == 0u) return a * b;
  return rotation_matrix_product_careful(a, b);
}

}  // namespace detail

/// rotation3<T>: a proper rotation of 3D space, stored as its matrix.
template <class T>
class rotation3 : public rotation_base<rotation3<T>> {
  static_assert(detail::is_supported_float_v<T>, "rotkit: rotation3<T> needs float or double");

 public:
  using value_type = T;

  /// The identity.
  constexpr rotation3() noexcept : m_(identity<T, 3>()) {}

  /// From a matrix that must be a rotation within tol (default: default_tolerance<T>); stored
  /// unchanged. In a constant expression a bad matrix is a compile error naming the defect
  /// (rotation3_from_matrix_error_matrix_has_non_finite_entries / _is_not_orthonormal /
  /// _is_a_reflection_determinant_is_minus_1). At run time it yields the poisoned rotation, whose
  /// matrix is all NaN and which every check rejects: at run time use try_make.
  constexpr explicit rotation3(const mat3<T>& rotation_matrix, T tolerance = default_tolerance<T>) noexcept
      : m_(rotation_matrix) {
    switch (detail::classify_rotation_matrix(rotation_matrix, tolerance)) {
      case detail::matrix_defect::none: return;
      case detail::matrix_defect::non_finite:
        detail::rotation3_from_matrix_error_matrix_has_non_finite_entries();
        break;
      case detail::matrix_defect::not_orthonormal:
        detail::rotation3_from_matrix_error_matrix_is_not_orthonormal();
        break;
      case detail::matrix_defect::reflection:
        detail::rotation3_from_matrix_error_matrix_is_a_reflection_determinant_is_minus_1();
        break;
    }
    m_ = poisoned().m_;
  }

  /// The run-time form of the checked constructor: empty unless m is a rotation within tol,
  /// otherwise rotation3(m, tol) (m stored unchanged).
  [[nodiscard]] static constexpr std::optional<rotation3> try_make(const mat3<T>& m,
                                                                   T tol = default_tolerance<T>) noexcept {
    if (detail::classify_rotation_matrix(m, tol) != detail::matrix_defect::none) return std::nullopt;
    return rotation3{detail::unchecked_t{}, m};
  }

  /// The derivation's construction: the rotated frame's axes x', y', z' become the rows.
  /// Checked like the constructor (a left-handed frame is a reflection): rotation3(M, tol) with
  /// M the matrix of those rows.
  [[nodiscard]] static constexpr rotation3 from_rows(const vec3<T>& x_axis, const vec3<T>& y_axis,
                                                     const vec3<T>& z_axis, T tol = default_tolerance<T>) noexcept {
    return rotation3{rotkit::from_rows(x_axis, y_axis, z_axis), tol};
  }
  /// The run-time form of from_rows: try_make of the matrix of those rows.
  [[nodiscard]] static constexpr std::optional<rotation3> try_from_rows(const vec3<T>& x_axis, const vec3<T>& y_axis,
                                                                        const vec3<T>& z_axis,
                                                                        T tol = default_tolerance<T>) noexcept {
    return try_make(rotkit::from_rows(x_axis, y_axis, z_axis), tol);
  }

  /// Deprecated spelling of the checked constructor rotation3(m, tol).
  [[deprecated("use rotation3<T>{m, tol} (the checked constructor)")]] [[nodiscard]] static constexpr rotation3
  from_matrix(const mat3<T>& m, T tol = default_tolerance<T>) noexcept {
    return rotation3{m, tol};
  }
  /// Deprecated spelling of try_make(m, tol).
  [[deprecated("use rotation3<T>::try_make(m, tol)")]] [[nodiscard]] static constexpr std::optional<rotation3>
  try_from_matrix(const mat3<T>& m, T tol = default_tolerance<T>) noexcept {
    return try_make(m, tol);
  }

  [[nodiscard]] constexpr const mat3<T>& matrix() const noexcept { return m_; }
  // row(i), col(i), transpose(), ==, !=: rotation_base (see the header comment for rows and
  // columns).

  /// The inverse rotation: the transpose of the matrix (exact, no arithmetic); transpose()
  /// returns the same.
  [[nodiscard]] constexpr rotation3 inverse() const noexcept {
    return rotation3{detail::unchecked_t{}, rotkit::transpose(m_)};
  }

  /// p' = R p, component i = row i . p.
  constexpr vec3<T> operator*(const vec3<T>& p) const noexcept { return m_ * p; }

  /// Composition: (A * B) p = A (B p). The matrix product, with products below twice the
  /// smallest normal dropped (detail::rotation_matrix_product: no spurious FE_UNDERFLOW).
  constexpr rotation3 operator*(const rotation3& b) const noexcept {
    return rotation3{detail::unchecked_t{}, detail::rotation_matrix_product(m_, b.m_)};
  }

 private:
  friend struct detail::access;
  constexpr rotation3(detail::unchecked_t, const mat3<T>& stored_matrix) noexcept : m_(stored_matrix) {}
  static constexpr rotation3 poisoned() noexcept {
    const T n = detail::quiet_nan<T>();
    return rotation3{detail::unchecked_t{}, mat3<T>{n, n, n, n, n, n, n, n, n}};
  }
  // == (rotation_base): exact equality of the matrices.
  constexpr bool stored_equal(const rotation3& b) const noexcept { return m_ == b.m_; }

  mat3<T> m_;
};

}  // namespace rotkit

#endif  // ROTKIT_ROTATION3_HPP
