// rotkit/vec.hpp — fixed-size column vectors: vec<T, N>, vec2<T>, vec3<T>.
//
//   constexpr rotkit::vec3<double> v{1, 2, 3};
//   static_assert(v[2] == 3 && rotkit::dot(v, v) == 14);
//   static_assert(rotkit::cross(rotkit::vec3<double>{1, 0, 0}, {0, 1, 0}) == rotkit::vec3<double>{0, 0, 1});
//
// Exactly N values of type T initialise a vec (list-initialisation refuses narrowing), or none
// (zero). Indexing is unchecked at run time like std::array; in a constant expression an index
// out of range is a compile error.
#ifndef ROTKIT_VEC_HPP
#define ROTKIT_VEC_HPP

#include "config.hpp"

#include <cstddef>
#include <utility>

#include "math/sqrt.hpp"

namespace rotkit {
namespace detail {

template <class T, std::size_t>
using repeat_t = T;

template <class T, std::size_t N, class Seq = std::make_index_sequence<N>>
struct vec_storage;

template <class T, std::size_t N, std::size_t... I>
struct vec_storage<T, N, std::index_sequence<I...>> {
  T data_[N];
  constexpr vec_storage() noexcept : data_{} {}
  constexpr vec_storage(repeat_t<T, I>... xs) noexcept : data_{xs...} {}  // NOLINT(google-explicit-constructor)
};

}  // namespace detail

/// vec<T, N>: N coordinates of type T, a column vector.
template <class T, std::size_t N>
struct vec : detail::vec_storage<T, N> {
  static_assert(N > 0, "rotkit: vec<T, N> needs N >= 1");
  using value_type = T;
  [[nodiscard]] static constexpr std::size_t size() noexcept { return N; }

  using detail::vec_storage<T, N>::vec_storage;

  constexpr T& operator[](std::size_t i) noexcept { return this->data_[i]; }
  constexpr const T& operator[](std::size_t i) const noexcept { return this->data_[i]; }

  constexpr vec& operator+=(const vec& o) noexcept {
    for (std::size_t i = 0; i < N; ++i) this->data_[i] += o.data_[i];
    return *this;
  }
  constexpr vec& operator-=(const vec& o) noexcept {
    for (std::size_t i = 0; i < N; ++i) this->data_[i] -= o.data_[i];
    return *this;
  }
  constexpr vec& operator*=(T s) noexcept {
    for (std::size_t i = 0; i < N; ++i) this->data_[i] = ROTKIT_MUL(this->data_[i], s);
    return *this;
  }
};

namespace detail {

/// Each coordinate converted by static_cast<T2> (exact when T2 is at least as wide as T, rounded
/// once to nearest otherwise; a NaN stays a NaN).
template <class T2, class T, std::size_t N>
constexpr vec<T2, N> elementwise_cast(const vec<T, N>& v) noexcept {
  vec<T2, N> c;
  for (std::size_t i = 0; i < N; ++i) c[i] = static_cast<T2>(v[i]);
  return c;
}

}  // namespace detail

template <class T>
using vec2 = vec<T, 2>;
template <class T>
using vec3 = vec<T, 3>;

template <class T, std::size_t N>
constexpr vec<T, N> operator+(vec<T, N> a, const vec<T, N>& b) noexcept {
  return a += b;
}
template <class T, std::size_t N>
constexpr vec<T, N> operator-(vec<T, N> a, const vec<T, N>& b) noexcept {
  return a -= b;
}
template <class T, std::size_t N>
constexpr vec<T, N> operator-(vec<T, N> a) noexcept {
  for (std::size_t i = 0; i < N; ++i) a[i] = -a[i];
  return a;
}
template <class T, std::size_t N>
constexpr vec<T, N> operator*(vec<T, N> a, T s) noexcept {
  return a *= s;
}
template <class T, std::size_t N>
constexpr vec<T, N> operator*(T s, vec<T, N> a) noexcept {
  return a *= s;
}

/// Exact, element-wise equality (NaN is unequal to everything).
template <class T, std::size_t N>
constexpr bool operator==(const vec<T, N>& a, const vec<T, N>& b) noexcept {
  for (std::size_t i = 0; i < N; ++i)
    if (!(a[i] <= b[i] && b[i] <= a[i])) return false;  // == without -Wfloat-equal noise
  return true;
}
template <class T, std::size_t N>
constexpr bool operator!=(const vec<T, N>& a, const vec<T, N>& b) noexcept {
  return !(a == b);
}

/// a . b, summed in index order.
template <class T, std::size_t N>
constexpr T dot(const vec<T, N>& a, const vec<T, N>& b) noexcept {
  T s = ROTKIT_MUL(a[0], b[0]);
  for (std::size_t i = 1; i < N; ++i) s += ROTKIT_MUL(a[i], b[i]);
  return s;
}

/// a x b (right-handed).
template <class T>
constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {ROTKIT_MUL(a[1], b[2]) - ROTKIT_MUL(a[2], b[1]), ROTKIT_MUL(a[2], b[0]) - ROTKIT_MUL(a[0], b[2]),
          ROTKIT_MUL(a[0], b[1]) - ROTKIT_MUL(a[1], b[0])};
}

/// Euclidean length, sqrt(a . a), correctly rounded sqrt of the rounded sum.
template <class T, std::size_t N>
constexpr T norm(const vec<T, N>& a) noexcept {
  return math::sqrt(dot(a, a));
}

}  // namespace rotkit

#endif  // ROTKIT_VEC_HPP
