// tools/accuracy/accuracy.cpp — ULP error of rotkit's math functions against MPFR, next to glibc.
//
// Build and run (from the repository root; run.sh does exactly this and passes its arguments on):
//   mkdir -p build/accuracy
//   g++ -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion
//       -Wshadow -Wdouble-promotion -Wold-style-cast -Werror -Iinclude -Itests -pthread
//       tools/accuracy/accuracy.cpp -o build/accuracy/accuracy -lmpfr -lgmp       (one line)
//   build/accuracy/accuracy [--samples N] [--threads N] [--seed S] [--histogram FILE]
//                  [--only GROUPS] [--exhaustive-float[=FUNCS]] [--exhaustive-strict]
//                  [--exhaustive-slice K] [--exhaustive-chunks A:B]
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
//   --exhaustive-float=FUNCS
//                        the same for the functions FUNCS, comma-separated, from sin cos tan asin
//                        acos atan sqrt, or all (e.g. --exhaustive-float=tan,asin,acos,atan)
//   --exhaustive-strict  with --exhaustive-float[=FUNCS]: MPFR for every input (hours, see below);
//                        alone it means --exhaustive-float --exhaustive-strict
//   --exhaustive-slice K with --exhaustive-float: only K of the 256 chunks of 2^24 inputs,
//                        evenly spaced (to time the full run: it takes about 256/K times longer)
//   --exhaustive-chunks A:B with --exhaustive-float: only chunks A to B - 1 (0 <= A < B <= 256;
//                        chunk k holds the bit patterns k * 2^24 to (k + 1) * 2^24 - 1, e.g. 63
//                        is [0.5, 2)), to compare a region with --exhaustive-strict cheaply
// Exit status: 0; 1 for a usage error; 2 if a spot check of the exhaustive mode's double reference
// fails (nothing printed); 3 if the exhaustive mode found a rotkit result outside a function's
// domain that is not NaN, a zero of the wrong sign, or math::sqrt differing from
// detail::sqrt_integer (the tables are printed first).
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
// Exhaustive float mode. 2^32 inputs through MPFR would take about 4 core-hours per function, so
// by default the reference is glibc's double-precision function of the float input (sincos() for
// sin and cos, tan(), asin(), acos(), atan(), sqrt(): error below 1 double ULP = 2^-29 float
// ULP) and MPFR at 200 bits recomputes every input where that could change a decision: an
// estimated error within 1e-6 ULP of 0.5 (correct rounding), a reference within 8 double ULPs of
// a power of two (the binade of the ULP; for sin and cos not at +-1, which |sin|, |cos| never
// reach), the exact cases (x = +-0, a zero reference as acos(1) = +0, atan(+-Inf), sqrt(+Inf):
// MPFR also checks the sign of zero results), and the maximum:
//   * sin, cos: every input whose estimate is within 1e-6 ULP of the running maximum (when above
//     1/4), so their max ULP (when >= 1/4) is MPFR's, and so is the worst input;
//   * tan, asin, acos, atan, sqrt: the input of largest estimate in each chunk of 2^24 (acos near
//     0 and atan near +-Inf have hundreds of millions of errors within 2^-30 ULP of each other,
//     which the rule above would send to MPFR one by one). The max ULP is MPFR's error at that
//     input, and no input's error exceeds it by more than 2^-27 ULP (twice the estimates' error).
// % CR is MPFR's; the mean is within 1e-8 ULP of MPFR's. Inputs outside a function's domain
// (sin/cos/tan of +-Inf, asin/acos of |x| > 1, sqrt of x < 0, NaN for all) are not measured; they
// must give NaN (counted on stderr). sqrt is also compared, bit for bit, with detail::sqrt_integer,
// the algorithm constant evaluation uses. One input in 4096 (of the measured finite ones) is also
// checked against MPFR to confirm the double reference's error bound (reported on stderr; a
// violation stops the program with exit status 2). --exhaustive-strict sends every input to MPFR
// instead.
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
#include "sampling.hpp"

namespace {

using rotkit_test::mp;

constexpr double k_two_pi = 6.283185307179586;  // the period of radians, for the range bounds only

// ---------------------------------------------------------------------------------------------
// Random numbers: counter-based (sample i of stream s is a function of (seed, s, i) only), so
// the samples do not depend on how the work is split between threads.

using rotkit_test::mix64;  // splitmix64's output function, tests/sampling.hpp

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
std::vector<std::string> g_notes;  // lines printed after the tables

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

// The functions of --exhaustive-float=LIST, and the groups that share one evaluation of the
// references (sin and cos: glibc's ::sincos and mpfr_sin_cos; every other function alone).
enum exh_id : int { exh_sin, exh_cos, exh_tan, exh_asin, exh_acos, exh_atan, exh_sqrt, exh_count };
enum exh_group : int { grp_sincos, grp_tan, grp_asin, grp_acos, grp_atan, grp_sqrt, grp_count };

struct options {
  std::uint64_t samples = 1000000;
  unsigned threads = 2;
  std::uint64_t seed = 20240601;
  std::string histogram_file;
  bool groups[group_count] = {true, true, true, true, true, true, true, true, true, true, true};
  bool exhaustive = false;
  bool exh_sel[exh_count] = {};  // functions of the exhaustive mode (default: sin, cos)
  bool strict = false;
  std::uint64_t slice = 256;  // chunks of the exhaustive run actually done
  std::uint64_t chunk_lo = 0, chunk_hi = 0;  // --exhaustive-chunks A:B (chunk_hi = 0: not given)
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

// ---- exhaustive float mode ------------------------------------------------------------------

struct exh_info {
  const char* key;           // name in --exhaustive-float=LIST
  const char* row_name;      // name in the table
  int func_order;            // sort key of the table (the random rows' numbering)
  int group;
  const char* domain;        // range label suffix: the inputs measured (all others must give NaN)
  const char* slice_domain;  // the same for a slice (empty for sin/cos: their labels as before)
};
constexpr exh_info exh_infos[exh_count] = {
    {"sin", "math::sin", 0, grp_sincos, " (finite)", ""},
    {"cos", "math::cos", 1, grp_sincos, " (finite)", ""},
    {"tan", "math::tan", 30, grp_tan, " (finite)", " (finite)"},
    {"asin", "math::asin", 40, grp_asin, " (\\|x\\| ≤ 1)", " (\\|x\\| ≤ 1)"},
    {"acos", "math::acos", 41, grp_acos, " (\\|x\\| ≤ 1)", " (\\|x\\| ≤ 1)"},
    {"atan", "math::atan", 20, grp_atan, " (all but NaN)", " (all but NaN)"},
    {"sqrt", "math::sqrt", 22, grp_sqrt, " (x ≥ 0: −0, +Inf incl.)", " (x ≥ 0: −0, +Inf incl.)"},
};
constexpr const char* grp_names[grp_count] = {"sin/cos", "tan", "asin", "acos", "atan", "sqrt"};
constexpr const char* grp_reference[grp_count] = {"sincos", "tan", "asin", "acos", "atan", "sqrt"};
constexpr const char* grp_outside[grp_count] = {"Inf/NaN", "Inf/NaN", "|x| > 1 or NaN", "|x| > 1 or NaN", "NaN",
                                                "x < 0 or NaN"};
// Table rows of the exhaustive mode sort after every random row of the same function and type.
constexpr int exhaustive_range_order = 100;

// The inputs whose error is measured. Outside them the exact value is NaN (sin, cos, tan of
// +-Inf; asin, acos of |x| > 1; sqrt of x < 0; anything of NaN) and rotkit must return NaN.
// atan(+-Inf) = +-pi/2 and sqrt(+Inf) = +Inf are measured (against MPFR); so are +-0.
bool in_domain(int f, float x) {
  switch (f) {
    case exh_asin:
    case exh_acos: return std::fabs(x) <= 1.0f;
    case exh_atan: return !std::isnan(x);
    case exh_sqrt: return x >= 0.0f;  // -0 >= 0 holds
    default: return std::isfinite(x);
  }
}

float rotkit_eval(int f, float x) {
  switch (f) {
    case exh_sin: return rotkit::math::sin(x);
    case exh_cos: return rotkit::math::cos(x);
    case exh_tan: return rotkit::math::tan(x);
    case exh_asin: return rotkit::math::asin(x);
    case exh_acos: return rotkit::math::acos(x);
    case exh_atan: return rotkit::math::atan(x);
    default: return rotkit::math::sqrt(x);
  }
}

// glibc's float functions (sinf, ... through the std:: float overloads): the comparison column.
float glibc_eval(int f, float x) {
  switch (f) {
    case exh_sin: return std::sin(x);
    case exh_cos: return std::cos(x);
    case exh_tan: return std::tan(x);
    case exh_asin: return std::asin(x);
    case exh_acos: return std::acos(x);
    case exh_atan: return std::atan(x);
    default: return std::sqrt(x);
  }
}

// glibc's double functions: the reference of the non-sincos groups (below 1 double ULP, checked by
// the spot checks; sqrt is correctly rounded by IEEE 754).
double reference_double(int f, double x) {
  switch (f) {
    case exh_tan: return std::tan(x);
    case exh_asin: return std::asin(x);
    case exh_acos: return std::acos(x);
    case exh_atan: return std::atan(x);
    default: return std::sqrt(x);
  }
}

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
  acc a[exh_count];
  std::uint64_t refined[grp_count] = {};          // inputs recomputed with MPFR
  std::uint64_t spot_checks[grp_count] = {};
  std::uint64_t spot_violations[grp_count] = {};  // double reference > 1 double ULP off
  double spot_max_double_ulp[grp_count] = {};
  std::uint64_t domain_bad[grp_count] = {};       // inputs outside the domain not giving NaN
  std::uint64_t zero_sign_bad[grp_count] = {};    // rotkit zeros of the wrong sign
  std::uint64_t sqrt_path_mismatch = 0;           // math::sqrt != detail::sqrt_integer (x > 0 finite)
};

struct exhaustive_worker {
  bool strict;
  bool sel[exh_count];
  mp ex[exh_count];  // the exact values of the current input (ex[f] for function f)
  mp xm{64};
  double local_max[2 * exh_count] = {};  // rotkit and glibc columns of each function (per chunk)
  // Deferred maximum (every function but sin and cos): the input with the largest estimated error
  // of each column in the chunk, sent to MPFR at the end of the chunk.
  struct candidate {
    bool has = false;
    double est = 0;
    float x = 0, got = 0;
  };
  candidate cand[2 * exh_count];

  exhaustive_worker(bool st, const bool (&s)[exh_count]) : strict(st) { std::copy(s, s + exh_count, sel); }

  void compute_exact(int g, float x) {
    rotkit_test::set_exact(xm.get(), x);
    switch (g) {
      case grp_sincos: mpfr_sin_cos(ex[exh_sin], ex[exh_cos], xm, MPFR_RNDN); break;
      case grp_tan: mpfr_tan(ex[exh_tan], xm, MPFR_RNDN); break;
      case grp_asin: mpfr_asin(ex[exh_asin], xm, MPFR_RNDN); break;
      case grp_acos: mpfr_acos(ex[exh_acos], xm, MPFR_RNDN); break;
      case grp_atan: mpfr_atan(ex[exh_atan], xm, MPFR_RNDN); break;
      default: mpfr_sqrt(ex[exh_sqrt], xm, MPFR_RNDN); break;
    }
  }

  // One result `got` of function f at x, d the double reference (glibc's double function), the
  // exact value computed lazily (once per input and group: have_exact). zero_sign_bad (rotkit's
  // column only) counts zero results whose sign differs from RN(exact)'s.
  void measure(int f, err_stat& st, double& lmax, candidate& cd, float got, double d, float x, bool& have_exact,
               std::uint64_t* zero_sign_bad, exhaustive_chunk& ch) {
    const int g = exh_infos[f].group;
    const bool deferred = g != grp_sincos;
    const double xd = static_cast<double>(x);
    double est = 0;
    // Exact cases go to MPFR: x = 0 (sin, tan, asin, atan, sqrt of +-0 are +-0: the ULP is the
    // subnormal one and the sign is checked), a zero reference (acos(1) = +0), infinite inputs
    // (atan(+-Inf) = +-RN(pi/2), sqrt(+Inf) = +Inf) and non-finite results.
    bool refine = strict || x == 0.0f || !std::isfinite(x) || !std::isfinite(got) || d == 0.0 || !std::isfinite(d);
    if (!refine) {
      bool ambiguous = false;
      double ulp = float_ulp_at(d, ambiguous);
      if (ambiguous) {
        // sin, cos: near +-1 the exact value is below 1 in magnitude (|sin x|, |cos x| < 1 for
        // float x != 0: pi is irrational), so its binade is [1/2, 1). No such bound holds for
        // tan (unbounded), atan (atan x = 1 at x = tan 1), asin, acos, sqrt: ask MPFR.
        if (g == grp_sincos && std::fabs(d) > 0.75) {
          ulp = 0x1p-24;
        } else {
          refine = true;
        }
      }
      if (!refine) {
        est = std::fabs(static_cast<double>(got) - d) / ulp;
        // Refine near the correct-rounding decision, and (sin, cos) for any candidate for the
        // row's maximum (only above 1/4 ULP, so that chunks of tiny errors do not all go to MPFR).
        // The other functions defer the maximum to the end of the chunk (see run_chunk): their
        // errors have long runs within 1e-6 of one another or rising step by step (acos near 0
        // and atan near +-Inf are RN(pi/2)'s 0.367 ULP plus a term below 2^-30 ULP), which this
        // rule would send to MPFR one by one (all 2^25 acos inputs of a 2-chunk test slice).
        refine = std::fabs(est - 0.5) < 1e-6 || (!deferred && est > std::max(lmax, 0.25) - 1e-6);
      }
    }
    if (refine) {
      if (!have_exact) {
        compute_exact(g, x);
        have_exact = true;
        ++ch.refined[g];
      }
      const ref<float> e(ex[f]);
      record(st, got, e, xd);
      if (zero_sign_bad != nullptr && e.rn() == 0.0f && !rotkit_test::same_bits(got, e.rn())) ++*zero_sign_bad;
      if (st.max > lmax) lmax = st.max;
      return;
    }
    // Not refined: est is within 2^-28 ULP of the true error and far from 0.5, so est < 0.5
    // decides correct rounding. There are no ties: sin, cos, tan, asin, acos, atan of a nonzero
    // float (and acos of x != 1) are transcendental (Lindemann-Weierstrass), and sqrt of a float
    // is either a float or irrational.
    if (!deferred) {
      st.add(est, est < 0.5, xd, 0, static_cast<double>(got), 0);
      return;
    }
    st.add_sum_only(est, est < 0.5);
    if (!cd.has || est > cd.est) cd = candidate{true, est, x, got};
  }

  // End of a chunk, deferred functions: the input of largest estimated error of each column goes
  // to MPFR and enters the maximum with its exact error. Every estimate is within 2^-28 ULP of
  // its true error, so no unrefined input of the chunk has an error above that one's + 2^-27.
  void finish_candidates(exhaustive_chunk& ch) {
    for (int f = exh_tan; f < exh_count; ++f) {
      for (int col = 0; col < 2; ++col) {
        candidate& cd = cand[2 * f + col];
        if (!cd.has) continue;
        compute_exact(exh_infos[f].group, cd.x);
        ++ch.refined[exh_infos[f].group];
        const ref<float> e(ex[f]);
        err_stat& st = col == 0 ? ch.a[f].rk : ch.a[f].gl;
        st.offer_max(e.ulp_error(cd.got), static_cast<double>(cd.x), 0, static_cast<double>(cd.got),
                     static_cast<double>(e.rn()));
        cd = candidate{};
      }
    }
  }

  // One spot check of the double reference d of function f against MPFR (in double ULPs).
  void spot_check(int f, float x, double d, bool have_exact, exhaustive_chunk& ch) {
    const int g = exh_infos[f].group;
    if (!have_exact) compute_exact(g, x);
    const double e = rotkit_test::ulp_error(d, ex[f]);
    ch.spot_max_double_ulp[g] = std::max(ch.spot_max_double_ulp[g], e);
    if (!(e <= 1.0)) ++ch.spot_violations[g];
  }

  void run_sincos(std::uint64_t b, float x, exhaustive_chunk& ch) {
    const float rs = sel[exh_sin] ? rotkit::math::sin(x) : 0.0f;
    const float rc = sel[exh_cos] ? rotkit::math::cos(x) : 0.0f;
    if (!std::isfinite(x)) {
      if ((sel[exh_sin] && !std::isnan(rs)) || (sel[exh_cos] && !std::isnan(rc))) ++ch.domain_bad[grp_sincos];
      return;
    }
    double ds = 0, dc = 0;
    ::sincos(static_cast<double>(x), &ds, &dc);
    bool have_exact = false;
    if (sel[exh_sin])
      measure(exh_sin, ch.a[exh_sin].rk, local_max[0], cand[0], rs, ds, x, have_exact, &ch.zero_sign_bad[grp_sincos], ch);
    if (sel[exh_cos])
      measure(exh_cos, ch.a[exh_cos].rk, local_max[2], cand[2], rc, dc, x, have_exact, &ch.zero_sign_bad[grp_sincos], ch);
    if (sel[exh_sin]) measure(exh_sin, ch.a[exh_sin].gl, local_max[1], cand[1], std::sin(x), ds, x, have_exact, nullptr, ch);
    if (sel[exh_cos]) measure(exh_cos, ch.a[exh_cos].gl, local_max[3], cand[3], std::cos(x), dc, x, have_exact, nullptr, ch);
    if ((b & 0xfffu) == 0x5a5u && !strict) {  // spot check of the double reference
      ++ch.spot_checks[grp_sincos];
      compute_exact(grp_sincos, x);
      spot_check(exh_sin, x, ds, true, ch);
      spot_check(exh_cos, x, dc, true, ch);
    }
  }

  void run_one(int f, std::uint64_t b, float x, exhaustive_chunk& ch) {
    const int g = exh_infos[f].group;
    const float r = rotkit_eval(f, x);
    if (!in_domain(f, x)) {
      if (!std::isnan(r)) ++ch.domain_bad[g];
      return;
    }
    const double d = reference_double(f, static_cast<double>(x));
    const std::size_t k = 2 * static_cast<std::size_t>(f);
    bool have_exact = false;
    measure(f, ch.a[f].rk, local_max[k], cand[k], r, d, x, have_exact, &ch.zero_sign_bad[g], ch);
    measure(f, ch.a[f].gl, local_max[k + 1], cand[k + 1], glibc_eval(f, x), d, x, have_exact, nullptr, ch);
    // sqrt: the run-time path is the instruction; constant evaluation uses the integer algorithm.
    if (f == exh_sqrt && x > 0.0f && std::isfinite(x) &&
        !rotkit_test::same_bits(r, rotkit::detail::sqrt_integer(x)))
      ++ch.sqrt_path_mismatch;
    if ((b & 0xfffu) == 0x5a5u && !strict && std::isfinite(x)) {
      ++ch.spot_checks[g];
      spot_check(f, x, d, have_exact, ch);
    }
  }

  void run_chunk(std::uint64_t first, std::uint64_t count, exhaustive_chunk& ch) {
    std::fill(std::begin(local_max), std::end(local_max), 0.0);
    const bool sincos_on = sel[exh_sin] || sel[exh_cos];
    for (std::uint64_t b = first; b < first + count; ++b) {
      const float x = from_bits<float>(b);
      if (sincos_on) run_sincos(b, x, ch);
      for (int f = exh_tan; f < exh_count; ++f)
        if (sel[f]) run_one(f, b, x, ch);
    }
    finish_candidates(ch);
  }
};

// Returns false if some rotkit result outside the measured domain was not NaN or some zero
// result had the wrong sign (the table is printed all the same).
bool run_exhaustive(const options& o, std::chrono::steady_clock::time_point t0) {
  constexpr std::uint64_t total = std::uint64_t{1} << 32;
  constexpr std::uint64_t chunk = std::uint64_t{1} << 24;
  constexpr std::uint64_t all_chunks = total / chunk;
  const bool range = o.chunk_hi != 0;
  const std::uint64_t nchunks = range ? o.chunk_hi - o.chunk_lo : std::min(o.slice, all_chunks);
  const bool full = nchunks == all_chunks;
  // The first bit pattern of the k-th chunk run.
  const auto chunk_start = [&](std::uint64_t k) {
    return (range ? o.chunk_lo + k : k * all_chunks / nchunks) * chunk;
  };
  std::vector<exhaustive_chunk> chunks(nchunks);
  std::atomic<std::uint64_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::mutex print_mutex;
  const double start = elapsed_s(t0);
  const std::clock_t cpu0 = std::clock();
  std::string names;
  for (int f = 0; f < exh_count; ++f)
    if (o.exh_sel[f]) names += std::string(names.empty() ? "" : "/") + exh_infos[f].key;
  std::fprintf(stderr, "exhaustive float %s: %" PRIu64 " chunks of 2^24 inputs on %u threads%s\n", names.c_str(),
               nchunks, o.threads, o.strict ? " (strict: MPFR for every input)" : "");
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < o.threads; ++t) {
    pool.emplace_back([&] {
      exhaustive_worker w(o.strict, o.exh_sel);
      for (;;) {
        const std::uint64_t k = next.fetch_add(1);
        if (k >= nchunks) break;
        w.run_chunk(chunk_start(k), chunk, chunks[k]);
        const std::uint64_t d = done.fetch_add(1) + 1;
        const std::lock_guard<std::mutex> lock(print_mutex);
        const double el = elapsed_s(t0) - start;
        std::fprintf(stderr, "  exhaustive: %3" PRIu64 "/%" PRIu64 " chunks, %.0f s elapsed, ~%.0f s left\n", d,
                     nchunks, el, el / static_cast<double>(d) * static_cast<double>(nchunks - d));
      }
    });
  }
  for (auto& th : pool) th.join();
  exhaustive_chunk sum;  // merged in chunk order: the result does not depend on timing
  std::uint64_t path_mismatch = 0;
  for (const auto& ch : chunks) {
    for (int f = 0; f < exh_count; ++f) sum.a[f].merge(ch.a[f]);
    for (int g = 0; g < grp_count; ++g) {
      sum.refined[g] += ch.refined[g];
      sum.spot_checks[g] += ch.spot_checks[g];
      sum.spot_violations[g] += ch.spot_violations[g];
      sum.domain_bad[g] += ch.domain_bad[g];
      sum.zero_sign_bad[g] += ch.zero_sign_bad[g];
      sum.spot_max_double_ulp[g] = std::max(sum.spot_max_double_ulp[g], ch.spot_max_double_ulp[g]);
    }
    path_mismatch += ch.sqrt_path_mismatch;
  }
  std::fprintf(stderr, "exhaustive done in %.0f s wall, %.0f s CPU\n", elapsed_s(t0) - start,
               static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
  bool on[grp_count] = {};
  for (int f = 0; f < exh_count; ++f) on[exh_infos[f].group] = on[exh_infos[f].group] || o.exh_sel[f];
  std::uint64_t violations = 0, special_bad = 0;
  for (int g = 0; g < grp_count; ++g) {
    if (!on[g]) continue;
    std::fprintf(stderr,
                 "  %s: %" PRIu64 " inputs recomputed with MPFR; %" PRIu64
                 " spot checks of glibc's double %s reference, max %.3f double ULP, %" PRIu64
                 " above 1 ULP; %" PRIu64 " %s inputs not giving NaN; %" PRIu64 " zeros of the wrong sign\n",
                 grp_names[g], sum.refined[g], sum.spot_checks[g], grp_reference[g], sum.spot_max_double_ulp[g],
                 sum.spot_violations[g], sum.domain_bad[g], grp_outside[g], sum.zero_sign_bad[g]);
    violations += sum.spot_violations[g];
    special_bad += sum.domain_bad[g] + sum.zero_sign_bad[g];
  }
  if (o.exh_sel[exh_sqrt])
    std::fprintf(stderr, "  sqrt: %" PRIu64 " inputs where math::sqrt and detail::sqrt_integer differ\n", path_mismatch);
  if (violations != 0) {
    std::fprintf(stderr, "error: the double reference broke its error bound; rerun with --exhaustive-strict\n");
    std::exit(2);
  }
  for (int f = 0; f < exh_count; ++f) {
    if (!o.exh_sel[f]) continue;
    const exh_info& in = exh_infos[f];
    const std::string label = full ? std::string("exhaustive: all 2^32") + in.domain
        : range ? "exhaustive chunks " + std::to_string(o.chunk_lo) + "–" + std::to_string(o.chunk_hi - 1) + " of 256" +
                      in.slice_domain
                : "exhaustive slice: " + std::to_string(nchunks) + "/256 of 2^32" + in.slice_domain;
    g_rows.push_back(row{in.func_order, in.row_name, "float", exhaustive_range_order, label, false, false, sum.a[f]});
  }
  if (o.exh_sel[exh_sqrt]) {
    g_notes.push_back("Exhaustive math::sqrt: the run-time result (the square-root instruction) and " +
                      std::string("detail::sqrt_integer (the algorithm of constant evaluation) differ on ") +
                      std::to_string(path_mismatch) + " of the finite x > 0 inputs.");
  }
  if (special_bad != 0) std::fprintf(stderr, "error: special values violated (results outside the domain not NaN, or zeros of the wrong sign)\n");
  return special_bad == 0 && path_mismatch == 0;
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
  for (const std::string& n : g_notes) std::printf("\n%s\n", n.c_str());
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
               "[--exhaustive-float[=FUNCS]] [--exhaustive-strict] [--exhaustive-slice K] "
               "[--exhaustive-chunks A:B]\n"
               "  GROUPS: comma-separated, from trig degrees turns gradians atan atan2 sqrt hypot tan "
               "tan-units asin-acos, or inverse (= tan,tan-units,asin-acos)\n"
               "  FUNCS: comma-separated, from sin cos tan asin acos atan sqrt, or all (default: sin,cos)\n");
  std::exit(1);
}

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
          if (key == exh_infos[f].key || key == "all") {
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
  const bool special_ok = !o.exhaustive || run_exhaustive(o, t0);
  print_tables();
  if (!o.histogram_file.empty()) write_histogram(o.histogram_file);
  std::fprintf(stderr, "total %.1f s\n", elapsed_s(t0));
  return special_ok ? 0 : 3;
}
