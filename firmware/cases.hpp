// firmware/cases.hpp — the cases of the Cortex-M4F bit-for-bit suite, shared by the host program
// that writes the expected bit patterns (firmware/gen_expected.cpp, host compiler) and the target
// suite (firmware/suite.cpp, arm-none-eabi-g++). Everything here is constexpr, so one definition
// serves three evaluations that must agree bit for bit:
//   1. constant evaluation by the HOST compiler (written to expected.hpp by gen_expected),
//   2. constant evaluation by the CROSS compiler (tables compiled into the target image),
//   3. run-time evaluation ON THE TARGET (Cortex-M4F VFP code, inputs hidden behind volatile).
//
// Inputs are built from bit patterns (splitmix64 streams, sign / exponent / fraction fields), not
// by floating-point arithmetic, so host and target see the same inputs whatever either compiler
// does with expressions. Each case produces up to max_words 32-bit words: a float is its bit
// pattern, a double two words (low, high), a q15/q31 its raw value sign-extended to 32 bits.
#ifndef ROTKIT_FIRMWARE_CASES_HPP
#define ROTKIT_FIRMWARE_CASES_HPP

#include <array>
#include <cstddef>
#include <cstdint>

#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>
#include <rotkit/rotkit.hpp>

namespace rotkit_fw {

// The families of cases. Each one is evaluated on `cases` inputs and yields `words` words per case.
enum class family : unsigned {
  trig_rad_f,    // math::sin, math::cos, math::sincos (sin, cos) of float radians
  trig_deg_f,    // rotkit::sin, cos, sincos of degrees<float>
  trig_turn_f,   // the same for turns<float>
  sqrt_f,        // math::sqrt(x), math::hypot(x, y)
  atan2_f,       // rotkit::atan2(y, x).value()
  rot2_f,        // rotation2<float>(radians a) * v, rotation2<float>(degrees a) * v
  axis_rot_f,    // rot_x, rot_y, rot_z (degrees<float>) * v
  rot3_f,        // (rot_z(a) * rot_y(b) * rot_x(c)) * v and its inverse * v, float
  lut_lookup_f,  // lookup_nearest, lookup_linear, lookup_cubic on sin_table<float, 256>
  trig_rad_d,    // math::sin, math::cos, math::sincos of double radians
  trig_deg_d,    // rotkit::sincos of degrees<double>
  sqrt_atan2_d,  // math::sqrt(x), rotkit::atan2(y, x) in double
  rot3_d,        // as rot3_f, double
  motor_q15,     // clarke, park, inverse_park in q15 (rotor angle from rotation_table)
  motor_q31,     // the same in q31
  count_
};
inline constexpr std::size_t family_count = static_cast<std::size_t>(family::count_);
inline constexpr std::size_t max_words = 12;

struct family_info {
  const char* name;
  std::size_t cases;
  std::size_t words;
};

constexpr family_info info(family f) noexcept {
  switch (f) {
    case family::trig_rad_f: return {"trig_rad_f", 1024, 4};
    case family::trig_deg_f: return {"trig_deg_f", 512, 4};
    case family::trig_turn_f: return {"trig_turn_f", 512, 4};
    case family::sqrt_f: return {"sqrt_f", 512, 2};
    case family::atan2_f: return {"atan2_f", 512, 1};
    case family::rot2_f: return {"rot2_f", 256, 4};
    case family::axis_rot_f: return {"axis_rot_f", 256, 3};
    case family::rot3_f: return {"rot3_f", 256, 6};
    case family::lut_lookup_f: return {"lut_lookup_f", 512, 3};
    case family::trig_rad_d: return {"trig_rad_d", 256, 8};
    case family::trig_deg_d: return {"trig_deg_d", 128, 4};
    case family::sqrt_atan2_d: return {"sqrt_atan2_d", 128, 4};
    case family::rot3_d: return {"rot3_d", 64, 12};
    case family::motor_q15: return {"motor_q15", 512, 6};
    case family::motor_q31: return {"motor_q31", 512, 6};
    case family::count_: break;
  }
  return {"?", 0, 0};
}

// The raw material of one case: four 64-bit random words.
struct input {
  std::uint64_t u[4];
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
  std::uint64_t s = 0x726f746b6974u ^ (static_cast<std::uint64_t>(f) << 40) ^ (static_cast<std::uint64_t>(i) * 0x9e37u);
  input in{};
  for (std::uint64_t& w : in.u) w = splitmix(s);
  return in;
}

// A float from fields: sign from bit 63 of u, exponent uniform in [emin, emax] (unbiased), fraction
// from the low bits. Log-uniform magnitudes, no arithmetic involved.
constexpr float make_float(std::uint64_t u, int emin, int emax) noexcept {
  const auto span = static_cast<std::uint64_t>(emax - emin + 1);
  const int e = emin + static_cast<int>((u >> 32) % span);
  const std::uint32_t sign = static_cast<std::uint32_t>(u >> 63) << 31;
  const auto biased = static_cast<std::uint32_t>(e + 127);
  return rotkit::detail::from_bits<float>(sign | (biased << 23) | static_cast<std::uint32_t>(u & 0x7FFFFFu));
}
constexpr double make_double(std::uint64_t u, int emin, int emax) noexcept {
  const auto span = static_cast<std::uint64_t>(emax - emin + 1);
  const int e = emin + static_cast<int>((u >> 52 & 0x7FFu) % span);
  const std::uint64_t sign = u & (std::uint64_t{1} << 63);
  const auto biased = static_cast<std::uint64_t>(e + 1023);
  return rotkit::detail::from_bits<double>(sign | (biased << 52) | (u & 0xFFFFFFFFFFFFFu));
}

// Special values first: every family of floating-point inputs starts with these.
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

// Any finite float / double: every exponent, subnormals included (exponent field 0).
constexpr float any_float(std::uint64_t u) noexcept {
  auto b = static_cast<std::uint32_t>(u);
  if ((b & 0x7F800000u) == 0x7F800000u) b &= 0xBFFFFFFFu;  // Inf/NaN exponent -> finite
  return rotkit::detail::from_bits<float>(b);
}
constexpr double any_double(std::uint64_t u) noexcept {
  if ((u & 0x7FF0000000000000u) == 0x7FF0000000000000u) u &= 0xBFFFFFFFFFFFFFFFu;
  return rotkit::detail::from_bits<double>(u);
}

// Radian-like inputs: specials, then a mix of |x| < 4 (no reduction), up to 2^24 (Cody-Waite),
// any finite value (Payne-Hanek), by the low bits of u[1].
template <class T>
constexpr T radian_input(const input& in, std::size_t i) noexcept {
  if (i < special_count) return special<T>(i);
  const std::uint64_t u = in.u[0];
  if constexpr (sizeof(T) == 4) {
    switch (in.u[1] % 4) {
      case 0: return make_float(u, -30, 1);
      case 1: return make_float(u, -2, 12);
      case 2: return make_float(u, 12, 24);
      default: return any_float(u);
    }
  } else {
    switch (in.u[1] % 4) {
      case 0: return make_double(u, -60, 1);
      case 1: return make_double(u, -2, 20);
      case 2: return make_double(u, 20, 60);
      default: return any_double(u);
    }
  }
}

// Degree / turn inputs: also exact multiples of 15 degrees / 1/8 turn (the exact paths).
template <class T>
constexpr T periodic_input(const input& in, std::size_t i, T step, int emax) noexcept {
  if (i < special_count) return special<T>(i);
  if (in.u[1] % 4 == 0) {
    const auto k = static_cast<std::int32_t>(in.u[2] % 200001u) - 100000;  // |k| <= 10^5, exact in float
    return static_cast<T>(k) * step;  // exact: step is 15 or 1/8 and |k * step| < 2^24
  }
  if constexpr (sizeof(T) == 4) {
    return in.u[1] % 4 == 1 ? any_float(in.u[0]) : make_float(in.u[0], -20, emax);
  } else {
    return in.u[1] % 4 == 1 ? any_double(in.u[0]) : make_double(in.u[0], -40, emax);
  }
}

// Words of a result.
struct words {
  std::uint32_t w[max_words];
  std::size_t n;
  constexpr void put(float x) noexcept { w[n++] = rotkit::detail::to_bits(x); }
  constexpr void put(double x) noexcept {
    const std::uint64_t b = rotkit::detail::to_bits(x);
    w[n++] = static_cast<std::uint32_t>(b);
    w[n++] = static_cast<std::uint32_t>(b >> 32);
  }
  constexpr void put(std::int32_t raw) noexcept { w[n++] = static_cast<std::uint32_t>(raw); }
  constexpr void put(rotkit::q15 q) noexcept { put(std::int32_t{q.raw()}); }
  constexpr void put(rotkit::q31 q) noexcept { put(std::int32_t{q.raw()}); }
};

// Tables used by the cases (and checked themselves, see `tables` below).
inline constexpr auto sin_f256 = rotkit::lut::sin_table<float, 256>();
inline constexpr auto rot_q15_256 = rotkit::lut::rotation_table<rotkit::fixed_rotation2<rotkit::q15>, 256>();
inline constexpr auto rot_q31_256 = rotkit::lut::rotation_table<rotkit::fixed_rotation2<rotkit::q31>, 256>();

template <class T>
constexpr void put_vec(words& out, const rotkit::vec<T, 3>& v) noexcept {
  out.put(v[0]);
  out.put(v[1]);
  out.put(v[2]);
}

template <class T>
constexpr void rot3_case(words& out, const input& in) noexcept {
  using rotkit::degrees;
  const T a = periodic_input<T>(in, special_count, T(15), 10);
  const T b = periodic_input<T>(input{{in.u[1], in.u[2], in.u[3], in.u[0]}}, special_count, T(15), 10);
  const T c = periodic_input<T>(input{{in.u[2], in.u[3], in.u[0], in.u[1]}}, special_count, T(15), 10);
  const rotkit::rotation3<T> r =
      rotkit::rot_z(degrees<T>{a}) * rotkit::rot_y(degrees<T>{b}) * rotkit::rot_x(degrees<T>{c});
  T x{}, y{}, z{};
  if constexpr (sizeof(T) == 4) {
    x = make_float(in.u[3], -10, 10);
    y = make_float(in.u[3] * 3u, -10, 10);
    z = make_float(in.u[3] * 5u, -10, 10);
  } else {
    x = make_double(in.u[3], -10, 10);
    y = make_double(in.u[3] * 3u, -10, 10);
    z = make_double(in.u[3] * 5u, -10, 10);
  }
  const rotkit::vec<T, 3> v{x, y, z};
  put_vec(out, r * v);
  put_vec(out, r.inverse() * v);
}

template <class Q>
constexpr Q make_q(std::uint64_t u) noexcept {
  using raw_t = decltype(Q{}.raw());
  if constexpr (sizeof(raw_t) == 2) {
    return Q::from_raw(static_cast<raw_t>(static_cast<std::int32_t>(u & 0xFFFFu) - 32768));
  } else {
    return Q::from_raw(static_cast<raw_t>(static_cast<std::int64_t>(u & 0xFFFFFFFFu) - (std::int64_t{1} << 31)));
  }
}

template <class Q, std::size_t N>
constexpr void motor_case(words& out, const input& in, const std::array<rotkit::fixed_rotation2<Q>, N>& rots) noexcept {
  // Phase currents as they come from an ADC: any value, including the extremes (saturation).
  const Q a = make_q<Q>(in.u[0]);
  const Q b = make_q<Q>(in.u[0] >> 32);
  const auto& r = rots[in.u[1] % N];
  const rotkit::alpha_beta<Q> ab = rotkit::clarke(a, b);
  const rotkit::dq<Q> d = rotkit::park(ab, r);
  const rotkit::alpha_beta<Q> back = rotkit::inverse_park(rotkit::dq<Q>{make_q<Q>(in.u[2]), make_q<Q>(in.u[3])}, r);
  out.put(ab.alpha);
  out.put(ab.beta);
  out.put(d.d);
  out.put(d.q);
  out.put(back.alpha);
  out.put(back.beta);
}

// One case: the same code at compile time (host and cross compiler) and at run time (target).
constexpr words evaluate(family f, const input& in, std::size_t i) noexcept {
  using rotkit::degrees;
  using rotkit::radians;
  using rotkit::turns;
  words out{};
  switch (f) {
    case family::trig_rad_f: {
      const float x = radian_input<float>(in, i);
      const auto sc = rotkit::math::sincos(x);
      out.put(rotkit::math::sin(x));
      out.put(rotkit::math::cos(x));
      out.put(sc.sin);
      out.put(sc.cos);
      break;
    }
    case family::trig_deg_f:
    case family::trig_turn_f: {
      const bool deg = f == family::trig_deg_f;
      const float x = periodic_input<float>(in, i, deg ? 15.0f : 0.125f, deg ? 30 : 22);
      const auto sc = deg ? rotkit::sincos(degrees<float>{x}) : rotkit::sincos(turns<float>{x});
      out.put(deg ? rotkit::sin(degrees<float>{x}) : rotkit::sin(turns<float>{x}));
      out.put(deg ? rotkit::cos(degrees<float>{x}) : rotkit::cos(turns<float>{x}));
      out.put(sc.sin);
      out.put(sc.cos);
      break;
    }
    case family::sqrt_f: {
      float x = i < special_count ? special<float>(i) : any_float(in.u[0]);
      if (i >= special_count && in.u[1] % 2 == 0) x = rotkit::detail::abs(x);  // mostly valid inputs
      out.put(rotkit::math::sqrt(x));
      out.put(rotkit::math::hypot(x, make_float(in.u[2], -40, 40)));
      break;
    }
    case family::atan2_f: {
      const float y = i < special_count ? special<float>(i) : make_float(in.u[0], -30, 30);
      const float x = i < special_count ? special<float>((i * 3) % special_count) : make_float(in.u[1], -30, 30);
      out.put(rotkit::atan2(y, x).value());
      break;
    }
    case family::rot2_f: {
      const float a = radian_input<float>(in, special_count + i);  // finite angles only
      const float d = periodic_input<float>(in, special_count + i, 15.0f, 12);
      const rotkit::vec2<float> v{make_float(in.u[2], -10, 10), make_float(in.u[3], -10, 10)};
      const rotkit::vec2<float> p = rotkit::rotation2<float>(radians<float>{a}) * v;
      const rotkit::vec2<float> q = rotkit::rotation2<float>(degrees<float>{d}) * v;
      out.put(p[0]);
      out.put(p[1]);
      out.put(q[0]);
      out.put(q[1]);
      break;
    }
    case family::axis_rot_f: {
      const float d = periodic_input<float>(in, special_count + i, 15.0f, 12);
      const rotkit::vec3<float> v{make_float(in.u[2], -10, 10), make_float(in.u[3], -10, 10),
                                  make_float(in.u[2] ^ in.u[3], -10, 10)};
      rotkit::vec3<float> p{};
      switch (in.u[1] % 3) {
        case 0: p = rotkit::rot_x(degrees<float>{d}) * v; break;
        case 1: p = rotkit::rot_y(degrees<float>{d}) * v; break;
        default: p = rotkit::rot_z(degrees<float>{d}) * v; break;
      }
      put_vec(out, p);
      break;
    }
    case family::rot3_f: rot3_case<float>(out, in); break;
    case family::lut_lookup_f: {
      const turns<float> phase{i < special_count ? special<float>(i) : make_float(in.u[0], -20, 10)};
      out.put(rotkit::lut::lookup_nearest(sin_f256, phase));
      out.put(rotkit::lut::lookup_linear(sin_f256, phase));
      out.put(rotkit::lut::lookup_cubic(sin_f256, phase));
      break;
    }
    case family::trig_rad_d: {
      const double x = radian_input<double>(in, i);
      const auto sc = rotkit::math::sincos(x);
      out.put(rotkit::math::sin(x));
      out.put(rotkit::math::cos(x));
      out.put(sc.sin);
      out.put(sc.cos);
      break;
    }
    case family::trig_deg_d: {
      const auto sc = rotkit::sincos(degrees<double>{periodic_input<double>(in, i, 15.0, 60)});
      out.put(sc.sin);
      out.put(sc.cos);
      break;
    }
    case family::sqrt_atan2_d: {
      const double x = i < special_count ? special<double>(i) : rotkit::detail::abs(any_double(in.u[0]));
      out.put(rotkit::math::sqrt(x));
      out.put(rotkit::atan2(make_double(in.u[1], -60, 60), make_double(in.u[2], -60, 60)).value());
      break;
    }
    case family::rot3_d: rot3_case<double>(out, in); break;
    case family::motor_q15: motor_case(out, in, rot_q15_256); break;
    case family::motor_q31: motor_case(out, in, rot_q31_256); break;
    case family::count_: break;
  }
  return out;
}

// All words of a family, in constant evaluation: cases * words entries.
template <family F>
constexpr auto compute() noexcept {
  constexpr family_info fi = info(F);
  std::array<std::uint32_t, fi.cases * fi.words> all{};
  for (std::size_t i = 0; i < fi.cases; ++i) {
    const words w = evaluate(F, make_input(F, i), i);
    for (std::size_t k = 0; k < fi.words; ++k) all[i * fi.words + k] = w.w[k];
  }
  return all;
}

// Look-up tables compared word for word. Each is generated here by rotkit's constexpr generators
// (host and cross compiler) and, on the target, also at run time with an opaque range.
enum class table : unsigned {
  t_sin_f256,         // sin_table<float, 256>(), full turn
  t_sincos_q15_512,   // sincos_table<q15, 512>()
  t_cos_q31_1024,     // cos_table<q31, 1024>()
  t_sin_d64_quarter,  // sin_table<double, 64>(quarter_wave)
  t_rot2_f64,         // rotation_table<rotation2<float>, 64>()
  t_rot_q15_256,      // rotation_table<fixed_rotation2<q15>, 256>()
  t_rot_q31_256,      // rotation_table<fixed_rotation2<q31>, 256>()
  count_
};
inline constexpr std::size_t table_count = static_cast<std::size_t>(table::count_);

constexpr const char* table_name(table t) noexcept {
  switch (t) {
    case table::t_sin_f256: return "sin_table<float,256>";
    case table::t_sincos_q15_512: return "sincos_table<q15,512>";
    case table::t_cos_q31_1024: return "cos_table<q31,1024>";
    case table::t_sin_d64_quarter: return "sin_table<double,64>(quarter_wave)";
    case table::t_rot2_f64: return "rotation_table<rotation2<float>,64>";
    case table::t_rot_q15_256: return "rotation_table<fixed_rotation2<q15>,256>";
    case table::t_rot_q31_256: return "rotation_table<fixed_rotation2<q31>,256>";
    case table::count_: break;
  }
  return "?";
}

template <class E>
constexpr void put_entry(words& w, const E& e) noexcept {
  if constexpr (std::is_same_v<E, rotkit::sincos_result<rotkit::q15>>) {
    w.put(e.sin);
    w.put(e.cos);
  } else if constexpr (std::is_same_v<E, rotkit::rotation2<float>> ||
                       std::is_same_v<E, rotkit::fixed_rotation2<rotkit::q15>> ||
                       std::is_same_v<E, rotkit::fixed_rotation2<rotkit::q31>>) {
    w.put(e.cos());
    w.put(e.sin());
  } else {
    w.put(e);
  }
}

// The words of a table (entries in order, each entry's words in order).
template <class E, std::size_t N>
constexpr std::size_t entry_words() noexcept {
  words w{};
  put_entry(w, E{});
  return w.n;
}
template <class E, std::size_t N>
constexpr auto table_words(const std::array<E, N>& t) noexcept {
  constexpr std::size_t W = entry_words<E, N>();
  std::array<std::uint32_t, N * W> all{};
  for (std::size_t i = 0; i < N; ++i) {
    words w{};
    put_entry(w, t[i]);
    for (std::size_t k = 0; k < W; ++k) all[i * W + k] = w.w[k];
  }
  return all;
}

// The table generators with their range as a parameter, so that the target can call them with a
// range the optimiser cannot see (a run-time generation, not a folded constant).
template <table T>
constexpr auto generate(rotkit::lut::turn_range full, rotkit::lut::turn_range quarter) noexcept {
  using namespace rotkit;
  if constexpr (T == table::t_sin_f256) return lut::sin_table<float, 256>(full);
  else if constexpr (T == table::t_sincos_q15_512) return lut::sincos_table<q15, 512>(full);
  else if constexpr (T == table::t_cos_q31_1024) return lut::cos_table<q31, 1024>(full);
  else if constexpr (T == table::t_sin_d64_quarter) return lut::sin_table<double, 64>(quarter);
  else if constexpr (T == table::t_rot2_f64) return lut::rotation_table<rotation2<float>, 64>(full);
  else if constexpr (T == table::t_rot_q15_256) return lut::rotation_table<fixed_rotation2<q15>, 256>(full);
  else return lut::rotation_table<fixed_rotation2<q31>, 256>(full);
}

template <table T>
constexpr auto table_constant() noexcept {
  return table_words(generate<T>(rotkit::lut::full_turn, rotkit::lut::quarter_wave));
}

}  // namespace rotkit_fw

#endif  // ROTKIT_FIRMWARE_CASES_HPP
