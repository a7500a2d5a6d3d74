// What the accuracy tool measures and prints: error statistics per table row, the rows and notes
// of the report, and the histogram of double math::sin errors.
#ifndef ROTKIT_ACCURACY_STATS_HPP
#define ROTKIT_ACCURACY_STATS_HPP

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "mpfr_oracle.hpp"

namespace accuracy {

using rotkit_test::mp;

template <class T>
T from_bits(std::uint64_t b) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    const auto u = static_cast<std::uint32_t>(b);
    T r;
    std::memcpy(&r, &u, sizeof r);
    return r;
  } else {
    T r;
    std::memcpy(&r, &b, sizeof r);
    return r;
  }
}

template <class T>
std::uint64_t to_bits(T x) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    std::uint32_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u;
  } else {
    std::uint64_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u;
  }
}

// ---------------------------------------------------------------------------------------------
// Statistics.

struct err_stat {
  std::uint64_t n = 0;
  std::uint64_t cr = 0;
  double max = 0;
  double sum = 0;
  bool has_worst = false;
  double wx = 0, wy = 0;  // worst input(s), widened exactly to double
  double wgot = 0;        // result there
  double wexact = 0;      // RN(exact) there

  void add(double err, bool is_cr, double x, double y, double got, double rn) {
    ++n;
    if (is_cr) ++cr;
    sum += err;
    offer_max(err, x, y, got, rn);
  }
  // An error that counts for the maximum only (its input is already counted in n, cr and sum).
  void offer_max(double err, double x, double y, double got, double rn) {
    if (!has_worst || err > max) {
      has_worst = true;
      max = err;
      wx = x;
      wy = y;
      wgot = got;
      wexact = rn;
    }
  }
  // An input counted in n, cr and sum only (its error enters the maximum through offer_max).
  void add_sum_only(double err, bool is_cr) {
    ++n;
    if (is_cr) ++cr;
    sum += err;
  }
  void merge(const err_stat& o) {
    n += o.n;
    cr += o.cr;
    sum += o.sum;
    if (o.has_worst && (!has_worst || o.max > max)) {
      has_worst = true;
      max = o.max;
      wx = o.wx;
      wy = o.wy;
      wgot = o.wgot;
      wexact = o.wexact;
    }
  }
};

struct acc {
  err_stat rk;                   // rotkit
  err_stat gl;                   // glibc
  std::uint64_t mismatches = 0;  // sincos members that differ from sin/cos (bitwise)
  void merge(const acc& o) {
    rk.merge(o.rk);
    gl.merge(o.gl);
    mismatches += o.mismatches;
  }
};

struct row {
  int func_order;
  std::string func;
  std::string type;
  int range_order;
  std::string range;
  bool two_args;
  bool has_mismatch_check;
  acc a;
};

// The rows of the tables and the lines printed after them.
struct report {
  std::vector<row> rows;
  std::vector<std::string> notes;
};

// Histogram of double math::sin errors, bins of 0.01 ULP up to hist_max ULP plus an overflow bin.
constexpr int hist_bins_per_ulp = 100;
constexpr int hist_max_ulp = 16;
constexpr std::size_t hist_size = std::size_t{hist_bins_per_ulp} * hist_max_ulp + 1;
struct histogram {
  std::vector<std::uint64_t> rk = std::vector<std::uint64_t>(hist_size, 0);
  std::vector<std::uint64_t> gl = std::vector<std::uint64_t>(hist_size, 0);
  static std::size_t bin(double err) {
    if (!(err < static_cast<double>(hist_max_ulp))) return hist_size - 1;
    return static_cast<std::size_t>(err * hist_bins_per_ulp);
  }
};

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// One error measurement: ULP error and correct rounding against the exact value.
template <class T>
using ref = rotkit_test::reference<T>;

template <class T>
void record(err_stat& s, T got, const ref<T>& exact, double x, double y = 0) {
  s.add(exact.ulp_error(got), exact.correctly_rounded(got), x, y, static_cast<double>(got),
        static_cast<double>(exact.rn()));
}

inline double elapsed_s(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_STATS_HPP
