// rotkit/detail/parse_literal.hpp: the value of a numeric literal, from its characters, correctly
// rounded to float or double, at compile time.
//
// What: rotkit::detail::literal_value<T, Cs...> is the value of the C++ integer or floating literal
// spelled by the characters Cs... (as a literal operator template `template <char... Cs>
// operator""_x()` receives them: no suffix), rounded once, to nearest with ties to even, to T
// (float or double, IEEE binary32 / binary64). Accepted spellings: decimal, octal (017), hex (0x1F)
// and binary (0b101) integers of any length, decimal floating literals (1.5, .5, 5., 1e10, 1.5E-3,
// 1e+3) and hex floating literals (0x1.8p3, 0x.8P-1), all with digit separators (1'000).
//
// Why: the cooked form of a floating literal operator receives the literal as the widest floating
// type (80-bit extended precision on x86); converting that to double rounds a second time, which
// gives a wrong last bit for some literals (double rounding), and rotkit uses no extended-precision
// type at all. Reading the characters and rounding once avoids both.
//
// How: decimal literals become an exact big integer D and a power of ten, D * 10^E. For E >= 0 the
// exact product D * 5^E is formed; for E < 0 a 64-bit quotient of D * 2^s / 5^-E is computed by long
// division, the remainder giving a sticky bit. Binary-based literals (hex, octal, binary) are exact
// in a 64-bit accumulator plus a sticky bit. One rounding (guard + sticky, ties to even, gradual
// underflow) then gives the bits, and __builtin_bit_cast the value. Everything is constexpr, with
// fixed-size arrays: no heap, no exceptions, no recursion, no extended-precision type.
//
// Limits:
//  - Only the first 800 significant decimal digits are kept; when more are given, a nonzero digit is
//    appended in their place (a sticky digit). This is still exact rounding: every rounding boundary
//    of a double (a double, or the midpoint of two) has at most 768 significant digits (113 for
//    float), so none can lie strictly between the kept digits and the true value. Any number of
//    digits is accepted.
//  - Any exponent is accepted (it saturates at +-10^15 while being read, far beyond any literal's
//    digit count, so the result is unaffected). A result too large for T, or a nonzero literal that
//    rounds to zero in T, is a compile error ("rotkit: angle literal is out of range for the type:
//    ..."). Zero literals (0, 0.0, 0x0p0) give +0.
//  - Cost in constant evaluation: linear in the literal's length; the worst case (more than 800
//    digits, value near the subnormal range) stays below a tenth of Clang's default
//    -fconstexpr-steps and GCC's default -fconstexpr-ops-limit; only literals of tens of
//    thousands of characters exceed them (tools/literal_check/gen.py --cost prints the counts).
//  - T must be float or double with IEEE binary32 / binary64 formats (checked).
#ifndef ROTKIT_DETAIL_PARSE_LITERAL_HPP
#define ROTKIT_DETAIL_PARSE_LITERAL_HPP

#include <cstdint>
#include <limits>
#include <type_traits>

namespace rotkit::detail {
namespace literal_parse_impl {

enum class status : unsigned char { ok, malformed, overflow, underflow, capacity };

struct result {
  std::uint64_t bits = 0;  // the IEEE encoding (low 32 bits for float)
  status st = status::ok;
};

constexpr result fail(status s) noexcept {
  result r;
  r.st = s;
  return r;
}

// A binary floating format: values are M * 2^q, 0 < M < 2^p, qmin <= q <= qmax.
struct format {
  int p = 0;              // significand bits, hidden bit included (24, 53)
  std::int64_t qmin = 0;  // q of the subnormals (-149, -1074)
  std::int64_t qmax = 0;  // q of the top binade (104, 971)
  std::int64_t lmin = 0;  // a decimal literal d.ddd * 10^L with L < lmin surely rounds to 0,
  std::int64_t lmax = 0;  // one with L > lmax surely overflows
};

template <class T>
constexpr format format_of() noexcept {
  using lim = std::numeric_limits<T>;
  format f;
  f.p = lim::digits;
  f.qmin = std::int64_t{lim::min_exponent} - lim::digits;
  f.qmax = std::int64_t{lim::max_exponent} - lim::digits;
  // 0.30103 ~ log10(2) (the division truncates towards zero); the margins make the bounds safe:
  // 10^(lmax+1) > 2^(qmax+p) > the largest finite value, 10^lmin < 2^(qmin-1) = half the smallest.
  f.lmin = f.qmin * 30103 / 100000 - 3;
  f.lmax = (f.qmax + f.p) * 30103 / 100000 + 1;
  return f;
}

// ---- Rounding ----------------------------------------------------------------------------------

constexpr int bit_length(std::uint64_t x) noexcept {
  int r = 0;
  while (x != 0) {
    x >>= 1;
    ++r;
  }
  return r;
}

// Rounds (m + t) * 2^e to the format, where t = 0 if !sticky and 0 < t < 1 if sticky. m != 0; when
// sticky, m must have at least p + 2 bits (so that t lies below the guard bit).
constexpr result round_to(const format& f, std::uint64_t m, std::int64_t e, bool sticky) noexcept {
  const int len = bit_length(m);
  if (sticky && len < f.p + 2) return fail(status::capacity);  // not reached: callers keep >= 57 bits
  std::int64_t q = e + len - f.p;
  if (q < f.qmin) q = f.qmin;
  const std::int64_t shift = q - e;  // bits of m below the last kept bit
  std::uint64_t sig = 0;
  if (shift <= 0) {
    sig = m << (-shift);  // exact: sig < 2^p
  } else if (shift <= 64) {
    const std::uint64_t half = std::uint64_t{1} << (shift - 1);
    const std::uint64_t rest = shift == 64 ? m : m & ((half << 1) - 1);
    sig = shift == 64 ? 0 : m >> shift;
    if (rest > half || (rest == half && (sticky || (sig & 1) != 0))) ++sig;
    if (sig == (std::uint64_t{1} << f.p)) {  // rounded up to the next binade
      sig >>= 1;
      ++q;
    }
  }  // else: below half of the smallest subnormal, sig stays 0
  if (sig == 0) return fail(status::underflow);
  if (q > f.qmax) return fail(status::overflow);
  const std::uint64_t hidden = std::uint64_t{1} << (f.p - 1);
  // sig < hidden only for subnormals (q == qmin): biased exponent 0. A subnormal that rounded up
  // to `hidden` gets biased exponent 1, which is right.
  const std::uint64_t biased = sig >= hidden ? static_cast<std::uint64_t>(q - f.qmin + 1) : 0;
  result r;
  r.bits = (biased << (f.p - 1)) | (sig & (hidden - 1));
  return r;
}

// ---- A fixed-capacity unsigned big integer ----------------------------------------------------

// 800 kept digits + 1 sticky digit: D < 10^801 (2661 bits). Divisors 5^k, k <= 801 + 326, shifted
// by 63 bits: 2678 bits. 90 limbs (2880 bits) hold both, with margin; exceeding it is reported.
inline constexpr int max_digits = 800;
inline constexpr int big_limbs = 90;

struct big {
  std::uint32_t w[big_limbs] = {};  // little-endian limbs; w[n-1] != 0 when n > 0
  int n = 0;
  bool over = false;  // capacity exceeded (then the value is garbage)
};

constexpr void push_limb(big& a, std::uint64_t limb) noexcept {
  if (a.n == big_limbs) {
    a.over = true;
    return;
  }
  a.w[a.n] = static_cast<std::uint32_t>(limb);
  ++a.n;
}

// a = a * f + add
constexpr void mul_add(big& a, std::uint32_t f, std::uint32_t add) noexcept {
  std::uint64_t carry = add;
  for (int i = 0; i < a.n; ++i) {
    const std::uint64_t t = std::uint64_t{a.w[i]} * f + carry;
    a.w[i] = static_cast<std::uint32_t>(t);
    carry = t >> 32;
  }
  if (carry != 0) push_limb(a, carry);
}

// a = a * 5^k
constexpr void mul_pow5(big& a, std::int64_t k) noexcept {
  constexpr std::uint32_t pow5_13 = 1220703125U;  // 5^13, the largest power of 5 below 2^32
  for (; k >= 13 && !a.over; k -= 13) mul_add(a, pow5_13, 0);
  std::uint32_t f = 1;
  for (; k > 0; --k) f *= 5U;
  mul_add(a, f, 0);
}

constexpr int bit_length(const big& a) noexcept {
  return a.n == 0 ? 0 : (a.n - 1) * 32 + bit_length(std::uint64_t{a.w[a.n - 1]});
}

// a = a * 2^s, s >= 0
constexpr void shift_left(big& a, std::int64_t s) noexcept {
  if (a.n == 0 || s == 0) return;
  const std::int64_t len = bit_length(a) + s;
  if (len > std::int64_t{big_limbs} * 32) {
    a.over = true;
    return;
  }
  const int limbs = static_cast<int>(s / 32);
  const int bits = static_cast<int>(s % 32);
  const int n = static_cast<int>((len + 31) / 32);
  for (int i = n - 1; i >= 0; --i) {  // downwards: reads at indices <= i, not yet overwritten
    const int j = i - limbs;
    const std::uint32_t hi = (j >= 0 && j < a.n) ? a.w[j] : 0U;
    const std::uint32_t lo = (j >= 1 && j - 1 < a.n) ? a.w[j - 1] : 0U;
    a.w[i] = bits == 0 ? hi : ((hi << bits) | (lo >> (32 - bits)));
  }
  a.n = n;
}

// a = floor(a / 2)
constexpr void shift_right_1(big& a) noexcept {
  for (int i = 0; i < a.n; ++i) {
    const std::uint32_t next = i + 1 < a.n ? a.w[i + 1] : 0U;
    a.w[i] = (a.w[i] >> 1) | (next << 31);
  }
  if (a.n > 0 && a.w[a.n - 1] == 0) --a.n;
}

constexpr int compare(const big& a, const big& b) noexcept {
  if (a.n != b.n) return a.n < b.n ? -1 : 1;
  for (int i = a.n - 1; i >= 0; --i) {
    if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
  }
  return 0;
}

// a = a - b, requires a >= b
constexpr void subtract(big& a, const big& b) noexcept {
  std::uint64_t borrow = 0;
  for (int i = 0; i < a.n; ++i) {
    const std::uint64_t sub = (i < b.n ? std::uint64_t{b.w[i]} : 0U) + borrow;
    const std::uint64_t cur = a.w[i];
    a.w[i] = static_cast<std::uint32_t>(cur - sub);  // modulo 2^32
    borrow = cur < sub ? 1U : 0U;
  }
  while (a.n > 0 && a.w[a.n - 1] == 0) --a.n;
}

// The 64 bits of a starting at bit pos.
constexpr std::uint64_t bits_at(const big& a, int pos) noexcept {
  std::uint64_t r = 0;
  for (int k = 0; k < 3; ++k) {
    const int li = pos / 32 + k;
    if (li >= a.n) break;
    const std::uint64_t limb = a.w[li];
    const int sh = 32 * k - pos % 32;
    if (sh < 0) {
      r |= limb >> (-sh);
    } else if (sh < 64) {
      r |= limb << sh;
    }
  }
  return r;
}

// Whether a has a nonzero bit below bit pos.
constexpr bool any_below(const big& a, int pos) noexcept {
  const int li = pos / 32;
  for (int i = 0; i < li && i < a.n; ++i) {
    if (a.w[i] != 0) return true;
  }
  const std::uint32_t mask = (std::uint32_t{1} << (pos % 32)) - 1U;
  return li < a.n && (a.w[li] & mask) != 0;
}

// Returns floor(a / (c / 2^63)) and leaves the remainder in a, where c = b * 2^63 and
// 2^62 * b <= a < 2^64 * b (so the quotient has 63 or 64 bits). Restoring binary long division.
constexpr std::uint64_t divide(big& a, big& c) noexcept {
  std::uint64_t q = 0;
  for (int bit = 63; bit >= 0; --bit) {  // c == b * 2^bit here
    if (compare(a, c) >= 0) {
      subtract(a, c);
      q |= std::uint64_t{1} << bit;
    }
    shift_right_1(c);
  }
  return q;
}

// ---- Parsing -----------------------------------------------------------------------------------

constexpr int digit_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

constexpr bool is_decimal_digit(char c) noexcept { return c >= '0' && c <= '9'; }

inline constexpr std::int64_t exponent_cap = 1000000000000000;  // 10^15

// Reads [sign] digit-sequence (separators allowed) from s[i..n) into e, saturating at +-10^15.
// Returns false if malformed.
constexpr bool read_exponent(const char* s, int n, int i, std::int64_t& e) noexcept {
  bool negative = false;
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    negative = s[i] == '-';
    ++i;
  }
  bool any = false;
  std::int64_t v = 0;
  for (; i < n; ++i) {
    if (s[i] == '\'') continue;
    if (!is_decimal_digit(s[i])) return false;
    any = true;
    v = v * 10 + (s[i] - '0');
    if (v > exponent_cap) v = exponent_cap;
  }
  e = negative ? -v : v;
  return any;
}

// Hex (bits 4, with optional fraction and p-exponent), octal (3) and binary (1) literals.
// Keeps the leading digits exactly in a 64-bit accumulator (at least 61 bits of them) and folds
// the rest into a sticky bit.
constexpr result binary_based(const format& f, const char* s, int n, int start, int bits) noexcept {
  const bool hex = bits == 4;
  const std::uint64_t limit = std::uint64_t{1} << (64 - bits);
  std::uint64_t m = 0;
  std::int64_t e = 0;
  bool sticky = false;
  bool point = false;
  bool any = false;
  int i = start;
  for (; i < n; ++i) {
    const char c = s[i];
    if (c == '\'') continue;
    if (hex && c == '.') {
      if (point) return fail(status::malformed);
      point = true;
      continue;
    }
    if (hex && (c == 'p' || c == 'P')) break;
    const int d = digit_value(c);
    if (d < 0 || d >= (1 << bits)) return fail(status::malformed);
    any = true;
    if (m < limit) {
      m = (m << bits) | static_cast<std::uint64_t>(d);
      if (point) e -= bits;
    } else {
      sticky = sticky || d != 0;
      if (!point) e += bits;
    }
  }
  if (!any) return fail(status::malformed);
  if (i < n) {
    std::int64_t pe = 0;
    if (!read_exponent(s, n, i + 1, pe)) return fail(status::malformed);
    e += pe;
  } else if (point) {
    return fail(status::malformed);  // a hex fraction needs its binary exponent
  }
  if (m == 0) return result{};
  return round_to(f, m, e, sticky);
}

// Decimal integer and floating literals.
constexpr result decimal(const format& f, const char* s, int n) noexcept {
  // Pass 1: digit count, position of the point, first and last nonzero digit, exponent.
  std::int64_t nd = 0, int_digits = 0, first = -1, last = -1;
  bool point = false;
  int i = 0;
  for (; i < n; ++i) {
    const char c = s[i];
    if (c == '\'') continue;
    if (c == '.') {
      if (point) return fail(status::malformed);
      point = true;
      int_digits = nd;
      continue;
    }
    if (c == 'e' || c == 'E') break;
    if (!is_decimal_digit(c)) return fail(status::malformed);
    if (c != '0') {
      if (first < 0) first = nd;
      last = nd;
    }
    ++nd;
  }
  if (nd == 0) return fail(status::malformed);
  if (!point) int_digits = nd;
  std::int64_t ex = 0;
  if (i < n && !read_exponent(s, n, i + 1, ex)) return fail(status::malformed);
  if (first < 0) return result{};  // zero

  // value = 0.d(first)... * 10^(L+1), i.e. the first significant digit has weight 10^L
  const std::int64_t lead = ex + int_digits - 1 - first;
  if (lead > f.lmax) return fail(status::overflow);
  if (lead < f.lmin) return fail(status::underflow);
  const std::int64_t count = last - first + 1;
  const std::int64_t keep = count < max_digits ? count : max_digits;

  // Pass 2: the kept digits, 9 at a time, into D.
  big d;
  std::uint32_t chunk = 0, scale = 1;
  std::int64_t idx = 0;
  for (int j = 0; j < n && idx < first + keep; ++j) {
    const char c = s[j];
    if (c == 'e' || c == 'E') break;
    if (!is_decimal_digit(c)) continue;
    if (idx >= first) {
      chunk = chunk * 10U + static_cast<std::uint32_t>(c - '0');
      scale *= 10U;
      if (scale == 1000000000U) {
        mul_add(d, scale, chunk);
        chunk = 0;
        scale = 1;
      }
    }
    ++idx;
  }
  std::int64_t digits = keep;
  if (count > keep) {  // the dropped digits include the last nonzero one: sticky digit
    chunk = chunk * 10U + 1U;
    scale *= 10U;
    ++digits;
  }
  if (scale > 1) mul_add(d, scale, chunk);
  const std::int64_t e10 = lead - (digits - 1);  // value = D * 10^e10

  std::uint64_t m = 0;
  std::int64_t e2 = 0;
  bool sticky = false;
  if (e10 >= 0) {
    // D * 10^e10 = (D * 5^e10) * 2^e10, exact (fewer than 1040 bits since lead <= lmax).
    mul_pow5(d, e10);
    if (d.over) return fail(status::capacity);
    const int len = bit_length(d);
    if (len <= 64) {
      m = bits_at(d, 0);
      e2 = e10;
    } else {
      m = bits_at(d, len - 64);
      sticky = any_below(d, len - 64);
      e2 = e10 + len - 64;
    }
  } else {
    // D / 5^k * 2^-k: scale so that the quotient has 63..64 bits, divide, remainder -> sticky.
    const std::int64_t k = -e10;
    big b;
    push_limb(b, 1);
    mul_pow5(b, k);
    const std::int64_t s2 = std::int64_t{bit_length(b)} + 63 - bit_length(d);
    if (s2 >= 0) {
      shift_left(d, s2);  // D * 2^s2 / 5^k
    } else {
      shift_left(b, -s2);  // D / (5^k * 2^-s2)
    }
    shift_left(b, 63);
    if (d.over || b.over) return fail(status::capacity);
    m = divide(d, b);
    sticky = d.n != 0;
    e2 = -k - s2;
  }
  return round_to(f, m, e2, sticky);
}

constexpr result convert(const format& f, const char* s, int n) noexcept {
  if (n <= 0) return fail(status::malformed);
  if (n >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return binary_based(f, s, n, 2, 4);
  if (n >= 2 && s[0] == '0' && (s[1] == 'b' || s[1] == 'B')) return binary_based(f, s, n, 2, 1);
  if (s[0] == '0') {  // octal integer, unless it is a decimal floating literal such as 0.5 or 0e0
    bool floating = false;
    for (int i = 0; i < n; ++i) floating = floating || s[i] == '.' || s[i] == 'e' || s[i] == 'E';
    if (!floating) return binary_based(f, s, n, 0, 3);
  }
  return decimal(f, s, n);
}

template <class T>
constexpr T from_bits(std::uint64_t b) noexcept {
  if constexpr (std::is_same<T, float>::value) {
    return __builtin_bit_cast(float, static_cast<std::uint32_t>(b));
  } else if constexpr (std::is_same<T, double>::value) {
    return __builtin_bit_cast(double, b);
  } else {
    return T{};
  }
}

template <class T>
inline constexpr bool is_supported =
    (std::is_same<T, float>::value && sizeof(float) == 4 && std::numeric_limits<float>::digits == 24) ||
    (std::is_same<T, double>::value && sizeof(double) == 8 && std::numeric_limits<double>::digits == 53);

template <class T, char... Cs>
struct parse {
  static_assert(is_supported<T>, "rotkit: literal_value<T, ...>: T must be float or double (IEEE binary32/binary64)");
  static constexpr char chars[sizeof...(Cs) + 1] = {Cs..., '\0'};
  static constexpr result r =
      is_supported<T> ? convert(format_of<T>(), static_cast<const char*>(chars), static_cast<int>(sizeof...(Cs)))
                      : result{};
  static_assert(r.st != status::overflow,
                "rotkit: angle literal is out of range for the type: too large (it would overflow)");
  static_assert(r.st != status::underflow,
                "rotkit: angle literal is out of range for the type: too small (a nonzero literal "
                "would round to zero)");
  static_assert(r.st != status::malformed, "rotkit: malformed numeric literal");
  static_assert(r.st != status::capacity, "rotkit: literal exceeds the capacity of the literal parser's big integer");
  static constexpr T value = from_bits<T>(r.bits);
};

}  // namespace literal_parse_impl

// The value of the numeric literal spelled by Cs..., correctly rounded (round-to-nearest-even) to T.
// T is float or double. Evaluated only at compile time.
template <class T, char... Cs>
inline constexpr T literal_value = literal_parse_impl::parse<T, Cs...>::value;

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_PARSE_LITERAL_HPP
