// tools/accuracy/accuracy.cpp — ULP error of rotkit's math functions against MPFR, next to glibc.
//
// Build and run (from the repository root; run.sh does exactly this and passes its arguments on):
//   mkdir -p build/accuracy
//   g++ -std=c++17 -O2 -ffp-contract=off -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion
//       -Wshadow -Wdouble-promotion -Wold-style-cast -Werror -Iinclude -Itests -pthread
//       tools/accuracy/accuracy.cpp -o build/accuracy/accuracy -lmpfr -lgmp       (one line)
//   build/accuracy/accuracy [--samples N] [--threads N] [--seed S] [--histogram FILE]
//                  [--only GROUPS] [--exhaustive-float] [--exhaustive-strict] [--exhaustive-slice K]
//   or simply: tools/accuracy/run.sh [same options]
//
// Options:
//   --samples N          random samples per row (default 1000000; 0 skips the random rows)
//   --threads N          worker threads (default 2). Results do not depend on timing; the mean
//                        ULP's last digits may depend on N (sums are split per thread).
//   --seed S             base seed of the counter-based generator (default 20240601)
//   --histogram FILE     CSV of the double math::sin errors (all its rows), bins of 0.01 ULP,
//                        rotkit and glibc counts side by side
//   --only GROUPS        only these random-row groups, comma-separated, from: trig (sin/cos/
//                        sincos), degrees, turns, gradians, atan, atan2, sqrt, hypot, tan (radians),
//                        tan-units (degrees/turns/gradians), asin-acos; or "inverse" for the last
//                        three (default: all)
//   --exhaustive-float   add rows for math::sin and math::cos over all 2^32 float bit patterns
//   --exhaustive-strict  with --exhaustive-float: MPFR for every input (hours, see below)
//   --exhaustive-slice K with --exhaustive-float: only K of the 256 chunks of 2^24 inputs,
//                        evenly spaced (to time the full run: it takes about 256/K times longer)
//
// Method. Every reference value is MPFR's, computed with tests/mpfr_oracle.hpp at 200 bits;
// error = |computed - exact| / ulp(exact), ulp being that of the target type in the exact
// value's binade (subnormal spacing below the normal range). Each exact value is summarised once
// in MPFR as RN(exact) and (exact - RN(exact)) / ulp (rotkit_test::reference), and each error is
// finished in double arithmetic, exactly for results within a factor 2 of the exact value.
// "% CR" counts results equal to RN(exact) (the MPFR value rounded once to the target type).
// Each random row takes its N samples half uniform in the range and half log-uniform in
// magnitude (from 2^-40, double, or 2^-20, float, up to the bound), random sign; "all finite"
// rows draw random bit patterns and keep the finite ones; "tiny" rows are log-uniform over the
// subnormals and just above them (|x| from 2^-1074 to 2^-1000, float 2^-149 to 2^-120).
// math::sin/cos/sincos and math::tan also get a row "x ≈ kπ/2": within 3 ULPs of k·π/2, k
// log-uniform up to 2^30 (float 2^14), where the remainder of the argument reduction is small
// (for tan: next to its zeros and poles). math::tan also gets "π/2 − d": d log-uniform from
// 2^-40 (float 2^-20) to 1/2, towards the first pole. asin and acos take their own ranges:
// [-1, 1] uniform; |x| <= 1/2 log-uniform from 2^-40 (float 2^-20) ("near 0"); 1 - |x| = k·2^-p
// with k log-uniform in [1, 2^(p-1)] ("near ±1", down to the last ULP below 1); "tiny". Two-argument
// functions draw both arguments that way, independently. The glibc columns evaluate std::sin,
// std::cos, ::sincos, std::atan, std::atan2, std::sqrt, std::hypot (float overloads: sinf, ...)
// on the same samples (and std::tan, std::asin, std::acos); for degrees/turns/gradians glibc has no
// such function, so the column shows what plain code does without rotkit: std::sin(x * k) (and
// std::tan(x * k)), k = RN(2 pi / period) in the same type. Exact poles of tan in those units
// (x = quarter turn + n half turns, exact value infinite) count as correct, error 0, when the
// result is the infinity of C23 tanpi's sign (mpfr_tanu's); any other result there counts as an
// error of +Inf. std::tan(x * k) is never infinite, so glibc's column shows inf for such rows.
//
// Exhaustive float mode. 2^32 inputs through MPFR would take about 4 core-hours, so by default
// the reference is glibc's double-precision sincos() (error below 1 double ULP = 2^-29 float
// ULP) and MPFR at 200 bits recomputes every input where that could change a decision: an
// estimated error within 1e-6 ULP of 0.5 (correct rounding) or of the running maximum (when above
// 1/4), or a reference within 8 double ULPs of a power of two other than 1 (the binade of the
// ULP). Max ULP (when >= 1/4) and % CR are therefore MPFR's; the mean is within 1e-8 ULP of
// MPFR's. One input in 4096 is also checked against MPFR to confirm the double reference's error
// bound (reported on stderr; a violation stops the program with exit status 2).
// --exhaustive-strict sends every input to MPFR instead.
#include <rotkit/trig.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "mpfr_oracle.hpp"

namespace {

using rotkit_test::mp;

constexpr double k_two_pi = 6.283185307179586;  // the period of radians, for the range bounds only

// ---------------------------------------------------------------------------------------------
// Random numbers: counter-based (sample i of stream s is a function of (seed, s, i) only), so
// the samples do not depend on how the work is split between threads.

constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15u;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

class sample_rng {
 public:
  sample_rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept
      : state_(mix64(mix64(seed ^ (stream * 0xd1342543de82ef95u)) + index)) {}
  std::uint64_t next() noexcept {
    state_ += 0x9e3779b97f4a7c15u;
    return mix64(state_);
  }
  double unit() noexcept { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)

 private:
  std::uint64_t state_;
};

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
// Ranges.

enum class range_id { eighth, half, e5, e22, all_finite, tiny, near_half_pi, to_pole, unit_interval, near_zero,
                      near_one };
constexpr range_id all_ranges[] = {range_id::eighth, range_id::half, range_id::e5, range_id::e22,
                                   range_id::all_finite, range_id::tiny};

// Bound of a range for a unit whose full turn is `period` units (2 pi for radians).
double range_bound(range_id r, double period) {
  switch (r) {
    case range_id::eighth: return period / 8;
    case range_id::half: return period / 2;
    case range_id::e5: return 1e5;
    case range_id::e22: return 1e22;
    default: return std::numeric_limits<double>::infinity();
  }
}

// A value drawn for range r: half uniform on [-B, B], half log-uniform in magnitude; "tiny" is
// log-uniform over the subnormals and a little above (2^-1074 .. 2^-1000, 2^-149 .. 2^-120).
template <class T>
T draw(sample_rng& g, range_id r, double period) {
  if (r == range_id::all_finite) {
    for (;;) {
      const T x = from_bits<T>(g.next());
      if (std::isfinite(x)) return x;
    }
  }
  if (r == range_id::near_half_pi) {
    // Within 3 ULPs of k * pi/2 for k log-uniform in [1, 2^30] (float 2^14): small remainders, where
    // the reduction's absolute error matters most.
    constexpr double kmax = std::is_same_v<T, float> ? 14.0 : 30.0;
    const double k = std::floor(std::exp2(kmax * g.unit()));
    constexpr double pi_2_hi = 0x1.921fb54442d18p+0;
    constexpr double pi_2_lo = 0x1.1a62633145c07p-54;
    T x = static_cast<T>(k * pi_2_hi + k * pi_2_lo);  // within about 1 ULP of k * pi/2
    const int steps = static_cast<int>(g.next() % 7) - 3;
    for (int j = 0; j < steps; ++j) x = std::nextafter(x, std::numeric_limits<T>::infinity());
    for (int j = 0; j > steps; --j) x = std::nextafter(x, T(0));
    return (g.next() & 1u) != 0 ? -x : x;
  }
  if (r == range_id::to_pole) {  // pi/2 - d, d log-uniform in [2^-40 (float 2^-20), 1/2]
    const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
    const double d = std::exp2(lo + (-1.0 - lo) * g.unit());
    const T x = static_cast<T>(0x1.921fb54442d18p+0 - d);
    return (g.next() & 1u) != 0 ? -x : x;
  }
  if (r == range_id::unit_interval) return static_cast<T>(2.0 * g.unit() - 1.0);
  if (r == range_id::near_zero) {  // |x| <= 1/2, log-uniform
    const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
    const T x = static_cast<T>(std::exp2(lo + (-1.0 - lo) * g.unit()));
    return (g.next() & 1u) != 0 ? -x : x;
  }
  if (r == range_id::near_one) {  // 1 - k 2^-p, k log-uniform in [1, 2^(p-1)]: each one a T
    constexpr int p = std::numeric_limits<T>::digits;
    const double k = std::floor(std::exp2(static_cast<double>(p - 1) * g.unit()));
    const T x = static_cast<T>(1.0 - std::ldexp(k, -p));
    return (g.next() & 1u) != 0 ? -x : x;
  }
  if (r == range_id::tiny) {
    const double lo = std::is_same_v<T, float> ? -149.0 : -1074.0;
    const double hi = std::is_same_v<T, float> ? -120.0 : -1000.0;
    const double mag = std::exp2(lo + (hi - lo) * g.unit());
    return static_cast<T>((g.next() & 1u) != 0 ? -mag : mag);
  }
  const double b = range_bound(r, period);
  const T bt = static_cast<T>(b);
  T x = T(0);
  if ((g.next() & 1u) != 0) {
    x = static_cast<T>((2.0 * g.unit() - 1.0) * b);
  } else {
    const double lo = std::is_same_v<T, float> ? -20.0 : -40.0;
    const double mag = std::exp2(lo + (std::log2(b) - lo) * g.unit());
    x = static_cast<T>((g.next() & 1u) != 0 ? -mag : mag);
  }
  if (std::fabs(x) > bt) x = std::copysign(bt, x);
  return x;
}

// ---------------------------------------------------------------------------------------------
// Statistics.

struct err_stat {
  std::uint64_t n = 0;
  std::uint64_t cr = 0;
  double max = 0;
  double sum = 0;
  bool has_worst = false;
  double wx = 0, wy = 0;   // worst input(s), widened exactly to double
  double wgot = 0;         // result there
  double wexact = 0;       // RN(exact) there

  void add(double err, bool is_cr, double x, double y, double got, double rn) {
    ++n;
    if (is_cr) ++cr;
    sum += err;
    if (!has_worst || err > max) {
      has_worst = true;
      max = err;
      wx = x;
      wy = y;
      wgot = got;
      wexact = rn;
    }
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
  err_stat rk;   // rotkit
  err_stat gl;   // glibc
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

std::vector<row> g_rows;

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
histogram g_hist;
std::mutex g_hist_mutex;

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

// Runs body(i, accs) for i in [0, n) on `threads` threads; each thread owns a Body built from
// args (MPFR variables are per thread) and a private copy of the accumulators, merged in thread
// order at the end so that the result does not depend on timing.
// CPU seconds (all threads) per function group, for the summary on stderr.
constexpr int group_count = 11;
constexpr const char* group_names[group_count] = {"sin/cos/sincos", "degrees", "turns", "gradians", "atan", "atan2",
                                                  "sqrt", "hypot", "tan", "tan-units", "asin-acos"};
// --only's names for the same groups
constexpr const char* group_keys[group_count] = {"trig", "degrees", "turns", "gradians", "atan", "atan2",
                                                 "sqrt", "hypot", "tan", "tan-units", "asin-acos"};
double g_group_cpu[group_count] = {};

template <class F>
auto timed(int group, F&& f) {
  const std::clock_t c0 = std::clock();
  auto r = f();
  g_group_cpu[group] += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return r;
}

template <class Body, class... Args>
std::vector<acc> run_parallel(std::uint64_t n, unsigned threads, std::size_t nacc, const Args&... args) {
  std::vector<std::vector<acc>> per(threads, std::vector<acc>(nacc));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      Body body(args...);
      const std::uint64_t lo = n * t / threads;
      const std::uint64_t hi = n * (t + 1) / threads;
      for (std::uint64_t i = lo; i < hi; ++i) body(i, per[t]);
      body.finish();
    });
  }
  for (auto& th : pool) th.join();
  std::vector<acc> out(nacc);
  for (unsigned t = 0; t < threads; ++t)
    for (std::size_t k = 0; k < nacc; ++k) out[k].merge(per[t][k]);
  return out;
}

struct job_params {
  std::uint64_t seed;
  std::uint64_t stream;
  range_id range;
};

// ---- bodies ---------------------------------------------------------------------------------

// math::sin, math::cos, math::sincos (rows 0, 1, 2).
template <class T>
struct radian_trig_body {
  job_params p;
  bool histogram_on;
  mp s, c;
  histogram h;
  radian_trig_body(const job_params& jp, bool hist) : p(jp), histogram_on(hist && std::is_same_v<T, double>) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, k_two_pi);
    rotkit_test::exact_sin_cos(s, c, x);
    const T rs = rotkit::math::sin(x);
    const T rc = rotkit::math::cos(x);
    const rotkit::sincos_result<T> rsc = rotkit::math::sincos(x);
    const T gs = std::sin(x);
    const T gc = std::cos(x);
    T gss = 0, gsc = 0;
    if constexpr (std::is_same_v<T, float>) {
      ::sincosf(x, &gss, &gsc);
    } else {
      ::sincos(x, &gss, &gsc);
    }
    const double xd = static_cast<double>(x);
    const ref<T> es(s), ec(c);
    record(a[0].rk, rs, es, xd);
    record(a[0].gl, gs, es, xd);
    record(a[1].rk, rc, ec, xd);
    record(a[1].gl, gc, ec, xd);
    record(a[2].rk, rsc.sin, es, xd);
    record(a[2].rk, rsc.cos, ec, xd);
    record(a[2].gl, gss, es, xd);
    record(a[2].gl, gsc, ec, xd);
    if (!rotkit_test::same_bits(rsc.sin, rs)) ++a[2].mismatches;
    if (!rotkit_test::same_bits(rsc.cos, rc)) ++a[2].mismatches;
    if (histogram_on) {
      ++h.rk[histogram::bin(es.ulp_error(rs))];
      ++h.gl[histogram::bin(es.ulp_error(gs))];
    }
  }
  void finish() {
    if (!histogram_on) return;
    const std::lock_guard<std::mutex> lock(g_hist_mutex);
    for (std::size_t k = 0; k < hist_size; ++k) {
      g_hist.rk[k] += h.rk[k];
      g_hist.gl[k] += h.gl[k];
    }
  }
};

// rotkit::sin / cos / sincos of an angle in unit U (rows 0: sin, 1: cos; sincos is checked for
// bit identity and counted in row 0's mismatches).
template <class T, class U>
struct periodic_trig_body {
  job_params p;
  T k;  // RN(2 pi / period), for the glibc column
  mp s, c;
  periodic_trig_body(const job_params& jp, T kk) : p(jp), k(kk) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, static_cast<double>(U::period));
    rotkit_test::exact_sin_cos_periodic(s, c, x, U::period);
    const rotkit::angle<T, U> ang{x};
    const T rs = rotkit::sin(ang);
    const T rc = rotkit::cos(ang);
    const rotkit::sincos_result<T> rsc = rotkit::sincos(ang);
    const T gs = std::sin(x * k);
    const T gc = std::cos(x * k);
    const double xd = static_cast<double>(x);
    const ref<T> es(s), ec(c);
    record(a[0].rk, rs, es, xd);
    record(a[0].gl, gs, es, xd);
    record(a[1].rk, rc, ec, xd);
    record(a[1].gl, gc, ec, xd);
    if (!rotkit_test::same_bits(rsc.sin, rs)) ++a[0].mismatches;
    if (!rotkit_test::same_bits(rsc.cos, rc)) ++a[1].mismatches;
  }
  void finish() {}
};

template <class T>
struct atan_body {
  job_params p;
  mp e;
  explicit atan_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, k_two_pi);
    rotkit_test::exact_atan(e, x);
    const ref<T> r(e);
    record(a[0].rk, rotkit::math::atan(x), r, static_cast<double>(x));
    record(a[0].gl, static_cast<T>(std::atan(x)), r, static_cast<double>(x));
  }
  void finish() {}
};

template <class T>
struct atan2_body {
  job_params p;
  mp e;
  explicit atan2_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T y = draw<T>(g, p.range, k_two_pi);
    const T x = draw<T>(g, p.range, k_two_pi);
    rotkit_test::exact_atan2(e, y, x);
    const ref<T> r(e);
    record(a[0].rk, rotkit::math::atan2(y, x), r, static_cast<double>(y), static_cast<double>(x));
    record(a[0].gl, static_cast<T>(std::atan2(y, x)), r, static_cast<double>(y), static_cast<double>(x));
  }
  void finish() {}
};

template <class T>
struct sqrt_body {
  job_params p;
  mp e;
  explicit sqrt_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = std::fabs(draw<T>(g, p.range, k_two_pi));
    rotkit_test::exact_sqrt(e, x);
    const ref<T> r(e);
    record(a[0].rk, rotkit::math::sqrt(x), r, static_cast<double>(x));
    record(a[0].gl, static_cast<T>(std::sqrt(x)), r, static_cast<double>(x));
  }
  void finish() {}
};

template <class T>
struct hypot_body {
  job_params p;
  mp e;
  explicit hypot_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, k_two_pi);
    const T y = draw<T>(g, p.range, k_two_pi);
    rotkit_test::exact_hypot(e, x, y);
    const ref<T> r(e);
    record(a[0].rk, rotkit::math::hypot(x, y), r, static_cast<double>(x), static_cast<double>(y));
    record(a[0].gl, static_cast<T>(std::hypot(x, y)), r, static_cast<double>(x), static_cast<double>(y));
  }
  void finish() {}
};

// math::tan (row 0).
template <class T>
struct tan_body {
  job_params p;
  mp e;
  mp xm{64};
  explicit tan_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, k_two_pi);
    rotkit_test::set_exact(xm.get(), x);
    mpfr_tan(e, xm, MPFR_RNDN);
    const ref<T> r(e);
    record(a[0].rk, rotkit::math::tan(x), r, static_cast<double>(x));
    record(a[0].gl, static_cast<T>(std::tan(x)), r, static_cast<double>(x));
  }
  void finish() {}
};

// rotkit::tan of an angle in unit U (row 0). The reference is tan(2 pi x / period) from the exact
// periodic sin and cos (the reduction is exact, as for sin/cos); at an exact pole (cos = 0) the
// expected result is C23 tanpi's infinity, +Inf where sin = +1.
template <class T, class U>
struct periodic_tan_body {
  job_params p;
  T k;  // RN(2 pi / period), for the glibc column
  mp s, c, t;
  periodic_tan_body(const job_params& jp, T kk) : p(jp), k(kk) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, static_cast<double>(U::period));
    rotkit_test::exact_sin_cos_periodic(s, c, x, U::period);
    const T rt = rotkit::tan(rotkit::angle<T, U>{x});
    const T gt = std::tan(x * k);
    const double xd = static_cast<double>(x);
    if (mpfr_zero_p(c)) {
      const T want = mpfr_cmp_ui(s, 1) == 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
      constexpr double inf = std::numeric_limits<double>::infinity();
      a[0].rk.add(rt == want ? 0.0 : inf, rt == want, xd, 0, static_cast<double>(rt), static_cast<double>(want));
      a[0].gl.add(gt == want ? 0.0 : inf, gt == want, xd, 0, static_cast<double>(gt), static_cast<double>(want));
      return;
    }
    mpfr_div(t, s, c, MPFR_RNDN);
    const ref<T> r(t);
    record(a[0].rk, rt, r, xd);
    record(a[0].gl, gt, r, xd);
  }
  void finish() {}
};

// math::asin and math::acos (rows 0, 1).
template <class T>
struct asin_acos_body {
  job_params p;
  mp e;
  mp xm{64};
  explicit asin_acos_body(const job_params& jp) : p(jp) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p.seed, p.stream, i);
    const T x = draw<T>(g, p.range, k_two_pi);
    const double xd = static_cast<double>(x);
    rotkit_test::set_exact(xm.get(), x);
    mpfr_asin(e, xm, MPFR_RNDN);
    {
      const ref<T> r(e);
      record(a[0].rk, rotkit::math::asin(x), r, xd);
      record(a[0].gl, static_cast<T>(std::asin(x)), r, xd);
    }
    mpfr_acos(e, xm, MPFR_RNDN);
    {
      const ref<T> r(e);
      record(a[1].rk, rotkit::math::acos(x), r, xd);
      record(a[1].gl, static_cast<T>(std::acos(x)), r, xd);
    }
  }
  void finish() {}
};

// ---- range labels ---------------------------------------------------------------------------

enum class label_kind { radians, degrees, turns, gradians, plain, pair, nonneg };

std::string range_label(range_id r, label_kind k, bool is_float) {
  std::string b;
  if (r == range_id::near_half_pi)
    return is_float ? "x ≈ kπ/2, k ≤ 2^14 (±3 ULP)" : "x ≈ kπ/2, k ≤ 2^30 (±3 ULP)";
  if (r == range_id::to_pole) return is_float ? "x = ±(π/2 − d), d in 2^-20 … 1/2" : "x = ±(π/2 − d), d in 2^-40 … 1/2";
  if (r == range_id::unit_interval) return "\\|x\\| ≤ 1 (uniform)";
  if (r == range_id::near_zero) return is_float ? "near 0: \\|x\\| in 2^-20 … 1/2" : "near 0: \\|x\\| in 2^-40 … 1/2";
  if (r == range_id::near_one) return is_float ? "near ±1: 1 − \\|x\\| in 2^-24 … 1/2" : "near ±1: 1 − \\|x\\| in 2^-53 … 1/2";
  if (r == range_id::tiny) {
    const std::string t = is_float ? "2^-149 … 2^-120" : "2^-1074 … 2^-1000";
    if (k == label_kind::pair) return "tiny: \\|x\\|, \\|y\\| in " + t;
    if (k == label_kind::nonneg) return "tiny: x in " + t;
    return "tiny: \\|x\\| in " + t;
  }
  switch (r) {
    case range_id::eighth:
      b = k == label_kind::degrees ? "45" : k == label_kind::turns ? "1/8" : k == label_kind::gradians ? "50" : "π/4";
      break;
    case range_id::half:
      b = k == label_kind::degrees ? "180" : k == label_kind::turns ? "1/2" : k == label_kind::gradians ? "200" : "π";
      break;
    case range_id::e5: b = "1e5"; break;
    case range_id::e22: b = "1e22"; break;
    default: return k == label_kind::pair ? "x, y all finite" : k == label_kind::nonneg ? "x ≥ 0 finite" : "all finite";
  }
  if (k == label_kind::pair) return "\\|x\\|, \\|y\\| ≤ " + b;
  if (k == label_kind::nonneg) return "0 ≤ x ≤ " + b;
  return "\\|x\\| ≤ " + b;
}

int range_index(range_id r) { return static_cast<int>(r); }

void add_rows(const std::vector<acc>& res, const std::vector<std::string>& names, int func_order0,
              const char* type, range_id r, label_kind k, bool two_args, bool mismatch) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    g_rows.push_back(row{func_order0 + static_cast<int>(j), names[j], type, range_index(r),
                         range_label(r, k, std::strcmp(type, "float") == 0), two_args, mismatch, res[j]});
  }
}

struct options {
  std::uint64_t samples = 1000000;
  unsigned threads = 2;
  std::uint64_t seed = 20240601;
  std::string histogram_file;
  bool groups[group_count] = {true, true, true, true, true, true, true, true, true, true, true};
  bool exhaustive = false;
  bool strict = false;
  std::uint64_t slice = 256;  // chunks of the exhaustive run actually done
};

double elapsed_s(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
T rn_two_pi_over(unsigned long period) {
  mp v(rotkit_test::oracle_prec);
  mpfr_const_pi(v, MPFR_RNDN);
  mpfr_mul_2ui(v, v, 1, MPFR_RNDN);
  mpfr_div_ui(v, v, period, MPFR_RNDN);
  return rotkit_test::round_to<T>(v);
}

template <class T>
void run_random_rows(const options& o, std::chrono::steady_clock::time_point t0) {
  const char* tn = type_name<T>();
  const std::uint64_t tstream = std::is_same_v<T, float> ? 0 : 1000;
  const bool* on = o.groups;
  for (range_id r : all_ranges) {
    const std::uint64_t rs = static_cast<std::uint64_t>(range_index(r));
    auto params = [&](std::uint64_t func) { return job_params{o.seed, tstream + 10 * func + rs, r}; };
    if (on[0]) {
      const bool hist = !o.histogram_file.empty();
      auto res = timed(0, [&] { return run_parallel<radian_trig_body<T>>(o.samples, o.threads, 3, params(0), hist); });
      add_rows(res, {"math::sin", "math::cos", "math::sincos"}, 0, tn, r, label_kind::radians, false, true);
    }
    if (on[1]) {
      auto res = timed(1, [&] { return run_parallel<periodic_trig_body<T, rotkit::degree>>(o.samples, o.threads, 2, params(1),
                                                                    rn_two_pi_over<T>(360)); });
      add_rows(res, {"sin(degrees)", "cos(degrees)"}, 10, tn, r, label_kind::degrees, false, true);
    }
    if (on[2]) {
      auto res = timed(2, [&] { return run_parallel<periodic_trig_body<T, rotkit::turn>>(o.samples, o.threads, 2, params(2),
                                                                  rn_two_pi_over<T>(1)); });
      add_rows(res, {"sin(turns)", "cos(turns)"}, 12, tn, r, label_kind::turns, false, true);
    }
    if (on[3]) {
      auto res = timed(3, [&] { return run_parallel<periodic_trig_body<T, rotkit::gradian>>(o.samples, o.threads, 2, params(3),
                                                                     rn_two_pi_over<T>(400)); });
      add_rows(res, {"sin(gradians)", "cos(gradians)"}, 14, tn, r, label_kind::gradians, false, true);
    }
    if (on[4]) {
      auto res = timed(4, [&] { return run_parallel<atan_body<T>>(o.samples, o.threads, 1, params(4)); });
      add_rows(res, {"math::atan"}, 20, tn, r, label_kind::plain, false, false);
    }
    if (on[5]) {
      auto res = timed(5, [&] { return run_parallel<atan2_body<T>>(o.samples, o.threads, 1, params(5)); });
      add_rows(res, {"math::atan2"}, 21, tn, r, label_kind::pair, true, false);
    }
    if (on[6]) {
      auto res = timed(6, [&] { return run_parallel<sqrt_body<T>>(o.samples, o.threads, 1, params(6)); });
      add_rows(res, {"math::sqrt"}, 22, tn, r, label_kind::nonneg, false, false);
    }
    if (on[7]) {
      auto res = timed(7, [&] { return run_parallel<hypot_body<T>>(o.samples, o.threads, 1, params(7)); });
      add_rows(res, {"math::hypot"}, 23, tn, r, label_kind::pair, true, false);
    }
    if (on[8]) {
      auto res = timed(8, [&] { return run_parallel<tan_body<T>>(o.samples, o.threads, 1, params(8)); });
      add_rows(res, {"math::tan"}, 30, tn, r, label_kind::radians, false, false);
    }
    if (on[9]) {
      auto res = timed(9, [&] { return run_parallel<periodic_tan_body<T, rotkit::degree>>(o.samples, o.threads, 1, params(9),
                                                                     rn_two_pi_over<T>(360)); });
      add_rows(res, {"tan(degrees)"}, 31, tn, r, label_kind::degrees, false, false);
      res = timed(9, [&] { return run_parallel<periodic_tan_body<T, rotkit::turn>>(o.samples, o.threads, 1, params(10),
                                                                  rn_two_pi_over<T>(1)); });
      add_rows(res, {"tan(turns)"}, 32, tn, r, label_kind::turns, false, false);
      res = timed(9, [&] { return run_parallel<periodic_tan_body<T, rotkit::gradian>>(o.samples, o.threads, 1, params(11),
                                                                     rn_two_pi_over<T>(400)); });
      add_rows(res, {"tan(gradians)"}, 33, tn, r, label_kind::gradians, false, false);
    }
    std::fprintf(stderr, "[%7.1f s] %s, range %d done\n", elapsed_s(t0), tn, range_index(r));
  }
  for (range_id r : {range_id::near_half_pi, range_id::to_pole}) {
    const job_params p{o.seed, tstream + 90 + static_cast<std::uint64_t>(range_index(r)), r};
    if (on[0] && r == range_id::near_half_pi) {
      const bool hist = !o.histogram_file.empty();
      auto res = timed(0, [&] { return run_parallel<radian_trig_body<T>>(o.samples, o.threads, 3, p, hist); });
      add_rows(res, {"math::sin", "math::cos", "math::sincos"}, 0, tn, r, label_kind::radians, false, true);
    }
    if (on[8]) {
      const job_params pt{o.seed, tstream + 190 + static_cast<std::uint64_t>(range_index(r)), r};
      auto res = timed(8, [&] { return run_parallel<tan_body<T>>(o.samples, o.threads, 1, pt); });
      add_rows(res, {"math::tan"}, 30, tn, r, label_kind::radians, false, false);
    }
  }
  if (on[10]) {
    for (range_id r : {range_id::unit_interval, range_id::near_zero, range_id::near_one, range_id::tiny}) {
      const job_params p{o.seed, tstream + 290 + static_cast<std::uint64_t>(range_index(r)), r};
      auto res = timed(10, [&] { return run_parallel<asin_acos_body<T>>(o.samples, o.threads, 2, p); });
      add_rows(res, {"math::asin", "math::acos"}, 40, tn, r, label_kind::plain, false, false);
    }
  }
}

// ---- exhaustive float sin/cos ---------------------------------------------------------------

// The float ULP at a finite double d != 0, read from d's exponent bits: 2^max(e - 23, -149) for
// 2^e <= |d| < 2^(e+1). Sets `ambiguous` when d is within 8 double ULPs of a power of two, where
// the exact value (within 1 double ULP of d) may lie in the binade below or above.
inline double float_ulp_at(double d, bool& ambiguous) {
  const std::uint64_t b = to_bits(d);
  const int e = static_cast<int>((b >> 52) & 0x7ffu) - 1023;
  const std::uint64_t frac = b & ((std::uint64_t{1} << 52) - 1);
  ambiguous = frac < 8 || frac > (std::uint64_t{1} << 52) - 8;
  const int u = std::max(e - 23, -149);  // d is a normal double: float subnormals are
  return from_bits<double>(static_cast<std::uint64_t>(u + 1023) << 52);
}

struct exhaustive_chunk {
  acc sin_a, cos_a;
  std::uint64_t refined = 0;
  std::uint64_t spot_checks = 0;
  std::uint64_t spot_violations = 0;
  double spot_max_double_ulp = 0;
  std::uint64_t nonfinite_bad = 0;  // Inf/NaN inputs not giving NaN
};

struct exhaustive_worker {
  bool strict;
  mp s, c;
  double local_max[4] = {0, 0, 0, 0};  // rotkit sin, cos, glibc sin, cos (per chunk)

  explicit exhaustive_worker(bool st) : strict(st) {}

  // One result r for the reference d (a double estimate of the exact value ex, computed lazily).
  void measure(err_stat& st, double& lmax, float got, double d, float x, bool& have_exact, bool want_sin,
               std::uint64_t& refined) {
    const double xd = static_cast<double>(x);
    double est = 0;
    bool refine = strict || x == 0.0f || !std::isfinite(got);
    if (!refine) {
      bool ambiguous = false;
      double ulp = float_ulp_at(d, ambiguous);
      if (ambiguous) {
        // Near +-1 the exact value is below 1 in magnitude (|sin x|, |cos x| < 1 for float
        // x != 0: pi is irrational), so its binade is [1/2, 1). Elsewhere ask MPFR.
        if (std::fabs(d) > 0.75) {
          ulp = 0x1p-24;
        } else {
          refine = true;
        }
      }
      if (!refine) {
        est = std::fabs(static_cast<double>(got) - d) / ulp;
        // Refine near the correct-rounding decision and for any candidate for the row's
        // maximum (only above 1/4 ULP, so that chunks of tiny errors do not all go to MPFR).
        refine = std::fabs(est - 0.5) < 1e-6 || est > std::max(lmax, 0.25) - 1e-6;
      }
    }
    if (refine) {
      if (!have_exact) {
        rotkit_test::exact_sin_cos(s, c, x);
        have_exact = true;
        ++refined;
      }
      const ref<float> ex(want_sin ? s.get() : c.get());
      record(st, got, ex, xd);
      if (st.max > lmax) lmax = st.max;
      return;
    }
    // Not refined: est is within 2^-28 ULP of the true error and far from 0.5, so est < 0.5
    // decides correct rounding (sin and cos of a nonzero float are irrational: no ties).
    st.add(est, est < 0.5, xd, 0, static_cast<double>(got), 0);
  }

  void run_chunk(std::uint64_t first, std::uint64_t count, exhaustive_chunk& ch) {
    std::fill(std::begin(local_max), std::end(local_max), 0.0);
    for (std::uint64_t b = first; b < first + count; ++b) {
      const float x = from_bits<float>(b);
      const float rs = rotkit::math::sin(x);
      const float rc = rotkit::math::cos(x);
      if (!std::isfinite(x)) {
        if (!std::isnan(rs) || !std::isnan(rc)) ++ch.nonfinite_bad;
        continue;
      }
      const float gs = std::sin(x);
      const float gc = std::cos(x);
      double ds = 0, dc = 0;
      ::sincos(static_cast<double>(x), &ds, &dc);
      bool have_exact = false;
      measure(ch.sin_a.rk, local_max[0], rs, ds, x, have_exact, true, ch.refined);
      measure(ch.cos_a.rk, local_max[1], rc, dc, x, have_exact, false, ch.refined);
      measure(ch.sin_a.gl, local_max[2], gs, ds, x, have_exact, true, ch.refined);
      measure(ch.cos_a.gl, local_max[3], gc, dc, x, have_exact, false, ch.refined);
      if ((b & 0xfffu) == 0x5a5u && !strict) {  // spot check of the double reference
        rotkit_test::exact_sin_cos(s, c, x);
        const double es = rotkit_test::ulp_error(ds, s);
        const double ec = rotkit_test::ulp_error(dc, c);
        ++ch.spot_checks;
        ch.spot_max_double_ulp = std::max({ch.spot_max_double_ulp, es, ec});
        if (!(es <= 1.0) || !(ec <= 1.0)) ++ch.spot_violations;
      }
    }
  }
};

void run_exhaustive(const options& o, std::chrono::steady_clock::time_point t0) {
  constexpr std::uint64_t total = std::uint64_t{1} << 32;
  constexpr std::uint64_t chunk = std::uint64_t{1} << 24;
  constexpr std::uint64_t all_chunks = total / chunk;
  const std::uint64_t nchunks = std::min(o.slice, all_chunks);
  const bool full = nchunks == all_chunks;
  std::vector<exhaustive_chunk> chunks(nchunks);
  std::atomic<std::uint64_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::mutex print_mutex;
  const double start = elapsed_s(t0);
  std::fprintf(stderr, "exhaustive float sin/cos: %" PRIu64 " chunks of 2^24 inputs on %u threads%s\n",
               nchunks, o.threads, o.strict ? " (strict: MPFR for every input)" : "");
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < o.threads; ++t) {
    pool.emplace_back([&] {
      exhaustive_worker w(o.strict);
      for (;;) {
        const std::uint64_t k = next.fetch_add(1);
        if (k >= nchunks) break;
        w.run_chunk(k * all_chunks / nchunks * chunk, chunk, chunks[k]);
        const std::uint64_t d = done.fetch_add(1) + 1;
        const std::lock_guard<std::mutex> lock(print_mutex);
        const double el = elapsed_s(t0) - start;
        std::fprintf(stderr, "  exhaustive: %3" PRIu64 "/%" PRIu64 " chunks, %.0f s elapsed, ~%.0f s left\n", d,
                     nchunks, el, el / static_cast<double>(d) * static_cast<double>(nchunks - d));
      }
    });
  }
  for (auto& th : pool) th.join();
  acc sin_a, cos_a;
  std::uint64_t refined = 0, spots = 0, violations = 0, nonfinite_bad = 0;
  double spot_max = 0;
  for (const auto& ch : chunks) {
    sin_a.merge(ch.sin_a);
    cos_a.merge(ch.cos_a);
    refined += ch.refined;
    spots += ch.spot_checks;
    violations += ch.spot_violations;
    nonfinite_bad += ch.nonfinite_bad;
    spot_max = std::max(spot_max, ch.spot_max_double_ulp);
  }
  std::fprintf(stderr,
               "exhaustive done in %.0f s: %" PRIu64 " inputs recomputed with MPFR; %" PRIu64
               " spot checks of glibc's double sincos reference, max %.3f double ULP, %" PRIu64
               " above 1 ULP; %" PRIu64 " Inf/NaN inputs not giving NaN\n",
               elapsed_s(t0) - start, refined, spots, spot_max, violations, nonfinite_bad);
  if (violations != 0) {
    std::fprintf(stderr, "error: the double reference broke its error bound; rerun with --exhaustive-strict\n");
    std::exit(2);
  }
  const std::string label = full ? "exhaustive: all 2^32 (finite)"
                                 : "exhaustive slice: " + std::to_string(nchunks) + "/256 of 2^32";
  g_rows.push_back(row{0, "math::sin", "float", 10, label, false, false, sin_a});
  g_rows.push_back(row{1, "math::cos", "float", 10, label, false, false, cos_a});
  if (nonfinite_bad != 0) std::fprintf(stderr, "error: Inf/NaN inputs gave non-NaN results\n");
}

// ---- output ---------------------------------------------------------------------------------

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

void print_tables() {
  // (func_order, type, range_order) is unique per row: a plain sort is deterministic.
  std::sort(g_rows.begin(), g_rows.end(), [](const row& a, const row& b) {
    if (a.func_order != b.func_order) return a.func_order < b.func_order;
    if (a.type != b.type) return a.type < b.type;  // "double" before "float"
    return a.range_order < b.range_order;
  });
  std::printf("| function | type | range | samples | max ULP | mean ULP | %% CR | glibc max ULP | glibc %% CR |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const row& r : g_rows) {
    const err_stat& k = r.a.rk;
    const err_stat& g = r.a.gl;
    const std::uint64_t inputs = r.func == "math::sincos" ? k.n / 2 : k.n;
    std::printf("| %s | %s | %s | %" PRIu64 " | %s | %s | %s | %s | %s |\n", r.func.c_str(), r.type.c_str(),
                r.range.c_str(), inputs, ulps(k.max).c_str(),
                fmt("%.4f", k.n ? k.sum / static_cast<double>(k.n) : 0.0).c_str(), pct(k.cr, k.n).c_str(),
                ulps(g.max).c_str(), pct(g.cr, g.n).c_str());
  }
  std::printf("\nmath::sincos rows count both members (2 results per input). For degrees/turns/gradians\n"
              "the glibc columns are std::sin(x * k), k = RN(2π/period): glibc has no such functions.\n");

  std::printf("\n#### Worst inputs (rotkit)\n\n");
  std::printf("| function | type | range | max ULP | input | rotkit result | RN(exact) |\n");
  std::printf("|---|---|---|---:|---|---|---|\n");
  for (const row& r : g_rows) {
    const err_stat& k = r.a.rk;
    if (!k.has_worst) continue;
    char in[160];
    if (r.two_args)
      std::snprintf(in, sizeof in, "(%a, %a)", k.wx, k.wy);
    else
      std::snprintf(in, sizeof in, "%a (%.17g)", k.wx, k.wx);
    char got[64], ex[64];
    std::snprintf(got, sizeof got, "%a", k.wgot);
    std::snprintf(ex, sizeof ex, "%a", k.wexact);
    std::printf("| %s | %s | %s | %.3f | %s | %s | %s |\n", r.func.c_str(), r.type.c_str(), r.range.c_str(), k.max, in,
                got, ex);
  }

  bool any_check = false;
  for (const row& r : g_rows) any_check = any_check || r.has_mismatch_check;
  if (any_check) {
    std::uint64_t total = 0;
    std::string bad;
    for (const row& r : g_rows) {
      if (!r.has_mismatch_check) continue;
      total += r.a.mismatches;
      if (r.a.mismatches != 0)
        bad += "  " + r.func + " " + r.type + " " + r.range + ": " + std::to_string(r.a.mismatches) + "\n";
    }
    std::printf("\nsincos bit identity (math::sincos vs math::sin/cos, rotkit::sincos vs rotkit::sin/cos of "
                "degrees/turns/gradians, every sample): %" PRIu64 " mismatches\n%s",
                total, bad.c_str());
  }
}

void write_histogram(const std::string& file) {
  std::ofstream out(file);
  if (!out) {
    std::fprintf(stderr, "error: cannot write %s\n", file.c_str());
    std::exit(1);
  }
  std::size_t last = 0;
  for (std::size_t k = 0; k < hist_size; ++k)
    if (g_hist.rk[k] != 0 || g_hist.gl[k] != 0) last = k;
  last = std::max(last, std::size_t{hist_bins_per_ulp} - 1);
  out << "ulp_lo,ulp_hi,rotkit_double_sin,glibc_double_sin\n";
  for (std::size_t k = 0; k <= last; ++k) {
    if (k == hist_size - 1) {
      out << hist_max_ulp << ",inf," << g_hist.rk[k] << ',' << g_hist.gl[k] << '\n';
    } else {
      out << fmt("%.2f", static_cast<double>(k) / hist_bins_per_ulp) << ','
          << fmt("%.2f", static_cast<double>(k + 1) / hist_bins_per_ulp) << ',' << g_hist.rk[k] << ','
          << g_hist.gl[k] << '\n';
    }
  }
}

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: accuracy [--samples N] [--threads N] [--seed S] [--histogram FILE] [--only GROUPS] "
               "[--exhaustive-float] [--exhaustive-strict] [--exhaustive-slice K]\n"
               "  GROUPS: comma-separated, from trig degrees turns gradians atan atan2 sqrt hypot tan "
               "tan-units asin-acos, or inverse (= tan,tan-units,asin-acos)\n");
  std::exit(1);
}

options parse(int argc, char** argv) {
  options o;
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
          o.groups[8] = o.groups[9] = o.groups[10] = true;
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
    } else if (a == "--exhaustive-slice") {
      o.slice = std::stoull(value());
      if (o.slice == 0) usage();
    } else if (a == "--exhaustive-strict") {
      o.exhaustive = true;
      o.strict = true;
    } else {
      usage();
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const options o = parse(argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  if (o.samples > 0) {
    run_random_rows<float>(o, t0);
    run_random_rows<double>(o, t0);
  }
  if (o.samples > 0) {
    std::fprintf(stderr, "CPU seconds per group:");
    for (int g = 0; g < group_count; ++g)
      if (o.groups[static_cast<std::size_t>(g)]) std::fprintf(stderr, " %s %.1f;", group_names[g], g_group_cpu[g]);
    std::fprintf(stderr, "\n");
  }
  if (o.exhaustive) run_exhaustive(o, t0);
  print_tables();
  if (!o.histogram_file.empty()) write_histogram(o.histogram_file);
  std::fprintf(stderr, "total %.1f s\n", elapsed_s(t0));
  return 0;
}
