// A header with an unintended floating-point == (not detail::exactly_equal): the negative
// control of the -Wfloat-equal check in cmake/compile_check.cmake.
#ifndef ROTKIT_FLOAT_EQUAL_CONTROL_HPP
#define ROTKIT_FLOAT_EQUAL_CONTROL_HPP
template <class T>
constexpr bool plain_is_zero(T x) noexcept {
  return x == T(0);
}
#endif
