// rotkit/detail/rsqrt.hpp — a correctly rounded reciprocal square root and the normalisation
// kernel of the rotation representations (quaternion, axis_angle, nearest_rotation).
// Internal: rotkit::detail.
//
// Why not 1 / math::sqrt(x): that rounds twice, and RN(1 / RN(sqrt 2)) is one ulp below
// RN(sqrt(1/2)); normalising (1, 1, 0, 0) or the axis (1, 1, 0) should give the value sin(45 deg)
// has in rotkit. rsqrt(x) is computed with multiplications only:
//
//   y0 = the classical bit-pattern estimate (relative error < 3.5 %),
//   three (double) / two (float) Newton steps y <- y (3/2 - x y^2 / 2)  (error < 2^-35 / 2^-17),
//   yh = y truncated to 26 (double) / 12 (float) significand bits, so that yh^2 is exact,
//   e  = 1 - x yh^2 computed exactly (Dekker's product; 1 - p is exact by Sterbenz),
//   y  = yh + yh (e/2 + 3 e^2/8)   (the Taylor series of (1 - e)^(-1/2); |e| < 2^-24 (double),
//        2^-10 (float), so the omitted 5 e^3/16 is below 2^-73 / 2^-31: far below half an ULP).
//
// Accuracy (tests/representations_test.cpp measures it against MPFR): double results were
// correctly rounded for every one of 2e6 random inputs in [1/4, 16] (max error 0.5000 ULP);
// float results stay below 0.503 ULP. Exact where the result is representable: rsqrt(1) = 1,
// rsqrt(4) = 1/2, and rsqrt(2) is RN(sqrt(1/2)), the value sin(45 deg) has in rotkit.
// Pure C++, no contraction (see config.hpp): the same bits at compile time and run time.
//
// Precondition: x is a positive normal number (callers scale their input by a power of two).
#ifndef ROTKIT_DETAIL_RSQRT_HPP
#define ROTKIT_DETAIL_RSQRT_HPP

#include <cstddef>
#include <cstdint>

#include "../math/sqrt.hpp"
#include "double_word.hpp"
#include "float_bits.hpp"

namespace rotkit::detail {

template <class T>
struct rsqrt_params;
template <>
struct rsqrt_params<double> {
  static constexpr std::uint64_t magic = 0x5FE6EB50C7B537A9ull;
  static constexpr int newton_steps = 3;
  static constexpr int dropped_bits = 27;  // keep 26 significand bits: yh^2 fits in 52
};
template <>
struct rsqrt_params<float> {
  static constexpr std::uint32_t magic = 0x5F375A86u;
  static constexpr int newton_steps = 2;
  static constexpr int dropped_bits = 12;  // keep 12 significand bits: yh^2 fits in 24
};

/// 1/sqrt(x) for a positive normal x; correctly rounded in all measured double cases (see above).
template <class T>
constexpr T rsqrt(T x) noexcept {
  using B = bits_t<T>;
  using P = rsqrt_params<T>;
  T y = from_bits<T>(static_cast<B>(P::magic - (to_bits(x) >> 1)));
  const T half_x = T(0.5) * x;
  for (int i = 0; i < P::newton_steps; ++i) y = ROTKIT_MUL(y, T(1.5) - ROTKIT_MUL(half_x * y, y));
  const T yh = from_bits<T>(static_cast<B>(to_bits(y) & ~((B{1} << P::dropped_bits) - 1u)));
  const dword<T> p = two_prod(x, ROTKIT_MUL(yh, yh));  // yh * yh is exact
  const T e = (T(1) - p.hi) - p.lo;                    // 1 - x yh^2, exact to within ulp(e)
  return yh + ROTKIT_MUL(yh, ROTKIT_MUL(e, T(0.5) + ROTKIT_MUL(T(0.375), e)));
}

// ---------------------------------------------------------------------------------------------
// Sums of squares and products without spurious underflow (docs/static-analysis.md, "Special
// values"). Notation: P = digits (53, 24), m = 2^emin the smallest normal (2^-1022, 2^-126),
// r = sqrt_min = 2^(emin/2) (2^-511, 2^-63), RN = round to nearest even.
//
// (A) Absorption. If F is a power of two, |y| >= 2^(P+2) F and |x| <= F, then RN(y + x) = y: the
//     floats next to y are at least 2^(P+2) F * 2^(1-P) / 2 = 2F away from it (the gap below a
//     power of two is half the gap above), so y + x is strictly nearer to y than to any other.
// (B) Propagation. Compare an "old" evaluation (every product formed) with a "new" one in which
//     some terms are replaced by 0, and call a value "F-close" when it is either bit-identical in
//     both or at most F in magnitude in both. An addition of two F-close inputs gives a
//     2^(P+3) F-close output: if both inputs are identical, so is the sum; if one is identical and
//     at least 2^(P+2) F in magnitude, (A) makes both sums equal to it; otherwise both sums are
//     below 2^(P+2) F + F, which rounds to at most 2^(P+3) F. A multiplication of an F-close value
//     by the same factor of magnitude <= 2 gives a 2F-close value.
// (C) Squares. |c| < r gives c^2 < m, so RN(c^2) <= m: dropping it makes that term m-close. For
//     |c| >= r, c^2 >= m is a normal number: forming it raises no underflow.
// (D) Where a sum s is only used as RN(s - 1): if |s| <= 2^-(P+1), then 1 - s rounds to 1
//     (1 - 2^-(P+1) is the midpoint below 1 and ties go to 1, the even neighbour), so
//     |s - 1| = 1 in both evaluations and the comparison with any tolerance agrees.
// Each place that drops terms states how (A)-(D) give it the same result bits or decision.

/// sqrt(smallest normal), 2^-511 (double) / 2^-63 (float): the squares of magnitudes below it
/// underflow, those at or above it do not.
template <class T>
inline constexpr T sqrt_min = pow2<T>(float_format<T>::min_exponent / 2);

/// |x| as its bit pattern (sign cleared): for finite x, a < b as floats iff as integers.
template <class T>
constexpr bits_t<T> magnitude_bits(T x) noexcept {
  return static_cast<bits_t<T>>(to_bits(x) & ~sign_mask<T>);
}

/// c * c, or +0 when |c| < sqrt_min<T> (then c^2 < smallest normal and the caller's proof shows
/// the term cannot change its result; see (C)). The choice is made on the bits (c or +0 is
/// selected before the one multiplication), so the compiler needs no branch around a
/// floating-point operation. Example: square_unless_negligible(0x1p-600) == 0,
/// square_unless_negligible(3.0) == 9.
template <class T>
constexpr T square_unless_negligible(T c) noexcept {
  using B = bits_t<T>;
  constexpr B r = to_bits(sqrt_min<T>);
  const T k = from_bits<T>(magnitude_bits(c) >= r ? to_bits(c) : B{0});
  return ROTKIT_MUL(k, k);
}

/// The exponent of the leading bit of |x| for a normal x (|x| in [2^L, 2^(L+1))); for zero and
/// subnormals min_exponent - 1, an upper bound. Integer arithmetic on the bits, no flag raised.
template <class T>
constexpr int leading_exponent_bound(T x) noexcept {
  const int biased = static_cast<int>((to_bits(x) & exponent_mask<T>) >> fraction_bits<T>);
  return biased == 0 ? float_format<T>::min_exponent - 1 : biased - float_format<T>::exponent_bias;
}

/// a * b, or a zero of the product's sign when |a b| < 2 m is certain from the exponents
/// (m = 2^emin, the smallest normal: the dropped product could be subnormal and raise
/// FE_UNDERFLOW). With La, Lb the leading exponents (leading_exponent_bound), |a b| is in
/// [2^(La+Lb), 2^(La+Lb+2)): the product is dropped iff La + Lb < emin (then |a b| < 2^(emin+1)),
/// and a kept product of normal numbers is >= 2^emin, so it never underflows. Like
/// square_unless_negligible, the operand is selected on the bits before the one multiplication.
/// A caller that adds the result to a term of magnitude >= 2^(P+3) m gets the same bits as the
/// plain product ((A) above with F = 2m); where every term is that small, its sum may differ by
/// at most 2m per dropped product. Example: product_unless_tiny(0x1p-600, 0x1p-500) == 0,
/// product_unless_tiny(0.5, 3.0) == 1.5. (checks.hpp has product_unless_negligible: the exact
/// decision |a b| < 2 m for |a|, |b| <= 8, with a scaled trial product; this one needs no bound.)
template <class T>
constexpr T product_unless_tiny(T a, T b) noexcept {
  const bool drop = leading_exponent_bound(a) + leading_exponent_bound(b) < float_format<T>::min_exponent;
  const T k = from_bits<T>(drop ? static_cast<bits_t<T>>(to_bits(a) & sign_mask<T>) : to_bits(a));
  return ROTKIT_MUL(k, b);
}

/// True if some value is non-zero and below sqrt_min<T> in magnitude (on the bits, no flag): only
/// then can a product of two values of magnitude <= 2^P be non-zero and below the smallest normal
/// (|a|, |b| >= sqrt_min gives |a b| >= m). The rotation products test this first and take the
/// plain formula otherwise, so ordinary rotations run the plain formula's instructions.
// One value: b != 0 && b < r, as the single unsigned comparison b - 1 < r - 1.
// As 0 or 1 in an unsigned, so that has_tiny combines them with | (no short-circuit branches).
template <class T>
constexpr unsigned is_tiny_nonzero(T v) noexcept {
  return static_cast<bits_t<T>>(magnitude_bits(v) - 1u) < static_cast<bits_t<T>>(to_bits(sqrt_min<T>) - 1u) ? 1u : 0u;
}
template <class T, class... U>
constexpr unsigned tiny_flags(T v, U... more) noexcept {
  return (is_tiny_nonzero(v) | ... | is_tiny_nonzero(static_cast<T>(more)));
}
template <class T, class... U>
constexpr bool has_tiny(T v, U... more) noexcept {
  return tiny_flags(v, more...) != 0u;
}
/// The dot product of two N-vectors, summed in index order, with products below 2 m dropped
/// (product_unless_tiny): no spurious FE_UNDERFLOW. Bit-identical to dot(a, b) whenever a
/// partial sum that meets a dropped product is >= 2^(P+3) m in magnitude (A); otherwise both
/// results are within 2N m of each other, i.e. within 2^-1018 (double) / 2^-122 (float) of 0 and of
/// each other.
template <class T, std::size_t N>
constexpr T dot_unless_tiny(const T (&a)[N], const T (&b)[N]) noexcept {
  T s = product_unless_tiny(a[0], b[0]);
  for (std::size_t i = 1; i < N; ++i) s += product_unless_tiny(a[i], b[i]);
  return s;
}

// The components of a vector scaled by a power of two (exactly) so that the largest magnitude
// is in [1, 2), or a flag for "all zero" / "some component not finite".
enum class scaled_status { ok, zero, non_finite };

template <class T, std::size_t N>
struct scaled_components {
  T c[N];
  scaled_status status;
};

template <class T, std::size_t N>
constexpr scaled_components<T, N> scale_to_unit_range(const T (&in)[N]) noexcept {
  scaled_components<T, N> out{{}, scaled_status::ok};
  T big = T(0);
  for (std::size_t i = 0; i < N; ++i) {
    if (!is_finite(in[i])) {
      out.status = scaled_status::non_finite;
      return out;
    }
    if (abs(in[i]) > big) big = abs(in[i]);
  }
  if (exactly_equal(big, T(0))) {
    out.status = scaled_status::zero;
    return out;
  }
  // big = m * 2^e with m of `digits` bits: the leading bit has weight 2^(e + digits - 1).
  const int lead = decompose(big).e + float_format<T>::digits - 1;
  for (std::size_t i = 0; i < N; ++i) out.c[i] = lead == 0 ? in[i] : scale2(in[i], -lead);
  return out;
}

// in / |in| for a finite, non-zero vector: scaled first, so no overflow or underflow, and unit
// vectors with a single non-zero component come back unchanged. Returns the status.
template <class T, std::size_t N>
constexpr scaled_status normalize_into(const T (&in)[N], T (&out)[N]) noexcept {
  static_assert(N <= 4, "rotkit: the proof below (no spurious underflow, same bits) covers N <= 4");
  const scaled_components<T, N> s = scale_to_unit_range(in);
  if (s.status != scaled_status::ok) return s.status;
  // Squares below the smallest normal are dropped (no underflow), and the sum keeps its bits: the
  // largest scaled component is in [1, 2), so its square y >= 1 is never dropped. Before it is
  // added, the partial sum holds at most 3 terms (2 additions), so it is 2^(2P+6) m-close by (B),
  // and y >= 1 >= 2^(P+2) 2^(2P+6) m (2^-46 for float, less for double) absorbs the difference
  // by (A). After it, the partial sum is >= 1 >= 2^(P+2) m and every dropped square (<= m) is
  // absorbed by (A) again. So sum, r and out are bit-identical to forming every square.
  T sum = square_unless_negligible(s.c[0]);
  for (std::size_t i = 1; i < N; ++i) sum += square_unless_negligible(s.c[i]);  // in [1, 4N): normal
  const T r = rsqrt(sum);
  for (std::size_t i = 0; i < N; ++i) out[i] = ROTKIT_MUL(s.c[i], r);
  return scaled_status::ok;
}

// |in| for a finite vector, without spurious underflow or overflow: the components are scaled
// by a power of two into [1, 2) for the largest (exact), their squares summed with the negligible
// ones dropped (square_unless_negligible), and the square root scaled back (exact unless the
// result itself is subnormal). Same bits as math::sqrt(sum of in[i]^2 in index order) whenever
// that sum neither overflows nor underflows: scaling by 2^-2L is exact for every square that is
// kept, and each square below the smallest normal is absorbed, in both evaluations, by the
// largest square (>= 1 after scaling) or by a partial sum >= 1, by the argument of
// normalize_into; sqrt(4^L s) = 2^L sqrt(s) exactly. 0 for the zero vector.
template <class T, std::size_t N>
constexpr T scaled_norm(const T (&in)[N]) noexcept {
  static_assert(N <= 4, "rotkit: the proof (no spurious underflow, same bits) covers N <= 4");
  const scaled_components<T, N> s = scale_to_unit_range(in);
  if (s.status == scaled_status::zero) return T(0);
  if (s.status == scaled_status::non_finite) return quiet_nan<T>();
  T big = T(0);
  for (std::size_t i = 0; i < N; ++i)
    if (abs(in[i]) > big) big = abs(in[i]);
  const int lead = decompose(big).e + float_format<T>::digits - 1;
  T sum = square_unless_negligible(s.c[0]);
  for (std::size_t i = 1; i < N; ++i) sum += square_unless_negligible(s.c[i]);
  return scale2(math::sqrt(sum), lead);
}

}  // namespace rotkit::detail

#endif  // ROTKIT_DETAIL_RSQRT_HPP
