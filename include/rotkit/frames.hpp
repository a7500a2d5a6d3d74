// rotkit/frames.hpp — frame-typed rotations and vectors: composing rotations of mismatched
// coordinate frames is a compile error, at zero run-time cost.
//
//   struct world {};  struct body {};  struct sensor {};        // frames: any class types
//   using namespace rotkit::literals;
//   constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));   // body -> world
//   constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));  // sensor -> body
//   constexpr auto R_WS = R_WB * R_BS;                          // framed<world, sensor, rotation3<double>>
//   constexpr auto v_W = R_WS * rotkit::in<sensor>(rotkit::vec3<double>{0, 0, 1});  // vec_in<world, ...>
//   static_assert(v_W.coords() == rotkit::vec3<double>{1, 0, 0});      // sensor z = world x
//   // R_BS * R_WB, R_WB * v_W and v_W + rotkit::in<body>(...) do not compile; the message
//   // names both frames.
//
// Notation (Drake's, docs/frames.md): framed<A, B, R> is R_AB, the rotation that takes the
// coordinates of a vector expressed in frame B to its coordinates expressed in frame A:
// v_A = R_AB * v_B. Adjacent frame names cancel: R_AB * R_BC = R_AC, R_AB * v_B = v_A, and
// R_AB.inverse() = R_BA. Row i of R_AB is the i-th axis of A expressed in B (the derivation's
// "rotated frame" is A, the original frame B); column j is the j-th axis of B expressed in A.
//
// Zero overhead: framed<A, B, R> holds exactly one R and vec_in<F, V> exactly one V, so sizes,
// trivial copyability and constexpr-ness are those of R and V, and every operation is the plain
// operation on the unwrapped values (tests/codegen checks the generated code is identical).
//
// Mismatches (R_AB * R_CD with B != C, R_AB * v_C with B != C, v_A + v_B, v_A - v_B,
// dot/cross of vectors in different frames) select an overload whose body is a static_assert on
// detail::frames_match<Expected, Actual>, so the first error names both frames. These overloads
// are deliberately viable and have a deduced return type: asking decltype() about a mismatched
// product is the same hard error, not a substitution failure. Everything else that has no
// meaning (R_AB * plain vec3, R_AB * plain rotation, v_A * v_A, v_A + plain vec, framed
// conversions between different frame pairs, conversions to and from the plain types) is simply
// absent, so detection idioms and std::is_convertible see it as absent.
//
// Frames are user-declared class types (complete or not, never cv-qualified); nothing to
// register. R is any rotkit rotation type (rotation2<T>, axis_rotation<Axis, T>, rotation3<T>,
// ...): framed<A, B, R> uses only R's matrix(), inverse(), operator* and operator==.
#ifndef ROTKIT_FRAMES_HPP
#define ROTKIT_FRAMES_HPP

#include "config.hpp"

#include <cstddef>
#include <type_traits>
#include <utility>

#include "vec.hpp"

namespace rotkit {

template <class A, class B, class R>
class framed;
template <class F, class V>
class vec_in;

/// is_framed_v<T>: T is some framed<A, B, R> (without cv or reference).
template <class T>
struct is_framed : std::false_type {};
template <class A, class B, class R>
struct is_framed<framed<A, B, R>> : std::true_type {};
template <class T>
inline constexpr bool is_framed_v = is_framed<T>::value;

/// is_vec_in_v<T>: T is some vec_in<F, V> (without cv or reference).
template <class T>
struct is_vec_in : std::false_type {};
template <class F, class V>
struct is_vec_in<vec_in<F, V>> : std::true_type {};
template <class T>
inline constexpr bool is_vec_in_v = is_vec_in<T>::value;

namespace detail {

// The condition of every frame-mismatch static_assert. Its template arguments are the frame the
// operation expected and the frame it was given, and both compilers print them: Clang in
// "static assertion failed due to requirement 'detail::frames_match<body, sensor>::value'", GCC in
// "note: 'rotkit::detail::frames_match<body, sensor>::value' evaluates to false" (and in the
// "[with ...]" of its instantiation context). value is a member of its own, not inherited from
// std::is_same, or GCC's note would name std::integral_constant<bool, false> instead.
template <class Expected, class Actual>
struct frames_match {
  static constexpr bool value = std::is_same_v<Expected, Actual>;
};

// A frame: a class type (complete or not), not cv-qualified. std::is_class has no completeness
// precondition, so `struct world;` alone is a frame.
template <class F>
inline constexpr bool is_frame_v =
    std::is_class_v<F> && !std::is_const_v<F> && !std::is_volatile_v<F> && !is_framed_v<F> && !is_vec_in_v<F>;

template <class T>
struct is_rotkit_vec : std::false_type {};
template <class T, std::size_t N>
struct is_rotkit_vec<vec<T, N>> : std::true_type {};

// What framed<A, B, R> needs of R: a non-cv class type with .matrix() and an .inverse() that
// returns an R. (A class with its own value member, like frames_match, so that GCC's note names
// it.)
template <class R, class = void>
struct has_rotation_members : std::false_type {};
template <class R>
struct has_rotation_members<
    R, std::void_t<decltype(std::declval<const R&>().matrix()), decltype(std::declval<const R&>().inverse())>>
    : std::bool_constant<std::is_class_v<R> && !std::is_const_v<R> && !std::is_volatile_v<R> &&
                         std::is_same_v<decltype(std::declval<const R&>().inverse()), R>> {};
template <class R>
struct is_rotation_like {
  static constexpr bool value = has_rotation_members<R>::value;
};

// The type of R1 * R2 (absent when there is no such product). A class, so that diagnostics show
// the resulting type rather than the decltype expression.
template <class R1, class R2, class = void>
struct product {};
template <class R1, class R2>
struct product<R1, R2, std::void_t<decltype(std::declval<const R1&>() * std::declval<const R2&>())>> {
  using type = std::remove_cv_t<decltype(std::declval<const R1&>() * std::declval<const R2&>())>;
};
template <class R1, class R2>
using product_t = typename product<R1, R2>::type;

// Tag of the rotkit-internal constructors of framed and vec_in that initialise the held value
// directly from the prvalue that a callable returns (guaranteed copy elision, no temporary). A
// framed result is thus built exactly as the plain one is, and the optimiser sees the same
// program: copying the plain result into the wrapper instead is enough for GCC 12 to emit
// different code (tests/codegen).
struct in_place_from_t {
  explicit in_place_from_t() = default;
};
inline constexpr in_place_from_t in_place_from{};

// The matrix type of R, for row()/col().
template <class R>
using matrix_t = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const R&>().matrix())>>;

}  // namespace detail

/// framed<A, B, R>: the rotation R_AB, taking coordinates expressed in frame B to coordinates
/// expressed in frame A (v_A = R_AB * v_B). Made with frames<A, B>(r).
///
/// Invariant: holds exactly one R (sizeof(framed<A, B, R>) == sizeof(R); trivially copyable
/// and usable in constant expressions when R is). The default value is R's default, the
/// identity for every rotkit rotation. Preconditions (checked): A and B are class types
/// (frames); R is a rotation type: a class with .matrix() and an .inverse() returning R.
///
///   constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
///   static_assert(std::is_same_v<decltype(R_WB.inverse()),
///                                rotkit::framed<body, world, rotkit::axis_rotation<rotkit::axis::z, double>>>);
///   static_assert((R_WB * R_WB.inverse()).unframed() == rotkit::rot_z(0_deg));  // R_WW = I, exactly
template <class A, class B, class R>
class framed {
  static_assert(
      detail::is_frame_v<A> && detail::is_frame_v<B>,
      "rotkit: framed<A, B, R>: the frames A and B must be (non-cv) class types you declare, e.g. struct world {};");
  static_assert(!is_framed_v<R>,
                "rotkit: framed<A, B, R>: R is already a framed rotation; relabelling its frames must be explicit: "
                "frames<A, B>(r.unframed())");
  static_assert(is_framed_v<R> || detail::is_rotation_like<R>::value,
                "rotkit: framed<A, B, R>: R must be a rotation type (rotation2, axis_rotation, rotation3, ...) with "
                ".matrix() and an .inverse() returning R");

 public:
  using to_frame = A;    ///< the frame results are expressed in
  using from_frame = B;  ///< the frame operands must be expressed in
  using rotation_type = R;

  /// R's default: the identity for rotkit's rotations.
  constexpr framed() = default;

  /// The rotation `rotation` read as R_AB. Explicit: a plain rotation does not silently
  /// acquire frames (nor lose them: there is no conversion back, use unframed()).
  constexpr explicit framed(const R& rotation) noexcept(std::is_nothrow_copy_constructible_v<R>) : r_(rotation) {}

  /// rotkit-internal: the rotation make() returns, initialised in place (see in_place_from_t).
  template <class Make>
  constexpr framed(detail::in_place_from_t, const Make& make) noexcept(noexcept(make())) : r_(make()) {}

  /// Same frames, another representation that converts implicitly to R (e.g. an axis_rotation
  /// to a rotation3). There is no conversion between different frame pairs.
  template <class R2, class = std::enable_if_t<!std::is_same_v<R2, R> && std::is_convertible_v<const R2&, R>>>
  // NOLINTNEXTLINE(google-explicit-constructor)
  constexpr framed(const framed<A, B, R2>& other) noexcept(std::is_nothrow_constructible_v<R, const R2&>)
      : r_(other.unframed()) {}

  /// The plain rotation, without frames.
  [[nodiscard]] constexpr const R& unframed() const noexcept { return r_; }

  /// R's matrix (returned as R returns it).
  [[nodiscard]] constexpr decltype(auto) matrix() const noexcept(noexcept(std::declval<const R&>().matrix())) {
    return r_.matrix();
  }

  /// Row i (i < dimension): the i-th axis of frame A, expressed in frame B (the derivation's
  /// rows are the axes of the rotated frame, here A).
  [[nodiscard]] constexpr auto row(std::size_t i) const noexcept(noexcept(std::declval<const R&>().matrix())) {
    return vec_in<B, decltype(std::declval<const detail::matrix_t<R>&>().row(i))>(detail::in_place_from,
                                                                                  [&] { return r_.matrix().row(i); });
  }
  /// Column j (j < dimension): the j-th axis of frame B, expressed in frame A (R_AB e_j).
  [[nodiscard]] constexpr auto col(std::size_t j) const noexcept(noexcept(std::declval<const R&>().matrix())) {
    return vec_in<A, decltype(std::declval<const detail::matrix_t<R>&>().col(j))>(detail::in_place_from,
                                                                                  [&] { return r_.matrix().col(j); });
  }

  /// R_BA = R_AB^-1, which takes coordinates in A back to B.
  [[nodiscard]] constexpr framed<B, A, R> inverse() const noexcept(noexcept(std::declval<const R&>().inverse())) {
    return framed<B, A, R>(detail::in_place_from, [&] { return r_.inverse(); });
  }
  /// The same as inverse(): the inverse of a rotation is its transpose (docs/conventions.md).
  [[nodiscard]] constexpr framed<B, A, R> transpose() const noexcept(noexcept(std::declval<const R&>().inverse())) {
    return inverse();
  }

  /// R_AB * R_BC = R_AC: the product of the plain rotations, of the plain product's type (so
  /// rot_z * rot_z stays an axis_rotation). R_BC is applied first.
  /// (The return type is framed<A, C, detail::product_t<R, R2>>, deduced so that diagnostics
  /// spell the plain product type; the overload exists only when R * R2 does.)
  template <class C, class R2, class P = detail::product_t<R, R2>>
  friend constexpr auto operator*(const framed& lhs,
                                  const framed<B, C, R2>& rhs) noexcept(noexcept(std::declval<const R&>() *
                                                                                 std::declval<const R2&>())) {
    return framed<A, C, P>(detail::in_place_from, [&] { return lhs.r_ * rhs.unframed(); });
  }

  /// R_AB * R_CD with C != B: a compile error naming B (expected) and C (given).
  template <class C, class D, class R2, class = std::enable_if_t<!detail::frames_match<B, C>::value>>
  friend constexpr auto operator*(const framed&, const framed<C, D, R2>&) noexcept {
    static_assert(detail::frames_match<B, C>::value,
                  "rotkit: frame mismatch in R_AB * R_CD: the left rotation takes coordinates expressed in frame B, "
                  "so the right one must give coordinates in B, but it gives them in frame C "
                  "(frames_match<B, C>: B = expected, C = given)");
  }

  /// R_AB * v_B = v_A: the plain product R * v, expressed in A.
  /// (Exists only when R * V does; if that product is one of R's own static_assert overloads,
  /// e.g. rotation2 * vec3, R's message is the error.)
  template <class V, class = detail::product_t<R, V>>
  friend constexpr auto operator*(const framed& lhs,
                                  const vec_in<B, V>& rhs) noexcept(noexcept(std::declval<const R&>() *
                                                                             std::declval<const V&>())) {
    using result = decltype(std::declval<const R&>() * std::declval<const V&>());
    if constexpr (std::is_void_v<result>) {
      static_cast<void>(lhs.r_ * rhs.coords());  // R refuses V with its own message (e.g. rotation2 * vec3)
    } else {
      return vec_in<A, result>(detail::in_place_from, [&] { return lhs.r_ * rhs.coords(); });
    }
  }

  /// R_AB * v_C with C != B: a compile error naming B (expected) and C (given).
  template <class C, class V, class = std::enable_if_t<!detail::frames_match<B, C>::value>>
  friend constexpr auto operator*(const framed&, const vec_in<C, V>&) noexcept {
    static_assert(detail::frames_match<B, C>::value,
                  "rotkit: frame mismatch in R_AB * v_C: the rotation takes coordinates expressed in frame B, "
                  "but the vector is expressed in frame C (frames_match<B, C>: B = expected, C = given)");
  }

  /// Equality of the plain rotations (same frames and same R only).
  friend constexpr bool operator==(const framed& lhs, const framed& rhs) noexcept(noexcept(std::declval<const R&>() ==
                                                                                           std::declval<const R&>())) {
    return lhs.r_ == rhs.r_;
  }
  friend constexpr bool operator!=(const framed& lhs, const framed& rhs) noexcept(noexcept(std::declval<const R&>() ==
                                                                                           std::declval<const R&>())) {
    return !(lhs.r_ == rhs.r_);
  }

 private:
  R r_{};
};

/// frames<A, B>(r): the rotation r read as R_AB (coordinates in B to coordinates in A).
///
///   constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));
///   static_assert(std::is_same_v<decltype(R_BS)::from_frame, sensor>);
template <class A, class B, class R>
[[nodiscard]] constexpr framed<A, B, R> frames(const R& rotation) noexcept(std::is_nothrow_copy_constructible_v<R>) {
  return framed<A, B, R>{rotation};
}

/// vec_in<F, V>: the coordinates V (a rotkit::vec<T, N>) of a vector expressed in frame F.
/// Made with in<F>(v); the plain coordinates come back with .coords().
///
/// Arithmetic that keeps its meaning: v_F + w_F, v_F - w_F, -v_F, s * v_F, v_F * s (s of the
/// value type), dot(v_F, w_F), cross(v_F, w_F) (3D), norm(v_F), element access, ==.
/// Mixing frames is a compile error naming both frames; mixing with plain vectors does not
/// exist. Invariant: holds exactly one V (same size, trivially copyable, usable in constant
/// expressions). The default value is the zero vector.
///
///   constexpr auto v = rotkit::in<world>(rotkit::vec3<double>{1, 2, 3});
///   static_assert(rotkit::dot(v, v) == 14 && (v + v)[2] == 6 && (2 * v).coords()[0] == 2);
template <class F, class V>
class vec_in {
  static_assert(detail::is_frame_v<F>,
                "rotkit: vec_in<F, V>: the frame F must be a (non-cv) class type you declare, e.g. struct world {};");
  static_assert(
      detail::is_rotkit_vec<V>::value,
      "rotkit: vec_in<F, V>: V must be a rotkit::vec<T, N> (vec2<T>, vec3<T>); in<F>(v) takes a plain vector");

 public:
  using frame = F;
  using vector_type = V;
  using value_type = typename V::value_type;
  [[nodiscard]] static constexpr std::size_t size() noexcept { return V::size(); }

  /// The zero vector.
  constexpr vec_in() noexcept = default;
  /// The coordinates, read as expressed in F. Explicit: plain coordinates do not silently
  /// acquire a frame (nor lose it: there is no conversion back, use coords()).
  constexpr explicit vec_in(const V& coordinates) noexcept : v_(coordinates) {}
  /// rotkit-internal: the coordinates make() returns, initialised in place (see in_place_from_t).
  template <class Make>
  constexpr vec_in(detail::in_place_from_t, const Make& make) noexcept(noexcept(make())) : v_(make()) {}

  /// The plain coordinates.
  [[nodiscard]] constexpr const V& coords() const noexcept { return v_; }
  /// Coordinate i (precondition i < size(); unchecked like vec).
  constexpr value_type& operator[](std::size_t i) noexcept { return v_[i]; }
  constexpr const value_type& operator[](std::size_t i) const noexcept { return v_[i]; }

  constexpr vec_in& operator+=(const vec_in& other) noexcept {
    v_ += other.v_;
    return *this;
  }
  constexpr vec_in& operator-=(const vec_in& other) noexcept {
    v_ -= other.v_;
    return *this;
  }
  constexpr vec_in& operator*=(value_type factor) noexcept {
    v_ *= factor;
    return *this;
  }

  // The operators take and return their operands as vec's operators do (the left one by value,
  // updated in place), so that the code generated is the plain code (tests/codegen).
  friend constexpr vec_in operator+(vec_in lhs, const vec_in& rhs) noexcept { return lhs += rhs; }
  friend constexpr vec_in operator-(vec_in lhs, const vec_in& rhs) noexcept { return lhs -= rhs; }
  friend constexpr vec_in operator+(const vec_in& operand) noexcept { return operand; }
  friend constexpr vec_in operator-(vec_in operand) noexcept {
    for (std::size_t i = 0; i < V::size(); ++i) operand.v_[i] = -operand.v_[i];
    return operand;
  }
  friend constexpr vec_in operator*(vec_in lhs, value_type factor) noexcept { return lhs *= factor; }
  friend constexpr vec_in operator*(value_type factor, vec_in rhs) noexcept { return rhs *= factor; }

  /// v_F + w_G and v_F - w_G with G != F: compile errors naming F and G.
  template <class G, class V2, class = std::enable_if_t<!detail::frames_match<F, G>::value>>
  friend constexpr auto operator+(const vec_in&, const vec_in<G, V2>&) noexcept {
    static_assert(
        detail::frames_match<F, G>::value,
        "rotkit: frame mismatch in v_F + w_G: the vectors are expressed in different frames F and G; "
        "rotate one into the other's frame first, e.g. v_F + R_FG * w_G (frames_match<F, G>: F = left, G = right)");
  }
  template <class G, class V2, class = std::enable_if_t<!detail::frames_match<F, G>::value>>
  friend constexpr auto operator-(const vec_in&, const vec_in<G, V2>&) noexcept {
    static_assert(
        detail::frames_match<F, G>::value,
        "rotkit: frame mismatch in v_F - w_G: the vectors are expressed in different frames F and G; "
        "rotate one into the other's frame first, e.g. v_F - R_FG * w_G (frames_match<F, G>: F = left, G = right)");
  }

  /// Exact element-wise equality (same frame and same V only).
  friend constexpr bool operator==(const vec_in& lhs, const vec_in& rhs) noexcept { return lhs.v_ == rhs.v_; }
  friend constexpr bool operator!=(const vec_in& lhs, const vec_in& rhs) noexcept { return !(lhs.v_ == rhs.v_); }

 private:
  V v_{};
};

/// in<F>(v): the plain coordinates v (a rotkit::vec<T, N>) read as expressed in frame F.
///
///   constexpr auto g_W = rotkit::in<world>(rotkit::vec3<double>{0, 0, -9.81});
///   static_assert(std::is_same_v<decltype(g_W), const rotkit::vec_in<world, rotkit::vec3<double>>>);
template <class F, class V>
[[nodiscard]] constexpr vec_in<F, V> in(const V& coordinates) noexcept {
  static_assert(!is_vec_in_v<V>,
                "rotkit: in<F>(v): v already has a frame; relabelling must be explicit: in<F>(v.coords())");
  return vec_in<F, V>{coordinates};
}

/// dot(v_F, w_F): the plain dot product (a number, the same in every frame). Same frame only.
template <class F, class V>
[[nodiscard]] constexpr typename V::value_type dot(const vec_in<F, V>& lhs, const vec_in<F, V>& rhs) noexcept {
  return dot(lhs.coords(), rhs.coords());
}
/// dot(v_F, w_G) with G != F: a compile error naming F and G.
template <class F, class V, class G, class V2, class = std::enable_if_t<!detail::frames_match<F, G>::value>>
constexpr auto dot(const vec_in<F, V>&, const vec_in<G, V2>&) noexcept {
  static_assert(detail::frames_match<F, G>::value,
                "rotkit: frame mismatch in dot(v_F, w_G): the vectors are expressed in different frames F and G; "
                "rotate one into the other's frame first (frames_match<F, G>: F = left, G = right)");
}

/// cross(v_F, w_F) = (v x w)_F, right-handed; both in the same 3D frame.
template <class F, class T>
[[nodiscard]] constexpr vec_in<F, vec3<T>> cross(const vec_in<F, vec3<T>>& lhs,
                                                 const vec_in<F, vec3<T>>& rhs) noexcept {
  return vec_in<F, vec3<T>>(detail::in_place_from, [&] { return cross(lhs.coords(), rhs.coords()); });
}
/// cross(v_F, w_G) with G != F: a compile error naming F and G.
template <class F, class V, class G, class V2, class = std::enable_if_t<!detail::frames_match<F, G>::value>>
constexpr auto cross(const vec_in<F, V>&, const vec_in<G, V2>&) noexcept {
  static_assert(detail::frames_match<F, G>::value,
                "rotkit: frame mismatch in cross(v_F, w_G): the vectors are expressed in different frames F and G; "
                "rotate one into the other's frame first (frames_match<F, G>: F = left, G = right)");
}

/// norm(v_F): the Euclidean length (the same in every frame).
template <class F, class V>
[[nodiscard]] constexpr typename V::value_type norm(const vec_in<F, V>& operand) noexcept {
  return norm(operand.coords());
}

}  // namespace rotkit

#endif  // ROTKIT_FRAMES_HPP
