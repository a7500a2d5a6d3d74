// Brute-force checker for rotkit::detail::literal_value (include/rotkit/detail/parse_literal.hpp).
// Run (from the repository root; needs python3, g++ and clang++-19):
//     python3 tools/literal_check/gen.py --cases 6000        (add --cost for constexpr step counts)
// gen.py generates literal spellings, writes them as lines of LC_* macro calls to case files in a
// temporary directory and compiles this file once per case file, with each compiler, as
//     <cxx> -std=c++17 <rotkit warning flags> -Werror -fno-exceptions -fno-rtti -fsyntax-only
//           -Iinclude -DROTKIT_LITERAL_CASES='"<case file>"' tools/literal_check/literal_check.cpp
// at the compilers' default constexpr limits. A case is a namespace-scope static_assert: the
// literal, read by rotkit through a literal operator template (the suffix is pasted on, so the
// compiler itself splits the literal into characters, exactly as for rotkit's angle literals), must
// equal both the exact reference computed by gen.py (a hex float, correctly rounded with rational
// arithmetic) and the compiler's own conversion of the same spelling.
#include <rotkit/detail/parse_literal.hpp>

#include <cstdint>

namespace literal_check {

template <char... Cs>
constexpr double operator""_lcd() {
  return rotkit::detail::literal_value<double, Cs...>;
}
template <char... Cs>
constexpr float operator""_lcf() {
  return rotkit::detail::literal_value<float, Cs...>;
}

constexpr bool same(double a, double b) {
  return __builtin_bit_cast(std::uint64_t, a) == __builtin_bit_cast(std::uint64_t, b);
}
constexpr bool same(float a, float b) {
  return __builtin_bit_cast(std::uint32_t, a) == __builtin_bit_cast(std::uint32_t, b);
}

}  // namespace literal_check

// LC_DOUBLE(literal, reference, plain): `plain` is the compiler's value of the same spelling
// (the literal itself, or a cast of an integer literal; the reference again when no integer type
// can hold it).
#define LC_DOUBLE(lit, ref, plain) \
  static_assert(literal_check::same(lit##_lcd, ref) && literal_check::same(lit##_lcd, plain), "literal_check: " #lit);
#define LC_FLOAT(lit, ref, plain) \
  static_assert(literal_check::same(lit##_lcf, ref) && literal_check::same(lit##_lcf, plain), "literal_check: " #lit);
// Only evaluates the literal: for out-of-range literals (a case file holding one of these must fail
// to compile, with rotkit's "out of range for the type" message) and for gen.py --cost.
#define LC_EVAL_DOUBLE(lit) inline constexpr double lc_value = lit##_lcd;
#define LC_EVAL_FLOAT(lit) inline constexpr float lc_value = lit##_lcf;

using literal_check::operator""_lcd;
using literal_check::operator""_lcf;

#ifdef ROTKIT_LITERAL_CASES
#include ROTKIT_LITERAL_CASES
#endif
