// tests/constants_test.cpp — every constant of include/rotkit/detail/constants.hpp, re-derived
// with MPFR at 2048 bits and compared bit for bit.
//
// A pair {hi, lo} must be hi = RN(c) and lo = RN(c - hi) in its type (both rounded once from the
// exact c); a single constant must be RN(c); two_over_pi_bits[j] must be bits 32j+1 .. 32j+32
// of 2/pi after the binary point. The Cody-Waite pieces of pi/2 must be: each but the last pi/2
// minus the pieces before it, truncated to 33 (double) or 12 (float) significant bits, the last
// RN of what is left; and cody_waite_limit a power of two small enough that k * piece is exact
// for every integer |k| < limit (piece bits + log2(limit) <= the type's digits).
#include <rotkit/detail/constants.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "mpfr_oracle.hpp"

namespace {

using rotkit::detail::constants;
using rotkit::detail::dword;
using rotkit_test::hex;
using rotkit_test::mp;

constexpr mpfr_prec_t prec = 2048;

// The exact constants, by name.
enum class c_id {
  pi_2,
  pi,
  pi_4,
  two_pi,
  pi_180,
  pi_200,
  deg_per_rad,
  grad_per_rad,
  turn_per_rad,
  sqrt1_2,
  sqrt3_2,
  atan_half,
  atan_3_2,
  two_over_pi
};

void exact(mpfr_ptr v, c_id id) {
  switch (id) {
    case c_id::pi_2:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_div_2ui(v, v, 1, MPFR_RNDN);
      break;
    case c_id::pi: mpfr_const_pi(v, MPFR_RNDN); break;
    case c_id::pi_4:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_div_2ui(v, v, 2, MPFR_RNDN);
      break;
    case c_id::two_pi:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_mul_2ui(v, v, 1, MPFR_RNDN);
      break;
    case c_id::pi_180:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_div_ui(v, v, 180, MPFR_RNDN);
      break;
    case c_id::pi_200:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_div_ui(v, v, 200, MPFR_RNDN);
      break;
    case c_id::deg_per_rad:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_ui_div(v, 180, v, MPFR_RNDN);
      break;
    case c_id::grad_per_rad:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_ui_div(v, 200, v, MPFR_RNDN);
      break;
    case c_id::turn_per_rad:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_mul_2ui(v, v, 1, MPFR_RNDN);
      mpfr_ui_div(v, 1, v, MPFR_RNDN);
      break;
    case c_id::sqrt1_2:
      mpfr_sqrt_ui(v, 2, MPFR_RNDN);
      mpfr_div_2ui(v, v, 1, MPFR_RNDN);
      break;
    case c_id::sqrt3_2:
      mpfr_sqrt_ui(v, 3, MPFR_RNDN);
      mpfr_div_2ui(v, v, 1, MPFR_RNDN);
      break;
    case c_id::atan_half:
      mpfr_set_d(v, 0.5, MPFR_RNDN);
      mpfr_atan(v, v, MPFR_RNDN);
      break;
    case c_id::atan_3_2:
      mpfr_set_d(v, 1.5, MPFR_RNDN);
      mpfr_atan(v, v, MPFR_RNDN);
      break;
    case c_id::two_over_pi:
      mpfr_const_pi(v, MPFR_RNDN);
      mpfr_ui_div(v, 2, v, MPFR_RNDN);
      break;
  }
}

// |v| < 2^e.
bool abs_below_pow2(mpfr_srcptr v, long e) {
  mp b(64);
  mpfr_set_ui_2exp(b, 1, e, MPFR_RNDN);
  return mpfr_zero_p(v) || mpfr_cmpabs(v, b) < 0;
}

template <class T>
void check_single(const char* name, T value, c_id id) {
  mp c(prec);
  exact(c, id);
  const T want = rotkit_test::round_to<T>(c);
  INFO(name << " (" << (std::is_same_v<T, float> ? "float" : "double") << "): header "
            << hex(static_cast<double>(value)) << ", RN(c) = " << hex(static_cast<double>(want)));
  CHECK(rotkit_test::same_bits(value, want));
}

template <class T>
void check_pair(const char* name, dword<T> value, c_id id) {
  mp c(prec);
  exact(c, id);
  const T hi = rotkit_test::round_to<T>(c);
  mp rest(prec);
  mpfr_sub_d(rest, c, static_cast<double>(hi), MPFR_RNDN);  // exact: c has 2048 bits, hi few
  const T lo = rotkit_test::round_to<T>(rest);
  INFO(name << " (" << (std::is_same_v<T, float> ? "float" : "double") << "): header {"
            << hex(static_cast<double>(value.hi)) << ", " << hex(static_cast<double>(value.lo)) << "}, MPFR {"
            << hex(static_cast<double>(hi)) << ", " << hex(static_cast<double>(lo)) << "}");
  CHECK(rotkit_test::same_bits(value.hi, hi));
  CHECK(rotkit_test::same_bits(value.lo, lo));
}

template <class T>
void check_all() {
  using k = constants<T>;
  check_pair<T>("pi_2", k::pi_2, c_id::pi_2);
  check_pair<T>("pi", k::pi, c_id::pi);
  check_pair<T>("pi_4", k::pi_4, c_id::pi_4);
  check_pair<T>("two_pi", k::two_pi, c_id::two_pi);
  check_pair<T>("pi_180", k::pi_180, c_id::pi_180);
  check_pair<T>("pi_200", k::pi_200, c_id::pi_200);
  check_pair<T>("deg_per_rad", k::deg_per_rad, c_id::deg_per_rad);
  check_pair<T>("grad_per_rad", k::grad_per_rad, c_id::grad_per_rad);
  check_pair<T>("turn_per_rad", k::turn_per_rad, c_id::turn_per_rad);
  check_single<T>("sqrt1_2", k::sqrt1_2, c_id::sqrt1_2);
  check_single<T>("sqrt3_2", k::sqrt3_2, c_id::sqrt3_2);
  check_pair<T>("atan_half", k::atan_half, c_id::atan_half);
  check_pair<T>("atan_3_2", k::atan_3_2, c_id::atan_3_2);
  check_single<T>("two_over_pi", k::two_over_pi, c_id::two_over_pi);
}

template <class T>
void check_cody_waite() {
  using k = constants<T>;
  constexpr const char* tn = std::is_same_v<T, float> ? "float" : "double";
  constexpr long digits = rotkit_test::target_format<T>::digits;
  constexpr mpfr_prec_t piece_bits = std::is_same_v<T, float> ? 12 : 33;
  constexpr std::size_t n = sizeof(k::cody_waite_pi_2) / sizeof(k::cody_waite_pi_2[0]);
  // The limit: a power of two 2^L with piece_bits + L <= digits.
  mp lim(64);
  rotkit_test::set_exact(lim.get(), k::cody_waite_limit);
  INFO(tn << " cody_waite_limit = " << hex(static_cast<double>(k::cody_waite_limit)));
  REQUIRE(mpfr_min_prec(lim) == 1);  // a power of two
  const long log2_limit = static_cast<long>(mpfr_get_exp(lim)) - 1;
  CHECK(piece_bits + log2_limit <= digits);
  // The pieces.
  mp rest(prec);
  exact(rest, c_id::pi_2);
  mp piece(prec);
  for (std::size_t i = 0; i < n; ++i) {
    T want = T(0);
    if (i + 1 < n) {
      mpfr_set_prec(piece, piece_bits);
      mpfr_set(piece, rest, MPFR_RNDZ);                     // truncated to piece_bits significant bits
      want = static_cast<T>(mpfr_get_d(piece, MPFR_RNDN));  // exact
    } else {
      want = rotkit_test::round_to<T>(rest);
    }
    INFO(tn << " cody_waite_pi_2[" << i << "]: header " << hex(static_cast<double>(k::cody_waite_pi_2[i])) << ", MPFR "
            << hex(static_cast<double>(want)));
    CHECK(rotkit_test::same_bits(k::cody_waite_pi_2[i], want));
    if (i + 1 < n) {
      // k * piece exact for |k| < limit: the piece needs at most digits - log2(limit) bits.
      mp pm(64);
      rotkit_test::set_exact(pm.get(), k::cody_waite_pi_2[i]);
      CHECK(static_cast<long>(mpfr_min_prec(pm)) + log2_limit <= digits);
    }
    mpfr_sub_d(rest, rest, static_cast<double>(want), MPFR_RNDN);  // exact
  }
  // What the pieces leave out of pi/2 (the reduction's error per unit of k).
  INFO(tn << " pi/2 - sum of pieces = " << mpfr_get_d(rest, MPFR_RNDN));
  CHECK(abs_below_pow2(rest, std::is_same_v<T, float> ? -75 : -150));
}

}  // namespace

TEST_CASE("constants: double pairs and values equal MPFR", "[constants][mpfr][REQ-ACC-6]") { check_all<double>(); }

TEST_CASE("constants: float pairs and values equal MPFR", "[constants][mpfr][REQ-ACC-6]") { check_all<float>(); }

TEST_CASE("constants: Cody-Waite pieces of pi/2 and their limit", "[constants][mpfr][REQ-ACC-6]") {
  check_cody_waite<double>();  // float's pieces: tests/sincos_table_test.cpp
}

TEST_CASE("constants: 40 limbs of 2/pi equal MPFR", "[constants][mpfr][REQ-ACC-6]") {
  constexpr std::size_t limbs = sizeof(rotkit::detail::two_over_pi_bits) / sizeof(rotkit::detail::two_over_pi_bits[0]);
  STATIC_REQUIRE(limbs == 40);
  mp f(prec);  // 1280 bits are used; 768 more guard them
  mpfr_const_pi(f, MPFR_RNDN);
  mpfr_ui_div(f, 2, f, MPFR_RNDN);  // 2/pi < 1: every bit is after the binary point
  mp ip(prec);
  for (std::size_t j = 0; j < limbs; ++j) {
    mpfr_mul_2ui(f, f, 32, MPFR_RNDN);  // exact
    mpfr_rint_floor(ip, f, MPFR_RNDN);  // the next 32 bits
    const auto want = static_cast<std::uint32_t>(mpfr_get_ui(ip, MPFR_RNDN));
    mpfr_sub(f, f, ip, MPFR_RNDN);  // exact
    char buf[96];
    std::snprintf(buf, sizeof buf, "limb %zu: header 0x%08X, MPFR 0x%08X", j,
                  static_cast<unsigned>(rotkit::detail::two_over_pi_bits[j]), static_cast<unsigned>(want));
    INFO(buf);
    CHECK(rotkit::detail::two_over_pi_bits[j] == want);
  }
}
