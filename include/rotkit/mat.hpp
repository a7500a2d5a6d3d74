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

#include "config.hpp"

#include <cstddef>
#include <utility>

#include "detail/float_bits.hpp"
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
  [[nodiscard]] static constexpr std::size_t rows() noexcept { return R; }
  [[nodiscard]] static constexpr std::size_t cols() noexcept { return C; }

  using detail::mat_storage<T, R * C>::mat_storage;

  constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return this->data_[r * C + c]; }
  constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept { return this->data_[r * C + c]; }

  /// Row r as a vector.
  [[nodiscard]] constexpr vec<T, C> row(std::size_t r) const noexcept {
    vec<T, C> v;
    for (std::size_t c = 0; c < C; ++c) v[c] = (*this)(r, c);
    return v;
  }
  /// Column c as a vector.
  [[nodiscard]] constexpr vec<T, R> col(std::size_t c) const noexcept {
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

namespace detail {

// The products below are written as pack expansions instead of index loops: for the 3 x 3 case
// every compiler then sees 9 (or 27) independent multiply-add chains of straight-line code with
// constant offsets, builds the result in registers and writes it once, instead of a zeroed
// temporary filled through loops that GCC 12 at -O2 only partly flattens. The order of the
// arithmetic is that of a loop: a unary left fold (... + x_k) is ((x_0 + x_1) + x_2) + ..., the
// same sum in k order as `s = x_0; s += x_1; ...`, so results are bit for bit those of the loop.

// sum over k of a(i, k) b(k, j), in k order
template <class T, std::size_t R, std::size_t K, std::size_t C, std::size_t... k>
constexpr T mat_product_entry(const mat<T, R, K>& a, const mat<T, K, C>& b, std::size_t i, std::size_t j,
                              std::index_sequence<k...>) noexcept {
  return (... + ROTKIT_MUL(a(i, k), b(k, j)));
}
template <class T, std::size_t R, std::size_t K, std::size_t C, std::size_t... e>
constexpr mat<T, R, C> mat_product(const mat<T, R, K>& a, const mat<T, K, C>& b, std::index_sequence<e...>) noexcept {
  return {mat_product_entry(a, b, e / C, e % C, std::make_index_sequence<K>{})...};  // e = i C + j, row-major
}
// sum over k of m(i, k) v[k], in k order
template <class T, std::size_t R, std::size_t C, std::size_t... k>
constexpr T mat_vec_entry(const mat<T, R, C>& m, const vec<T, C>& v, std::size_t i,
                          std::index_sequence<k...>) noexcept {
  return (... + ROTKIT_MUL(m(i, k), v[k]));
}
template <class T, std::size_t R, std::size_t C, std::size_t... i>
constexpr vec<T, R> mat_vec_product(const mat<T, R, C>& m, const vec<T, C>& v, std::index_sequence<i...>) noexcept {
  return {mat_vec_entry(m, v, i, std::make_index_sequence<C>{})...};
}

/// Whether every entry of m is finite (decided on the bits: no comparison with a NaN, no
/// FE_INVALID).
template <class T, std::size_t R, std::size_t C>
constexpr bool all_finite(const mat<T, R, C>& m) noexcept {
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (!is_finite(m(i, j))) return false;
  return true;
}

/// Each entry converted by static_cast<T2> (exact when T2 is at least as wide as T, rounded once to
/// nearest otherwise; a NaN stays a NaN).
template <class T2, class T, std::size_t R, std::size_t C>
constexpr mat<T2, R, C> elementwise_cast(const mat<T, R, C>& m) noexcept {
  mat<T2, R, C> c;
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) c(i, j) = static_cast<T2>(m(i, j));
  return c;
}

}  // namespace detail

/// (A B)(i, j) = sum over k of A(i, k) B(k, j), summed in k order:
/// ((A(i,0) B(0,j) + A(i,1) B(1,j)) + A(i,2) B(2,j)) for 3 x 3, each product and sum rounded once.
template <class T, std::size_t R, std::size_t K, std::size_t C>
constexpr mat<T, R, C> operator*(const mat<T, R, K>& a, const mat<T, K, C>& b) noexcept {
  return detail::mat_product(a, b, std::make_index_sequence<R * C>{});
}

/// M v: component i is row i . v (the derivation's p' = (p . x', p . y', p . z')), summed in
/// k order like dot: ((M(i,0) v0 + M(i,1) v1) + M(i,2) v2) for 3 x 3.
template <class T, std::size_t R, std::size_t C>
constexpr vec<T, R> operator*(const mat<T, R, C>& m, const vec<T, C>& v) noexcept {
  return detail::mat_vec_product(m, v, std::make_index_sequence<R>{});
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
    for (std::size_t j = 0; j < C; ++j) a(i, j) = ROTKIT_MUL(a(i, j), s);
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
  return ROTKIT_MUL(m(0, 0), m(1, 1)) - ROTKIT_MUL(m(0, 1), m(1, 0));
}

/// det of a 3 x 3 matrix: row 0 . (row 1 x row 2), the triple product.
template <class T>
constexpr T determinant(const mat3<T>& m) noexcept {
  return dot(m.row(0), cross(m.row(1), m.row(2)));
}

}  // namespace rotkit

#endif  // ROTKIT_MAT_HPP
