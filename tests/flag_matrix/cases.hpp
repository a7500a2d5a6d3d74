// tests/flag_matrix/cases.hpp — the calls of the flag-matrix test (tests/flag_matrix/matrix.cpp):
// every family of rotkit functions with floating-point arithmetic, each evaluated on inputs made
// from bit patterns. Everything here is constexpr, so that the same code is evaluated twice and
// compared bit for bit:
//   1. in constant evaluation (tables in matrix.cpp), where no compiler contracts a*b+c, and
//   2. at run time, compiled with whatever flags the build under test uses (-O level,
//      -ffp-contract mode, -march with or without FMA, the Cortex-M4F's VFMA.F32).
// The harness itself does no floating-point arithmetic: inputs come from integer bit patterns, and
// sums and products of rotkit values are rotkit's own operations. Otherwise the test's own code
// could be contracted and differ between the two evaluations for reasons that are not rotkit's.
#ifndef ROTKIT_FLAG_MATRIX_CASES_HPP
#define ROTKIT_FLAG_MATRIX_CASES_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <rotkit/rotkit.hpp>
#if defined(ROTKIT_FLAG_MATRIX_BOOST)
#include <boost/units/systems/angle/degrees.hpp>
#include <boost/units/systems/si/plane_angle.hpp>
#include <rotkit/boost_units.hpp>
#endif

namespace rotkit_flag_matrix {

// ---- the families ----------------------------------------------------------------------------
enum class family : unsigned {
  math_f,   // math::sin, cos, sincos, tan, atan, asin, acos, sqrt, hypot, atan2 (float)
  math_d,   // the same, double
  units_f,  // sin, cos, tan, sincos of degrees, turns, gradians; angle_cast; angle arithmetic
  units_d,
  linalg_f,  // dot, cross, norm, M v, M M, det, v s + w, 2 x 2 det
  linalg_d,
  rot2_f,  // rotation2 from radians and degrees: apply, compose, inverse
  rot2_d,
  axis_f,  // rot_x/y/z: apply, same-axis and mixed composition
  axis_d,
  rot3_f,  // rotation3 composition, application, inverse, orthonormality_error
  rot3_d,
  quat_f,  // quaternion: from_unnormalized, matrix, apply, product, slerp, nlerp, casts
  quat_d,
  axang_f,  // axis_angle: matrix, apply, cast to quaternion and back
  axang_d,
  euler_f,  // yaw_pitch_roll / roll_pitch_yaw: matrix, apply, casts from rotation3
  euler_d,
  nearest_f,  // nearest_rotation of perturbed rotation matrices
  nearest_d,
  frames_f,  // framed rotations and vectors
  frames_d,
  quarter_f,  // quarter turns from quaternions, axis-angles and Euler angles: exact 0 / +-1
  quarter_d,
  lut_f,    // lut look-ups (nearest, linear, cubic) on float and double tables
  fixed_q,  // q15 / q31 from and to float/double, fixed_rotation2(angle), park
#if defined(ROTKIT_FLAG_MATRIX_BOOST)
  boost_d,  // the Boost.Units bridge
#endif
#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
  control_f,  // negative control: an unfenced copy of two kernels (must mismatch with FMA)
  control_d,
#endif
  count_
};
inline constexpr std::size_t family_count = static_cast<std::size_t>(family::count_);
inline constexpr std::size_t max_words = 96;

struct family_info {
  const char* name;
  std::size_t cases;
};

// ROTKIT_FLAG_MATRIX_CASE_SHIFT = k divides every family's case count by 2^k (tools/flag_matrix.sh
// all uses 2: about 22,700 results per build instead of 90,800, a quarter of the constexpr cost).
#if !defined(ROTKIT_FLAG_MATRIX_CASE_SHIFT)
#define ROTKIT_FLAG_MATRIX_CASE_SHIFT 0
#endif
constexpr family_info full_info(family f) noexcept;
constexpr family_info info(family f) noexcept {
  const family_info i = full_info(f);
  return {i.name, i.cases >> ROTKIT_FLAG_MATRIX_CASE_SHIFT};
}
constexpr family_info full_info(family f) noexcept {
  switch (f) {
    case family::math_f: return {"math_f", 1024};
    case family::math_d: return {"math_d", 768};
    case family::units_f: return {"units_f", 512};
    case family::units_d: return {"units_d", 256};
    case family::linalg_f: return {"linalg_f", 256};
    case family::linalg_d: return {"linalg_d", 128};
    case family::rot2_f: return {"rot2_f", 256};
    case family::rot2_d: return {"rot2_d", 128};
    case family::axis_f: return {"axis_f", 256};
    case family::axis_d: return {"axis_d", 128};
    case family::rot3_f: return {"rot3_f", 128};
    case family::rot3_d: return {"rot3_d", 64};
    case family::quat_f: return {"quat_f", 128};
    case family::quat_d: return {"quat_d", 64};
    case family::axang_f: return {"axang_f", 128};
    case family::axang_d: return {"axang_d", 64};
    case family::euler_f: return {"euler_f", 128};
    case family::euler_d: return {"euler_d", 64};
    case family::nearest_f: return {"nearest_f", 64};
    case family::nearest_d: return {"nearest_d", 32};
    case family::frames_f: return {"frames_f", 128};
    case family::frames_d: return {"frames_d", 64};
    case family::quarter_f: return {"quarter_f", 64};
    case family::quarter_d: return {"quarter_d", 64};
    case family::lut_f: return {"lut_f", 512};
    case family::fixed_q: return {"fixed_q", 512};
#if defined(ROTKIT_FLAG_MATRIX_BOOST)
    case family::boost_d: return {"boost_d", 256};
#endif
#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
    case family::control_f: return {"control_f", 256};
    case family::control_d: return {"control_d", 256};
#endif
    case family::count_: break;
  }
  return {"?", 0};
}

// ---- inputs from bit patterns ------------------------------------------------------------------
struct input {
  std::uint64_t u[6];
};

// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", 2014; the
// constants are those of its published reference code).
constexpr std::uint64_t splitmix(std::uint64_t& s) noexcept {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

constexpr input make_input(family f, std::size_t i) noexcept {
  std::uint64_t s =
      0x666c61676dull ^ (static_cast<std::uint64_t>(f) << 44) ^ (static_cast<std::uint64_t>(i) * 0x9e3779b1u);
  input in{};
  for (std::uint64_t& w : in.u) w = splitmix(s);
  return in;
}

// A value of T with sign from bit 63 of u, exponent uniform in [emin, emax] (unbiased) and the
// fraction from the low bits: log-uniform magnitudes, no arithmetic.
template <class T>
constexpr T make(std::uint64_t u, int emin, int emax) noexcept {
  const auto span = static_cast<std::uint64_t>(emax - emin + 1);
  if constexpr (sizeof(T) == 4) {
    const int e = emin + static_cast<int>((u >> 32) % span);
    const std::uint32_t sign = static_cast<std::uint32_t>(u >> 63) << 31;
    const auto biased = static_cast<std::uint32_t>(e + 127);
    return rotkit::detail::from_bits<float>(sign | (biased << 23) | static_cast<std::uint32_t>(u & 0x7FFFFFu));
  } else {
    const int e = emin + static_cast<int>((u >> 40) % span);
    const std::uint64_t sign = u & (std::uint64_t{1} << 63);
    const auto biased = static_cast<std::uint64_t>(e + 1023);
    return rotkit::detail::from_bits<double>(sign | (biased << 52) | (u & 0xFFFFFFFFFFFFFu));
  }
}

// A positive value in [2^emin, 2^(emax+1)).
template <class T>
constexpr T make_pos(std::uint64_t u, int emin, int emax) noexcept {
  return make<T>(u & ~(std::uint64_t{1} << 63), emin, emax);
}

// Any finite T (every exponent, subnormals included).
template <class T>
constexpr T any_finite(std::uint64_t u) noexcept {
  if constexpr (sizeof(T) == 4) {
    auto b = static_cast<std::uint32_t>(u);
    if ((b & 0x7F800000u) == 0x7F800000u) b &= 0xBFFFFFFFu;
    return rotkit::detail::from_bits<float>(b);
  } else {
    if ((u & 0x7FF0000000000000u) == 0x7FF0000000000000u) u &= 0xBFFFFFFFFFFFFFFFu;
    return rotkit::detail::from_bits<double>(u);
  }
}

inline constexpr std::size_t special_count = 10;
template <class T>
constexpr T special(std::size_t i) noexcept {
  using lim = std::numeric_limits<T>;
  switch (i) {
    case 0: return T(0);
    case 1: return -T(0);
    case 2: return lim::infinity();
    case 3: return -lim::infinity();
    case 4: return lim::quiet_NaN();
    case 5: return lim::denorm_min();
    case 6: return -lim::min();
    case 7: return lim::max();
    case 8: return lim::epsilon();
    default: return -lim::max();
  }
}

// Radian-like arguments: specials first, then no reduction, Cody-Waite, and any finite value.
template <class T>
constexpr T radian_input(const input& in, std::size_t i) noexcept {
  if (i < special_count) return special<T>(i);
  switch (in.u[1] % 4) {
    case 0: return make<T>(in.u[0], sizeof(T) == 4 ? -30 : -60, 1);
    case 1: return make<T>(in.u[0], -2, 12);
    case 2: return make<T>(in.u[0], 12, sizeof(T) == 4 ? 24 : 40);
    default: return any_finite<T>(in.u[0]);
  }
}

// An angle in units of `step`-multiples (exact paths: 15 degrees, 1/8 turn, 25 gradians) or any
// value up to 2^emax.
template <class T>
constexpr T periodic_input(std::uint64_t u, std::uint64_t v, std::int32_t step_num, int step_exp, int emax) noexcept {
  if (v % 4 == 0) {
    // k * step with k a small integer and step = step_num * 2^step_exp: built by bits, exact.
    const auto k = static_cast<std::int32_t>(u % 20001u) - 10000;
    const std::int64_t m = static_cast<std::int64_t>(k) * step_num;  // |m| < 2^20
    if (m == 0) return T(0);
    return rotkit::detail::scale2(static_cast<T>(m), step_exp);  // exact: an integer times 2^e
  }
  return make<T>(u, -20, emax);
}

// Unit-ish vector components and matrix entries: magnitudes 2^-10 .. 2^10.
template <class T>
constexpr T coord(std::uint64_t u) noexcept {
  return make<T>(u, -10, 10);
}

template <class T>
constexpr rotkit::vec3<T> make_vec(const input& in, unsigned k) noexcept {
  return {coord<T>(in.u[k % 6]), coord<T>(in.u[(k + 1) % 6] * 3u), coord<T>(in.u[(k + 2) % 6] * 5u)};
}

template <class T>
constexpr rotkit::degrees<T> deg_input(std::uint64_t u, std::uint64_t v) noexcept {
  return rotkit::degrees<T>{periodic_input<T>(u, v, 15, 0, 10)};
}

// ---- results -------------------------------------------------------------------------------------
struct words {
  std::uint32_t w[max_words];
  std::size_t n;        // words used
  std::size_t results;  // values stored (a float, a double, an integer)
  constexpr void put(float x) noexcept {
    w[n++] = rotkit::detail::to_bits(x);
    ++results;
  }
  constexpr void put(double x) noexcept {
    const std::uint64_t b = rotkit::detail::to_bits(x);
    w[n++] = static_cast<std::uint32_t>(b);
    w[n++] = static_cast<std::uint32_t>(b >> 32);
    ++results;
  }
  constexpr void put_int(std::int64_t v) noexcept {
    const auto b = static_cast<std::uint64_t>(v);
    w[n++] = static_cast<std::uint32_t>(b);
    w[n++] = static_cast<std::uint32_t>(b >> 32);
    ++results;
  }
  template <class T, std::size_t N>
  constexpr void put(const rotkit::vec<T, N>& v) noexcept {
    for (std::size_t i = 0; i < N; ++i) put(v[i]);
  }
  template <class T, std::size_t R, std::size_t C>
  constexpr void put(const rotkit::mat<T, R, C>& m) noexcept {
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < C; ++j) put(m(i, j));
  }
  template <class T>
  constexpr void put(const rotkit::quaternion<T>& q) noexcept {
    put(q.w());
    put(q.x());
    put(q.y());
    put(q.z());
  }
};

// ---- the families' bodies ----------------------------------------------------------------------
template <class T>
constexpr void math_case(words& out, const input& in, std::size_t i) noexcept {
  namespace m = rotkit::math;
  const T x = radian_input<T>(in, i);
  const T y = i < special_count ? special<T>((i * 3) % special_count) : make<T>(in.u[2], -40, 40);
  const T unit = make<T>(in.u[3], -30, -1);  // |unit| < 1: asin and acos in their domain
  const auto sc = m::sincos(x);
  out.put(m::sin(x));
  out.put(m::cos(x));
  out.put(sc.sin);
  out.put(sc.cos);
  out.put(m::tan(x));
  out.put(m::atan(x));
  out.put(m::asin(unit));
  out.put(m::acos(unit));
  out.put(m::sqrt(rotkit::detail::abs(x)));
  // hypot of two huge values overflows, which constant evaluation refuses: finite-range inputs.
  out.put(m::hypot(make<T>(in.u[4], -40, 40), y));
  out.put(m::atan2(y, x));
}

template <class T>
constexpr void units_case(words& out, const input& in) noexcept {
  using rotkit::degrees;
  using rotkit::gradians;
  using rotkit::turns;
  const degrees<T> d{periodic_input<T>(in.u[0], in.u[1], 15, 0, 30)};
  const turns<T> t{periodic_input<T>(in.u[2], in.u[1] >> 8, 1, -3, 22)};
  const gradians<T> g{periodic_input<T>(in.u[3], in.u[1] >> 16, 25, 0, 30)};
  const auto scd = rotkit::sincos(d);
  out.put(rotkit::sin(d));
  out.put(rotkit::cos(d));
  out.put(rotkit::tan(d));
  out.put(scd.sin);
  out.put(scd.cos);
  out.put(rotkit::sin(t));
  out.put(rotkit::cos(t));
  out.put(rotkit::tan(t));
  out.put(rotkit::sin(g));
  out.put(rotkit::cos(g));
  out.put(rotkit::tan(g));
  out.put(rotkit::angle_cast<rotkit::radians<T>>(d).value());
  out.put(rotkit::angle_cast<turns<T>>(rotkit::radians<T>{make<T>(in.u[4], -10, 10)}).value());
  out.put(rotkit::angle_cast<degrees<T>>(g).value());
  const T s = make<T>(in.u[5], -4, 4);
  out.put((d * s + degrees<T>{make<T>(in.u[4], -4, 8)}).value());  // rotkit's angle * and +
  out.put(rotkit::radians<T>{make<T>(in.u[4], -4, 20)}.wrapped().value());
}

template <class T>
constexpr void linalg_case(words& out, const input& in) noexcept {
  const rotkit::vec3<T> a = make_vec<T>(in, 0), b = make_vec<T>(in, 3);
  const rotkit::mat3<T> M{coord<T>(in.u[0] * 7u),  coord<T>(in.u[1] * 7u),  coord<T>(in.u[2] * 7u),
                          coord<T>(in.u[3] * 7u),  coord<T>(in.u[4] * 7u),  coord<T>(in.u[5] * 7u),
                          coord<T>(in.u[0] * 11u), coord<T>(in.u[1] * 11u), coord<T>(in.u[2] * 11u)};
  const rotkit::mat3<T> N{coord<T>(in.u[3] * 13u), coord<T>(in.u[4] * 13u), coord<T>(in.u[5] * 13u),
                          coord<T>(in.u[0] * 17u), coord<T>(in.u[1] * 17u), coord<T>(in.u[2] * 17u),
                          coord<T>(in.u[3] * 19u), coord<T>(in.u[4] * 19u), coord<T>(in.u[5] * 19u)};
  const rotkit::mat2<T> P{coord<T>(in.u[0] * 23u), coord<T>(in.u[1] * 23u), coord<T>(in.u[2] * 23u),
                          coord<T>(in.u[3] * 23u)};
  const T s = coord<T>(in.u[5] * 29u);
  out.put(rotkit::dot(a, b));
  out.put(rotkit::cross(a, b));
  out.put(rotkit::norm(a));
  out.put(M * a);
  out.put(M * N);
  out.put(rotkit::determinant(M));
  out.put(rotkit::determinant(P));
  out.put(a * s + b);
  out.put(M * s + N);
}

template <class T>
constexpr void rot2_case(words& out, const input& in, std::size_t i) noexcept {
  const T a = radian_input<T>(in, special_count + i);  // finite angles
  const rotkit::degrees<T> d = deg_input<T>(in.u[2], in.u[3]);
  const rotkit::vec2<T> v{coord<T>(in.u[4]), coord<T>(in.u[5])};
  const rotkit::rotation2<T> r1(rotkit::radians<T>{a});
  const rotkit::rotation2<T> r2(d);
  out.put(r1 * v);
  out.put(r2 * v);
  const rotkit::rotation2<T> c = r1 * r2;
  out.put(c.cos());
  out.put(c.sin());
  out.put(r1.inverse() * v);
  out.put(c.angle().value());
}

template <class T>
constexpr void axis_case(words& out, const input& in) noexcept {
  const rotkit::degrees<T> a = deg_input<T>(in.u[0], in.u[1]), b = deg_input<T>(in.u[2], in.u[3]);
  const rotkit::vec3<T> v = make_vec<T>(in, 4);
  out.put(rotkit::rot_x(a) * v);
  out.put(rotkit::rot_y(a) * v);
  out.put(rotkit::rot_z(a) * v);
  out.put((rotkit::rot_z(a) * rotkit::rot_z(b)) * v);
  out.put((rotkit::rot_z(a) * rotkit::rot_x(b)) * v);
  out.put((rotkit::rot_y(rotkit::radians<T>{make<T>(in.u[5], -8, 3)})).matrix());
}

template <class T>
constexpr rotkit::rotation3<T> make_rotation(const input& in, unsigned k) noexcept {
  return rotkit::rot_z(deg_input<T>(in.u[k % 6], in.u[(k + 1) % 6])) *
         rotkit::rot_y(deg_input<T>(in.u[(k + 2) % 6], in.u[(k + 3) % 6])) *
         rotkit::rot_x(deg_input<T>(in.u[(k + 4) % 6], in.u[(k + 5) % 6]));
}

template <class T>
constexpr void rot3_case(words& out, const input& in) noexcept {
  const rotkit::rotation3<T> r = make_rotation<T>(in, 0), s = make_rotation<T>(in, 3);
  const rotkit::vec3<T> v = make_vec<T>(in, 1);
  out.put(r * v);
  out.put(r.inverse() * v);
  out.put((r * s).matrix());
  out.put(rotkit::orthonormality_error(r.matrix()));
}

template <class T>
constexpr rotkit::quaternion<T> make_quaternion(const input& in, unsigned k) noexcept {
  return rotkit::quaternion<T>::from_unnormalized(make<T>(in.u[k % 6], -6, 1), make<T>(in.u[(k + 1) % 6], -6, 1),
                                                  make<T>(in.u[(k + 2) % 6], -6, 1), make<T>(in.u[(k + 3) % 6], -6, 1));
}

template <class T>
constexpr void quat_case(words& out, const input& in) noexcept {
  const rotkit::quaternion<T> q = make_quaternion<T>(in, 0), p = make_quaternion<T>(in, 2);
  const rotkit::vec3<T> v = make_vec<T>(in, 4);
  const T t = rotkit::detail::from_bits<T>(static_cast<rotkit::detail::bits_t<T>>(
      rotkit::detail::to_bits(T(1)) - (in.u[5] % (sizeof(T) == 4 ? 0x3F800000u : 0x3FF0000000000000u))));  // in (0, 1]
  out.put(q);
  out.put(q.matrix());
  out.put(q * v);
  out.put(q * p);
  out.put(rotkit::slerp(q, p, t));
  out.put(rotkit::nlerp(q, p, t));
  const auto aa = rotkit::rotation_cast<rotkit::axis_angle<T>>(q);
  out.put(aa.axis());
  out.put(aa.angle().value());
  const auto e = rotkit::rotation_cast<rotkit::yaw_pitch_roll<T>>(q);
  out.put(e.first().value());
  out.put(e.second().value());
  out.put(e.third().value());
  out.put(rotkit::rotation_cast<rotkit::quaternion<T>>(rotkit::rotation_cast<rotkit::rotation3<T>>(q)));
}

template <class T>
constexpr void axang_case(words& out, const input& in) noexcept {
  const rotkit::axis_angle<T> r{make_vec<T>(in, 0), rotkit::radians<T>{make<T>(in.u[3], -12, 6)}};
  const rotkit::vec3<T> v = make_vec<T>(in, 2);
  out.put(r.matrix());
  out.put(r * v);
  out.put(rotkit::rotation_cast<rotkit::quaternion<T>>(r));
  const auto back = rotkit::rotation_cast<rotkit::axis_angle<T>>(rotkit::rotation_cast<rotkit::rotation3<T>>(r));
  out.put(back.axis());
  out.put(back.angle().value());
}

template <class T>
constexpr void euler_case(words& out, const input& in) noexcept {
  const rotkit::yaw_pitch_roll<T, rotkit::degree> e{deg_input<T>(in.u[0], in.u[1]), deg_input<T>(in.u[2], in.u[3]),
                                                    deg_input<T>(in.u[4], in.u[5])};
  const rotkit::vec3<T> v = make_vec<T>(in, 1);
  out.put(e.matrix());
  out.put(e * v);
  const rotkit::rotation3<T> r = make_rotation<T>(in, 2);
  const auto ypr = rotkit::rotation_cast<rotkit::yaw_pitch_roll<T>>(r);
  out.put(ypr.first().value());
  out.put(ypr.second().value());
  out.put(ypr.third().value());
  const auto rpy = rotkit::rotation_cast<rotkit::roll_pitch_yaw<T, rotkit::degree>>(r);
  out.put(rpy.first().value());
  out.put(rpy.second().value());
  out.put(rpy.third().value());
}

template <class T>
constexpr void nearest_case(words& out, const input& in) noexcept {
  const rotkit::rotation3<T> r = make_rotation<T>(in, 0);
  const int e = sizeof(T) == 4 ? -16 : -40;
  const rotkit::mat3<T> noise{
      make<T>(in.u[0] * 3u, e - 8, e), make<T>(in.u[1] * 3u, e - 8, e), make<T>(in.u[2] * 3u, e - 8, e),
      make<T>(in.u[3] * 3u, e - 8, e), make<T>(in.u[4] * 3u, e - 8, e), make<T>(in.u[5] * 3u, e - 8, e),
      make<T>(in.u[0] * 5u, e - 8, e), make<T>(in.u[1] * 5u, e - 8, e), make<T>(in.u[2] * 5u, e - 8, e)};
  out.put(rotkit::nearest_rotation(r.matrix() + noise).matrix());
}

struct world {};
struct body {};
struct sensor {};

template <class T>
constexpr void frames_case(words& out, const input& in) noexcept {
  const auto R_WB = rotkit::frames<world, body>(make_rotation<T>(in, 0));
  const auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(deg_input<T>(in.u[1], in.u[2])));
  const auto v_S = rotkit::in<sensor>(make_vec<T>(in, 3));
  out.put((R_WB * R_BS * v_S).coords());
  out.put((R_WB * (R_BS * v_S)).coords());
  out.put((R_WB * R_BS).inverse().matrix());
  out.put((v_S * coord<T>(in.u[5]) + v_S).coords());
}

// Quarter turns written the ways users write them; every matrix entry must be exactly 0 or +-1
// (matrix.cpp asserts that of the constant evaluation, so equal bits at run time prove it there).
template <class T>
constexpr void quarter_case(words& out, const input& in) noexcept {
  const T h = sizeof(T) == 4 ? T(0.70710678f) : T(0.70710678118654752);
  const unsigned k = static_cast<unsigned>(in.u[0] % 6);  // axis and sign
  const T sgn = (k & 1u) != 0 ? -h : h;
  const T qx = k / 2 == 0 ? sgn : T(0), qy = k / 2 == 1 ? sgn : T(0), qz = k / 2 == 2 ? sgn : T(0);
  const rotkit::quaternion<T> q = rotkit::quaternion<T>::from_unnormalized(h, qx, qy, qz);
  out.put(rotkit::rotation_cast<rotkit::rotation3<T>>(q).matrix());
  const rotkit::vec3<T> axis{k / 2 == 0 ? T(1) : T(0), k / 2 == 1 ? T(1) : T(0), k / 2 == 2 ? T(1) : T(0)};
  const auto quarters = static_cast<int>(in.u[1] % 7) - 3;  // -3 .. 3 quarter turns
  const rotkit::axis_angle<T, rotkit::degree> aa{axis, rotkit::degrees<T>{static_cast<T>(90 * quarters)}};
  out.put(rotkit::rotation_cast<rotkit::rotation3<T>>(aa).matrix());
  const auto e1 = static_cast<int>(in.u[2] % 5) - 2, e2 = static_cast<int>(in.u[3] % 3) - 1,
             e3 = static_cast<int>(in.u[4] % 5) - 2;
  const rotkit::yaw_pitch_roll<T, rotkit::degree> e{rotkit::degrees<T>{static_cast<T>(90 * e1)},
                                                    rotkit::degrees<T>{static_cast<T>(90 * e2)},
                                                    rotkit::degrees<T>{static_cast<T>(90 * e3)}};
  out.put(rotkit::rotation_cast<rotkit::rotation3<T>>(e).matrix());
}

inline constexpr auto sin_f256 = rotkit::lut::sin_table<float, 256>();
inline constexpr auto cos_d64 = rotkit::lut::cos_table<double, 64>();

constexpr void lut_case(words& out, const input& in, std::size_t i) noexcept {
  const rotkit::turns<float> phase{i < special_count ? special<float>(i) : make<float>(in.u[0], -20, 10)};
  out.put(rotkit::lut::lookup_nearest(sin_f256, phase));
  out.put(rotkit::lut::lookup_linear(sin_f256, phase));
  out.put(rotkit::lut::lookup_cubic(sin_f256, phase));
  const rotkit::turns<double> pd{make<double>(in.u[1], -20, 10)};
  out.put(rotkit::lut::lookup_linear(cos_d64, pd));
  out.put(rotkit::lut::lookup_cubic(cos_d64, pd));
}

constexpr void fixed_case(words& out, const input& in) noexcept {
  const double x = make<double>(in.u[0], -20, 0);
  const float y = make<float>(in.u[1], -20, 0);
  const rotkit::q15 a = rotkit::q15::from_double(x);
  const rotkit::q31 b = rotkit::q31::from_float(y);
  out.put_int(a.raw());
  out.put_int(b.raw());
  out.put(a.to_double());
  out.put(b.to_float());
  const auto r = rotkit::fixed_rotation2<rotkit::q15>{
      rotkit::degrees<double>{periodic_input<double>(in.u[2], in.u[3], 15, 0, 12)}};
  out.put_int(r.cos().raw());
  out.put_int(r.sin().raw());
  const rotkit::dq<rotkit::q15> d =
      rotkit::park(rotkit::clarke(a, rotkit::q15::from_double(make<double>(in.u[4], -8, -1))), r);
  out.put_int(d.d.raw());
  out.put_int(d.q.raw());
}

#if defined(ROTKIT_FLAG_MATRIX_BOOST)
constexpr void boost_case(words& out, const input& in) noexcept {
  namespace bu = boost::units;
  const auto qd =
      bu::quantity<bu::degree::plane_angle, double>::from_value(periodic_input<double>(in.u[0], in.u[1], 15, 0, 20));
  const auto qr = bu::quantity<bu::si::plane_angle, double>::from_value(make<double>(in.u[2], -10, 10));
  out.put(rotkit::sin(qd));
  out.put(rotkit::cos(qr));
  out.put(rotkit::from_boost(qd).value());
  out.put(rotkit::angle_cast<rotkit::radians<double>>(qd).value());
  out.put(rotkit::rot_z(qd) * make_vec<double>(in, 3));
}
#endif

#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
// The negative control: plain copies of two rotkit kernels, without ROTKIT_MUL, so that a compiler
// that contracts fuses them. Under -march=x86-64-v3 with contraction on they must mismatch; the
// flag-matrix run of the control build fails unless they do.
template <class T>
constexpr void control_case(words& out, const input& in) noexcept {
  const T w = make<T>(in.u[0], -3, -1), x = make<T>(in.u[1], -3, -1), y = make<T>(in.u[2], -3, -1),
          z = make<T>(in.u[3], -3, -1);
  const T n2 = (w * w + x * x) + (y * y + z * z);
  const T s = T(2) / n2;
  const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, wz = w * z;
  out.put(T(1) - s * (yy + zz));
  out.put(s * (xy - wz));
  out.put(T(1) - s * (xx + zz));
  const T r = make<T>(in.u[4], -4, -1), r2 = r * r;
  out.put(r + r * r2 * (T(-1) / T(6) + r2 * (T(1) / T(120) + r2 * (T(-1) / T(5040)))));
}
#endif

// One case of one family.
constexpr words evaluate(family f, std::size_t i) noexcept {
  const input in = make_input(f, i);
  words out{};
  switch (f) {
    case family::math_f: math_case<float>(out, in, i); break;
    case family::math_d: math_case<double>(out, in, i); break;
    case family::units_f: units_case<float>(out, in); break;
    case family::units_d: units_case<double>(out, in); break;
    case family::linalg_f: linalg_case<float>(out, in); break;
    case family::linalg_d: linalg_case<double>(out, in); break;
    case family::rot2_f: rot2_case<float>(out, in, i); break;
    case family::rot2_d: rot2_case<double>(out, in, i); break;
    case family::axis_f: axis_case<float>(out, in); break;
    case family::axis_d: axis_case<double>(out, in); break;
    case family::rot3_f: rot3_case<float>(out, in); break;
    case family::rot3_d: rot3_case<double>(out, in); break;
    case family::quat_f: quat_case<float>(out, in); break;
    case family::quat_d: quat_case<double>(out, in); break;
    case family::axang_f: axang_case<float>(out, in); break;
    case family::axang_d: axang_case<double>(out, in); break;
    case family::euler_f: euler_case<float>(out, in); break;
    case family::euler_d: euler_case<double>(out, in); break;
    case family::nearest_f: nearest_case<float>(out, in); break;
    case family::nearest_d: nearest_case<double>(out, in); break;
    case family::frames_f: frames_case<float>(out, in); break;
    case family::frames_d: frames_case<double>(out, in); break;
    case family::quarter_f: quarter_case<float>(out, in); break;
    case family::quarter_d: quarter_case<double>(out, in); break;
    case family::lut_f: lut_case(out, in, i); break;
    case family::fixed_q: fixed_case(out, in); break;
#if defined(ROTKIT_FLAG_MATRIX_BOOST)
    case family::boost_d: boost_case(out, in); break;
#endif
#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
    case family::control_f: control_case<float>(out, in); break;
    case family::control_d: control_case<double>(out, in); break;
#endif
    case family::count_: break;
  }
  return out;
}

// Words and results per case of a family (every case of a family stores the same number).
constexpr words shape(family f) noexcept { return evaluate(f, 0); }

// All words of a family, in constant evaluation.
template <family F>
struct table {
  static constexpr std::size_t cases = info(F).cases;
  static constexpr std::size_t words_per_case = shape(F).n;
  static constexpr std::size_t results_per_case = shape(F).results;
  std::array<std::uint32_t, cases * words_per_case> w;
};
template <family F>
constexpr table<F> compute() noexcept {
  table<F> t{};
  for (std::size_t i = 0; i < table<F>::cases; ++i) {
    const words r = evaluate(F, i);
    for (std::size_t k = 0; k < table<F>::words_per_case; ++k) t.w[i * table<F>::words_per_case + k] = r.w[k];
  }
  return t;
}

}  // namespace rotkit_flag_matrix

#endif  // ROTKIT_FLAG_MATRIX_CASES_HPP
