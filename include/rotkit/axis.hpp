// rotkit/axis.hpp — the principal axes as tag types: rotkit::axis::x, axis::y, axis::z.
//
// Each tag knows its index (0, 1, 2) and the two axes that follow it cyclically (x -> y -> z -> x).
// A positive rotation about an axis turns the first following axis toward the second (right-hand
// rule): about z, x toward y; about x, y toward z; about y, z toward x.
#ifndef ROTKIT_AXIS_HPP
#define ROTKIT_AXIS_HPP

#include "config.hpp"

#include <cstddef>
#include <type_traits>

namespace rotkit {
namespace axis {

struct x {
  static constexpr std::size_t index = 0;
};
struct y {
  static constexpr std::size_t index = 1;
};
struct z {
  static constexpr std::size_t index = 2;
};

}  // namespace axis

/// Is A one of the axis tags axis::x, axis::y, axis::z?
template <class A>
struct is_axis
    : std::bool_constant<std::is_same_v<A, axis::x> || std::is_same_v<A, axis::y> || std::is_same_v<A, axis::z>> {};
template <class A>
inline constexpr bool is_axis_v = is_axis<A>::value;

namespace detail {
// The axes a positive rotation about A turns from (first) and toward (second).
template <class A>
struct axis_plane {
  static constexpr std::size_t fixed = A::index;
  static constexpr std::size_t first = (A::index + 1) % 3;
  static constexpr std::size_t second = (A::index + 2) % 3;
};
}  // namespace detail

}  // namespace rotkit

#endif  // ROTKIT_AXIS_HPP
