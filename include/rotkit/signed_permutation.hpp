// rotkit/signed_permutation.hpp — the 24 rotations that map axes to axes (sensor mounting),
// signed_permutation: exact in integers, exact in every conversion, exact on int16 samples.
//
//   using rotkit::signed_axis;
//   constexpr rotkit::signed_permutation p{signed_axis::neg_y, signed_axis::pos_x, signed_axis::pos_z};
//   static_assert(p == rotkit::signed_permutation::from_quarter_turns<rotkit::axis::z>(1));  // rot_z(90 deg)
//   static_assert(p * rotkit::vec3<double>{1, 0, 0} == rotkit::vec3<double>{0, 1, 0});
//   static_assert(p.apply_saturating(rotkit::vec3<std::int16_t>{0, -32768, 0}) ==
//                 rotkit::vec3<std::int16_t>{32767, 0, 0});                      // -(-32768) saturates
//   static_assert(rotkit::rotation_cast<rotkit::rotation3<float>>(p).matrix() == p.matrix<float>());
//   // rotkit::signed_permutation{signed_axis::pos_x, signed_axis::pos_y, signed_axis::neg_z} in a
//   // constant expression does not compile: "signed_permutation_error_determinant_is_minus_one_a_reflection"
//
// Meaning: output axis i takes the input axis source_index(i) with the sign sign(i):
// (P v)_i = sign(i) v[source_index(i)]. The matrix has exactly one non-zero entry per row and per
// column, M(i, source_index(i)) = sign(i), every entry exactly 0 or +-1, and det M = +1 (the 24
// improper signed permutations are refused). p' = M p, rows = axes of the rotated frame, inverse
// = transpose (docs/conventions.md).
//
// Invariants: a signed_permutation is one of the 24 proper ones (all_signed_permutations) or the
// documented poisoned value, which only the checked constructor makes, at run time, from bad
// input (no output axis has a source: is_poisoned()). Products, inverses and conversions of a
// poisoned value are poisoned: a poisoned rotation3 / quaternion / ... (every number NaN) from
// rotation_cast, an empty try_rotation_cast, NaN components on a float vector, and zero components
// on integer samples (integers have no NaN; check is_poisoned() or use try_make).
//
// Exactness (no rounding anywhere but where the target's numbers are irrational):
//   * composition, inverse and the application to integer and floating-point vectors select and
//     negate components: no arithmetic but negation;
//   * matrix<T>() has entries exactly 0, +1, -1;
//   * representation_traits: value_type double; to_matrix gives that matrix and to_quaternion the
//     canonical unit quaternion (w >= 0, at w = 0 the first non-zero component > 0) whose
//     components are 0, +-1/2, +-1 or +-RN(sqrt(1/2)), the correctly rounded double
//     0x1.6a09e667f3bcdp-1. A float target is converted in double and rounded once (the hub's
//     value-type rule): 0, +-1/2, +-1 are exact in float and RN_float(RN_double(sqrt(1/2))) =
//     0x1.6a09e6p-1 = RN_float(sqrt(1/2)), because sqrt(1/2) is 1.8e-8 from the nearest float
//     midpoint and RN_double moves it by at most 2^-54 (checked in static_tests/mounting.cpp by
//     exact integer squares and in tests/mounting_test.cpp against MPFR). Shepperd's method on the
//     matrix would give 0x1.6a09e667f3bccp-1 for some of them (one ulp low): the hub takes the
//     quaternion route to quaternion and axis_angle targets and the matrix route to rotation3 and
//     euler, so each target gets its exact input.
//
// Integer samples (raw int16 IMU vectors): negating -32768 overflows int16. Two forms, neither
// with signed-overflow UB (constant evaluation refuses UB, so the static tests prove this on the
// edge values):
//   * apply_saturating(v): the same integer type, -(-32768) -> 32767 (generally min -> max); every
//     other value exact;
//   * apply_widening(v): int32_t components (int64_t for an int32_t sample), every value exact.
// operator* takes float and double vectors only: an integer sample must choose one of the two.
//
// Reference: the 24 elements are the rotation group of the cube (the octahedral group O,
// isomorphic to S4); signed permutation matrices with det +1.
#ifndef ROTKIT_SIGNED_PERMUTATION_HPP
#define ROTKIT_SIGNED_PERMUTATION_HPP

#include "config.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include "axis.hpp"
#include "detail/float_bits.hpp"
#include "detail/not_an_angle.hpp"
#include "mat.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rotation3.hpp"
#include "vec.hpp"

namespace rotkit {

/// The source of one output axis: an input axis and a sign. The values are +-(index + 1).
enum class signed_axis : std::int8_t { neg_z = -3, neg_y = -2, neg_x = -1, pos_x = 1, pos_y = 2, pos_z = 3 };

namespace detail {

// Reaching one of these in a constant expression is the compile error; the name is the message.
inline void signed_permutation_error_entry_is_not_a_signed_axis() noexcept {}
inline void signed_permutation_error_axes_repeat_not_a_permutation() noexcept {}
inline void signed_permutation_error_determinant_is_minus_one_a_reflection() noexcept {}

// The name GCC prints for P * an integer vector (detail/not_an_angle.hpp explains the pattern).
struct signed_permutation_times_integer_sample_use_apply_saturating_or_apply_widening {};

enum class signed_permutation_defect { none, not_a_signed_axis, repeated_axis, reflection };

constexpr int signed_axis_code(signed_axis a) noexcept { return static_cast<int>(a); }
constexpr int code_magnitude(int c) noexcept { return c < 0 ? -c : c; }

// The defect of the three sources (x', y', z'), or none.
constexpr signed_permutation_defect classify_signed_permutation(signed_axis a0, signed_axis a1,
                                                                signed_axis a2) noexcept {
  const int c[3] = {signed_axis_code(a0), signed_axis_code(a1), signed_axis_code(a2)};
  for (const int ci : c)
    if (ci == 0 || code_magnitude(ci) > 3) return signed_permutation_defect::not_a_signed_axis;
  const int i0 = code_magnitude(c[0]) - 1, i1 = code_magnitude(c[1]) - 1, i2 = code_magnitude(c[2]) - 1;
  if (i0 == i1 || i0 == i2 || i1 == i2) return signed_permutation_defect::repeated_axis;
  // The permutation (i0, i1, i2) is even iff it is a cyclic shift of (0, 1, 2).
  const bool even = i1 == (i0 + 1) % 3;
  const int negatives = (c[0] < 0 ? 1 : 0) + (c[1] < 0 ? 1 : 0) + (c[2] < 0 ? 1 : 0);
  const bool det_plus = even == (negatives % 2 == 0);
  return det_plus ? signed_permutation_defect::none : signed_permutation_defect::reflection;
}

constexpr void report_signed_permutation_defect(signed_permutation_defect d) noexcept {
  switch (d) {
    case signed_permutation_defect::none: break;
    case signed_permutation_defect::not_a_signed_axis: signed_permutation_error_entry_is_not_a_signed_axis(); break;
    case signed_permutation_defect::repeated_axis: signed_permutation_error_axes_repeat_not_a_permutation(); break;
    case signed_permutation_defect::reflection: signed_permutation_error_determinant_is_minus_one_a_reflection(); break;
  }
}

// The correctly rounded sqrt(1/2) of T (see the header comment for the float argument).
template <class T>
inline constexpr T sqrt_half = T(0x1.6a09e667f3bcdp-1);
template <>
inline constexpr float sqrt_half<float> = 0x1.6a09e6p-1F;

// sqrt(k) / 2 for k = 4 c^2 in {0, 1, 2, 4}: 0, 1/2, sqrt(1/2), 1.
template <class T>
constexpr T half_sqrt_of(int k) noexcept {
  if (k == 0) return T(0);
  if (k == 1) return T(0.5);
  if (k == 2) return sqrt_half<T>;
  return T(1);
}

}  // namespace detail

/// signed_permutation: one of the 24 proper rotations that map axes to axes (see the header
/// comment). Composes, inverts and applies exactly.
///
/// Preconditions: none (every input is checked). Invariant: one of all_signed_permutations, or
/// the poisoned value (is_poisoned()) made at run time from bad input.
///
///   constexpr auto roll_180 = rotkit::signed_permutation::from_quarter_turns<rotkit::axis::x>(2);
///   static_assert(roll_180 * roll_180 == rotkit::signed_permutation{});
class signed_permutation {
 public:
  /// The identity.
  constexpr signed_permutation() noexcept = default;

  /// The sources of x', y', z': (P v)_i = sign v[index] for source i = +-(index + 1).
  /// Checked: each a signed_axis value, no input axis twice, det +1. Bad input is a compile error
  /// in a constant expression (signed_permutation_error_entry_is_not_a_signed_axis,
  /// _axes_repeat_not_a_permutation, _determinant_is_minus_one_a_reflection) and the poisoned
  /// value at run time.
  constexpr signed_permutation(signed_axis x_from, signed_axis y_from, signed_axis z_from) noexcept
      : code_{static_cast<std::int8_t>(x_from), static_cast<std::int8_t>(y_from), static_cast<std::int8_t>(z_from)} {
    const detail::signed_permutation_defect d = detail::classify_signed_permutation(x_from, y_from, z_from);
    if (d == detail::signed_permutation_defect::none) return;
    detail::report_signed_permutation_defect(d);
    code_[0] = code_[1] = code_[2] = 0;
  }

  /// The run-time form of the checked constructor: empty exactly where it fails.
  [[nodiscard]] static constexpr std::optional<signed_permutation> try_make(signed_axis x_from, signed_axis y_from,
                                                                            signed_axis z_from) noexcept {
    if (detail::classify_signed_permutation(x_from, y_from, z_from) != detail::signed_permutation_defect::none)
      return std::nullopt;
    return signed_permutation{x_from, y_from, z_from};
  }

  /// n quarter turns (any int, taken mod 4) about the axis A, right-hand rule: the exact matrix
  /// of rot_x / rot_y / rot_z(n * 90 deg).
  template <class A>
  [[nodiscard]] static constexpr signed_permutation from_quarter_turns(int n) noexcept {
    static_assert(is_axis_v<A>, "rotkit: signed_permutation::from_quarter_turns<A>: A must be axis::x, y or z");
    // One quarter turn about A: the first following axis takes minus the second, the second
    // takes the first (axis.hpp: a positive turn takes first toward second).
    constexpr std::size_t f = detail::axis_plane<A>::first, s = detail::axis_plane<A>::second;
    signed_permutation q;
    q.code_[f] = static_cast<std::int8_t>(-static_cast<int>(s + 1));
    q.code_[s] = static_cast<std::int8_t>(f + 1);
    signed_permutation r;
    for (int k = ((n % 4) + 4) % 4; k > 0; --k) r = compose(q, r);  // not *: see compose
    return r;
  }

  /// The source of output axis i (i < 3).
  [[nodiscard]] constexpr signed_axis source(std::size_t i) const noexcept {
    return static_cast<signed_axis>(code_[i]);
  }
  /// The input axis that feeds output axis i (i < 3); 0 for a poisoned value.
  [[nodiscard]] constexpr std::size_t source_index(std::size_t i) const noexcept {
    const int m = detail::code_magnitude(code_[i]);
    return m == 0 ? 0 : static_cast<std::size_t>(m - 1);
  }
  /// The sign (+1 or -1) with which it feeds output axis i; 0 for a poisoned value.
  [[nodiscard]] constexpr int sign(std::size_t i) const noexcept { return code_[i] > 0 ? 1 : (code_[i] < 0 ? -1 : 0); }

  /// The documented poisoned value (run-time bad input to the checked constructor).
  [[nodiscard]] constexpr bool is_poisoned() const noexcept { return code_[0] == 0; }

  /// The rotation matrix, entries exactly 0 and +-1 (NaN everywhere for a poisoned value).
  template <class T = double>
  [[nodiscard]] constexpr mat3<T> matrix() const noexcept {
    static_assert(detail::is_supported_float_v<T>, "rotkit: signed_permutation::matrix<T>: T must be float or double");
    mat3<T> m;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = is_poisoned() ? std::numeric_limits<T>::quiet_NaN() : T(0);
      if (!is_poisoned()) m(i, source_index(i)) = T(sign(i));
    }
    return m;
  }

  /// The inverse, which is the transpose (exact).
  [[nodiscard]] constexpr signed_permutation inverse() const noexcept {
    signed_permutation r = *this;
    if (is_poisoned()) return r;
    for (std::size_t i = 0; i < 3; ++i)
      r.code_[source_index(i)] = static_cast<std::int8_t>(sign(i) * static_cast<int>(i + 1));
    return r;
  }
  /// The same as inverse().
  [[nodiscard]] constexpr signed_permutation transpose() const noexcept { return inverse(); }

  /// (a * b) v = a (b v), composed in integers; poisoned if either is.
  friend constexpr signed_permutation operator*(const signed_permutation& a, const signed_permutation& b) noexcept {
    return compose(a, b);
  }

  /// P v for an integer sample, in the same type: exact except -min, which saturates to max
  /// (-(-32768) -> 32767 for int16_t). No overflow, no UB. Zero for a poisoned P.
  template <class I>
  [[nodiscard]] constexpr vec3<I> apply_saturating(const vec3<I>& v) const noexcept {
    static_assert(std::is_integral_v<I> && std::is_signed_v<I> && sizeof(I) <= 4,
                  "rotkit: apply_saturating takes signed integer samples of up to 32 bits");
    vec3<I> r{};
    if (is_poisoned()) return r;
    for (std::size_t i = 0; i < 3; ++i) {
      const I x = v[source_index(i)];
      if (sign(i) > 0) {
        r[i] = x;
      } else {
        r[i] = x == std::numeric_limits<I>::min() ? std::numeric_limits<I>::max() : static_cast<I>(-x);
      }
    }
    return r;
  }
  /// The same for a std::array sample.
  template <class I>
  [[nodiscard]] constexpr std::array<I, 3> apply_saturating(const std::array<I, 3>& v) const noexcept {
    const vec3<I> r = apply_saturating(vec3<I>{v[0], v[1], v[2]});
    return {r[0], r[1], r[2]};
  }

  /// P v for an integer sample, widened: int32_t components (int64_t for int32_t input), every
  /// value exact (-(-32768) = 32768). Zero for a poisoned P.
  template <class I>
  [[nodiscard]] constexpr auto apply_widening(const vec3<I>& v) const noexcept {
    static_assert(std::is_integral_v<I> && std::is_signed_v<I> && sizeof(I) <= 4,
                  "rotkit: apply_widening takes signed integer samples of up to 32 bits");
    using W = std::conditional_t<(sizeof(I) < 4), std::int32_t, std::int64_t>;
    vec3<W> r{};
    if (is_poisoned()) return r;
    for (std::size_t i = 0; i < 3; ++i) {
      const W x = static_cast<W>(v[source_index(i)]);
      r[i] = sign(i) > 0 ? x : static_cast<W>(-x);
    }
    return r;
  }
  /// The same for a std::array sample.
  template <class I>
  [[nodiscard]] constexpr auto apply_widening(const std::array<I, 3>& v) const noexcept {
    const auto r = apply_widening(vec3<I>{v[0], v[1], v[2]});
    return std::array<typename decltype(r)::value_type, 3>{r[0], r[1], r[2]};
  }

  /// Exact equality (two poisoned values are equal).
  friend constexpr bool operator==(const signed_permutation& a, const signed_permutation& b) noexcept {
    return a.code_[0] == b.code_[0] && a.code_[1] == b.code_[1] && a.code_[2] == b.code_[2];
  }
  friend constexpr bool operator!=(const signed_permutation& a, const signed_permutation& b) noexcept {
    return !(a == b);
  }

 private:
  // a * b. Member functions call this, not *: overload resolution for * inside the class would
  // consider the hub's mixed product (rotation_cast.hpp) and instantiate representation_traits
  // <signed_permutation> before its specialisation below.
  static constexpr signed_permutation compose(const signed_permutation& a, const signed_permutation& b) noexcept {
    signed_permutation r;
    if (a.is_poisoned() || b.is_poisoned()) {
      r.code_[0] = r.code_[1] = r.code_[2] = 0;
      return r;
    }
    for (std::size_t i = 0; i < 3; ++i) r.code_[i] = static_cast<std::int8_t>(a.sign(i) * b.code_[a.source_index(i)]);
    return r;
  }

  std::int8_t code_[3] = {1, 2, 3};
};

/// signed_permutation is a source of the hub (representation.hpp): rotation_cast to every cast
/// target, try_rotation_cast (empty for a poisoned value), and the mixed product with double
/// representations. value_type double: conversions to float round once (the header comment).
/// It is not a cast target: a general rotation is not a signed permutation.
template <>
struct representation_traits<signed_permutation> {
  using value_type = double;
  static constexpr mat3<double> to_matrix(const signed_permutation& p) noexcept { return p.matrix<double>(); }
  /// The canonical quaternion, components 0, +-1/2, +-RN(sqrt(1/2)), +-1, from the integer matrix:
  /// 4 w^2 = 1 + tr M, 4 x^2 = 1 + m00 - m11 - m22 (...), signs from 4 w x = m21 - m12 (...), or,
  /// at w = 0, from 4 x y = m01 + m10 (...), the first non-zero component positive.
  static constexpr quaternion<double> to_quaternion(const signed_permutation& p) noexcept {
    if (p.is_poisoned()) return detail::access::poisoned<quaternion<double>>();
    int m[3][3] = {};
    for (std::size_t i = 0; i < 3; ++i) m[i][p.source_index(i)] = p.sign(i);
    const int w4 = 1 + m[0][0] + m[1][1] + m[2][2];
    const int x4 = 1 + m[0][0] - m[1][1] - m[2][2];
    const int y4 = 1 - m[0][0] + m[1][1] - m[2][2];
    const int z4 = 1 - m[0][0] - m[1][1] + m[2][2];
    int sx = 1, sy = 1, sz = 1;  // signs relative to the positive leading component
    if (w4 > 0) {
      sx = m[2][1] - m[1][2];
      sy = m[0][2] - m[2][0];
      sz = m[1][0] - m[0][1];
    } else if (x4 > 0) {
      sy = m[0][1] + m[1][0];
      sz = m[0][2] + m[2][0];
    } else {
      sz = m[1][2] + m[2][1];  // x = 0, y > 0 (y4 > 0 here: x4 = w4 = 0 leaves y4 + z4 = 4, y4 = z4 = 2 or z4 = 4)
    }
    const auto signed_part = [](int s, int k) {
      return s < 0 ? -detail::half_sqrt_of<double>(k) : detail::half_sqrt_of<double>(k);
    };
    return detail::access::unchecked(detail::half_sqrt_of<double>(w4), signed_part(sx, x4), signed_part(sy, y4),
                                     signed_part(sz, z4));
  }
  static constexpr bool has_non_finite(const signed_permutation& p) noexcept { return p.is_poisoned(); }
  /// P * rotation3 and rotation3 * P: this header (exact, both value types).
  template <class B>
  static constexpr bool has_own_product =
      std::disjunction_v<std::is_same<B, rotation3<float>>, std::is_same<B, rotation3<double>>>;
};

/// p' = P p for a float or double vector: selection and negation, exact (NaN for a poisoned P).
template <class T, class = std::enable_if_t<detail::is_supported_float_v<T>>>
constexpr vec3<T> operator*(const signed_permutation& p, const vec3<T>& v) noexcept {
  vec3<T> r;
  for (std::size_t i = 0; i < 3; ++i) {
    const T x = v[p.source_index(i)];
    r[i] = p.is_poisoned() ? std::numeric_limits<T>::quiet_NaN() : (p.sign(i) < 0 ? -x : x);
  }
  return r;
}

/// An integer sample has no operator*: -(-32768) does not fit, so the caller chooses
/// apply_saturating or apply_widening.
ROTKIT_DETAIL_DELETED_BEGIN
template <class I, class = std::enable_if_t<std::is_integral_v<I>>>
detail::signed_permutation_times_integer_sample_use_apply_saturating_or_apply_widening operator*(
    const signed_permutation&, const vec3<I>&) noexcept =
    ROTKIT_DETAIL_DELETED("rotkit: signed_permutation * an integer vector: use apply_saturating or apply_widening");
ROTKIT_DETAIL_DELETED_END

/// P R: the rows of R permuted and negated (exact); poisoned if either is.
template <class T>
constexpr rotation3<T> operator*(const signed_permutation& p, const rotation3<T>& r) noexcept {
  if (p.is_poisoned()) return detail::access::poisoned<rotation3<T>>();
  mat3<T> m;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const T x = r.matrix()(p.source_index(i), j);
      m(i, j) = p.sign(i) < 0 ? -x : x;
    }
  return detail::access::unchecked(m);
}
/// R P: the columns of R permuted and negated (exact); poisoned if either is.
template <class T>
constexpr rotation3<T> operator*(const rotation3<T>& r, const signed_permutation& p) noexcept {
  if (p.is_poisoned()) return detail::access::poisoned<rotation3<T>>();
  mat3<T> m;
  for (std::size_t k = 0; k < 3; ++k)  // column source_index(k) of R P is sign(k) times column k of R
    for (std::size_t i = 0; i < 3; ++i) {
      const T x = r.matrix()(i, k);
      m(i, p.source_index(k)) = p.sign(k) < 0 ? -x : x;
    }
  return detail::access::unchecked(m);
}

namespace detail {

// The 24, in lexicographic order of the codes (x', y', z' sources from neg_z = -3 to pos_z = 3).
constexpr std::array<signed_permutation, 24> enumerate_signed_permutations() noexcept {
  std::array<signed_permutation, 24> all{};
  std::size_t n = 0;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) {
        const auto sa = static_cast<signed_axis>(a), sb = static_cast<signed_axis>(b), sc = static_cast<signed_axis>(c);
        const std::optional<signed_permutation> p = signed_permutation::try_make(sa, sb, sc);
        if (p && n < all.size()) all[n++] = *p;
      }
  return all;
}

}  // namespace detail

/// The 24 proper signed permutations, in lexicographic order of their sources (x', then y', then
/// z', each from neg_z to pos_z). Checked below: 24 distinct values, closed under composition and
/// inversion, the identity among them (a group).
inline constexpr std::array<signed_permutation, 24> all_signed_permutations = detail::enumerate_signed_permutations();

namespace detail {

// A signed_permutation's position among all 7^3 triples of codes -3..3: distinct values have
// distinct keys, so membership is one table look-up and the group check below is 24^2 products.
constexpr std::size_t code_key(const signed_permutation& p) noexcept {
  const int key = ((signed_axis_code(p.source(0)) + 3) * 7 + signed_axis_code(p.source(1)) + 3) * 7 +
                  signed_axis_code(p.source(2)) + 3;  // 0 .. 342
  return static_cast<std::size_t>(key);
}
struct key_set {
  bool in[343];
};
constexpr bool is_group_of_24(const std::array<signed_permutation, 24>& all) noexcept {
  key_set s{};
  for (const signed_permutation& p : all) {
    if (p.is_poisoned() || s.in[code_key(p)]) return false;  // a poisoned value or a repeat
    s.in[code_key(p)] = true;
  }
  for (const signed_permutation& a : all) {
    if (!s.in[code_key(a.inverse())]) return false;  // closed under inversion
    for (const signed_permutation& b : all)
      if (!s.in[code_key(a * b)]) return false;  // closed under composition
  }
  return s.in[code_key(signed_permutation{})];  // the identity
}
static_assert(is_group_of_24(all_signed_permutations),
              "rotkit: all_signed_permutations must be 24 distinct rotations closed under composition");

}  // namespace detail

}  // namespace rotkit

#endif  // ROTKIT_SIGNED_PERMUTATION_HPP
