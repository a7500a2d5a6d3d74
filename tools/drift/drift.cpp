// Drift of composed rotations: 10^6 compositions of small rotations, with and without periodic
// re-orthonormalisation, as rotation3 (matrix products, re-orthonormalised with
// nearest_rotation), as quaternion (Hamilton products, re-normalised with normalized()), and as
// same-axis axis_rotation and rotation2 (re-normalised with normalized()).
//
//   tools/drift/run.sh            (builds with g++ -O2 and runs this)
//
// Experiment A (double, exact reference): every step is the same rotation by 2^-10 degree about
// the fixed axis (1, 2, 3)/sqrt(14), so after N steps the exact result is the rotation by
// N * 2^-10 degree (exact in double for N <= 10^6) about that axis. The reference is rotkit's
// axis-angle matrix of that angle (degrees: exact reduction, sin/cos < 1 ULP, Rodrigues: a few
// epsilon), far more accurate than the drift measured.
// Experiment B (float, random steps): every step is a different random rotation (axis uniform on
// the sphere, angle uniform in [0, 1e-2] rad); the reference is the same chain in double.
//
// Reported at N = 10, 100, ..., 10^6: the orthonormality error max |R R^T - I| (for quaternions
// ||q|^2 - 1| too) and the deviation from the reference max |R - R_ref| (entries), in units of
// the type's epsilon. Re-orthonormalisation: every K = 1000 steps.
#include <rotkit/axis_angle.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace {

using rotkit::axis_angle;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::vec3;

constexpr long steps = 1000000;
constexpr long reortho_every = 1000;

template <class T>
double max_abs_diff(const mat3<T>& a, const mat3<double>& b) {
  double w = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) w = std::fmax(w, std::fabs(static_cast<double>(a(i, j)) - b(i, j)));
  return w;
}
template <class T>
double norm_error(const quaternion<T>& q) {
  const double w = static_cast<double>(q.w()), x = static_cast<double>(q.x()), y = static_cast<double>(q.y()),
               z = static_cast<double>(q.z());
  return std::fabs(w * w + x * x + y * y + z * z - 1);
}
// The rotation matrix of q without the 2/|q|^2 correction of quaternion::matrix(): what a chain
// of unnormalised quaternions really represents as a linear map (|q|^2 times a rotation).
template <class T>
mat3<double> raw_matrix(const quaternion<T>& q) {
  const double w = static_cast<double>(q.w()), x = static_cast<double>(q.x()), y = static_cast<double>(q.y()),
               z = static_cast<double>(q.z());
  return {w * w + x * x - y * y - z * z, 2 * (x * y - w * z),           2 * (x * z + w * y),
          2 * (x * y + w * z),           w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
          2 * (x * z - w * y),           2 * (y * z + w * x),           w * w - x * x - y * y + z * z};
}

// Experiment C (same-axis products, double and float): axis_rotation<z> and rotation2 composed
// with themselves, 10^6 times the step 2^-10 degree; the exact result after N steps is the
// rotation by N * 2^-10 degree (exact in float and double for N <= 10^6), computed directly.
// Reported: |c^2 + s^2 - 1| and max(|c - c_ref|, |s - s_ref|), without and with normalized()
// every K steps. rotation2 and axis_rotation use the same arithmetic; the program checks that
// their (c, s) stay bit-identical and prints one table per type.
template <class T>
void run_same_axis(const char* title) {
  const double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  const auto step = rotkit::rot_z(rotkit::degrees<T>{T(0x1p-10)});
  const rotkit::rotation2<T> step2(rotkit::degrees<T>{T(0x1p-10)});
  auto r = rotkit::rot_z(rotkit::degrees<T>{T(0)}), rn = r;
  rotkit::rotation2<T> p(rotkit::degrees<T>{T(0)}), pn = p;
  bool same = true;
  std::printf("\n%s\n\n", title);
  std::printf(
      "| N | c^2 + s^2 - 1 | (c, s) - ref | + normalized / 1000: c^2 + s^2 - 1 | (c, s) - ref "
      "|\n|---|---|---|---|---|\n");
  long next = 10;
  for (long n = 1; n <= steps; ++n) {
    r = r * step;
    rn = rn * step;
    p = p * step2;
    pn = pn * step2;
    if (n % reortho_every == 0) {
      rn = rn.normalized();
      pn = pn.normalized();
    }
    same = same && p.cos() == r.cos() && p.sin() == r.sin() && pn.cos() == rn.cos() && pn.sin() == rn.sin();
    if (n == next) {
      const auto ref = rotkit::rot_z(rotkit::degrees<T>{static_cast<T>(n) * T(0x1p-10)});
      auto norm = [](T c, T s) {
        return std::fabs(static_cast<double>(c) * static_cast<double>(c) +
                         static_cast<double>(s) * static_cast<double>(s) - 1);
      };
      auto dev = [&ref](T c, T s) {
        return std::fmax(std::fabs(static_cast<double>(c) - static_cast<double>(ref.cos())),
                         std::fabs(static_cast<double>(s) - static_cast<double>(ref.sin())));
      };
      std::printf("| 10^%d | %.3g | %.3g | %.3g | %.3g |\n",
                  static_cast<int>(std::lround(std::log10(static_cast<double>(n)))), norm(r.cos(), r.sin()) / eps,
                  dev(r.cos(), r.sin()) / eps, norm(rn.cos(), rn.sin()) / eps, dev(rn.cos(), rn.sin()) / eps);
      next *= 10;
    }
  }
  std::printf("\nrotation2 and axis_rotation bit-identical at every step: %s\n", same ? "yes" : "NO");
}

struct row {
  double orth, dev, norm;  // in epsilon of the type
};

void print_header(const char* title) {
  std::printf("\n%s\n\n", title);
  std::printf(
      "| N | rotation3: R R^T - I | rotation3: R - R_ref | + nearest_rotation / 1000: R R^T - I | R - R_ref |"
      " quaternion: q^2 - 1 | q: M - R_ref | + normalized / 1000: q^2 - 1 | M - R_ref |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
}

template <class T, class StepFn, class RefFn>
void run(const char* title, StepFn step, RefFn reference) {
  const double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  rotation3<T> R{}, Rn{};
  quaternion<T> q{}, qn{};
  print_header(title);
  long next = 10;
  for (long n = 1; n <= steps; ++n) {
    const quaternion<T> dq = step(n);  // the n-th step (same sequence for every representation)
    const rotation3<T> dR = rotation_cast<rotation3<T>>(dq);
    R = R * dR;
    Rn = Rn * dR;
    q = q * dq;
    qn = qn * dq;
    if (n % reortho_every == 0) {
      Rn = rotkit::nearest_rotation(Rn.matrix());
      qn = qn.normalized();
    }
    if (n == next) {
      const mat3<double> ref = reference(n);
      const row a{static_cast<double>(rotkit::orthonormality_error(R.matrix())) / eps,
                  max_abs_diff(R.matrix(), ref) / eps, 0};
      const row b{static_cast<double>(rotkit::orthonormality_error(Rn.matrix())) / eps,
                  max_abs_diff(Rn.matrix(), ref) / eps, 0};
      // a quaternion chain: its norm drift, and the deviation of the rotation it represents
      // (raw_matrix: the linear map q p q*, which is scaled by |q|^2 if q drifted off unit)
      const row c{0, max_abs_diff(raw_matrix(q), ref) / eps, norm_error(q) / eps};
      const row d{0, max_abs_diff(raw_matrix(qn), ref) / eps, norm_error(qn) / eps};
      std::printf("| 10^%d | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g |\n",
                  static_cast<int>(std::lround(std::log10(static_cast<double>(n)))), a.orth, a.dev, b.orth, b.dev,
                  c.norm, c.dev, d.norm, d.dev);
      next *= 10;
    }
  }
}

}  // namespace

int main() {
  std::printf("rotkit drift: %ld compositions of small rotations; errors in units of the type's epsilon\n", steps);
  std::printf("(re-orthonormalised columns: every %ld steps; R_ref: the exact or double-precision reference)\n",
              reortho_every);

  // A: double, the same step 2^-10 degree about (1, 2, 3)/sqrt(14); exact reference.
  {
    const vec3<double> axis{1, 2, 3};
    const auto dq =
        rotation_cast<quaternion<double>>(axis_angle<double, rotkit::degree>{axis, rotkit::degrees<double>{0x1p-10}});
    run<double>(
        "A. double: 10^6 times the rotation by 2^-10 degree about (1, 2, 3)/sqrt(14) (exact reference)",
        [dq](long) { return dq; },
        [axis](long n) {
          return axis_angle<double, rotkit::degree>{axis, rotkit::degrees<double>{static_cast<double>(n) * 0x1p-10}}
              .matrix();
        });
  }

  // B: float, random steps; reference: the same chain in double (composed as rotation3 products,
  // re-orthonormalised every step so that its own drift stays far below float's epsilon).
  {
    std::mt19937_64 gen(20261214);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> angle(0.0, 1e-2);
    std::vector<quaternion<double>> seq(static_cast<std::size_t>(steps));
    for (auto& s : seq) {
      const vec3<double> a{normal(gen), normal(gen), normal(gen)};
      s = rotation_cast<quaternion<double>>(axis_angle<double>{a, rotkit::radians<double>{angle(gen)}});
    }
    std::vector<mat3<double>> refs;
    rotation3<double> ref{};
    long next = 10;
    for (long n = 1; n <= steps; ++n) {
      // the float chain uses the float-rounded steps: so does the reference
      const quaternion<float> f = rotation_cast<quaternion<float>>(seq[static_cast<std::size_t>(n - 1)]);
      ref = ref * rotation_cast<rotation3<double>>(rotation_cast<quaternion<double>>(f));
      if (n % 64 == 0) ref = rotkit::nearest_rotation(ref.matrix());
      if (n == next) {
        refs.push_back(ref.matrix());
        next *= 10;
      }
    }
    run<float>(
        "B. float: 10^6 different random steps (angle < 0.01 rad, random axis; reference: the same chain in double)",
        [&seq](long n) { return rotation_cast<quaternion<float>>(seq[static_cast<std::size_t>(n - 1)]); },
        [&refs](long n) {
          std::size_t k = 0;
          for (long m = 10; m < n; m *= 10) ++k;
          return refs[k];
        });
  }
  run_same_axis<double>(
      "C1. double, same-axis products: axis_rotation<z> (and rotation2), 10^6 times 2^-10 degree (exact reference)");
  run_same_axis<float>(
      "C2. float, same-axis products: axis_rotation<z> (and rotation2), 10^6 times 2^-10 degree (exact reference)");
  return 0;
}
