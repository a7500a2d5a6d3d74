// rotkit-gen's argument parser (see options.hpp). Hand-written rather than getopt: getopt keeps
// global state and permutes argv, which a fuzzer calling parse_options repeatedly cannot use.
#include "options.hpp"

#include <cstring>

#include <rotkit/lut.hpp>

namespace rotkit_gen {
namespace {

// Values are parsed with their own bound, far below int64 overflow: no arithmetic below can wrap.
constexpr std::int64_t number_limit = std::int64_t{1} << 62;

bool parse_unsigned(const std::string& s, std::int64_t& out) {
  if (s.empty() || s.size() > 19) return false;
  std::int64_t v = 0;
  for (const char ch : s) {
    if (ch < '0' || ch > '9') return false;
    if (v > (number_limit - 10) / 10) return false;  // v 10 + 9 stays below 2^62
    v = v * 10 + (ch - '0');
  }
  out = v;
  return true;
}

struct rational {
  std::int64_t num;
  std::int64_t den;
};

// [-]digits[/digits], denominator > 0.
bool parse_rational(const std::string& s, rational& out) {
  std::string t = s;
  bool negative = false;
  if (!t.empty() && t[0] == '-') {
    negative = true;
    t.erase(0, 1);
  }
  const std::size_t slash = t.find('/');
  std::int64_t num = 0;
  std::int64_t den = 1;
  if (slash == std::string::npos) {
    if (!parse_unsigned(t, num)) return false;
  } else {
    if (!parse_unsigned(t.substr(0, slash), num) || !parse_unsigned(t.substr(slash + 1), den) || den == 0) return false;
  }
  out = {negative ? -num : num, den};
  return true;
}

std::int64_t gcd(std::int64_t a, std::int64_t b) {
  while (b != 0) {
    const std::int64_t r = a % b;
    a = b;
    b = r;
  }
  return a;
}

// a * b if |a b| < 2^62, checked by division before multiplying.
bool checked_mul(std::int64_t a, std::int64_t b, std::int64_t& out) {
  const std::int64_t ua = a < 0 ? -a : a;
  const std::int64_t ub = b < 0 ? -b : b;
  if (ua != 0 && ub >= number_limit / ua) return false;
  out = a * b;
  return true;
}

// "full", "quarter", or FIRST:LAST with rationals in turns (e.g. 1/8:3/8, -3/7:5/7, 0:1).
bool parse_range(const std::string& s, table_range& out, std::string& why) {
  if (s == "full") {
    out = {table_range::kind::full, 0, 1, 1};
    return true;
  }
  if (s == "quarter") {
    out = {table_range::kind::quarter, 0, 1, 4};
    return true;
  }
  const std::size_t colon = s.find(':');
  rational a{};
  rational b{};
  if (colon == std::string::npos || !parse_rational(s.substr(0, colon), a) || !parse_rational(s.substr(colon + 1), b)) {
    why =
        "expected 'full', 'quarter' or FIRST:LAST in turns, each an integer or a fraction P/Q with Q > 0 (e.g. "
        "1/8:3/8)";
    return false;
  }
  // Common denominator lcm(a.den, b.den) = a.den / g * b.den.
  const std::int64_t g = gcd(a.den, b.den);
  std::int64_t den = 0;
  std::int64_t first = 0;
  std::int64_t last = 0;
  if (!checked_mul(a.den / g, b.den, den) || !checked_mul(a.num, den / a.den, first) ||
      !checked_mul(b.num, den / b.den, last)) {
    why = "the numbers are too large";
    return false;
  }
  if (first >= last) {
    why = "the range is empty: FIRST must be less than LAST";
    return false;
  }
  out = {table_range::kind::custom, first, last, den};
  return true;
}

bool is_keyword(const std::string& s) {
  // C99/C11 and C++17 keywords and alternative tokens: the name is used in both languages.
  // clang-format off
  static const char* const words[] = {
      "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
      "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
      "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
      "volatile", "while", "alignas", "alignof", "and", "and_eq", "asm", "bitand", "bitor", "bool",
      "catch", "char16_t", "char32_t", "char8_t", "class", "compl", "concept", "consteval", "constexpr",
      "constinit", "const_cast", "co_await", "co_return", "co_yield", "decltype", "delete",
      "dynamic_cast", "explicit", "export", "false", "friend", "mutable", "namespace", "new", "noexcept",
      "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public",
      "reinterpret_cast", "requires", "static_assert", "static_cast", "template", "this",
      "thread_local", "throw", "true", "try", "typeid", "typename", "using", "virtual", "wchar_t",
      "xor", "xor_eq"};
  // clang-format on
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

// A C identifier that is safe at file scope in C and C++: not reserved (no leading underscore,
// no double underscore), not a keyword, at most 63 characters (C99's guaranteed significant
// length for internal identifiers).
bool check_name(const std::string& s, std::string& why) {
  if (s.empty()) {
    why = "the name is empty";
    return false;
  }
  if (s.size() > 63) {
    why = "the name is longer than 63 characters";
    return false;
  }
  for (const char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
    if (!ok) {
      why = "the name must consist of letters, digits and '_' (a C identifier)";
      return false;
    }
  }
  if (s[0] >= '0' && s[0] <= '9') {
    why = "the name must not start with a digit";
    return false;
  }
  if (s[0] == '_' || s.find("__") != std::string::npos) {
    why = "names starting with '_' or containing '__' are reserved in C and C++";
    return false;
  }
  if (is_keyword(s)) {
    why = "the name is a C or C++ keyword";
    return false;
  }
  return true;
}

// Printable rendering of a user-supplied value inside an error message.
std::string quoted(const std::string& s) {
  std::string out = "'";
  static const char hex[] = "0123456789abcdef";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7f && ch != '\'') {
      out += ch;
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15u];
    }
  }
  return out + "'";
}

struct spec {
  const char* long_name;  // without "--"
  char short_name;        // 0: none
  bool takes_value;
};
const spec specs[] = {
    {"function", 'f', true}, {"type", 't', true},   {"entries", 'n', true}, {"range", 'r', true},  {"name", 0, true},
    {"lang", 'l', true},     {"output", 'o', true}, {"help", 'h', false},   {"version", 0, false},
};
constexpr std::size_t spec_count = sizeof specs / sizeof specs[0];

}  // namespace

const char* function_name(function f) noexcept {
  switch (f) {
    case function::sin: return "sin";
    case function::cos: return "cos";
    case function::sincos: return "sincos";
  }
  return "?";
}

const char* type_name(value_type t) noexcept {
  switch (t) {
    case value_type::q15: return "q15";
    case value_type::q31: return "q31";
    case value_type::f32: return "float";
    case value_type::f64: return "double";
  }
  return "?";
}

std::string default_name(const options& o) {
  std::string n =
      std::string("rotkit_") + function_name(o.fn) + "_" + type_name(o.type) + "_" + std::to_string(o.entries);
  if (o.range.k == table_range::kind::quarter) {
    n += "_quarter";
  } else if (o.range.k == table_range::kind::custom) {
    // Appended piece by piece: GCC 12 at -O3 in C++20 reports a false -Wrestrict for
    // "literal" + std::string&& (GCC bug 105329), and the magnitude is taken unsigned so that
    // INT64_MIN cannot overflow.
    const auto append_part = [&n](std::int64_t v) {
      n += '_';
      if (v < 0) n += 'm';
      const std::uint64_t magnitude =
          v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
      n += std::to_string(magnitude);
    };
    append_part(o.range.first);
    append_part(o.range.last);
    append_part(o.range.den);
  }
  return n;
}

std::string usage() {
  return "Usage: rotkit-gen [OPTION]...\n"
         "Writes a C99 (or C++17) header holding a sine/cosine look-up table whose entries are\n"
         "rotkit's correctly rounded constexpr table entries, with metadata (formula, rounding,\n"
         "maximum error, FNV-1a checksum, rotkit version, command line) and an include guard.\n"
         "Without options: a 256-entry Q15 sine/cosine table over a full turn, to standard output.\n"
         "\n"
         "  -f, --function F   sin, cos or sincos ({sin, cos} pairs)       [sincos]\n"
         "  -t, --type T       q15 (int16_t), q31 (int32_t), float, double [q15]\n"
         "  -n, --entries N    number of entries, 1 .. 1048576             [256]\n"
         "  -r, --range R      full ([0, 1) turn), quarter ([0, 1/4) turn), or\n"
         "                     FIRST:LAST in turns, e.g. 1/8:3/8 or -1/2:1/2 [full]\n"
         "                     entry k is at FIRST + k (LAST - FIRST) / N turns\n"
         "      --name NAME    C identifier of the table [rotkit_<f>_<t>_<N>[_quarter]]\n"
         "  -l, --lang L       c (C99 header) or c++ (C++17 header with static_asserts) [c]\n"
         "  -o, --output FILE  write FILE (via a temporary file in its directory and a rename;\n"
         "                     on any error FILE is left untouched); '-' or none: standard output\n"
         "  -h, --help         this text\n"
         "      --version      rotkit-gen's version (rotkit's)\n"
         "\n"
         "Exit status: 0 success, 1 the table or the output could not be written, 2 bad arguments.\n"
         "Example: rotkit-gen -f sin -t float -n 1024 --name sin_f32 -o sin_f32.h\n";
}

parse_result parse_options(int argc, const char* const* argv) {
  parse_result r;
  bool seen[spec_count] = {};
  const auto fail = [&r](std::string msg) {
    r.error = std::move(msg);
    return r;
  };
  for (int i = 1; argv != nullptr && i < argc; ++i) {
    if (argv[i] == nullptr) return fail("argument " + std::to_string(i) + " is missing (null)");
    const std::string arg = argv[i];
    r.opts.args.push_back(arg);
    const spec* sp = nullptr;
    std::string value;
    bool has_inline_value = false;
    if (arg.size() > 2 && arg[0] == '-' && arg[1] == '-') {
      const std::size_t eq = arg.find('=');
      const std::string key = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
      for (const spec& s : specs)
        if (key == s.long_name) sp = &s;
      if (eq != std::string::npos) {
        has_inline_value = true;
        value = arg.substr(eq + 1);
      }
    } else if (arg.size() == 2 && arg[0] == '-' && arg[1] != '-') {
      for (const spec& s : specs)
        if (s.short_name != 0 && arg[1] == s.short_name) sp = &s;
    }
    if (sp == nullptr) {
      if (arg.empty() || arg[0] != '-' || arg == "-")
        return fail("unexpected argument " + quoted(arg) + " (rotkit-gen takes options only)");
      return fail("unknown option " + quoted(arg));
    }
    const std::string opt_name = std::string("--") + sp->long_name;
    const auto index = static_cast<std::size_t>(sp - specs);
    if (seen[index]) return fail("option " + opt_name + " given twice");
    seen[index] = true;
    if (!sp->takes_value) {
      if (has_inline_value) return fail("option " + opt_name + " takes no value");
      r.act = std::strcmp(sp->long_name, "help") == 0 ? action::help : action::version;
      continue;
    }
    if (!has_inline_value) {
      if (i + 1 >= argc || argv[i + 1] == nullptr) return fail("option " + opt_name + " needs a value");
      value = argv[++i];
      r.opts.args.push_back(value);
    }
    const std::string bad = "invalid value " + quoted(value) + " for " + opt_name + ": ";
    const std::string key = sp->long_name;
    if (key == "function") {
      if (value == "sin") r.opts.fn = function::sin;
      else if (value == "cos") r.opts.fn = function::cos;
      else if (value == "sincos") r.opts.fn = function::sincos;
      else return fail(bad + "expected sin, cos or sincos");
    } else if (key == "type") {
      if (value == "q15") r.opts.type = value_type::q15;
      else if (value == "q31") r.opts.type = value_type::q31;
      else if (value == "float") r.opts.type = value_type::f32;
      else if (value == "double") r.opts.type = value_type::f64;
      else return fail(bad + "expected q15, q31, float or double");
    } else if (key == "entries") {
      std::int64_t n = 0;
      if (!parse_unsigned(value, n) || n < 1 || static_cast<std::uint64_t>(n) > max_entries)
        return fail(bad + "expected a whole number from 1 to " + std::to_string(max_entries));
      r.opts.entries = static_cast<std::size_t>(n);
    } else if (key == "range") {
      std::string why;
      if (!parse_range(value, r.opts.range, why)) return fail(bad + why);
    } else if (key == "name") {
      std::string why;
      if (!check_name(value, why)) return fail(bad + why);
      r.opts.name = value;
    } else if (key == "lang") {
      if (value == "c" || value == "c99") r.opts.lang = language::c99;
      else if (value == "c++" || value == "c++17") r.opts.lang = language::cxx17;
      else return fail(bad + "expected c or c++");
    } else if (key == "output") {
      if (value.empty()) return fail(bad + "the file name is empty");
      r.opts.output = value == "-" ? std::string() : value;
    }
  }
  if (r.act != action::generate) return r;
  const table_range& g = r.opts.range;
  if (!rotkit::lut::is_valid_range(rotkit::lut::turn_range{g.first, g.last, g.den}, r.opts.entries))
    return fail(
        "the range and the number of entries exceed rotkit's limits: with the range as "
        "FIRST/DEN:LAST/DEN (common denominator DEN), |FIRST|, |LAST| < 2^20 DEN, DEN N < 2^48 "
        "and |FIRST| N, |LAST| N < 2^60 are required");
  if (r.opts.name.empty()) {
    r.opts.name = default_name(r.opts);
    std::string why;
    if (!check_name(r.opts.name, why))
      return fail("the default name " + quoted(r.opts.name) + " is not usable (" + why + "): give --name");
  }
  return r;
}

}  // namespace rotkit_gen
