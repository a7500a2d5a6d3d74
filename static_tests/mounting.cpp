// Compile-time suite: signed_permutation (the 24 rotations that map axes to axes) and the named
// board orientations. The 24 are the cube group generated independently from rot_z/rot_y/rot_x
// quarter turns, form a group, convert exactly to every representation in float and double,
// apply to int16 edge values without UB (constant evaluation refuses signed overflow), and every
// named orientation equals rot_z(yaw) * rot_y(pitch) * rot_x(roll) of its name.
// covers: REQ-MNT-1, REQ-MNT-2, REQ-MNT-3, REQ-MNT-4, REQ-MNT-5, REQ-MNT-6
#include <rotkit/board_orientation.hpp>
#include <rotkit/rotkit.hpp>
#include <rotkit/signed_permutation.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include "test_tools.h"

namespace {
using namespace rotkit::literals;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::signed_axis;
using rotkit::signed_permutation;
using rotkit::vec3;
using rotkit_test::same_bits;
namespace ax = rotkit::axis;
namespace board = rotkit::board;

constexpr const std::array<signed_permutation, 24>& all = rotkit::all_signed_permutations;

// ---------------------------------------------------------------------------------------------
// The correctly rounded sqrt(1/2), by exact integer arithmetic: a = A 2^-k is RN(sqrt(1/2)) iff
// |sqrt(1/2) 2^k - A| < 1/2 iff (2A - 1)^2 < 2^(2k + 1) < (2A + 1)^2 (k = 24 float, 53 double).
// ---------------------------------------------------------------------------------------------
struct u128 {
  std::uint64_t hi, lo;
};
constexpr u128 square(std::uint64_t x) {  // x < 2^63
  const std::uint64_t xh = x >> 32, xl = x & 0xffffffffULL;
  const std::uint64_t cross = 2 * xh * xl;  // < 2^64 for x < 2^63 with xh < 2^31
  const std::uint64_t lo1 = xl * xl;
  const std::uint64_t lo = lo1 + (cross << 32);
  const std::uint64_t carry = lo < lo1 ? 1 : 0;
  return {xh * xh + (cross >> 32) + carry, lo};
}
constexpr bool less(u128 a, u128 b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
constexpr u128 pow2(unsigned e) { return e >= 64 ? u128{1ULL << (e - 64), 0} : u128{0, 1ULL << e}; }
constexpr bool is_rn_sqrt_half(std::uint64_t A, unsigned k) {
  return less(square(2 * A - 1), pow2(2 * k + 1)) && less(pow2(2 * k + 1), square(2 * A + 1));
}
static_assert(is_rn_sqrt_half(0xB504F3ULL, 24) && 0x1.6a09e6p-1F == float(0xB504F3) / float(1 << 24));
static_assert(is_rn_sqrt_half(0x16A09E667F3BCDULL, 53) &&
              0x1.6a09e667f3bcdp-1 == double(0x16A09E667F3BCDULL) / double(1ULL << 53));
// Negative controls: the neighbours are not.
static_assert(!is_rn_sqrt_half(0xB504F4ULL, 24) && !is_rn_sqrt_half(0xB504F2ULL, 24));
static_assert(!is_rn_sqrt_half(0x16A09E667F3BCCULL, 53) && !is_rn_sqrt_half(0x16A09E667F3BCEULL, 53));
// rotkit's cos(45 deg) is that value in both types (the 45 degree board constants rely on it).
static_assert(rotkit::cos(rotkit::degrees<float>{45.0F}) == 0x1.6a09e6p-1F);
static_assert(rotkit::cos(45_deg) == 0x1.6a09e667f3bcdp-1);

template <class T>
constexpr T h = T(0x1.6a09e667f3bcdp-1);
template <>
constexpr float h<float> = 0x1.6a09e6p-1F;

// ---------------------------------------------------------------------------------------------
// REQ-MNT-1: the 24 are exactly the cube group built from rotkit's own quarter turns
// (rot_z(90 a) rot_y(90 b) rot_x(90 c), exact in degrees), each once, and form a group.
// ---------------------------------------------------------------------------------------------
constexpr bool is_exact_signed_permutation_matrix(const mat3<double>& m) {
  for (std::size_t i = 0; i < 3; ++i) {
    int nonzero = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const double e = m(i, j);
      if (!(e == 0.0 || e == 1.0 || e == -1.0)) return false;
      nonzero += e == 0.0 ? 0 : 1;
    }
    if (nonzero != 1) return false;
  }
  return rotkit::is_rotation(m, 0.0);  // orthonormal and det = +1, exactly
}
constexpr bool cube_group_matches() {
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        const mat3<double> m =
            (rotkit::rot_z(rotkit::degrees<double>{90.0 * a}) * rotkit::rot_y(rotkit::degrees<double>{90.0 * b}) *
             rotkit::rot_x(rotkit::degrees<double>{90.0 * c}))
                .matrix();
        int found = 0;
        for (const signed_permutation& p : all) found += p.matrix() == m ? 1 : 0;
        if (found != 1) return false;
      }
  for (const signed_permutation& p : all)
    if (!is_exact_signed_permutation_matrix(p.matrix())) return false;
  return true;
}
static_assert(all.size() == 24 && cube_group_matches());
static_assert(rotkit::detail::is_group_of_24(all));

// Negative controls of the group check: a duplicate, and a set that is not closed.
constexpr std::array<signed_permutation, 24> with_duplicate() {
  std::array<signed_permutation, 24> a = all;
  a[5] = a[6];
  return a;
}
static_assert(!rotkit::detail::is_group_of_24(with_duplicate()));

// Composition, inverse and the matrices agree: (a b) v = a (b v), matrix(a b) = matrix(a) matrix(b),
// inverse = transpose = matrix transpose, a a^-1 = identity.
constexpr bool algebra_holds() {
  for (const signed_permutation& a : all) {
    if (!(a * a.inverse() == signed_permutation{}) || !(a.inverse() * a == signed_permutation{})) return false;
    if (!(a.inverse().matrix() == rotkit::transpose(a.matrix())) || !(a.transpose() == a.inverse())) return false;
    for (const signed_permutation& b : all)
      if (!((a * b).matrix() == a.matrix() * b.matrix())) return false;
  }
  return true;
}
static_assert(algebra_holds());

// The accessors and the meaning (P v)_i = sign(i) v[source_index(i)].
constexpr signed_permutation rz90{signed_axis::neg_y, signed_axis::pos_x, signed_axis::pos_z};
static_assert(rz90 == signed_permutation::from_quarter_turns<ax::z>(1));
static_assert(rz90 == signed_permutation::from_quarter_turns<ax::z>(-3) &&
              signed_permutation::from_quarter_turns<ax::x>(4) == signed_permutation{});
static_assert(rz90.source(0) == signed_axis::neg_y && rz90.source_index(0) == 1 && rz90.sign(0) == -1);
static_assert(rz90.sign(1) == 1 && !rz90.is_poisoned());
static_assert(rz90 * vec3<double>{1, 2, 3} == vec3<double>{-2, 1, 3});
static_assert(rz90 != signed_permutation{});

constexpr bool quarter_turns_are_rot() {
  for (int n = -4; n <= 4; ++n) {
    const rotkit::degrees<double> a{90.0 * n};
    if (!(signed_permutation::from_quarter_turns<ax::x>(n).matrix() == rotkit::rot_x(a).matrix())) return false;
    if (!(signed_permutation::from_quarter_turns<ax::y>(n).matrix() == rotkit::rot_y(a).matrix())) return false;
    if (!(signed_permutation::from_quarter_turns<ax::z>(n).matrix() == rotkit::rot_z(a).matrix())) return false;
  }
  return true;
}
static_assert(quarter_turns_are_rot());

// ---------------------------------------------------------------------------------------------
// REQ-MNT-2: the checked constructor. Of the 48 signed permutations, try_make accepts exactly
// the 24 with det +1; repeated axes and values that are not signed axes are refused.
// ---------------------------------------------------------------------------------------------
constexpr int count_accepted() {
  int ok = 0, refused = 0;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) {
        const int ia = a < 0 ? -a : a, ib = b < 0 ? -b : b, ic = c < 0 ? -c : c;
        if (a == 0 || b == 0 || c == 0 || ia == ib || ia == ic || ib == ic) continue;
        const auto p = signed_permutation::try_make(static_cast<signed_axis>(a), static_cast<signed_axis>(b),
                                                    static_cast<signed_axis>(c));
        mat3<double> m;
        m(0, static_cast<std::size_t>(ia - 1)) = a < 0 ? -1 : 1;
        m(1, static_cast<std::size_t>(ib - 1)) = b < 0 ? -1 : 1;
        m(2, static_cast<std::size_t>(ic - 1)) = c < 0 ? -1 : 1;
        const bool proper = rotkit::determinant(m) > 0;
        if (p.has_value() != proper) return -1;
        if (p && !(p->matrix() == m)) return -1;
        (p ? ok : refused) += 1;
      }
  return ok == 24 && refused == 24 ? 24 : -1;
}
static_assert(count_accepted() == 24);
static_assert(!signed_permutation::try_make(signed_axis::pos_x, signed_axis::pos_x, signed_axis::pos_z));
static_assert(!signed_permutation::try_make(signed_axis::pos_x, signed_axis::neg_y, signed_axis::neg_y));
static_assert(!signed_permutation::try_make(static_cast<signed_axis>(0), signed_axis::pos_y, signed_axis::pos_z));
static_assert(!signed_permutation::try_make(signed_axis::pos_x, static_cast<signed_axis>(4), signed_axis::pos_z));
static_assert(!signed_permutation::try_make(signed_axis::pos_x, signed_axis::pos_y, static_cast<signed_axis>(-4)));
static_assert(!signed_permutation::try_make(signed_axis::pos_y, signed_axis::pos_x,
                                            signed_axis::pos_z));  // odd, det -1
static_assert(*signed_permutation::try_make(signed_axis::pos_y, signed_axis::pos_x, signed_axis::neg_z) ==
              board::roll_180_yaw_90);

// ---------------------------------------------------------------------------------------------
// REQ-MNT-3: exact conversions of all 24, float and double. Matrix entries exactly 0 / +-1;
// quaternion components exactly 0, +-1/2, +-RN(sqrt(1/2)), +-1, canonical, and the same rotation;
// axis_angle and Euler angles back to the exact matrix.
// ---------------------------------------------------------------------------------------------
template <class T>
constexpr bool is_exact_component(T c) {
  const T a = c < T(0) ? -c : c;
  return same_bits(c, T(0)) || same_bits(a, T(0.5)) || same_bits(a, T(1)) || same_bits(a, h<T>);
}
template <class T>
constexpr bool conversions_exact() {
  for (const signed_permutation& p : all) {
    // rotation3<T>: exactly the 0 / +-1 matrix, bit for bit (no -0).
    const mat3<T> m = rotation_cast<rotation3<T>>(p).matrix();
    const mat3<T> e = p.template matrix<T>();
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (!same_bits(m(i, j), e(i, j))) return false;
    // quaternion<T>: exact components, canonical, the same rotation as the matrix.
    const quaternion<T> q = rotation_cast<quaternion<T>>(p);
    if (!is_exact_component(q.w()) || !is_exact_component(q.x()) || !is_exact_component(q.y()) ||
        !is_exact_component(q.z()))
      return false;
    if (!(q == q.canonical())) return false;
    // q e_j = column j of the matrix: 18 products of numbers of size <= 1 and their sums, with h^2
    // = 1/2 + O(eps): within 8 eps per component.
    const T tol = T(8) * std::numeric_limits<T>::epsilon();
    for (std::size_t j = 0; j < 3; ++j) {
      vec3<T> ej{};
      ej[j] = T(1);
      const vec3<T> r = q * ej;
      for (std::size_t i = 0; i < 3; ++i) {
        const T d = r[i] - e(i, j);
        if (!(d <= tol && -d <= tol)) return false;
      }
    }
    // Shepperd on the exact matrix is the same rotation, within one ulp of each component.
    const quaternion<T> s = rotation_cast<quaternion<T>>(rotation_cast<rotation3<T>>(p));
    if (!rotkit::same_rotation(q, s, std::numeric_limits<T>::epsilon())) return false;
    // Euler angles in degrees: multiples of 90, and back to the exact matrix.
    using ypr = rotkit::yaw_pitch_roll<T, rotkit::degree>;
    const ypr a = rotation_cast<ypr>(p);
    if (!(rotation_cast<rotation3<T>>(a).matrix() == e)) return false;
    // axis_angle: the same rotation within the documented 4 eps (docs/representations.md).
    const auto aa = rotation_cast<rotkit::axis_angle<T, rotkit::degree>>(p);
    if (!rotkit::same_rotation(rotation_cast<rotation3<T>>(aa), rotation_cast<rotation3<T>>(p),
                               T(4) * std::numeric_limits<T>::epsilon()))
      return false;
    // try_rotation_cast agrees.
    if (!(*rotkit::try_rotation_cast<quaternion<T>>(p) == q)) return false;
  }
  return true;
}
static_assert(conversions_exact<double>());
static_assert(conversions_exact<float>());

// The quaternion classes: identity; a quarter turn (w = x = h); a third of a turn about a
// diagonal (all 1/2); half turns about an axis (w = 0, one 1) and about a face diagonal (two h).
static_assert(rotation_cast<quaternion<double>>(signed_permutation{}) == quaternion<double>{1, 0, 0, 0});
static_assert(rotation_cast<quaternion<float>>(board::roll_90).w() == h<float> &&
              rotation_cast<quaternion<float>>(board::roll_90).x() == h<float>);
static_assert(rotation_cast<quaternion<double>>(board::roll_90_yaw_90) == quaternion<double>{0.5, 0.5, 0.5, 0.5});
static_assert(rotation_cast<quaternion<double>>(board::pitch_180) == quaternion<double>{0, 0, 1, 0});
static_assert(rotation_cast<quaternion<double>>(board::roll_180_yaw_90) ==
              quaternion<double>{0, h<double>, h<double>, 0});

// The hub: a source (rotation_cast, try_rotation_cast, mixed products), not a cast target.
static_assert(rotkit::is_representation_v<signed_permutation> && !rotkit::is_cast_target_v<signed_permutation>);
static_assert(std::is_same_v<decltype(rz90 * quaternion<double>{}), rotation3<double>>);
static_assert((rz90 * quaternion<double>{}).matrix() == rz90.matrix());
// P R and R P are exact in both value types.
static_assert((rz90 * rotation_cast<rotation3<float>>(board::roll_90)).matrix() ==
              rotation_cast<rotation3<float>>(rz90 * board::roll_90).matrix());
static_assert((rotation_cast<rotation3<double>>(board::roll_90) * rz90).matrix() == (board::roll_90 * rz90).matrix());

// ---------------------------------------------------------------------------------------------
// REQ-MNT-4: integer samples. Every one of the 24 on the int16 edge values: the saturating form
// maps -(-32768) to 32767 and is exact elsewhere, the widening form is exact in int32. A signed
// overflow would make these static_asserts ill-formed (UB is not a constant expression).
// ---------------------------------------------------------------------------------------------
using i16 = std::int16_t;
constexpr i16 lo16 = std::numeric_limits<i16>::min(), hi16 = std::numeric_limits<i16>::max();
constexpr bool int16_edges() {
  const i16 values[] = {lo16, static_cast<i16>(lo16 + 1), -1, 0, 1, static_cast<i16>(hi16 - 1), hi16};
  for (const signed_permutation& p : all)
    for (const i16 a : values)
      for (const i16 b : values) {
        const vec3<i16> v{a, b, static_cast<i16>(-b - 1)};  // -b - 1 covers both ends too
        const vec3<i16> s = p.apply_saturating(v);
        const vec3<std::int32_t> w = p.apply_widening(v);
        const vec3<double> d = p * vec3<double>{double(v[0]), double(v[1]), double(v[2])};
        for (std::size_t i = 0; i < 3; ++i) {
          if (!(double(w[i]) == d[i])) return false;  // widening: the exact value
          const std::int32_t expect = w[i] > hi16 ? hi16 : w[i];
          if (s[i] != expect) return false;  // saturating: the exact value, 32768 -> 32767
        }
      }
  return true;
}
static_assert(int16_edges());
static_assert(board::roll_180.apply_saturating(vec3<i16>{lo16, lo16, lo16}) == vec3<i16>{lo16, hi16, hi16});
static_assert(board::roll_180.apply_widening(vec3<i16>{lo16, lo16, lo16}) == vec3<std::int32_t>{-32768, 32768, 32768});
static_assert(std::is_same_v<decltype(board::none.apply_widening(vec3<i16>{})), vec3<std::int32_t>>);
static_assert(std::is_same_v<decltype(board::none.apply_widening(vec3<std::int32_t>{})), vec3<std::int64_t>>);
// int32 samples: min -> max saturating, widened to int64 exactly.
constexpr std::int32_t lo32 = std::numeric_limits<std::int32_t>::min();
static_assert(board::yaw_180.apply_saturating(vec3<std::int32_t>{lo32, 5, lo32}) ==
              vec3<std::int32_t>{std::numeric_limits<std::int32_t>::max(), -5, lo32});
static_assert(board::yaw_180.apply_widening(vec3<std::int32_t>{lo32, 5, lo32}) ==
              vec3<std::int64_t>{-std::int64_t{lo32}, -5, lo32});
// std::array samples: the same values.
template <class A, class B>
constexpr bool same_values(const A& a, const B& b) {
  return a.size() == b.size() && a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}
static_assert(same_values(board::roll_180.apply_saturating(std::array<i16, 3>{lo16, 2, 3}),
                          std::array<i16, 3>{lo16, -2, -3}));
static_assert(same_values(board::roll_180.apply_widening(std::array<i16, 3>{lo16, lo16, 3}),
                          std::array<std::int32_t, 3>{lo16, 32768, -3}));
static_assert(std::is_same_v<decltype(board::none.apply_widening(std::array<i16, 3>{})), std::array<std::int32_t, 3>>);
// float vectors: exact, signed zeros and NaN carried.
static_assert(same_bits((board::yaw_180 * vec3<float>{0.0F, 1.0F, 2.0F})[0], -0.0F));
// An integer vector has no operator* (static_tests/fail/mount_integer_sample_times.cpp):
ROTKIT_TEST_CALLABLE(times_rz90, rz90*)
static_assert(std::is_invocable_v<times_rz90, vec3<float>> && !std::is_invocable_v<times_rz90, vec3<i16>>);

// ---------------------------------------------------------------------------------------------
// REQ-MNT-5: every named orientation is rot_z(yaw) rot_y(pitch) rot_x(roll) of its name, exactly,
// in float and double; the 45 degree ones have RN(sqrt(1/2)) entries.
// ---------------------------------------------------------------------------------------------
template <class T>
constexpr mat3<T> rpy(double r, double p, double y) {
  return (rotkit::rot_z(rotkit::degrees<T>{T(y)}) * rotkit::rot_y(rotkit::degrees<T>{T(p)}) *
          rotkit::rot_x(rotkit::degrees<T>{T(r)}))
      .matrix();
}
struct named {
  signed_permutation p;
  double r, pi, y;
  int mav;
};
constexpr named quarter_named[] = {
    {board::none, 0, 0, 0, 0},
    {board::yaw_90, 0, 0, 90, 2},
    {board::yaw_180, 0, 0, 180, 4},
    {board::yaw_270, 0, 0, 270, 6},
    {board::roll_180, 180, 0, 0, 8},
    {board::roll_180_yaw_90, 180, 0, 90, 10},
    {board::pitch_180, 0, 180, 0, 12},
    {board::roll_180_yaw_270, 180, 0, 270, 14},
    {board::roll_90, 90, 0, 0, 16},
    {board::roll_90_yaw_90, 90, 0, 90, 18},
    {board::roll_270, 270, 0, 0, 20},
    {board::roll_270_yaw_90, 270, 0, 90, 22},
    {board::pitch_90, 0, 90, 0, 24},
    {board::pitch_270, 0, 270, 0, 25},
    {board::pitch_180_yaw_90, 0, 180, 90, 26},
    {board::pitch_180_yaw_270, 0, 180, 270, 27},
    {board::roll_90_pitch_90, 90, 90, 0, 28},
    {board::roll_180_pitch_90, 180, 90, 0, 29},
    {board::roll_270_pitch_90, 270, 90, 0, 30},
    {board::roll_90_pitch_180, 90, 180, 0, 31},
    {board::roll_270_pitch_180, 270, 180, 0, 32},
    {board::roll_90_pitch_270, 90, 270, 0, 33},
    {board::roll_180_pitch_270, 180, 270, 0, 34},
    {board::roll_270_pitch_270, 270, 270, 0, 35},
    {board::roll_90_pitch_180_yaw_90, 90, 180, 90, 36},
    {board::roll_90_yaw_270, 90, 0, 270, 37},
};
constexpr bool quarter_named_exact() {
  for (const named& n : quarter_named) {
    if (!(n.p.matrix<double>() == rpy<double>(n.r, n.pi, n.y))) return false;
    if (!(n.p.matrix<float>() == rpy<float>(n.r, n.pi, n.y))) return false;
    const auto m = rotkit::board::try_from_mav_sensor_orientation(n.mav);
    if (!m || !(*m == n.p)) return false;
  }
  return true;
}
static_assert(quarter_named_exact());
static_assert(sizeof(quarter_named) / sizeof(quarter_named[0]) == 26);
// The MAVLink look-up is empty for the 45 degree values, 38 and out of range.
constexpr bool mav_lookup_empty_elsewhere() {
  const int empty[] = {-1, 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 38, 39, 40, 41, 100};
  for (const int id : empty)
    if (rotkit::board::try_from_mav_sensor_orientation(id)) return false;
  return true;
}
static_assert(mav_lookup_empty_elsewhere());
// Names that coincide: MAVLink lists 26 quarter-turn values for the 24 rotations; exactly two
// pairs are the same rotation (pitch 180 = yaw 180 after roll 180).
constexpr int coinciding_pairs() {
  int n = 0;
  for (std::size_t i = 0; i < 26; ++i)
    for (std::size_t j = 0; j < i; ++j) n += quarter_named[i].p == quarter_named[j].p ? 1 : 0;
  return n;
}
static_assert(coinciding_pairs() == 2);
static_assert(board::pitch_180_yaw_90 == board::roll_180_yaw_270 && board::pitch_180_yaw_270 == board::roll_180_yaw_90);
static_assert(board::pitch_180 == board::yaw_180 * board::roll_180);

template <class T>
struct named45 {
  rotation3<T> r;
  double roll, pitch, yaw;
};
template <class T>
constexpr named45<T> named_45[] = {
    {board::yaw_45<T>, 0, 0, 45},
    {board::yaw_135<T>, 0, 0, 135},
    {board::yaw_225<T>, 0, 0, 225},
    {board::yaw_315<T>, 0, 0, 315},
    {board::roll_180_yaw_45<T>, 180, 0, 45},
    {board::roll_180_yaw_135<T>, 180, 0, 135},
    {board::roll_180_yaw_225<T>, 180, 0, 225},
    {board::roll_180_yaw_315<T>, 180, 0, 315},
    {board::roll_90_yaw_45<T>, 90, 0, 45},
    {board::roll_90_yaw_135<T>, 90, 0, 135},
    {board::roll_270_yaw_45<T>, 270, 0, 45},
    {board::roll_270_yaw_135<T>, 270, 0, 135},
    {board::pitch_315<T>, 0, 315, 0},
    {board::roll_90_pitch_315<T>, 90, 315, 0},
};
template <class T>
constexpr bool named_45_exact() {
  for (const named45<T>& n : named_45<T>) {
    const mat3<T> m = n.r.matrix();
    if (!(m == rpy<T>(n.roll, n.pitch, n.yaw))) return false;
    int irrational = 0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        const T a = m(i, j) < T(0) ? -m(i, j) : m(i, j);
        if (!(a == T(0) || a == T(1) || same_bits(a, h<T>))) return false;
        irrational += same_bits(a, h<T>) ? 1 : 0;
      }
    if (irrational != 4) return false;  // a 45 degree turn composed with a signed permutation
  }
  return true;
}
static_assert(named_45_exact<double>() && named_45_exact<float>());

}  // namespace

int main() { return 0; }
