// rotkit-gen's command line: parse_options turns argv into options or an error message.
//
// Kept apart from the generator and from I/O so that it can be fuzzed on its own (libFuzzer:
// split the input at NUL bytes into argv). It never throws on its own account (std::bad_alloc
// aside), never reads past argv[argc - 1], accepts argc <= 0 and null entries, and rejects every
// malformed value with a message naming the option and the problem.
//
//   const char* argv[] = {"rotkit-gen", "--type", "q31", "-n", "1000"};
//   const rotkit_gen::parse_result r = rotkit_gen::parse_options(5, argv);
//   // r.ok(), r.opts.type == value_type::q31, r.opts.entries == 1000
#ifndef ROTKIT_GEN_OPTIONS_HPP
#define ROTKIT_GEN_OPTIONS_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rotkit_gen {

enum class function { sin, cos, sincos };
enum class value_type { q15, q31, f32, f64 };
enum class language { c99, cxx17 };
enum class action { generate, help, version };

/// [first/den, last/den) turns; `kind` only chooses the wording of the metadata and default name.
struct table_range {
  enum class kind { full, quarter, custom };
  kind k = kind::full;
  std::int64_t first = 0;
  std::int64_t last = 1;
  std::int64_t den = 1;
};

/// Largest N accepted: 2^20 entries (8 MiB as double sincos) is far beyond any flash; the bound
/// keeps every generated file and every run of the generator small.
inline constexpr std::size_t max_entries = std::size_t{1} << 20;

struct options {
  function fn = function::sincos;     // default: a sine/cosine table for motor control ...
  value_type type = value_type::q15;  // ... in Q15 ...
  std::size_t entries = 256;          // ... of 256 entries ...
  table_range range{};                // ... over a full turn
  std::string name;                   // C identifier; empty: default_name(*this)
  language lang = language::c99;
  std::string output;             // empty or "-": standard output
  std::vector<std::string> args;  // argv[1..], for the metadata's command line
};

struct parse_result {
  action act = action::generate;
  options opts;
  std::string error;  // empty on success
  bool ok() const noexcept { return error.empty(); }
};

/// Parses argv[1 .. argc-1] (argv[0] is ignored). Each option may be given once, as
/// `--opt VALUE`, `--opt=VALUE` or (short forms) `-x VALUE`. Post-condition on success: the range
/// is valid for the number of entries (rotkit::lut::is_valid_range) and the name (given or
/// default) is a usable C identifier.
parse_result parse_options(int argc, const char* const* argv);

/// The --help text.
std::string usage();

/// rotkit_<function>_<type>_<N>[_quarter | _<first>_<last>_<den>], e.g. rotkit_sincos_q15_256.
std::string default_name(const options& o);

const char* function_name(function f) noexcept;
const char* type_name(value_type t) noexcept;

}  // namespace rotkit_gen

#endif  // ROTKIT_GEN_OPTIONS_HPP
