// The random rows of the accuracy tool (see random_rows.hpp and main.cpp).
#include "random_rows.hpp"

#include <rotkit/trig.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "checks.hpp"
#include "mpfr_oracle.hpp"
#include "sampling.hpp"

namespace accuracy {
namespace {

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

// ---------------------------------------------------------------------------------------------
// Ranges.

enum class range_id {
  eighth,
  half,
  e5,
  e22,
  all_finite,
  tiny,
  near_half_pi,
  to_pole,
  unit_interval,
  near_zero,
  near_one
};
constexpr range_id all_ranges[] = {range_id::eighth, range_id::half,       range_id::e5,
                                   range_id::e22,    range_id::all_finite, range_id::tiny};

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

// ---- range labels ---------------------------------------------------------------------------

enum class label_kind { radians, degrees, turns, gradians, plain, pair, nonneg };

std::string range_label(range_id r, label_kind k, bool is_float) {
  std::string b;
  if (r == range_id::near_half_pi) return is_float ? "x ≈ kπ/2, k ≤ 2^14 (±3 ULP)" : "x ≈ kπ/2, k ≤ 2^30 (±3 ULP)";
  if (r == range_id::to_pole) return is_float ? "x = ±(π/2 − d), d in 2^-20 … 1/2" : "x = ±(π/2 − d), d in 2^-40 … 1/2";
  if (r == range_id::unit_interval) return "\\|x\\| ≤ 1 (uniform)";
  if (r == range_id::near_zero) return is_float ? "near 0: \\|x\\| in 2^-20 … 1/2" : "near 0: \\|x\\| in 2^-40 … 1/2";
  if (r == range_id::near_one)
    return is_float ? "near ±1: 1 − \\|x\\| in 2^-24 … 1/2" : "near ±1: 1 − \\|x\\| in 2^-53 … 1/2";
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

void add_rows(report& out, const std::vector<acc>& res, const std::vector<std::string>& names, int func_order0,
              const char* type, range_id r, label_kind k, bool two_args, bool mismatch) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    out.rows.push_back(row{func_order0 + static_cast<int>(j), names[j], type, range_index(r),
                           range_label(r, k, std::strcmp(type, "float") == 0), two_args, mismatch, res[j]});
  }
}

// A check type passed as a value (for the generic lambda in run_random_rows).
template <class Check>
struct use {
  using type = Check;
};

// Runs body(i, accs) for i in [0, n) on `threads` threads; each thread owns a Body built from
// args (MPFR variables are per thread) and a private copy of the accumulators, merged in thread
// order at the end so that the result does not depend on timing.
template <class Body, class... Args>
std::vector<acc> run_parallel(std::uint64_t n, unsigned threads, const Args&... args) {
  std::vector<std::vector<acc>> per(threads, std::vector<acc>(Body::rows));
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
  std::vector<acc> out(Body::rows);
  for (unsigned t = 0; t < threads; ++t)
    for (std::size_t k = 0; k < Body::rows; ++k) out[k].merge(per[t][k]);
  return out;
}

struct job_params {
  std::uint64_t seed;
  std::uint64_t stream;
  range_id range;
};

// One sample of a check: sample i of the job's stream draws the check's inputs from the job's
// range (in order: x[0], then x[1]) and the check measures them.
template <class T, class Check>
class sample_body {
 public:
  static constexpr std::size_t rows = Check::rows;
  static constexpr std::size_t arity = Check::arity;
  template <class... Args>
  explicit sample_body(const job_params& p, const Args&... args) : p_(p), check_(args...) {}
  void operator()(std::uint64_t i, std::vector<acc>& a) {
    sample_rng g(p_.seed, p_.stream, i);
    T x[Check::arity];
    for (T& v : x) v = Check::input(draw<T>(g, p_.range, Check::period()));
    recorder<T> rec{a, static_cast<double>(x[0]), Check::arity > 1 ? static_cast<double>(x[Check::arity - 1]) : 0.0};
    check_.measure(x, rec);
  }
  void finish() { check_.finish(); }

 private:
  job_params p_;
  Check check_;
};

template <class T>
T rn_two_pi_over(unsigned long period) {
  mp v(rotkit_test::oracle_prec);
  mpfr_const_pi(v, MPFR_RNDN);
  mpfr_mul_2ui(v, v, 1, MPFR_RNDN);
  mpfr_div_ui(v, v, period, MPFR_RNDN);
  return rotkit_test::round_to<T>(v);
}

}  // namespace

template <class T>
void run_random_rows(const options& o, std::chrono::steady_clock::time_point t0, report& out, random_totals& totals) {
  const std::uint64_t tstream = std::is_same_v<T, float> ? 0 : 1000;
  const bool* on = o.groups;
  shared_histogram* const hist = o.histogram_file.empty() ? nullptr : &totals.hist;
  // The rows of one check over one job, with their CPU time added to the group's.
  const auto rows = [&](auto check, int group, const job_params& p, const std::vector<std::string>& names,
                        int func_order0, label_kind k, bool mismatch, auto... args) {
    using body = sample_body<T, typename decltype(check)::type>;
    const std::clock_t c0 = std::clock();
    const std::vector<acc> res = run_parallel<body>(o.samples, o.threads, p, args...);
    totals.group_cpu[group] += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    add_rows(out, res, names, func_order0, type_name<T>(), p.range, k, body::arity == 2, mismatch);
  };
  for (range_id r : all_ranges) {
    const std::uint64_t rs = static_cast<std::uint64_t>(range_index(r));
    auto params = [&](std::uint64_t func) { return job_params{o.seed, tstream + 10 * func + rs, r}; };
    if (on[group_trig])
      rows(use<radian_trig_check<T>>{}, group_trig, params(0), {"math::sin", "math::cos", "math::sincos"}, 0,
           label_kind::radians, true, hist);
    if (on[group_degrees])
      rows(use<periodic_trig_check<T, rotkit::degree>>{}, group_degrees, params(1), {"sin(degrees)", "cos(degrees)"},
           10, label_kind::degrees, true, rn_two_pi_over<T>(360));
    if (on[group_turns])
      rows(use<periodic_trig_check<T, rotkit::turn>>{}, group_turns, params(2), {"sin(turns)", "cos(turns)"}, 12,
           label_kind::turns, true, rn_two_pi_over<T>(1));
    if (on[group_gradians])
      rows(use<periodic_trig_check<T, rotkit::gradian>>{}, group_gradians, params(3),
           {"sin(gradians)", "cos(gradians)"}, 14, label_kind::gradians, true, rn_two_pi_over<T>(400));
    if (on[group_atan]) rows(use<atan_check<T>>{}, group_atan, params(4), {"math::atan"}, 20, label_kind::plain, false);
    if (on[group_atan2])
      rows(use<atan2_check<T>>{}, group_atan2, params(5), {"math::atan2"}, 21, label_kind::pair, false);
    if (on[group_sqrt])
      rows(use<sqrt_check<T>>{}, group_sqrt, params(6), {"math::sqrt"}, 22, label_kind::nonneg, false);
    if (on[group_hypot])
      rows(use<hypot_check<T>>{}, group_hypot, params(7), {"math::hypot"}, 23, label_kind::pair, false);
    if (on[group_tan]) rows(use<tan_check<T>>{}, group_tan, params(8), {"math::tan"}, 30, label_kind::radians, false);
    if (on[group_tan_units]) {
      rows(use<periodic_tan_check<T, rotkit::degree>>{}, group_tan_units, params(9), {"tan(degrees)"}, 31,
           label_kind::degrees, false, rn_two_pi_over<T>(360));
      rows(use<periodic_tan_check<T, rotkit::turn>>{}, group_tan_units, params(10), {"tan(turns)"}, 32,
           label_kind::turns, false, rn_two_pi_over<T>(1));
      rows(use<periodic_tan_check<T, rotkit::gradian>>{}, group_tan_units, params(11), {"tan(gradians)"}, 33,
           label_kind::gradians, false, rn_two_pi_over<T>(400));
    }
    std::fprintf(stderr, "[%7.1f s] %s, range %d done\n", elapsed_s(t0), type_name<T>(), range_index(r));
  }
  for (range_id r : {range_id::near_half_pi, range_id::to_pole}) {
    const job_params p{o.seed, tstream + 90 + static_cast<std::uint64_t>(range_index(r)), r};
    if (on[group_trig] && r == range_id::near_half_pi)
      rows(use<radian_trig_check<T>>{}, group_trig, p, {"math::sin", "math::cos", "math::sincos"}, 0,
           label_kind::radians, true, hist);
    if (on[group_tan]) {
      const job_params pt{o.seed, tstream + 190 + static_cast<std::uint64_t>(range_index(r)), r};
      rows(use<tan_check<T>>{}, group_tan, pt, {"math::tan"}, 30, label_kind::radians, false);
    }
  }
  if (on[group_asin_acos]) {
    for (range_id r : {range_id::unit_interval, range_id::near_zero, range_id::near_one, range_id::tiny}) {
      const job_params p{o.seed, tstream + 290 + static_cast<std::uint64_t>(range_index(r)), r};
      rows(use<asin_acos_check<T>>{}, group_asin_acos, p, {"math::asin", "math::acos"}, 40, label_kind::plain, false);
    }
  }
}

template void run_random_rows<float>(const options&, std::chrono::steady_clock::time_point, report&, random_totals&);
template void run_random_rows<double>(const options&, std::chrono::steady_clock::time_point, report&, random_totals&);

}  // namespace accuracy
