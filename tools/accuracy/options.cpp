// The accuracy tool's command line: see tools/accuracy/main.cpp for the options.
#include "options.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>

namespace accuracy {
namespace {

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: accuracy [--samples N] [--threads N] [--seed S] [--histogram FILE] [--only GROUPS] "
               "[--exhaustive-float[=FUNCS]] [--exhaustive-strict] [--exhaustive-slice K] "
               "[--exhaustive-chunks A:B]\n"
               "  GROUPS: comma-separated, from trig degrees turns gradians atan atan2 sqrt hypot tan "
               "tan-units asin-acos, or inverse (= tan,tan-units,asin-acos)\n"
               "  FUNCS: comma-separated, from sin cos tan asin acos atan sqrt, or all (default: sin,cos)\n");
  std::exit(1);
}

}  // namespace

options parse(int argc, char** argv) {
  options o;
  bool exh_list = false;  // --exhaustive-float=LIST given
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage();
      return argv[++i];
    };
    if (a == "--samples") {
      o.samples = static_cast<std::uint64_t>(std::stod(value()));
    } else if (a == "--threads") {
      o.threads = static_cast<unsigned>(std::stoul(value()));
      if (o.threads == 0) usage();
    } else if (a == "--seed") {
      o.seed = std::stoull(value());
    } else if (a == "--histogram") {
      o.histogram_file = value();
    } else if (a == "--only") {
      std::fill(std::begin(o.groups), std::end(o.groups), false);
      std::string list = value() + ",";
      for (std::size_t pos = 0; pos < list.size();) {
        const std::size_t comma = list.find(',', pos);
        const std::string key = list.substr(pos, comma - pos);
        pos = comma + 1;
        if (key == "inverse") {
          o.groups[group_tan] = o.groups[group_tan_units] = o.groups[group_asin_acos] = true;
          continue;
        }
        bool known = false;
        for (int k = 0; k < group_count; ++k) {
          if (key == group_keys[k]) {
            o.groups[static_cast<std::size_t>(k)] = true;
            known = true;
          }
        }
        if (!known) usage();
      }
    } else if (a == "--exhaustive-float") {
      o.exhaustive = true;
    } else if (a.rfind("--exhaustive-float=", 0) == 0) {
      o.exhaustive = true;
      exh_list = true;
      std::string list = a.substr(std::strlen("--exhaustive-float=")) + ",";
      for (std::size_t pos = 0; pos < list.size();) {
        const std::size_t comma = list.find(',', pos);
        const std::string key = list.substr(pos, comma - pos);
        pos = comma + 1;
        bool known = false;
        for (int f = 0; f < exh_count; ++f) {
          if (key == exh_keys[f] || key == "all") {
            o.exh_sel[f] = true;
            known = true;
          }
        }
        if (!known) usage();
      }
    } else if (a == "--exhaustive-slice") {
      o.slice = std::stoull(value());
      if (o.slice == 0) usage();
    } else if (a == "--exhaustive-chunks") {
      const std::string v = value();
      const std::size_t colon = v.find(':');
      if (colon == std::string::npos) usage();
      o.chunk_lo = std::stoull(v.substr(0, colon));
      o.chunk_hi = std::stoull(v.substr(colon + 1));
      if (o.chunk_lo >= o.chunk_hi || o.chunk_hi > 256) usage();
    } else if (a == "--exhaustive-strict") {
      o.exhaustive = true;
      o.strict = true;
    } else {
      usage();
    }
  }
  if (o.exhaustive && !exh_list) o.exh_sel[exh_sin] = o.exh_sel[exh_cos] = true;
  return o;
}

}  // namespace accuracy
