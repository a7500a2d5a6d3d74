// rotkit/math/sincos_result.hpp — the pair of results of sincos (math::sincos and rotkit::sincos).
#ifndef ROTKIT_MATH_SINCOS_RESULT_HPP
#define ROTKIT_MATH_SINCOS_RESULT_HPP

#include "../config.hpp"

namespace rotkit {

// The pair returned by sincos(); `.sin` and `.cos` name the two results.
template <class T>
struct sincos_result {
  T sin;
  T cos;
};

}  // namespace rotkit

#endif  // ROTKIT_MATH_SINCOS_RESULT_HPP
