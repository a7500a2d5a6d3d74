// rotkit/mat.hpp — fixed-size row-major matrices: mat<T, R, C>, mat2<T>, mat3<T>.
//
//   constexpr auto I = rotkit::identity<double, 3>();
//   constexpr rotkit::mat3<double> Rz{0, -1, 0,
//                                     1,  0, 0,
//                                     0,  0, 1};           // row-major, as written on paper
//   static_assert(Rz(0, 1) == -1 && Rz * rotkit::transpose(Rz) == I);
//
// Element m(r, c) is row r, column c. Matrices multiply column vectors from the left
// (pre-multiplication): p' = M p. Exactly R*C values (row-major) or none (zero) initialise a mat.
#ifndef ROTKIT_MAT_HPP
#define ROTKIT_MAT_HPP

#include <cstddef>
#include <utility>

#include "vec.hpp"

namespace rotkit {
namespace detail {

template <class T, std::size_t N, class Seq = std::make_index_sequence<N>>
struct mat_storage;

template <class T, std::size_t N, std::size_t... I>
struct mat_storage<T, N, std::index_sequence<I...>> {
  T data_[N];
  constexpr mat_storage() noexcept : data_{} {}
  constexpr mat_storage(repeat_t<T, I>... xs) noexcept : data_{xs...} {}  // NOLINT(google-explicit-constructor)
};

}  // namespace detail

/// mat<T, R, C>: R rows, C columns, stored row-major.
template <class T, std::size_t R, std::size_t C>
struct mat : detail::mat_storage<T, R * C> {
  static_assert(R > 0 && C > 0, "rotkit: mat<T, R, C> needs R, C >= 1");
  using value_type = T;
  static constexpr std::size_t rows() noexcept { return R; }
  static constexpr std::size_t cols() noexcept { return C; }

  using detail::mat_storage<T, R * C>::mat_storage;

  constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return this->data_[r * C + c]; }
  constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept { return this->data_[r * C + c]; }

  /// Row r as a vector.
  constexpr vec<T, C> row(std::size_t r) const noexcept {
    vec<T, C> v;
    for (std::size_t c = 0; c < C; ++c) v[c] = (*this)(r, c);
    return v;
  }
  /// Column c as a vector.
  constexpr vec<T, R> col(std::size_t c) const noexcept {
    vec<T, R> v;
    for (std::size_t r = 0; r < R; ++r) v[r] = (*this)(r, c);
    return v;
  }
};

template <class T>
using mat2 = mat<T, 2, 2>;
template <class T>
using mat3 = mat<T, 3, 3>;

/// The N x N identity.
template <class T, std::size_t N>
constexpr mat<T, N, N> identity() noexcept {
  mat<T, N, N> m;
  for (std::size_t i = 0; i < N; ++i) m(i, i) = T(1);
  return m;
}

/// A matrix whose rows are the given vectors.
template <class T, std::size_t C, class... Rows>
constexpr mat<T, 1 + sizeof...(Rows), C> from_rows(const vec<T, C>& first, const Rows&... rest) noexcept {
  mat<T, 1 + sizeof...(Rows), C> m;
  const vec<T, C>* rows[] = {&first, &rest...};
  for (std::size_t r = 0; r < 1 + sizeof...(Rows); ++r)
    for (std::size_t c = 0; c < C; ++c) m(r, c) = (*rows[r])[c];
  return m;
}

template <class T, std::size_t R, std::size_t C>
constexpr mat<T, C, R> transpose(const mat<T, R, C>& m) noexcept {
  mat<T, C, R> t;
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t c = 0; c < C; ++c) t(c, r) = m(r, c);
  return t;
}

/// (A B)(i, j) = sum over k of A(i, k) B(k, j), summed in k order.
template <class T, std::size_t R, std::size_t K, std::size_t C>
constexpr mat<T, R, C> operator*(const mat<T, R, K>& a, const mat<T, K, C>& b) noexcept {
  mat<T, R, C> p;
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) {
      T s = a(i, 0) * b(0, j);
      for (std::size_t k = 1; k < K; ++k) s += a(i, k) * b(k, j);
      p(i, j) = s;
    }
  return p;
}

/// M v: component i is row i . v (the derivation's p' = (p . x', p . y', p . z')).
template <class T, std::size_t R, std::size_t C>
constexpr vec<T, R> operator*(const mat<T, R, C>& m, const vec<T, C>& v) noexcept {
  vec<T, R> p;
  for (std::size_t i = 0; i < R; ++i) {
    T s = m(i, 0) * v[0];
    for (std::size_t k = 1; k < C; ++k) s += m(i, k) * v[k];
    p[i] = s;
  }
  return p;
}

template <class T, std::size_t R, std::size_t C>
constexpr mat<T, R, C> operator+(mat<T, R, C> a, const mat<T, R, C>& b) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) a(i, j) += b(i, j);
  return a;
}
template <class T, std::size_t R, std::size_t C>
constexpr mat<T, R, C> operator-(mat<T, R, C> a, const mat<T, R, C>& b) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) a(i, j) -= b(i, j);
  return a;
}
template <class T, std::size_t R, std::size_t C>
constexpr mat<T, R, C> operator*(mat<T, R, C> a, T s) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) a(i, j) *= s;
  return a;
}

/// Exact, element-wise equality (NaN is unequal to everything; -0 == +0).
template <class T, std::size_t R, std::size_t C>
constexpr bool operator==(const mat<T, R, C>& a, const mat<T, R, C>& b) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (!(a(i, j) <= b(i, j) && b(i, j) <= a(i, j))) return false;
  return true;
}
template <class T, std::size_t R, std::size_t C>
constexpr bool operator!=(const mat<T, R, C>& a, const mat<T, R, C>& b) noexcept {
  return !(a == b);
}

/// det of a 2 x 2 matrix: ad - bc.
template <class T>
constexpr T determinant(const mat2<T>& m) noexcept {
  return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
}

/// det of a 3 x 3 matrix: row 0 . (row 1 x row 2), the triple product.
template <class T>
constexpr T determinant(const mat3<T>& m) noexcept {
  return dot(m.row(0), cross(m.row(1), m.row(2)));
}

}  // namespace rotkit

#endif  // ROTKIT_MAT_HPP
