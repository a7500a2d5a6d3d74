// The accuracy tool's output: the Markdown tables and the histogram CSV (see report.hpp).
#include "report.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace accuracy {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ulps(double v) {
  if (std::isinf(v)) return "inf";
  return fmt(v < 1000 ? "%.3f" : "%.3g", v);
}

std::string pct(std::uint64_t k, std::uint64_t n) {
  if (n == 0) return "-";
  return fmt("%.4f", 100.0 * static_cast<double>(k) / static_cast<double>(n));
}

}  // namespace

void print_tables(report& rep) {
  // (func_order, type, range_order) is unique per row: a plain sort is deterministic.
  std::sort(rep.rows.begin(), rep.rows.end(), [](const row& a, const row& b) {
    if (a.func_order != b.func_order) return a.func_order < b.func_order;
    if (a.type != b.type) return a.type < b.type;  // "double" before "float"
    return a.range_order < b.range_order;
  });
  std::printf("| function | type | range | samples | max ULP | mean ULP | %% CR | glibc max ULP | glibc %% CR |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const row& r : rep.rows) {
    const err_stat& k = r.a.rk;
    const err_stat& g = r.a.gl;
    const std::uint64_t inputs = r.func == "math::sincos" ? k.n / 2 : k.n;
    std::printf("| %s | %s | %s | %" PRIu64 " | %s | %s | %s | %s | %s |\n", r.func.c_str(), r.type.c_str(),
                r.range.c_str(), inputs, ulps(k.max).c_str(),
                fmt("%.4f", k.n ? k.sum / static_cast<double>(k.n) : 0.0).c_str(), pct(k.cr, k.n).c_str(),
                ulps(g.max).c_str(), pct(g.cr, g.n).c_str());
  }
  std::printf(
      "\nmath::sincos rows count both members (2 results per input). For degrees/turns/gradians\n"
      "the glibc columns are std::sin(x * k), k = RN(2π/period): glibc has no such functions.\n");

  std::printf("\n#### Worst inputs (rotkit)\n\n");
  std::printf("| function | type | range | max ULP | input | rotkit result | RN(exact) |\n");
  std::printf("|---|---|---|---:|---|---|---|\n");
  for (const row& r : rep.rows) {
    const err_stat& k = r.a.rk;
    if (!k.has_worst) continue;
    char in[160];
    if (r.two_args) std::snprintf(in, sizeof in, "(%a, %a)", k.wx, k.wy);
    else std::snprintf(in, sizeof in, "%a (%.17g)", k.wx, k.wx);
    char got[64], ex[64];
    std::snprintf(got, sizeof got, "%a", k.wgot);
    std::snprintf(ex, sizeof ex, "%a", k.wexact);
    std::printf("| %s | %s | %s | %.3f | %s | %s | %s |\n", r.func.c_str(), r.type.c_str(), r.range.c_str(), k.max, in,
                got, ex);
  }

  bool any_check = false;
  for (const row& r : rep.rows) any_check = any_check || r.has_mismatch_check;
  if (any_check) {
    std::uint64_t total = 0;
    std::string bad;
    for (const row& r : rep.rows) {
      if (!r.has_mismatch_check) continue;
      total += r.a.mismatches;
      if (r.a.mismatches != 0)
        bad += "  " + r.func + " " + r.type + " " + r.range + ": " + std::to_string(r.a.mismatches) + "\n";
    }
    std::printf(
        "\nsincos bit identity (math::sincos vs math::sin/cos, rotkit::sincos vs rotkit::sin/cos of "
        "degrees/turns/gradians, every sample): %" PRIu64 " mismatches\n%s",
        total, bad.c_str());
  }
  for (const std::string& n : rep.notes) std::printf("\n%s\n", n.c_str());
}

void write_histogram(const std::string& file, const histogram& h) {
  std::ofstream out(file);
  if (!out) {
    std::fprintf(stderr, "error: cannot write %s\n", file.c_str());
    std::exit(1);
  }
  std::size_t last = 0;
  for (std::size_t k = 0; k < hist_size; ++k)
    if (h.rk[k] != 0 || h.gl[k] != 0) last = k;
  last = std::max(last, std::size_t{hist_bins_per_ulp} - 1);
  out << "ulp_lo,ulp_hi,rotkit_double_sin,glibc_double_sin\n";
  for (std::size_t k = 0; k <= last; ++k) {
    if (k == hist_size - 1) {
      out << hist_max_ulp << ",inf," << h.rk[k] << ',' << h.gl[k] << '\n';
    } else {
      out << fmt("%.2f", static_cast<double>(k) / hist_bins_per_ulp) << ','
          << fmt("%.2f", static_cast<double>(k + 1) / hist_bins_per_ulp) << ',' << h.rk[k] << ',' << h.gl[k] << '\n';
    }
  }
}

}  // namespace accuracy
