// rotkit-gen: computes the table with rotkit::lut's run-time-N entry functions (the code that
// computes the constexpr tables) and writes it as a C99 or C++17 header.
#include "generate.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include <rotkit/lut.hpp>

#ifndef ROTKIT_GEN_VERSION
#error "ROTKIT_GEN_VERSION (rotkit's version string) is set by tools/rotkit-gen/CMakeLists.txt"
#endif

namespace rotkit_gen {
namespace {

struct value {
  std::uint64_t bits;   // the stored bytes as an unsigned integer (two's complement / IEEE-754)
  std::string literal;  // exact C literal
};

struct column {
  std::vector<value> values;
  double max_error = 0.0;            // max |entry - exact| over unsaturated values, in LSB / ULP
  std::size_t saturated = 0;         // q formats: values whose RN is +1, stored as max()
  double max_error_saturated = 0.0;  // max |entry - exact| over those, in LSB (<= 1)
};

struct type_info {
  const char* c_type;    // C99 spelling (<stdint.h>)
  const char* cxx_type;  // C++ spelling (<cstdint>)
  int bytes;
  int frac_bits;     // q formats; 0 for float/double
  const char* unit;  // of the error
  const char* rotkit_type;
};

type_info info(value_type t) {
  switch (t) {
    case value_type::q15: return {"int16_t", "std::int16_t", 2, 15, "LSB", "rotkit::q15"};
    case value_type::q31: return {"int32_t", "std::int32_t", 4, 31, "LSB", "rotkit::q31"};
    case value_type::f32: return {"float", "float", 4, 0, "ULP", "float"};
    case value_type::f64: return {"double", "double", 8, 0, "ULP", "double"};
  }
  return {"?", "?", 0, 0, "?", "?"};
}

// %a prints the exact binary value (glibc: as many hex digits as needed); hex-float literals are
// C99 and C++17, so the compiler reads back exactly these bits, with no decimal rounding step.
std::string hex_literal(double v, bool is_float) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return std::string(buf) + (is_float ? "f" : "");
}

template <class V>
value encode(V v) {
  if constexpr (std::is_same_v<V, float>) {
    std::uint32_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return {b, hex_literal(static_cast<double>(v), true)};
  } else if constexpr (std::is_same_v<V, double>) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return {b, hex_literal(v, false)};
  } else {
    const auto raw = static_cast<std::int64_t>(v.raw());
    constexpr int width = static_cast<int>(sizeof(v.raw())) * 8;
    const std::uint64_t mask = (std::uint64_t{1} << width) - 1;
    // The most negative value has no literal of its type: write it as an expression of int.
    std::string lit =
        raw == -(std::int64_t{1} << (width - 1)) && width == 32 ? "(-2147483647 - 1)" : std::to_string(raw);
    return {static_cast<std::uint64_t>(raw) & mask, lit};
  }
}

template <class V>
double as_double(V v) {
  if constexpr (std::is_same_v<V, float> || std::is_same_v<V, double>) return static_cast<double>(v);
  else return v.to_double();
}

// One column (sin or cos) of the table, with its error against the exact value. The reference is
// rotkit's double-word evaluation of the same exact rational angle (relative error < 2^-92, see
// lut.hpp): far below the half-LSB / half-ULP being measured.
template <class V>
bool make_column(const options& o, bool cosine, column& col, std::string& error) {
  const rotkit::lut::turn_range rg{o.range.first, o.range.last, o.range.den};
  const type_info ti = info(o.type);
  col.values.reserve(o.entries);
  for (std::size_t k = 0; k < o.entries; ++k) {
    const std::optional<V> e =
        cosine ? rotkit::lut::try_cos_entry<V>(rg, o.entries, k) : rotkit::lut::try_sin_entry<V>(rg, o.entries, k);
    if (!e) {
      error = "entry " + std::to_string(k) + " (" + (cosine ? "cos" : "sin") +
              ") could not be computed: rotkit could not decide its rounding";
      return false;
    }
    col.values.push_back(encode(*e));
    const auto a =
        rotkit::detail::table_angle(rg, static_cast<std::int64_t>(o.entries), static_cast<std::int64_t>(k), cosine);
    const auto exact = rotkit::detail::sin_turns(a.m, a.d, true).v;
    const double x = as_double(*e);
    // x - hi is exact when x and hi are within a factor 2 (Sterbenz), else below 2^-53 of itself.
    const double diff = std::fabs((x - exact.hi) - exact.lo);
    double unit = 0.0;
    if (ti.frac_bits != 0) {
      unit = std::ldexp(1.0, -ti.frac_bits);
      if (exact.hi + exact.lo >= 1.0 - unit / 2) {  // RN (ties to even) gives +1, stored as max()
        ++col.saturated;
        if (diff / unit > col.max_error_saturated) col.max_error_saturated = diff / unit;
        continue;
      }
    } else if (exact.hi != 0.0) {
      int ex = 0;
      static_cast<void>(std::frexp(exact.hi, &ex));  // |hi| in [2^(ex-1), 2^ex)
      unit = std::ldexp(1.0, ex - (o.type == value_type::f32 ? 24 : 53));
    }
    if (unit != 0.0 && diff / unit > col.max_error) col.max_error = diff / unit;
  }
  return true;
}

std::string upper(const std::string& s) {
  std::string u = s;
  for (char& ch : u)
    if (ch >= 'a' && ch <= 'z') ch = static_cast<char>(ch - 'a' + 'A');
  return u;
}

// Shell-quoted, so that the line can be pasted back (comment_safe then makes it safe inside a
// /* */ comment: no "*/", no "??" (a C99 trigraph start), only printable ASCII).
std::string command_line(const options& o) {
  std::string cmd = "rotkit-gen";
  for (const std::string& a : o.args) {
    bool plain = !a.empty();
    for (const char ch : a) {
      const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                      std::strchr("_./:=+-,@%^", ch) != nullptr;
      if (!ok) plain = false;
    }
    cmd += ' ';
    if (plain) {
      cmd += a;
    } else {
      cmd += '\'';
      for (const char ch : a) cmd += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      cmd += '\'';
    }
  }
  return cmd;
}

std::string comment_safe(const std::string& cmd) {
  std::string safe;
  static const char hex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    const auto u = static_cast<unsigned char>(cmd[i]);
    if (u < 0x20 || u >= 0x7f) {
      safe += "\\x";
      safe += hex[u >> 4];
      safe += hex[u & 15u];
    } else if (cmd[i] == '/' && !safe.empty() && safe.back() == '*') {
      safe += "\\/";
    } else if (cmd[i] == '?' && !safe.empty() && safe.back() == '?') {
      safe += "\\?";
    } else {
      safe += cmd[i];
    }
  }
  return safe;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08lx", static_cast<unsigned long>(v));
  return buf;
}

std::string range_text(const table_range& r) {
  const auto frac = [&r](std::int64_t v) {
    return r.den == 1 ? std::to_string(v) : std::to_string(v) + "/" + std::to_string(r.den);
  };
  std::string s = "[" + frac(r.first) + ", " + frac(r.last) + ") turn";
  if (r.k == table_range::kind::full) s += " (full turn)";
  if (r.k == table_range::kind::quarter) s += " (quarter wave)";
  return s;
}

}  // namespace

bool generate_header(const options& o, std::string& out, std::string& error) {
  const type_info ti = info(o.type);
  const bool want_sin = o.fn != function::cos;
  const bool want_cos = o.fn != function::sin;
  const bool pairs = o.fn == function::sincos;
  const bool cxx = o.lang == language::cxx17;
  column s;
  column c;
  bool ok = true;
  const auto build = [&](bool cosine, column& col) {
    switch (o.type) {
      case value_type::q15: return make_column<rotkit::q15>(o, cosine, col, error);
      case value_type::q31: return make_column<rotkit::q31>(o, cosine, col, error);
      case value_type::f32: return make_column<float>(o, cosine, col, error);
      case value_type::f64: return make_column<double>(o, cosine, col, error);
    }
    return false;
  };
  if (want_sin) ok = ok && build(false, s);
  if (want_cos) ok = ok && build(true, c);
  if (!ok) return false;

  // Checksum over the stored bytes in table order: sin then cos of each entry for pairs.
  std::uint32_t h = fnv1a_basis;
  for (std::size_t k = 0; k < o.entries; ++k) {
    if (want_sin) h = fnv1a_step(h, s.values[k].bits, ti.bytes);
    if (want_cos) h = fnv1a_step(h, c.values[k].bits, ti.bytes);
  }
  const std::size_t n = o.entries;
  const std::size_t count = (want_sin ? n : 0) + (want_cos ? n : 0);
  const std::size_t saturated = s.saturated + c.saturated;
  const double max_error = s.max_error > c.max_error ? s.max_error : c.max_error;
  const double max_error_sat =
      s.max_error_saturated > c.max_error_saturated ? s.max_error_saturated : c.max_error_saturated;
  const std::string N = std::to_string(n);
  const std::string U = upper(o.name);
  const std::string guard = "ROTKIT_GEN_" + U + (cxx ? "_HPP" : "_H");
  const std::string entry_type = o.name + "_entry";
  const std::string ctype = cxx ? ti.cxx_type : ti.c_type;
  const std::string fnname = function_name(o.fn);
  const std::string rotkit_call = std::string("rotkit::lut::") + fnname + "_table<" + ti.rotkit_type + ", " + N +
                                  ">(rotkit::lut::turn_range{" + std::to_string(o.range.first) + ", " +
                                  std::to_string(o.range.last) + ", " + std::to_string(o.range.den) + "})";

  std::string t;
  const std::size_t slash = o.output.find_last_of('/');
  const std::string file = o.output.empty() ? o.name + (cxx ? ".hpp" : ".h")
                                            : (slash == std::string::npos ? o.output : o.output.substr(slash + 1));
  t += "/* " + comment_safe(file) +
       ": generated by rotkit-gen (rotkit " ROTKIT_GEN_VERSION "). Do not edit: regenerate with the command below.\n";
  t += " *\n";
  t += " * Command:   " + comment_safe(command_line(o)) + "\n";
  t += " * Table:     " + o.name + "[" + N + "], ";
  if (pairs) t += "{sin, cos} pairs of ";
  else t += std::string(fnname) + " values, ";
  if (ti.frac_bits != 0)
    t += "Q" + std::to_string(ti.frac_bits) + " (" + ti.c_type + ", value = raw / 2^" + std::to_string(ti.frac_bits) +
         ")\n";
  else t += std::string(ti.c_type) + " (IEEE-754 binary" + std::to_string(ti.bytes * 8) + ")\n";
  t += " * Angles:    theta_k = (FIRST N + k (LAST - FIRST)) / (DEN N) turns, k = 0 .. N-1, exact rationals\n";
  t += " *            with FIRST/DEN = " + std::to_string(o.range.first) + "/" + std::to_string(o.range.den) +
       ", LAST/DEN = " + std::to_string(o.range.last) + "/" + std::to_string(o.range.den) + ", N = " + N +
       ": the range " + range_text(o.range) + "\n";
  t += " * Formula:   ";
  if (want_sin) t += "sin(2 pi theta_k)";
  if (pairs) t += ", ";
  if (want_cos) t += "cos(2 pi theta_k)";
  t += "; 1 turn = 2 pi rad\n";
  if (ti.frac_bits != 0) {
    t += " * Rounding:  the exact value rounded once, to nearest with ties to even, on the 2^-" +
         std::to_string(ti.frac_bits) + " grid, then saturated:\n";
    t += " *            +1 (and anything within half an LSB of it) is stored as 2^" + std::to_string(ti.frac_bits) +
         " - 1; -1 is exact (" + std::to_string(saturated) + " of " + std::to_string(count) + " values saturated)\n";
  } else {
    t += " * Rounding:  the exact value rounded once to " + std::string(ti.c_type) +
         ", to nearest with ties to even (correctly rounded)\n";
  }
  t += " * Max error: |value - exact| <= " + fmt("%.6f", max_error) + " " + ti.unit + " over the " +
       std::to_string(count - saturated) + (ti.frac_bits != 0 ? " unsaturated" : "") + " values (bound: 0.5 " +
       ti.unit + (ti.frac_bits != 0 ? "" : " of the exact value") + ")";
  if (saturated != 0)
    t += ";\n *            " + fmt("%.6f", max_error_sat) + " LSB over the saturated ones (bound: 1 LSB)";
  t += "\n *            (measured by rotkit-gen against a double-word evaluation, relative error < 2^-92)\n";
  t += " * Checksum:  FNV-1a 32-bit over the values' bytes, each " + std::to_string(ti.bytes) +
       " bytes little-endian (" + (ti.frac_bits != 0 ? "two's complement" : "IEEE-754 bits") + "),\n";
  t += " *            in table order" + std::string(pairs ? " (sin, then cos, of each entry)" : "") + ": " + hex32(h) +
       "\n";
  t += " * Source:    the values of " + rotkit_call + "\n";
  t += " *            (include/rotkit/lut.hpp); rotkit-gen computes them with the same code at run time.\n";
  if (cxx)
    t += " * Checks:    static_asserts below (checksum; with ROTKIT_GEN_VERIFY defined and rotkit on the include\n"
         " *            path, every value against rotkit's constexpr table).\n";
  t += " */\n";
  t += "#ifndef " + guard + "\n#define " + guard + "\n\n";

  if (cxx) {
    t += "#if !defined(__cplusplus) || __cplusplus < 201703L\n#error \"" + o.name +
         ".hpp is a C++17 header (rotkit-gen --lang c writes a C99 one)\"\n#endif\n\n";
    t += "#include <cstddef>\n#include <cstdint>\n";
    if (o.type == value_type::f32 || o.type == value_type::f64)
      t += "#if __cplusplus >= 202002L && defined(__has_include)\n#if __has_include(<bit>)\n#include "
           "<bit>\n#endif\n#endif\n";
    t += "\n";
    t += "inline constexpr std::size_t " + o.name + "_size = " + N + ";\n";
    if (ti.frac_bits != 0)
      t += "inline constexpr int " + o.name + "_frac_bits = " + std::to_string(ti.frac_bits) + ";\n";
    t += "inline constexpr std::uint32_t " + o.name + "_fnv1a = " + hex32(h) + "u;\n";
    if (pairs) t += "struct " + entry_type + " {\n  " + ctype + " sin;\n  " + ctype + " cos;\n};\n";
    t += "\ninline constexpr " + (pairs ? entry_type : ctype) + " " + o.name + "[" + N + "] = {\n";
  } else {
    t += "#include <stdint.h>\n\n";
    t += "#define " + U + "_SIZE " + N + "\n";
    if (ti.frac_bits != 0) t += "#define " + U + "_FRAC_BITS " + std::to_string(ti.frac_bits) + "\n";
    t += "#define " + U + "_FNV1A UINT32_C(" + hex32(h) + ")\n";
    if (pairs)
      t += "\ntypedef struct " + entry_type + " {\n  " + ctype + " sin;\n  " + ctype + " cos;\n} " + entry_type + ";\n";
    t += "\n/* static const: constant data (.rodata, i.e. flash), one copy per translation unit that uses it. */\n";
    t += "static const " + (pairs ? entry_type : ctype) + " " + o.name + "[" + N + "] = {\n";
  }

  // Lines of about 100 columns, each starting with the index of its first entry.
  const std::size_t per_line = [&]() -> std::size_t {
    const std::size_t w = o.type == value_type::q15   ? 7
                          : o.type == value_type::f64 ? 24
                          : o.type == value_type::f32 ? 16
                                                      : 13;
    const std::size_t per = 88 / (pairs ? 2 * w + 4 : w);
    return per == 0 ? 1 : per;
  }();
  const std::size_t index_width = std::to_string(n - 1).size();
  for (std::size_t k = 0; k < n; ++k) {
    if (k % per_line == 0) {
      std::string idx = std::to_string(k);
      t += "  /* " + std::string(index_width - idx.size(), ' ') + idx + " */";
    }
    t += ' ';
    if (pairs) t += "{" + s.values[k].literal + ", " + c.values[k].literal + "}";
    else t += (want_sin ? s : c).values[k].literal;
    if (k + 1 < n) t += ',';
    if ((k + 1) % per_line == 0 || k + 1 == n) t += '\n';
  }
  t += "};\n";

  if (cxx) {
    const std::string D = o.name + "_detail";
    const std::size_t bytes = count * static_cast<std::size_t>(ti.bytes);
    // Clang's default -fconstexpr-steps (1,048,576) bounds what a static_assert may loop over;
    // 64 KiB of values stays well inside it (measured: docs/embedded.md).
    const bool check_sum = bytes <= 65536;
    const bool is_float = ti.frac_bits == 0;
    t += "\nnamespace " + D + " {\n";
    if (check_sum) {
      if (is_float) t += "#if defined(__cpp_lib_bit_cast) && __cpp_lib_bit_cast >= 201806L\n";
      t += "constexpr std::uint64_t bits(" + ctype + " v) noexcept { return ";
      if (o.type == value_type::q15) t += "static_cast<std::uint16_t>(v)";
      else if (o.type == value_type::q31) t += "static_cast<std::uint32_t>(v)";
      else if (o.type == value_type::f32) t += "std::bit_cast<std::uint32_t>(v)";
      else t += "std::bit_cast<std::uint64_t>(v)";
      t += "; }\n";
      t += "constexpr std::uint32_t step(std::uint32_t h, std::uint64_t v) noexcept {\n"
           "  for (int i = 0; i < " +
           std::to_string(ti.bytes) +
           "; ++i) h = (h ^ static_cast<std::uint32_t>((v >> (8 * i)) & 0xffu)) * std::uint32_t{16777619u};\n"
           "  return h;\n}\n";
      t += "constexpr std::uint32_t fnv1a() noexcept {\n  std::uint32_t h = 2166136261u;  // FNV-1a 32-bit offset "
           "basis\n";
      if (pairs)
        t += "  for (const " + entry_type + "& e : " + o.name + ") h = step(step(h, bits(e.sin)), bits(e.cos));\n";
      else t += "  for (const " + ctype + " v : " + o.name + ") h = step(h, bits(v));\n";
      t += "  return h;\n}\n";
      t += "static_assert(fnv1a() == " + o.name + "_fnv1a, \"rotkit-gen: the values of " + o.name +
           " do not match their checksum (edited?)\");\n";
      if (is_float) t += "#endif\n";
    } else {
      t += "// No checksum static_assert: " + std::to_string(bytes) +
           " bytes of values exceed what a static_assert can hash within Clang's default constexpr step limit.\n";
    }
    t += "}  // namespace " + D + "\n";
    t += "\n#if defined(ROTKIT_GEN_VERIFY)\n#include <rotkit/lut.hpp>\nnamespace " + D + " {\n";
    t += "inline constexpr auto reference = " + rotkit_call + ";\n";
    t += "constexpr bool same_as_rotkit() noexcept {\n  for (std::size_t k = 0; k < " + N + "; ++k) {\n";
    const auto get = [&](const std::string& ref, const std::string& gen) {
      return ti.frac_bits != 0 ? ref + ".raw() != " + gen : ref + " != " + gen;
    };
    if (pairs)
      t += "    if (" + get("reference[k].sin", o.name + "[k].sin") + " || " +
           get("reference[k].cos", o.name + "[k].cos") + ") return false;\n";
    else t += "    if (" + get("reference[k]", o.name + "[k]") + ") return false;\n";
    t += "  }\n  return true;\n}\n";
    t += "static_assert(same_as_rotkit(), \"rotkit-gen: " + o.name + " differs from " + fnname +
         "_table in rotkit/lut.hpp\");\n";
    t += "}  // namespace " + D + "\n#endif\n";
  }
  t += "\n#endif /* " + guard + " */\n";
  out = std::move(t);
  return true;
}

}  // namespace rotkit_gen
