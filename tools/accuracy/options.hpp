// The accuracy tool's command line (tools/accuracy/main.cpp lists the options): parse turns argv
// into options, or prints the usage and exits with status 1.
#ifndef ROTKIT_ACCURACY_OPTIONS_HPP
#define ROTKIT_ACCURACY_OPTIONS_HPP

#include <cstdint>
#include <string>

namespace accuracy {

// The groups of random rows, in the order they run; --only names them by group_keys.
inline constexpr int group_count = 11;
enum group_id : int {
  group_trig,
  group_degrees,
  group_turns,
  group_gradians,
  group_atan,
  group_atan2,
  group_sqrt,
  group_hypot,
  group_tan,
  group_tan_units,
  group_asin_acos
};
inline constexpr const char* group_names[group_count] = {"sin/cos/sincos", "degrees", "turns", "gradians", "atan",
                                                         "atan2",          "sqrt",    "hypot", "tan",      "tan-units",
                                                         "asin-acos"};
inline constexpr const char* group_keys[group_count] = {"trig", "degrees", "turns", "gradians",  "atan",     "atan2",
                                                        "sqrt", "hypot",   "tan",   "tan-units", "asin-acos"};

// The functions of --exhaustive-float=LIST, named by exh_keys.
enum exh_id : int { exh_sin, exh_cos, exh_tan, exh_asin, exh_acos, exh_atan, exh_sqrt, exh_count };
inline constexpr const char* exh_keys[exh_count] = {"sin", "cos", "tan", "asin", "acos", "atan", "sqrt"};

struct options {
  std::uint64_t samples = 1000000;
  unsigned threads = 2;
  std::uint64_t seed = 20240601;
  std::string histogram_file;
  bool groups[group_count] = {true, true, true, true, true, true, true, true, true, true, true};
  bool exhaustive = false;
  bool exh_sel[exh_count] = {};  // functions of the exhaustive mode (default: sin, cos)
  bool strict = false;
  std::uint64_t slice = 256;                 // chunks of the exhaustive run actually done
  std::uint64_t chunk_lo = 0, chunk_hi = 0;  // --exhaustive-chunks A:B (chunk_hi = 0: not given)
};

// The options of argv; on a usage error prints the usage and exits with status 1.
options parse(int argc, char** argv);

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_OPTIONS_HPP
