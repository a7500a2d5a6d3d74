// The generated C++17 headers on their own, without rotkit (ROTKIT_GEN_VERIFY not defined): they
// are self-contained and their checksum static_asserts hold under the project's warnings. Each is
// included twice to check its include guard.
#include "cos_double_37_range_cxx.hpp"
#include "cos_float_100_range_cxx.hpp"
#include "cos_q15_6_quarter_cxx.hpp"
#include "cos_q31_360_cxx.hpp"
#include "sin_float_256_quarter_cxx.hpp"
#include "sin_q15_1000_cxx.hpp"
#include "sin_q31_1_cxx.hpp"
#include "sincos_double_12_quarter_cxx.hpp"
#include "sincos_float_64_cxx.hpp"
#include "sincos_q15_4096_cxx.hpp"

// A value each, so that the tables are used: cos(0) saturates to 32767 in Q15.
int plain_cxx_check() {
  static_assert(gen_sincos_q15_4096_cxx[0].cos == 32767 && gen_sincos_q15_4096_cxx[1024].sin == 32767);
  static_assert(gen_sin_q31_1_cxx_size == 1 && gen_sin_q31_1_cxx[0] == 0);
  return gen_sin_q15_1000_cxx[250] == 32767 ? 0 : 1;
}
