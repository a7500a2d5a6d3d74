// fuzz/literal.cpp — libFuzzer target rotkit_fuzz_literal: the angle-literal parser
// (include/rotkit/detail/parse_literal.hpp), whose entry literal_parse_impl::convert(format, chars,
// length) is constexpr and so callable at run time on arbitrary bytes.
//
// Checks:
//   * any bytes: no out-of-bounds read (ASan: the input buffer has exactly `size` bytes), no
//     undefined behaviour (UBSan), a status among the five enumerators;
//   * a valid C++ integer or floating literal without suffix (the only strings a literal
//     operator template can receive; valid_literal() below implements [lex.icon] and
//     [lex.fcon] of C++17, digit separators included): the status and bits equal MPFR's reading
//     of the same literal (mpfr_strtofr in base 10, 16, 8 or 2, directly at 24 or 53 bits with
//     the exponent range of float or double and mpfr_subnormalize: one rounding to nearest-even,
//     subnormals included) — ok with RN(value); overflow iff RN overflows; underflow iff a
//     nonzero literal rounds to 0; zero literals give +0. `capacity` must never be returned for
//     a valid literal (the parser's comment: "not reached").
//
// Input: byte 0 bit 0 selects float (0) or double (1); the rest is the literal's text.
#include <rotkit/detail/parse_literal.hpp>

#include <cstdint>
#include <cstdio>
#include <string>

#include "common.hpp"
#include "mpfr_oracle.hpp"

namespace {

namespace lp = rotkit::detail::literal_parse_impl;

[[noreturn]] void violation(const char* type, const char* s, std::size_t n, const char* what, unsigned long long got,
                            unsigned long long want) {
  std::fprintf(
      stderr,
      "\nrotkit_fuzz_literal: VIOLATION (%s): %s\n  literal (%zu chars): \"%.*s\"\n  got 0x%llx, expected 0x%llx\n",
      type, what, n, static_cast<int>(n > 400 ? 400 : n), s, got, want);
  __builtin_trap();
}

bool is_dec(char c) { return c >= '0' && c <= '9'; }
bool is_oct(char c) { return c >= '0' && c <= '7'; }
bool is_bin(char c) { return c == '0' || c == '1'; }
bool is_hex(char c) { return is_dec(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// A digit sequence with optional single separators between digits ("1'000"); returns the number
// of characters consumed (0 if s[i] is not a digit).
template <class P>
std::size_t digit_seq(const char* s, std::size_t n, std::size_t i, P digit) {
  const std::size_t start = i;
  if (i >= n || !digit(s[i])) return 0;
  ++i;
  while (i < n) {
    if (digit(s[i])) {
      ++i;
    } else if (s[i] == '\'' && i + 1 < n && digit(s[i + 1])) {
      i += 2;
    } else {
      break;
    }
  }
  return i - start;
}

enum class kind { invalid, decimal, octal, hex, binary };

// C++17 integer-literal / floating-literal grammar, no suffix.
kind valid_literal(const char* s, std::size_t n) {
  if (n == 0) return kind::invalid;
  if (n >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    std::size_t i = 2;
    const std::size_t a = digit_seq(s, n, i, is_hex);
    i += a;
    bool point = false;
    std::size_t b = 0;
    if (i < n && s[i] == '.') {
      point = true;
      ++i;
      b = digit_seq(s, n, i, is_hex);
      i += b;
    }
    if (a == 0 && b == 0) return kind::invalid;
    if (i == n) return point ? kind::invalid : kind::hex;  // a hex floating literal needs p
    if (s[i] != 'p' && s[i] != 'P') return kind::invalid;
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t e = digit_seq(s, n, i, is_dec);
    return (e != 0 && i + e == n) ? kind::hex : kind::invalid;
  }
  if (n >= 2 && s[0] == '0' && (s[1] == 'b' || s[1] == 'B')) {
    const std::size_t a = digit_seq(s, n, 2, is_bin);
    return (a != 0 && 2 + a == n) ? kind::binary : kind::invalid;
  }
  std::size_t i = 0;
  const std::size_t a = digit_seq(s, n, i, is_dec);
  i += a;
  bool floating = false;
  std::size_t b = 0;
  if (i < n && s[i] == '.') {
    floating = true;
    ++i;
    b = digit_seq(s, n, i, is_dec);
    i += b;
  }
  if (a == 0 && b == 0) return kind::invalid;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    floating = true;
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t e = digit_seq(s, n, i, is_dec);
    if (e == 0) return kind::invalid;
    i += e;
  }
  if (i != n) return kind::invalid;
  if (floating) return kind::decimal;
  if (s[0] != '0') return kind::decimal;
  return digit_seq(s, n, 0, is_oct) == n ? kind::octal : kind::invalid;  // 0, 017, 0'7
}

template <class T>
void check(const char* s, std::size_t n) {
  const lp::format f = lp::format_of<T>();
  const lp::result r = lp::convert(f, s, static_cast<int>(n));
  const auto st = static_cast<unsigned>(r.st);
  if (st > static_cast<unsigned>(lp::status::capacity))
    violation(rotkit_fuzz::type_name<T>(), s, n, "status out of range", st, 0);
  const kind k = valid_literal(s, n);
  if (k == kind::invalid) return;  // the compiler never passes such a string; only safety is checked

  // MPFR's reading: without separators; octal in base 8 (the leading 0 is a digit there).
  std::string text;
  text.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (s[i] != '\'') text.push_back(s[i]);
  const int base = k == kind::hex ? 16 : k == kind::binary ? 2 : k == kind::octal ? 8 : 10;
  // mpfr_strtofr reads the exponent into a long: beyond that it goes wrong (found by this
  // target: e-32499999999999999949 read as an overflow). Clamp exponents of more than 12 digits
  // to 10^12, which changes nothing: with fewer than 10^6 digits, any |exponent| above 10^7
  // already means overflow, underflow or zero (the parser itself saturates at 10^15).
  if (k == kind::decimal || k == kind::hex) {
    const std::size_t e = text.find_first_of(k == kind::hex ? "pP" : "eE");
    if (e != std::string::npos) {
      std::size_t d = e + 1;
      if (d < text.size() && (text[d] == '+' || text[d] == '-')) ++d;
      std::size_t z = d;
      while (z + 1 < text.size() && text[z] == '0') ++z;
      if (text.size() - z > 12) text.replace(d, std::string::npos, "1000000000000");
    }
  }
  const mpfr_exp_t old_emin = mpfr_get_emin();
  const mpfr_exp_t old_emax = mpfr_get_emax();
  // IEEE binary32/64 in MPFR's convention (significand in [1/2, 1)): emax = 128 / 1024,
  // emin = emin_ieee - p + 2 = -148 / -1073, so that subnormalize sees the subnormals.
  mpfr_set_emin(std::is_same_v<T, float> ? -148 : -1073);
  mpfr_set_emax(std::is_same_v<T, float> ? 128 : 1024);
  mpfr_clear_flags();
  rotkit_test::mp v(std::numeric_limits<T>::digits);
  char* end = nullptr;
  int t = mpfr_strtofr(v, text.c_str(), &end, base, MPFR_RNDN);
  t = mpfr_subnormalize(v, t, MPFR_RNDN);
  const bool consumed = end == text.c_str() + text.size();
  const bool overflow = mpfr_inf_p(v) != 0;
  const bool zero = mpfr_zero_p(v) != 0;
  const double d = mpfr_get_d(v, MPFR_RNDN);  // exact: v has T's precision and range
  mpfr_set_emin(old_emin);
  mpfr_set_emax(old_emax);
  if (!consumed) violation(rotkit_fuzz::type_name<T>(), s, n, "harness: MPFR did not read the whole literal", 0, 0);

  const char* type = rotkit_fuzz::type_name<T>();
  if (r.st == lp::status::capacity) violation(type, s, n, "valid literal: status capacity (\"not reached\")", st, 0);
  if (r.st == lp::status::malformed) violation(type, s, n, "valid literal reported malformed", st, 0);
  if (overflow) {
    if (r.st != lp::status::overflow) violation(type, s, n, "overflows in T but status is not overflow", st, 2);
    return;
  }
  if (zero && t != 0) {  // nonzero literal that rounds to 0
    if (r.st != lp::status::underflow) violation(type, s, n, "rounds to zero in T but status is not underflow", st, 3);
    return;
  }
  if (r.st != lp::status::ok) violation(type, s, n, "representable literal not reported ok", st, 0);
  const auto want = rotkit_fuzz::bits_of(static_cast<T>(d));
  if (r.bits != want) violation(type, s, n, "bits differ from MPFR's correctly rounded value", r.bits, want);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The parser sees exactly size - 1 bytes: reading past them is an ASan report. The bytes stay
  // in libFuzzer's own buffer, so the one after the end is its redzone.
  const char* s = reinterpret_cast<const char*>(data + 1);
  if ((data[0] & 1u) != 0) {
    check<double>(s, size - 1);
  } else {
    check<float>(s, size - 1);
  }
  return 0;
}
