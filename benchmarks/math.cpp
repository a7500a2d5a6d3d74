// Throughput of rotkit's math kernels against glibc's std:: functions on the same inputs.
//
//   cmake --workflow --preset bench && build/bench/benchmarks/rotkit_bench_math
//
// Each benchmark evaluates the function on a fixed array of 4096 inputs (so the loop is bound by
// the function, not by memory), and reports items/s; docs/performance.md gives rotkit/glibc time
// ratios computed from these. Inputs: uniform in the stated range, fixed seed.
//
// The same 4096 inputs in the same order, pass after pass, let the CPU's branch predictors learn
// every data-dependent branch of both libraries (quadrant, range and polynomial tests): a best
// case that angles from a sensor or a simulation do not give. The *_fresh benchmarks take 2^20
// inputs instead (4 MB of floats, 8 MB of doubles, read in order, which the prefetchers keep up
// with at these rates), too many to learn: there every such branch is as unpredictable as the
// data. Measured on this machine (docs/performance.md), glibc's float sinf takes 2 ns per call on
// the 4096 inputs and 8 ns on the 2^20.
#include <rotkit/rotkit.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace {

template <class T>
std::vector<T> inputs(T lo, T hi, unsigned seed = 42, std::size_t n = 4096) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<T> d(lo, hi);
  std::vector<T> v(n);
  for (auto& x : v) x = d(gen);
  return v;
}

template <class T, class F>
void run(benchmark::State& state, const std::vector<T>& xs, F f) {
  for (auto _ : state) {
    for (T x : xs) benchmark::DoNotOptimize(f(x));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(xs.size()));
}

template <class T, class F>
void run2(benchmark::State& state, const std::vector<T>& ys, const std::vector<T>& xs, F f) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < xs.size(); ++i) benchmark::DoNotOptimize(f(ys[i], xs[i]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(xs.size()));
}

const auto d_pi = inputs<double>(-3.14159, 3.14159);
const auto d_1e5 = inputs<double>(-1e5, 1e5);
const auto d_pos = inputs<double>(0.0, 1e3);
const auto d_y = inputs<double>(-10.0, 10.0, 7);
const auto f_pi = inputs<float>(-3.14159f, 3.14159f);
const auto f_1e5 = inputs<float>(-1e5f, 1e5f);
const auto f_pos = inputs<float>(0.0f, 1e3f);
const auto f_y = inputs<float>(-10.0f, 10.0f, 7);
constexpr std::size_t fresh = std::size_t{1} << 20;
const auto d_pi_fresh = inputs<double>(-3.14159, 3.14159, 42, fresh);
const auto d_1e5_fresh = inputs<double>(-1e5, 1e5, 42, fresh);
const auto f_pi_fresh = inputs<float>(-3.14159f, 3.14159f, 42, fresh);
const auto f_1e5_fresh = inputs<float>(-1e5f, 1e5f, 42, fresh);

#define ROTKIT_BENCH_PAIR(name, data, rotkit_call, std_call) \
  void rotkit_##name(benchmark::State& s) {                  \
    run(s, data, [](auto x) { return rotkit_call; });        \
  }                                                          \
  void glibc_##name(benchmark::State& s) {                   \
    run(s, data, [](auto x) { return std_call; });           \
  }                                                          \
  BENCHMARK(rotkit_##name);                                  \
  BENCHMARK(glibc_##name);

ROTKIT_BENCH_PAIR(sin_double_pi, d_pi, rotkit::math::sin(x), std::sin(x))
ROTKIT_BENCH_PAIR(cos_double_pi, d_pi, rotkit::math::cos(x), std::cos(x))
ROTKIT_BENCH_PAIR(sin_double_1e5, d_1e5, rotkit::math::sin(x), std::sin(x))
ROTKIT_BENCH_PAIR(cos_double_1e5, d_1e5, rotkit::math::cos(x), std::cos(x))
// sincos: one rotkit call yielding both, against glibc's two calls (what portable code writes).
ROTKIT_BENCH_PAIR(
    sincos_double_pi, d_pi, [](auto sc) { return sc.sin + sc.cos; }(rotkit::math::sincos(x)), std::sin(x) + std::cos(x))
ROTKIT_BENCH_PAIR(
    sincos_double_1e5, d_1e5, [](auto sc) { return sc.sin + sc.cos; }(rotkit::math::sincos(x)),
    std::sin(x) + std::cos(x))
ROTKIT_BENCH_PAIR(sqrt_double, d_pos, rotkit::math::sqrt(x), std::sqrt(x))
ROTKIT_BENCH_PAIR(sin_float_pi, f_pi, rotkit::math::sin(x), std::sin(x))
ROTKIT_BENCH_PAIR(cos_float_pi, f_pi, rotkit::math::cos(x), std::cos(x))
ROTKIT_BENCH_PAIR(sin_float_1e5, f_1e5, rotkit::math::sin(x), std::sin(x))
ROTKIT_BENCH_PAIR(cos_float_1e5, f_1e5, rotkit::math::cos(x), std::cos(x))
ROTKIT_BENCH_PAIR(
    sincos_float_pi, f_pi, [](auto sc) { return sc.sin + sc.cos; }(rotkit::math::sincos(x)), std::sin(x) + std::cos(x))
ROTKIT_BENCH_PAIR(
    sincos_float_1e5, f_1e5, [](auto sc) { return sc.sin + sc.cos; }(rotkit::math::sincos(x)),
    std::sin(x) + std::cos(x))
ROTKIT_BENCH_PAIR(sqrt_float, f_pos, rotkit::math::sqrt(x), std::sqrt(x))

// Fresh inputs (see the top of the file): sin, cos and sincos of each set.
#define ROTKIT_BENCH_TRIG(suffix, data)                                                        \
  ROTKIT_BENCH_PAIR(sin_##suffix, data, rotkit::math::sin(x), std::sin(x))                     \
  ROTKIT_BENCH_PAIR(cos_##suffix, data, rotkit::math::cos(x), std::cos(x))                     \
  ROTKIT_BENCH_PAIR(                                                                           \
      sincos_##suffix, data, [](auto sc) { return sc.sin + sc.cos; }(rotkit::math::sincos(x)), \
      std::sin(x) + std::cos(x))
ROTKIT_BENCH_TRIG(double_pi_fresh, d_pi_fresh)
ROTKIT_BENCH_TRIG(double_1e5_fresh, d_1e5_fresh)
ROTKIT_BENCH_TRIG(float_pi_fresh, f_pi_fresh)
ROTKIT_BENCH_TRIG(float_1e5_fresh, f_1e5_fresh)

void rotkit_atan2_double(benchmark::State& s) {
  run2(s, d_y, d_pi, [](double y, double x) { return rotkit::math::atan2(y, x); });
}
void glibc_atan2_double(benchmark::State& s) {
  run2(s, d_y, d_pi, [](double y, double x) { return std::atan2(y, x); });
}
void rotkit_atan2_float(benchmark::State& s) {
  run2(s, f_y, f_pi, [](float y, float x) { return rotkit::math::atan2(y, x); });
}
void glibc_atan2_float(benchmark::State& s) {
  run2(s, f_y, f_pi, [](float y, float x) { return std::atan2(y, x); });
}
BENCHMARK(rotkit_atan2_double);
BENCHMARK(glibc_atan2_double);
BENCHMARK(rotkit_atan2_float);
BENCHMARK(glibc_atan2_float);

}  // namespace

BENCHMARK_MAIN();
