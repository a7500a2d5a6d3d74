// The exhaustive float mode of the accuracy tool (see exhaustive.hpp and main.cpp).
#include "exhaustive.hpp"

#include <rotkit/trig.hpp>

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mpfr_oracle.hpp"

namespace accuracy {
namespace {

// The groups of functions that share one evaluation of the references (sin and cos: glibc's
// ::sincos and mpfr_sin_cos; every other function alone).
enum exh_group : int { grp_sincos, grp_tan, grp_asin, grp_acos, grp_atan, grp_sqrt, grp_count };

struct exh_info {
  const char* row_name;  // name in the table
  int func_order;        // sort key of the table (the random rows' numbering)
  int group;
  const char* domain;        // range label suffix: the inputs measured (all others must give NaN)
  const char* slice_domain;  // the same for a slice (empty for sin/cos: their labels as before)
};
constexpr exh_info exh_infos[exh_count] = {
    {"math::sin", 0, grp_sincos, " (finite)", ""},
    {"math::cos", 1, grp_sincos, " (finite)", ""},
    {"math::tan", 30, grp_tan, " (finite)", " (finite)"},
    {"math::asin", 40, grp_asin, " (\\|x\\| ≤ 1)", " (\\|x\\| ≤ 1)"},
    {"math::acos", 41, grp_acos, " (\\|x\\| ≤ 1)", " (\\|x\\| ≤ 1)"},
    {"math::atan", 20, grp_atan, " (all but NaN)", " (all but NaN)"},
    {"math::sqrt", 22, grp_sqrt, " (x ≥ 0: −0, +Inf incl.)", " (x ≥ 0: −0, +Inf incl.)"},
};
constexpr const char* grp_names[grp_count] = {"sin/cos", "tan", "asin", "acos", "atan", "sqrt"};
constexpr const char* grp_reference[grp_count] = {"sincos", "tan", "asin", "acos", "atan", "sqrt"};
constexpr const char* grp_outside[grp_count] = {"Inf/NaN",        "Inf/NaN", "|x| > 1 or NaN",
                                                "|x| > 1 or NaN", "NaN",     "x < 0 or NaN"};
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
  std::uint64_t refined[grp_count] = {};  // inputs recomputed with MPFR
  std::uint64_t spot_checks[grp_count] = {};
  std::uint64_t spot_violations[grp_count] = {};  // double reference > 1 double ULP off
  double spot_max_double_ulp[grp_count] = {};
  std::uint64_t domain_bad[grp_count] = {};     // inputs outside the domain not giving NaN
  std::uint64_t zero_sign_bad[grp_count] = {};  // rotkit zeros of the wrong sign
  std::uint64_t sqrt_path_mismatch = 0;         // math::sqrt != detail::sqrt_integer (x > 0 finite)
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
      measure(exh_sin, ch.a[exh_sin].rk, local_max[0], cand[0], rs, ds, x, have_exact, &ch.zero_sign_bad[grp_sincos],
              ch);
    if (sel[exh_cos])
      measure(exh_cos, ch.a[exh_cos].rk, local_max[2], cand[2], rc, dc, x, have_exact, &ch.zero_sign_bad[grp_sincos],
              ch);
    if (sel[exh_sin])
      measure(exh_sin, ch.a[exh_sin].gl, local_max[1], cand[1], std::sin(x), ds, x, have_exact, nullptr, ch);
    if (sel[exh_cos])
      measure(exh_cos, ch.a[exh_cos].gl, local_max[3], cand[3], std::cos(x), dc, x, have_exact, nullptr, ch);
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
    if (f == exh_sqrt && x > 0.0f && std::isfinite(x) && !rotkit_test::same_bits(r, rotkit::detail::sqrt_integer(x)))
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

}  // namespace

bool run_exhaustive(const options& o, std::chrono::steady_clock::time_point t0, report& out) {
  constexpr std::uint64_t total = std::uint64_t{1} << 32;
  constexpr std::uint64_t chunk = std::uint64_t{1} << 24;
  constexpr std::uint64_t all_chunks = total / chunk;
  const bool range = o.chunk_hi != 0;
  const std::uint64_t nchunks = range ? o.chunk_hi - o.chunk_lo : std::min(o.slice, all_chunks);
  const bool full = nchunks == all_chunks;
  // The first bit pattern of the k-th chunk run.
  const auto chunk_start = [&](std::uint64_t k) { return (range ? o.chunk_lo + k : k * all_chunks / nchunks) * chunk; };
  std::vector<exhaustive_chunk> chunks(nchunks);
  std::atomic<std::uint64_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::mutex print_mutex;
  const double start = elapsed_s(t0);
  const std::clock_t cpu0 = std::clock();
  std::string names;
  for (int f = 0; f < exh_count; ++f)
    if (o.exh_sel[f]) names += std::string(names.empty() ? "" : "/") + exh_keys[f];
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
                 " spot checks of glibc's double %s reference, max %.3f double ULP, %" PRIu64 " above 1 ULP; %" PRIu64
                 " %s inputs not giving NaN; %" PRIu64 " zeros of the wrong sign\n",
                 grp_names[g], sum.refined[g], sum.spot_checks[g], grp_reference[g], sum.spot_max_double_ulp[g],
                 sum.spot_violations[g], sum.domain_bad[g], grp_outside[g], sum.zero_sign_bad[g]);
    violations += sum.spot_violations[g];
    special_bad += sum.domain_bad[g] + sum.zero_sign_bad[g];
  }
  if (o.exh_sel[exh_sqrt])
    std::fprintf(stderr, "  sqrt: %" PRIu64 " inputs where math::sqrt and detail::sqrt_integer differ\n",
                 path_mismatch);
  if (violations != 0) {
    std::fprintf(stderr, "error: the double reference broke its error bound; rerun with --exhaustive-strict\n");
    std::exit(2);
  }
  for (int f = 0; f < exh_count; ++f) {
    if (!o.exh_sel[f]) continue;
    const exh_info& in = exh_infos[f];
    const std::string label = full ? std::string("exhaustive: all 2^32") + in.domain
                              : range
                                  ? "exhaustive chunks " + std::to_string(o.chunk_lo) + "–" +
                                        std::to_string(o.chunk_hi - 1) + " of 256" + in.slice_domain
                                  : "exhaustive slice: " + std::to_string(nchunks) + "/256 of 2^32" + in.slice_domain;
    out.rows.push_back(row{in.func_order, in.row_name, "float", exhaustive_range_order, label, false, false, sum.a[f]});
  }
  if (o.exh_sel[exh_sqrt]) {
    out.notes.push_back("Exhaustive math::sqrt: the run-time result (the square-root instruction) and " +
                        std::string("detail::sqrt_integer (the algorithm of constant evaluation) differ on ") +
                        std::to_string(path_mismatch) + " of the finite x > 0 inputs.");
  }
  if (special_bad != 0)
    std::fprintf(stderr,
                 "error: special values violated (results outside the domain not NaN, or zeros of the wrong sign)\n");
  return special_bad == 0 && path_mismatch == 0;
}

}  // namespace accuracy
