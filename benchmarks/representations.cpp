// Throughput of rotkit's rotation representations against Eigen 3.4 (Matrix3d, Quaterniond,
// AngleAxisd) and GLM (dmat3, dquat), on the same inputs, double precision:
//
//   apply:   one rotation applied to n vec3<double> (out[i] = R * in[i])
//   compose: n pairs (out[i] = a[i] * b[i])
//   convert: n matrices -> quaternions and n quaternions -> matrices
//   (also, for information: axis-angle and Euler conversions, which evaluate trigonometry)
// with n = 10^6 (the specified workload, "/1000000": 24 to 216 MB per pass, so bound by memory
// bandwidth as much as by arithmetic) and n = 1024 ("/1024": in cache, the arithmetic; the same
// 1024 inputs repeat, so branch predictors learn them, which favours branchy code).
//
//   cmake --workflow --preset bench
//   build/bench/benchmarks/rotkit_bench_representations --benchmark_repetitions=5
//       --benchmark_min_time=0.1 --benchmark_enable_random_interleaving=true
//       --benchmark_report_aggregates_only=true
//   (one command line; compare medians), and the load-independent instruction counts:
//   benchmarks/instructions.sh build/bench/benchmarks/rotkit_bench_representations
//
// Every benchmark processes the same random rotations (a normalised 4D Gaussian, fixed seed) and
// vectors, copied element by element into freshly allocated arrays of each library's types before
// timing starts (rotkit's too), and every timed loop is the same out-of-line map1 / map2 (see
// there) after one untimed warm-up pass (see run); docs/performance.md ("Representations")
// compares the medians. All
// code in this file, Eigen's and GLM's included, is compiled with the same flags (rotkit's target
// adds none; Release: -O3, no -march). On a shared machine, interleave the
// repetitions and repeat whole runs: the memory-bound n = 10^6 loops vary by +-15 % between runs.
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#ifdef ROTKIT_HAVE_EIGEN
#include <Eigen/Core>
#include <Eigen/Geometry>
#endif
#ifdef ROTKIT_HAVE_GLM
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#endif
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace {

using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;

constexpr std::size_t count = 1000000;

// The shared inputs: 10^6 rotations as quaternions, two sets (for products), and 10^6 vectors.
struct inputs {
  std::vector<quaternion<double>> q1, q2;
  std::vector<vec3<double>> v;
  inputs() {
    std::mt19937_64 gen(20261214);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto rot = [&] {
      for (;;) {
        const double w = normal(gen), x = normal(gen), y = normal(gen), z = normal(gen);
        if (w * w + x * x + y * y + z * z > 1e-6) return quaternion<double>::from_unnormalized(w, x, y, z);
      }
    };
    q1.reserve(count);
    q2.reserve(count);
    v.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      q1.push_back(rot());
      q2.push_back(rot());
      v.push_back(vec3<double>{normal(gen), normal(gen), normal(gen)});
    }
  }
};
const inputs& data() {
  static const inputs d;
  return d;
}

// The one rotation of the apply benchmarks: 30 degrees about z for axis_rotation, and a general
// rotation (yaw 30, pitch 20, roll 10 degrees) for the others.
using namespace rotkit::literals;
const auto rz = rotkit::rot_z(30_deg);
const rotation3<double> R0 =
    rotation_cast<rotation3<double>>(rotkit::yaw_pitch_roll<double, rotkit::degree>{30_deg, 20_deg, 10_deg});
const quaternion<double> Q0 = rotation_cast<quaternion<double>>(R0);

// The output array of every benchmark, of every library: `count` elements starting 64 elements
// into a larger allocation, so that its page offset differs from the input arrays' (large
// allocations are page-aligned plus the same header). Without the shift, loads of in[i] and stores
// to out[i] share their address bits below 4 KiB and some loops stall on 4K aliasing while others
// do not, depending only on instruction order: that made the ranking of equivalent loops flip
// between harnesses.
template <class T>
struct output {
  std::vector<T> storage;
  explicit output(std::size_t n) : storage(n + 128) {}
  T* data() { return storage.data() + 64; }
  T& operator[](std::size_t i) { return data()[i]; }
};

// The timed loop of every benchmark of every library: an out-of-line function per operation,
// called with plain pointers and with the operation as a lambda that holds the applied rotation
// BY VALUE. So every library's loop is compiled the same way: the same (absent) knowledge about
// aliasing between input and output arrays, and the rotation in the lambda's own copy, which no
// store to out[i] can alias (a captured reference would force reloads after every store, more or
// fewer depending on the library's types). Out of line also makes each loop one function in
// `objdump -d` and in callgrind's per-function instruction counts (benchmarks/instructions.sh).
template <class Out, class X, class Op>
[[gnu::noinline]] void map1(Out* out, const X* x, std::size_t n, Op op) {
  for (std::size_t i = 0; i < n; ++i) op(out[i], x[i]);
}
template <class Out, class X, class Y, class Op>
[[gnu::noinline]] void map2(Out* out, const X* x, const Y* y, std::size_t n, Op op) {
  for (std::size_t i = 0; i < n; ++i) op(out[i], x[i], y[i]);
}

// One untimed pass first: it touches every page of the output array. Eigen's and GLM's types are
// not initialised by their default constructors, so their output arrays are fresh, never-written
// pages, and without this pass the first timed iteration pays one page fault per 4 KiB of output
// (measured: Eigen Matrix3d compose at 10^6 took 250 ns per item instead of 7 when Google
// Benchmark settled on one iteration); rotkit's outputs are zeroed on construction, so the
// unfairness went one way.
template <class Out, class F>
void run(benchmark::State& state, output<Out>& out, F body) {
  body();
  benchmark::ClobberMemory();
  for (auto _ : state) {
    body();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

// The number of items of a run: 10^6 (the specified workload; bound by memory bandwidth as much as
// by arithmetic) or 1024 (in cache: the arithmetic), the first n of the shared inputs.
std::size_t items(const benchmark::State& state) { return static_cast<std::size_t>(state.range(0)); }

// ---------------------------------------------------------------------------------------------
// rotkit
// ---------------------------------------------------------------------------------------------
void rotkit_axis_rotation_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<vec3<double>> in(data().v.begin(),
                                     data().v.begin() + static_cast<std::ptrdiff_t>(n));  // a fresh copy
  output<vec3<double>> out(n);
  const auto r = rz;
  run(state, out, [&] { map1(out.data(), in.data(), n, [r](auto& o, const auto& x) { o = r * x; }); });
}
void rotkit_rotation3_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<vec3<double>> in(data().v.begin(),
                                     data().v.begin() + static_cast<std::ptrdiff_t>(n));  // a fresh copy
  output<vec3<double>> out(n);
  const rotation3<double> r = R0;
  run(state, out, [&] { map1(out.data(), in.data(), n, [r](auto& o, const auto& x) { o = r * x; }); });
}
void rotkit_quaternion_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<vec3<double>> in(data().v.begin(),
                                     data().v.begin() + static_cast<std::ptrdiff_t>(n));  // a fresh copy
  output<vec3<double>> out(n);
  const quaternion<double> q = Q0;
  run(state, out, [&] { map1(out.data(), in.data(), n, [q](auto& o, const auto& x) { o = q * x; }); });
}
void rotkit_rotation3_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<rotation3<double>> a(n), b(n);
  output<rotation3<double>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = rotation_cast<rotation3<double>>(data().q1[i]);
    b[i] = rotation_cast<rotation3<double>>(data().q2[i]);
  }
  run(state, out,
      [&] { map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o = x * y; }); });
}
void rotkit_quaternion_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<quaternion<double>> a(data().q1.begin(), data().q1.begin() + static_cast<std::ptrdiff_t>(n)),
      b(data().q2.begin(), data().q2.begin() + static_cast<std::ptrdiff_t>(n));
  output<quaternion<double>> out(n);
  run(state, out,
      [&] { map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o = x * y; }); });
}
void rotkit_matrix_to_quaternion(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<rotation3<double>> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = rotation_cast<rotation3<double>>(data().q1[i]);
  output<quaternion<double>> out(n);
  run(state, out,
      [&] { map1(out.data(), m.data(), n, [](auto& o, const auto& x) { o = rotation_cast<quaternion<double>>(x); }); });
}
void rotkit_quaternion_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<quaternion<double>> q(data().q1.begin(), data().q1.begin() + static_cast<std::ptrdiff_t>(n));
  output<rotation3<double>> out(n);
  run(state, out,
      [&] { map1(out.data(), q.data(), n, [](auto& o, const auto& x) { o = rotation_cast<rotation3<double>>(x); }); });
}
void rotkit_axis_angle_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<rotkit::axis_angle<double>> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = rotation_cast<rotkit::axis_angle<double>>(data().q1[i]);
  output<rotation3<double>> out(n);
  run(state, out,
      [&] { map1(out.data(), a.data(), n, [](auto& o, const auto& x) { o = rotation_cast<rotation3<double>>(x); }); });
}
void rotkit_quaternion_to_axis_angle(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<quaternion<double>> q(data().q1.begin(), data().q1.begin() + static_cast<std::ptrdiff_t>(n));
  output<rotkit::axis_angle<double>> out(n);
  run(state, out, [&] {
    map1(out.data(), q.data(), n, [](auto& o, const auto& x) { o = rotation_cast<rotkit::axis_angle<double>>(x); });
  });
}
void rotkit_matrix_to_euler_zyx(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<rotation3<double>> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = rotation_cast<rotation3<double>>(data().q1[i]);
  output<rotkit::yaw_pitch_roll<double>> out(n);
  run(state, out, [&] {
    map1(out.data(), m.data(), n, [](auto& o, const auto& x) { o = rotation_cast<rotkit::yaw_pitch_roll<double>>(x); });
  });
}
void rotkit_euler_zyx_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<rotkit::yaw_pitch_roll<double>> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = rotation_cast<rotkit::yaw_pitch_roll<double>>(data().q1[i]);
  output<rotation3<double>> out(n);
  run(state, out,
      [&] { map1(out.data(), e.data(), n, [](auto& o, const auto& x) { o = rotation_cast<rotation3<double>>(x); }); });
}
BENCHMARK(rotkit_axis_rotation_apply)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_rotation3_apply)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_quaternion_apply)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_rotation3_compose)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_quaternion_compose)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_matrix_to_quaternion)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_quaternion_to_matrix)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_axis_angle_to_matrix)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_quaternion_to_axis_angle)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_matrix_to_euler_zyx)->Arg(1024)->Arg(count);
BENCHMARK(rotkit_euler_zyx_to_matrix)->Arg(1024)->Arg(count);

void rotkit_axis_angle_apply(benchmark::State& state) {  // the counterpart of eigen_angleaxisd_apply
  const std::size_t n = items(state);
  const std::vector<vec3<double>> in(data().v.begin(),
                                     data().v.begin() + static_cast<std::ptrdiff_t>(n));  // a fresh copy
  output<vec3<double>> out(n);
  const auto a = rotation_cast<rotkit::axis_angle<double>>(Q0);
  run(state, out, [&] { map1(out.data(), in.data(), n, [a](auto& o, const auto& x) { o = a * x; }); });
}
BENCHMARK(rotkit_axis_angle_apply)->Arg(1024)->Arg(count);

// The floor of every apply row: out[i] = -in[i], the same loads and stores as applying a rotation
// and one sign flip per coordinate (a plain copy would be compiled to a call of memcpy, whose
// non-temporal stores for large sizes no element-wise loop uses). At n = 10^6 an apply loop
// cannot be much faster than this, whatever its multiplication count; docs/performance.md
// compares the apply rows with it.
void floor_vec3_copy(benchmark::State& state) {
  const std::size_t n = items(state);
  const std::vector<vec3<double>> in(data().v.begin(),
                                     data().v.begin() + static_cast<std::ptrdiff_t>(n));  // a fresh copy
  output<vec3<double>> out(n);
  run(state, out, [&] { map1(out.data(), in.data(), n, [](auto& o, const auto& x) { o = -x; }); });
}
BENCHMARK(floor_vec3_copy)->Arg(1024)->Arg(count);

// ---------------------------------------------------------------------------------------------
// Eigen 3.4
// ---------------------------------------------------------------------------------------------
#ifdef ROTKIT_HAVE_EIGEN
Eigen::Matrix3d to_eigen(const mat3<double>& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
  return e;
}
Eigen::Quaterniond to_eigen(const quaternion<double>& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
std::vector<Eigen::Vector3d> eigen_vectors(std::size_t n) {
  std::vector<Eigen::Vector3d> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = Eigen::Vector3d(data().v[i][0], data().v[i][1], data().v[i][2]);
  return v;
}

void eigen_matrix3d_apply_rot_z(benchmark::State& state) {  // the same matrix as rotkit_axis_rotation_apply
  const std::size_t n = items(state);
  const auto in = eigen_vectors(n);
  output<Eigen::Vector3d> out(n);
  const Eigen::Matrix3d m = to_eigen(rz.matrix());
  run(state, out, [&] { map1(out.data(), in.data(), n, [m](auto& o, const auto& x) { o = m * x; }); });
}
void eigen_matrix3d_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const auto in = eigen_vectors(n);
  output<Eigen::Vector3d> out(n);
  const Eigen::Matrix3d m = to_eigen(R0.matrix());
  run(state, out, [&] { map1(out.data(), in.data(), n, [m](auto& o, const auto& x) { o = m * x; }); });
}
void eigen_quaterniond_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const auto in = eigen_vectors(n);
  output<Eigen::Vector3d> out(n);
  const Eigen::Quaterniond q = to_eigen(Q0);
  run(state, out, [&] { map1(out.data(), in.data(), n, [q](auto& o, const auto& x) { o = q * x; }); });
}
void eigen_angleaxisd_apply(benchmark::State& state) {  // for information: converts to a matrix per call
  const std::size_t n = items(state);
  const auto in = eigen_vectors(n);
  output<Eigen::Vector3d> out(n);
  const Eigen::AngleAxisd a(to_eigen(Q0));
  run(state, out, [&] { map1(out.data(), in.data(), n, [a](auto& o, const auto& x) { o = a * x; }); });
}
void eigen_matrix3d_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Matrix3d> a(n), b(n);
  output<Eigen::Matrix3d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to_eigen(data().q1[i]).toRotationMatrix();
    b[i] = to_eigen(data().q2[i]).toRotationMatrix();
  }
  run(state, out, [&] {
    map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o.noalias() = x * y; });
  });
}
void eigen_quaterniond_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Quaterniond> a(n), b(n);
  output<Eigen::Quaterniond> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to_eigen(data().q1[i]);
    b[i] = to_eigen(data().q2[i]);
  }
  run(state, out,
      [&] { map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o = x * y; }); });
}
void eigen_matrix_to_quaternion(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Matrix3d> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = to_eigen(data().q1[i]).toRotationMatrix();
  output<Eigen::Quaterniond> out(n);
  run(state, out, [&] { map1(out.data(), m.data(), n, [](auto& o, const auto& x) { o = Eigen::Quaterniond(x); }); });
}
void eigen_quaternion_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Quaterniond> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = to_eigen(data().q1[i]);
  output<Eigen::Matrix3d> out(n);
  run(state, out, [&] { map1(out.data(), q.data(), n, [](auto& o, const auto& x) { o = x.toRotationMatrix(); }); });
}
void eigen_angleaxis_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::AngleAxisd> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = Eigen::AngleAxisd(to_eigen(data().q1[i]));
  output<Eigen::Matrix3d> out(n);
  run(state, out, [&] { map1(out.data(), a.data(), n, [](auto& o, const auto& x) { o = x.toRotationMatrix(); }); });
}
void eigen_quaternion_to_angleaxis(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Quaterniond> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = to_eigen(data().q1[i]);
  output<Eigen::AngleAxisd> out(n);
  run(state, out, [&] { map1(out.data(), q.data(), n, [](auto& o, const auto& x) { o = Eigen::AngleAxisd(x); }); });
}
void eigen_matrix_to_euler_zyx(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<Eigen::Matrix3d> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = to_eigen(data().q1[i]).toRotationMatrix();
  output<Eigen::Vector3d> out(n);
  run(state, out, [&] { map1(out.data(), m.data(), n, [](auto& o, const auto& x) { o = x.eulerAngles(2, 1, 0); }); });
}
void eigen_euler_zyx_to_matrix(benchmark::State& state) {  // AngleAxis products, Eigen's documented way
  const std::size_t n = items(state);
  std::vector<Eigen::Vector3d> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto y = rotation_cast<rotkit::yaw_pitch_roll<double>>(data().q1[i]);
    e[i] = Eigen::Vector3d(y.first().value(), y.second().value(), y.third().value());
  }
  output<Eigen::Matrix3d> out(n);
  run(state, out, [&] {
    map1(out.data(), e.data(), n, [](auto& o, const auto& x) {
      o = Eigen::Matrix3d(Eigen::AngleAxisd(x[0], Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(x[1], Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitX()));
    });
  });
}
BENCHMARK(eigen_matrix3d_apply_rot_z)->Arg(1024)->Arg(count);
BENCHMARK(eigen_matrix3d_apply)->Arg(1024)->Arg(count);
BENCHMARK(eigen_quaterniond_apply)->Arg(1024)->Arg(count);
BENCHMARK(eigen_angleaxisd_apply)->Arg(1024)->Arg(count);
BENCHMARK(eigen_matrix3d_compose)->Arg(1024)->Arg(count);
BENCHMARK(eigen_quaterniond_compose)->Arg(1024)->Arg(count);
BENCHMARK(eigen_matrix_to_quaternion)->Arg(1024)->Arg(count);
BENCHMARK(eigen_quaternion_to_matrix)->Arg(1024)->Arg(count);
BENCHMARK(eigen_angleaxis_to_matrix)->Arg(1024)->Arg(count);
BENCHMARK(eigen_quaternion_to_angleaxis)->Arg(1024)->Arg(count);
BENCHMARK(eigen_matrix_to_euler_zyx)->Arg(1024)->Arg(count);
BENCHMARK(eigen_euler_zyx_to_matrix)->Arg(1024)->Arg(count);

#endif

// ---------------------------------------------------------------------------------------------
// GLM (column-major dmat3: m[column][row]; dquat(w, x, y, z), stored x, y, z, w)
// ---------------------------------------------------------------------------------------------
#ifdef ROTKIT_HAVE_GLM
glm::dmat3 to_glm(const mat3<double>& m) {
  glm::dmat3 g;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g[c][r] = m(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
  return g;
}
glm::dquat to_glm(const quaternion<double>& q) { return glm::dquat(q.w(), q.x(), q.y(), q.z()); }
std::vector<glm::dvec3> glm_vectors(std::size_t n) {
  std::vector<glm::dvec3> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = glm::dvec3(data().v[i][0], data().v[i][1], data().v[i][2]);
  return v;
}
void glm_dmat3_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const auto in = glm_vectors(n);
  output<glm::dvec3> out(n);
  const glm::dmat3 m = to_glm(R0.matrix());
  run(state, out, [&] { map1(out.data(), in.data(), n, [m](auto& o, const auto& x) { o = m * x; }); });
}
void glm_dquat_apply(benchmark::State& state) {
  const std::size_t n = items(state);
  const auto in = glm_vectors(n);
  output<glm::dvec3> out(n);
  const glm::dquat q = to_glm(Q0);
  run(state, out, [&] { map1(out.data(), in.data(), n, [q](auto& o, const auto& x) { o = q * x; }); });
}
void glm_dmat3_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<glm::dmat3> a(n), b(n);
  output<glm::dmat3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = glm::mat3_cast(to_glm(data().q1[i]));
    b[i] = glm::mat3_cast(to_glm(data().q2[i]));
  }
  run(state, out,
      [&] { map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o = x * y; }); });
}
void glm_dquat_compose(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<glm::dquat> a(n), b(n);
  output<glm::dquat> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to_glm(data().q1[i]);
    b[i] = to_glm(data().q2[i]);
  }
  run(state, out,
      [&] { map2(out.data(), a.data(), b.data(), n, [](auto& o, const auto& x, const auto& y) { o = x * y; }); });
}
void glm_matrix_to_quaternion(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<glm::dmat3> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = glm::mat3_cast(to_glm(data().q1[i]));
  output<glm::dquat> out(n);
  run(state, out, [&] { map1(out.data(), m.data(), n, [](auto& o, const auto& x) { o = glm::quat_cast(x); }); });
}
void glm_quaternion_to_matrix(benchmark::State& state) {
  const std::size_t n = items(state);
  std::vector<glm::dquat> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = to_glm(data().q1[i]);
  output<glm::dmat3> out(n);
  run(state, out, [&] { map1(out.data(), q.data(), n, [](auto& o, const auto& x) { o = glm::mat3_cast(x); }); });
}
BENCHMARK(glm_dmat3_apply)->Arg(1024)->Arg(count);
BENCHMARK(glm_dquat_apply)->Arg(1024)->Arg(count);
BENCHMARK(glm_dmat3_compose)->Arg(1024)->Arg(count);
BENCHMARK(glm_dquat_compose)->Arg(1024)->Arg(count);
BENCHMARK(glm_matrix_to_quaternion)->Arg(1024)->Arg(count);
BENCHMARK(glm_quaternion_to_matrix)->Arg(1024)->Arg(count);
#endif

}  // namespace

BENCHMARK_MAIN();
