// Throughput of the correctly rounded float sin, cos and sincos (detail/sinf_cr.hpp, both
// paths; the double path is what math::sin, cos and sincos of a float run on this host) against
// glibc's sinf, cosf, sincosf, on the same inputs: 4096 inputs repeated (branch predictors
// trained) and 2^20 fresh ones, uniform in [-pi, pi] and [-1e5, 1e5], fixed seed (as
// benchmarks/math.cpp).
//
//   build/bench/benchmarks/rotkit_bench_sinf_cr --benchmark_enable_random_interleaving=true
//       --benchmark_repetitions=10 --benchmark_report_aggregates_only=true   (one line)
//
// Ratios are taken between the medians of one such run (the benchmarks interleaved).
#include <rotkit/detail/sinf_cr.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace {

std::vector<float> inputs(float lo, float hi, std::size_t n) {
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<float> d(lo, hi);
  std::vector<float> v(n);
  for (auto& x : v) x = d(gen);
  return v;
}

template <class F>
void run(benchmark::State& state, const std::vector<float>& xs, F f) {
  for (auto _ : state) {
    for (float x : xs) benchmark::DoNotOptimize(f(x));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(xs.size()));
}

constexpr std::size_t fresh = std::size_t{1} << 20;
const auto pi_rep = inputs(-3.14159f, 3.14159f, 4096);
const auto e5_rep = inputs(-1e5f, 1e5f, 4096);
const auto pi_fresh = inputs(-3.14159f, 3.14159f, fresh);
const auto e5_fresh = inputs(-1e5f, 1e5f, fresh);

float glibc_sincos_sum(float x) {
  float s = 0, c = 0;
  ::sincosf(x, &s, &c);
  return s + c;
}

#define ROTKIT_BENCH_SET(set, data)                                                \
  void cr_sin_##set(benchmark::State& s) {                                         \
    run(s, data, [](float x) { return rotkit::detail::sinf_cr<0, false>(x); });    \
  }                                                                                \
  void soft_sin_##set(benchmark::State& s) {                                       \
    run(s, data, [](float x) { return rotkit::detail::sinf_cr<0, true>(x); });     \
  }                                                                                \
  void glibc_sin_##set(benchmark::State& s) {                                      \
    run(s, data, [](float x) { return ::sinf(x); });                               \
  }                                                                                \
  void cr_cos_##set(benchmark::State& s) {                                         \
    run(s, data, [](float x) { return rotkit::detail::sinf_cr<1, false>(x); });    \
  }                                                                                \
  void soft_cos_##set(benchmark::State& s) {                                       \
    run(s, data, [](float x) { return rotkit::detail::sinf_cr<1, true>(x); });     \
  }                                                                                \
  void glibc_cos_##set(benchmark::State& s) {                                      \
    run(s, data, [](float x) { return ::cosf(x); });                               \
  }                                                                                \
  void cr_sincos_##set(benchmark::State& s) {                                      \
    run(s, data, [](float x) {                                                     \
      const auto r = rotkit::detail::sincosf_cr<false>(x);                         \
      return r.sin + r.cos;                                                        \
    });                                                                            \
  }                                                                                \
  void glibc_sincos_##set(benchmark::State& s) { run(s, data, glibc_sincos_sum); } \
  BENCHMARK(cr_sin_##set);                                                         \
  BENCHMARK(soft_sin_##set);                                                       \
  BENCHMARK(glibc_sin_##set);                                                      \
  BENCHMARK(cr_cos_##set);                                                         \
  BENCHMARK(soft_cos_##set);                                                       \
  BENCHMARK(glibc_cos_##set);                                                      \
  BENCHMARK(cr_sincos_##set);                                                      \
  BENCHMARK(glibc_sincos_##set);

ROTKIT_BENCH_SET(pi_rep, pi_rep)
ROTKIT_BENCH_SET(e5_rep, e5_rep)
ROTKIT_BENCH_SET(pi_fresh, pi_fresh)
ROTKIT_BENCH_SET(e5_fresh, e5_fresh)

}  // namespace

BENCHMARK_MAIN();
