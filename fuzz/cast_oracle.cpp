// fuzz/cast_oracle.cpp — libFuzzer target rotkit_fuzz_cast_oracle: rotation_cast and
// try_rotation_cast from rotations made of raw bytes (NaN, +-Inf, huge and tiny numbers, angles near
// quarter turns, matrices a few epsilon off a rotation), float and double on either side, with
// oracles for the output, not only for the absence of UB:
//
//   poison in -> poison out: a source holding a non-finite number, or a mat3 that from_matrix
//       refuses, gives the poisoned target (every stored number NaN) and an empty try_rotation_cast;
//   a valid rotation in -> a rotation out: the result is finite, try_rotation_cast returns it (the
//       same bits), and its rotation matches the source's within the bound below;
//   round trip: the result cast back to the source's kind (when that is a cast target) matches the
//       source's rotation within twice the bound;
//   flags as documented (docs/safety.md, section 4), with feclearexcept / fetestexcept around the
//       cast alone: a valid source raises nothing but FE_INEXACT, and FE_UNDERFLOW only when the
//       exact value of a number of the result is below 2^(P+8) m (m the smallest normal: 2^-961
//       double, 2^-94 float), recognised as a result number non-zero and below that, or a source
//       number non-zero and below the larger of the two types' limits (a result that rounded to
//       zero), or a product of two source numbers below that limit (a second-order term near the
//       underflow range); a poisoned source
//       raises at most FE_INVALID;
//   poison in -> poison out also for the source itself: a checked constructor given a non-finite
//       number gives the poisoned value (every stored number NaN).
//
// Built with -ffp-exception-behavior=maytrap (fuzz/CMakeLists.txt), so that Clang neither
// speculates floating-point operations nor moves them across the flag tests.
//
// The rotations are compared as matrices computed here in double with libm (an independent
// oracle: Rodrigues for axis-angle, the product of axis matrices for Euler angles, the normalised
// quaternion formula), entry by entry. Bound, with eF, eT the epsilons of the source and target
// types: 16 eT (every documented conversion bound in docs/representations.md is at most 16 eps of
// the type it is computed in) + 16 eF (the source's own matrix, computed in its type, then
// re-normalised when widened) + 4 eps_float when narrowing (the rounding of the rotation,
// REQ-REP-14) + 2 * 64 eF for matrix sources (from_matrix accepts a matrix up to default_tolerance
// off a rotation, and the result is a rotation near it, not the matrix itself).
//
// Input: byte 0 = source kind (bits 0..2), source float/double (bit 3), target float/double
// (bit 4), decoding (bits 5..6: raw, moderate, near a rotation / quarter turn); byte 1 = target
// kind (mod 6); then the values.
// covers: REQ-BAD-12, REQ-REP-14
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <type_traits>

#include "common.hpp"

namespace {

using rotkit::mat3;
using rotkit::vec3;
using rotkit_fuzz::decode;
using rotkit_fuzz::decode_mode;
using rotkit_fuzz::reader;
using D3 = double[3][3];

const char* g_what = "";
// The numbers of the source and of the result, for the message.
double g_src[9], g_res[9];
int g_nsrc = 0, g_nres = 0;

[[noreturn]] void violation(const char* rule, double err = 0, double bound = 0) {
  std::fprintf(stderr, "\nrotkit_fuzz_cast_oracle: VIOLATION (%s): %s (error %a, bound %a)\n  source:", g_what, rule,
               err, bound);
  for (int i = 0; i < g_nsrc; ++i) std::fprintf(stderr, " %a", g_src[i]);
  std::fprintf(stderr, "\n  result:");
  for (int i = 0; i < g_nres; ++i) std::fprintf(stderr, " %a", g_res[i]);
  std::fprintf(stderr, "\n");
  __builtin_trap();
}
void require(bool ok, const char* rule) {
  if (!ok) violation(rule);
}

template <class T>
double eps() {
  return static_cast<double>(std::numeric_limits<T>::epsilon());
}

// ---- the oracle: a rotation's matrix in double, with libm ----------------------------------

struct dmat {
  double m[3][3];
};

dmat axis_matrix(std::size_t axis, double a) {
  dmat r{};
  const double c = std::cos(a), s = std::sin(a);
  const std::size_t i = (axis + 1) % 3, j = (axis + 2) % 3;
  r.m[axis][axis] = 1;
  r.m[i][i] = c;
  r.m[i][j] = -s;
  r.m[j][i] = s;
  r.m[j][j] = c;
  return r;
}
dmat mul(const dmat& a, const dmat& b) {
  dmat r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
  return r;
}
template <class U>
double to_radians(double v) {
  if constexpr (std::is_same_v<U, rotkit::degree>) {
    return std::fmod(v, 360.0) * (M_PI / 180.0);
  } else if constexpr (std::is_same_v<U, rotkit::turn>) {
    return std::fmod(v, 1.0) * (2 * M_PI);
  } else if constexpr (std::is_same_v<U, rotkit::gradian>) {
    return std::fmod(v, 400.0) * (M_PI / 200.0);
  } else {
    return v;
  }
}

template <class R>
dmat oracle(const R& r) {
  using rotkit::detail::kind_v;
  using K = rotkit::detail::representation_kind;
  constexpr K k = kind_v<R>;
  dmat o{};
  if constexpr (k == K::rotation3 || k == K::matrix) {
    const auto& m = [&r]() -> decltype(auto) {
      if constexpr (k == K::matrix) {
        return r;
      } else {
        return r.matrix();
      }
    }();
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) o.m[i][j] = static_cast<double>(m(i, j));
  } else if constexpr (k == K::quaternion) {
    double w = static_cast<double>(r.w()), x = static_cast<double>(r.x()), y = static_cast<double>(r.y()),
           z = static_cast<double>(r.z());
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    o = dmat{{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
              {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
              {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  } else if constexpr (k == K::axis_angle) {
    double n[3] = {static_cast<double>(r.axis()[0]), static_cast<double>(r.axis()[1]),
                   static_cast<double>(r.axis()[2])};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c /= len;
    const double a = to_radians<typename R::unit>(static_cast<double>(r.angle().value()));
    const double c = std::cos(a), s = std::sin(a), v = 1 - c;
    o = dmat{{{c + v * n[0] * n[0], v * n[0] * n[1] - s * n[2], v * n[0] * n[2] + s * n[1]},
              {v * n[0] * n[1] + s * n[2], c + v * n[1] * n[1], v * n[1] * n[2] - s * n[0]},
              {v * n[0] * n[2] - s * n[1], v * n[1] * n[2] + s * n[0], c + v * n[2] * n[2]}}};
  } else if constexpr (k == K::euler) {
    using U = typename R::unit;
    const dmat r1 = axis_matrix(R::first_axis::index, to_radians<U>(static_cast<double>(r.first().value())));
    const dmat r2 = axis_matrix(R::second_axis::index, to_radians<U>(static_cast<double>(r.second().value())));
    const dmat r3 = axis_matrix(R::third_axis::index, to_radians<U>(static_cast<double>(r.third().value())));
    o = std::is_same_v<typename R::order, rotkit::intrinsic> ? mul(mul(r1, r2), r3) : mul(mul(r3, r2), r1);
  } else {
    o = axis_matrix(R::axis_type::index, 0);
    const std::size_t i = (R::axis_type::index + 1) % 3, j = (R::axis_type::index + 2) % 3;
    const double c = static_cast<double>(r.cos()), s = static_cast<double>(r.sin()), n = std::sqrt(c * c + s * s);
    o.m[i][i] = c / n;
    o.m[i][j] = -s / n;
    o.m[j][i] = s / n;
    o.m[j][j] = c / n;
  }
  return o;
}

double distance(const dmat& a, const dmat& b) {
  double d = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) d = std::fmax(d, std::fabs(a.m[i][j] - b.m[i][j]));
  return d;
}

// ---- properties of a result ------------------------------------------------------------------

template <class R>
void numbers(const R& r, double* out, int& n) {
  using K = rotkit::detail::representation_kind;
  constexpr K k = rotkit::detail::kind_v<R>;
  n = 0;
  if constexpr (k == K::rotation3 || k == K::matrix) {
    const dmat o = oracle(r);
    for (const auto& row : o.m)
      for (double v : row) out[n++] = v;
  } else if constexpr (k == K::quaternion) {
    for (const auto v : {r.w(), r.x(), r.y(), r.z()}) out[n++] = static_cast<double>(v);
  } else if constexpr (k == K::axis_angle) {
    for (std::size_t i = 0; i < 3; ++i) out[n++] = static_cast<double>(r.axis()[i]);
    out[n++] = static_cast<double>(r.angle().value());
  } else if constexpr (k == K::euler) {
    for (const auto v : {r.first().value(), r.second().value(), r.third().value()}) out[n++] = static_cast<double>(v);
  } else {
    out[n++] = static_cast<double>(r.cos());
    out[n++] = static_cast<double>(r.sin());
  }
}
template <class R>
bool has_nonfinite(const R& r) {
  double v[9];
  int n = 0;
  numbers(r, v, n);
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return true;
  return false;
}
template <class R>
bool all_nan(const R& r) {
  double v[9];
  int n = 0;
  numbers(r, v, n);
  for (int i = 0; i < n; ++i)
    if (!std::isnan(v[i])) return false;
  return true;
}
template <class R>
bool same_bits(const R& a, const R& b) {
  double u[9], v[9];
  int n = 0, m = 0;
  numbers(a, u, n);
  numbers(b, v, m);
  for (int i = 0; i < n; ++i)
    if (rotkit_fuzz::bits_of(u[i]) != rotkit_fuzz::bits_of(v[i])) return false;
  return true;
}

// ---- the checks ------------------------------------------------------------------------------

// The flags raised by the cast alone: out of line, between the clear and the test, with every
// number of the result written to a volatile before the test (and -ffp-exception-behavior=maytrap).
template <class To, class From>
[[gnu::noinline]] To flagged_cast(const From& src, int& raised) {
  std::feclearexcept(FE_ALL_EXCEPT);
  const To r = rotkit::rotation_cast<To>(src);
  double v[9];
  int n = 0;
  numbers(r, v, n);
  for (int i = 0; i < n; ++i) {
    volatile double sink = v[i];
    static_cast<void>(sink);
  }
  raised = std::fetestexcept(FE_ALL_EXCEPT & ~FE_INEXACT);
  return r;
}

template <class T>
double small_limit() {
  return std::ldexp(1.0, std::numeric_limits<T>::min_exponent - 1 + std::numeric_limits<T>::digits + 8);
}

template <class To, class From>
void check(const From& src, bool valid, bool matrix_source) {
  using TF = rotkit::detail::source_value_type_t<From>;
  using TT = rotkit::detail::source_value_type_t<To>;
  int raised = 0;
  const To r = flagged_cast<To>(src, raised);
  const std::optional<To> t = rotkit::try_rotation_cast<To>(src);
  numbers(src, g_src, g_nsrc);
  numbers(r, g_res, g_nres);
  if (!valid) {
    if constexpr (rotkit::detail::kind_v<From> != rotkit::detail::representation_kind::matrix)
      require(all_nan(src), "poison in: the checked constructor must give the poisoned value");
    require(all_nan(r), "poison in: rotation_cast must give the poisoned value");
    require(!t.has_value(), "poison in: try_rotation_cast must be empty");
    require((raised & ~FE_INVALID) == 0, "flags: a poisoned source raised more than FE_INVALID");
    return;
  }
  // A result component whose exact value is below the limit: a result number non-zero and below
  // it, or (the component rounded to zero) a source number non-zero and below the source's limit.
  bool small = false;
  for (int i = 0; i < g_nres; ++i) small = small || (g_res[i] != 0 && std::fabs(g_res[i]) < small_limit<TT>());
  const double src_limit = std::fmax(small_limit<TF>(), small_limit<TT>());
  for (int i = 0; i < g_nsrc; ++i) small = small || (g_src[i] != 0 && std::fabs(g_src[i]) < src_limit);
  // A product of two source numbers below the limit: a second-order term of the rotation that is
  // itself near the underflow range (e.g. the quaternion component s_pitch s_roll of two tiny
  // Euler angles), which the result may keep (a quaternion target) or have normalised away.
  for (int i = 0; i < g_nsrc; ++i)
    for (int j = i; j < g_nsrc; ++j)
      small = small ||
              (g_src[i] != 0 && g_src[j] != 0 && std::ilogb(g_src[i]) + std::ilogb(g_src[j]) < std::ilogb(src_limit));
  if (!small) require(raised == 0, "flags: a valid source raised a flag other than FE_INEXACT");
  else require((raised & ~FE_UNDERFLOW) == 0, "flags: a valid source raised a flag other than FE_INEXACT/FE_UNDERFLOW");
  require(!has_nonfinite(r), "valid in: rotation_cast gave a non-finite number");
  require(t.has_value(), "valid in: try_rotation_cast empty");
  require(same_bits(*t, r), "try_rotation_cast and rotation_cast differ");
  const bool narrowing = sizeof(TT) < sizeof(TF);
  const double bound =
      16 * eps<TT>() + 16 * eps<TF>() + (narrowing ? 4 * eps<float>() : 0) + (matrix_source ? 128 * eps<TF>() : 0);
  const dmat ref = oracle(src);
  const double err = distance(oracle(r), ref);
  if (!(err <= bound)) violation("valid in: the result is another rotation", err, bound);
  if constexpr (rotkit::is_cast_target_v<From>) {
    const From back = rotkit::rotation_cast<From>(r);
    const double err2 = distance(oracle(back), ref);
    if (!(err2 <= 2 * bound)) violation("round trip: another rotation", err2, 2 * bound);
  }
}

template <class From>
void check_targets(const From& src, bool valid, bool matrix_source, unsigned target, bool to_double) {
  using TF = rotkit::detail::source_value_type_t<From>;
  using zxz =
      rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::extrinsic, double, rotkit::degree>;
  using zxzf =
      rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, rotkit::extrinsic, float, rotkit::degree>;
  static_cast<void>(sizeof(TF));
  switch (target % 6) {
    case 0:
      return to_double ? check<rotkit::rotation3<double>>(src, valid, matrix_source)
                       : check<rotkit::rotation3<float>>(src, valid, matrix_source);
    case 1:
      return to_double ? check<rotkit::quaternion<double>>(src, valid, matrix_source)
                       : check<rotkit::quaternion<float>>(src, valid, matrix_source);
    case 2:
      return to_double ? check<rotkit::axis_angle<double>>(src, valid, matrix_source)
                       : check<rotkit::axis_angle<float>>(src, valid, matrix_source);
    case 3:
      return to_double ? check<rotkit::axis_angle<double, rotkit::turn>>(src, valid, matrix_source)
                       : check<rotkit::axis_angle<float, rotkit::turn>>(src, valid, matrix_source);
    case 4:
      return to_double ? check<rotkit::yaw_pitch_roll<double>>(src, valid, matrix_source)
                       : check<rotkit::yaw_pitch_roll<float>>(src, valid, matrix_source);
    default: return to_double ? check<zxz>(src, valid, matrix_source) : check<zxzf>(src, valid, matrix_source);
  }
}

template <class T>
bool finite_all(const T* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

template <class T>
void run(reader& in, unsigned kind, decode_mode mode, unsigned target, bool to_double) {
  constexpr T quarter_rad = static_cast<T>(M_PI / 2);
  T v[9];
  const bool near = mode == decode_mode::near_multiple;
  if (kind <= 1) {  // a mat3 / rotation3::from_matrix: near a rotation, or any nine numbers
    if (near) {
      T q[4];
      for (T& c : q) c = decode<T>(in, decode_mode::moderate, T(1));
      const auto qu = rotkit::quaternion<T>::try_from_unnormalized(q[0], q[1], q[2], q[3]);
      const mat3<T> m = qu ? qu->matrix() : rotkit::identity<T, 3>();
      const int scale = in.byte() % 8;
      for (std::size_t i = 0; i < 9; ++i) {
        const int k = static_cast<int>(in.byte() % 16) - 8;
        v[i] = m(i / 3, i % 3) + static_cast<T>(k) * std::ldexp(std::numeric_limits<T>::epsilon(), scale);
      }
    } else {
      for (T& c : v) c = decode<T>(in, mode, T(1));
    }
    const mat3<T> m{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
    const bool valid = rotkit::rotation3<T>::try_make(m).has_value();
    g_what = kind == 0 ? "mat3" : "rotation3::from_matrix";
    if (kind == 0) return check_targets(m, valid, true, target, to_double);
    return check_targets(rotkit::rotation3<T>{m}, valid, true, target, to_double);
  }
  if (kind <= 3) {  // quaternions: the checked constructor, or from_unnormalized
    for (int i = 0; i < 4; ++i)
      v[i] = decode<T>(in, mode == decode_mode::near_multiple ? decode_mode::moderate : mode, T(1));
    if (kind == 2) {
      g_what = "quaternion{w, x, y, z}";
      const bool valid = rotkit::quaternion<T>::try_make(v[0], v[1], v[2], v[3]).has_value();
      return check_targets(rotkit::quaternion<T>{v[0], v[1], v[2], v[3]}, valid, false, target, to_double);
    }
    g_what = "quaternion::from_unnormalized";
    const bool valid = rotkit::quaternion<T>::try_from_unnormalized(v[0], v[1], v[2], v[3]).has_value();
    return check_targets(rotkit::quaternion<T>::from_unnormalized(v[0], v[1], v[2], v[3]), valid, false, target,
                         to_double);
  }
  if (kind <= 5) {  // axis_angle in radians or degrees
    for (int i = 0; i < 3; ++i) v[i] = decode<T>(in, near ? decode_mode::moderate : mode, T(1));
    if (kind == 4) {
      v[3] = decode<T>(in, mode, quarter_rad);
      g_what = "axis_angle<T, radian>";
      const bool valid = rotkit::axis_angle<T>::try_make({v[0], v[1], v[2]}, rotkit::radians<T>{v[3]}).has_value();
      return check_targets(rotkit::axis_angle<T>{{v[0], v[1], v[2]}, rotkit::radians<T>{v[3]}}, valid, false, target,
                           to_double);
    }
    v[3] = decode<T>(in, mode, T(90));
    g_what = "axis_angle<T, degree>";
    using A = rotkit::axis_angle<T, rotkit::degree>;
    const bool valid = A::try_make({v[0], v[1], v[2]}, rotkit::degrees<T>{v[3]}).has_value();
    return check_targets(A{{v[0], v[1], v[2]}, rotkit::degrees<T>{v[3]}}, valid, false, target, to_double);
  }
  if (kind == 6) {  // yaw_pitch_roll in radians
    for (int i = 0; i < 3; ++i) v[i] = decode<T>(in, mode, quarter_rad);
    g_what = "yaw_pitch_roll<T>";
    using E = rotkit::yaw_pitch_roll<T>;
    const bool valid = finite_all(v, 3);
    return check_targets(E{rotkit::radians<T>{v[0]}, rotkit::radians<T>{v[1]}, rotkit::radians<T>{v[2]}}, valid, false,
                         target, to_double);
  }
  v[0] = decode<T>(in, mode, T(90));  // axis_rotation about y, in degrees
  g_what = "rot_y";
  return check_targets(rotkit::rot_y(rotkit::degrees<T>{v[0]}), std::isfinite(v[0]), false, target, to_double);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  reader in(data, size);
  const unsigned b0 = in.byte();
  const unsigned target = in.byte();
  const unsigned kind = b0 & 7u;
  const bool src_double = (b0 & 8u) != 0, to_double = (b0 & 16u) != 0;
  const auto mode = static_cast<decode_mode>(((b0 >> 5) & 3u) % rotkit_fuzz::decode_modes);
  if (src_double) {
    run<double>(in, kind, mode, target, to_double);
  } else {
    run<float>(in, kind, mode, target, to_double);
  }
  return 0;
}
