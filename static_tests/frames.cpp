// Compile-time suite: frame-typed rotations and vectors (rotkit/frames.hpp).
// Chains of frames, inverses back to the identity, exact quarter turns carried through frames,
// result types, zero overhead (size, trivial copyability, constant expressions) and the
// operations that must not exist (detection idiom). The mismatches that are compile errors with a
// message are in static_tests/fail/frames_*.cpp.
// covers: REQ-FRM-1, REQ-FRM-3, REQ-FRM-5
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

#include <type_traits>
#include <utility>

namespace {
using namespace rotkit::literals;
using rotkit::framed;
using rotkit::mat3;
using rotkit::rotation3;
using rotkit::vec2;
using rotkit::vec3;
using rotkit::vec_in;
using zrot = rotkit::axis_rotation<rotkit::axis::z, double>;
using xrot = rotkit::axis_rotation<rotkit::axis::x, double>;

// Frames: user-declared empty types; a declaration alone is enough.
struct world {};
struct body {};
struct sensor {};
struct camera {};
struct declared_only;

// ---------------------------------------------------------------------------------------------
// The header's example: sensor -> body -> world, quarter turns, exact
// ---------------------------------------------------------------------------------------------
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));     // body x -> world y
constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));    // sensor y -> body z
constexpr auto R_SC = rotkit::frames<sensor, camera>(rotkit::rot_y(90_deg));  // camera z -> sensor x
constexpr auto R_WS = R_WB * R_BS;
constexpr auto v_W = R_WS * rotkit::in<sensor>(vec3<double>{0, 0, 1});
static_assert(v_W.coords() == vec3<double>{1, 0, 0});
// step by step: sensor z = (0, 0, 1)_S = (0, -1, 0)_B = (1, 0, 0)_W
static_assert(R_BS * rotkit::in<sensor>(vec3<double>{0, 0, 1}) == rotkit::in<body>(vec3<double>{0, -1, 0}));
static_assert(R_WB * rotkit::in<body>(vec3<double>{0, -1, 0}) == rotkit::in<world>(vec3<double>{1, 0, 0}));

// ---------------------------------------------------------------------------------------------
// Types: adjacent frames cancel; the rotation type is the plain product's type
// ---------------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(R_WB), const framed<world, body, zrot>>);
static_assert(std::is_same_v<decltype(R_WS), const framed<world, sensor, rotation3<double>>>);
static_assert(std::is_same_v<decltype(v_W), const vec_in<world, vec3<double>>>);
static_assert(std::is_same_v<decltype(R_WB)::to_frame, world> && std::is_same_v<decltype(R_WB)::from_frame, body>);
static_assert(std::is_same_v<decltype(R_WB)::rotation_type, zrot>);
// same axis stays an axis rotation, through frames too
static_assert(std::is_same_v<decltype(rotkit::frames<world, body>(rotkit::rot_z(30_deg)) *
                                      rotkit::frames<body, sensor>(rotkit::rot_z(60_deg))),
                             framed<world, sensor, zrot>>);
// a chain of four frames: world <- body <- sensor <- camera
constexpr auto R_WC = R_WB * R_BS * R_SC;
static_assert(std::is_same_v<decltype(R_WC), const framed<world, camera, rotation3<double>>>);
static_assert(std::is_same_v<decltype(R_WB * (R_BS * R_SC)), framed<world, camera, rotation3<double>>>);
// inverse and transpose swap the frames and keep the representation
static_assert(std::is_same_v<decltype(R_WB.inverse()), framed<body, world, zrot>>);
static_assert(std::is_same_v<decltype(R_WB.transpose()), framed<body, world, zrot>>);
static_assert(std::is_same_v<decltype(R_WC.inverse()), framed<camera, world, rotation3<double>>>);
// unframed() and matrix() give the plain rotation back, matrix() as the rotation returns it
static_assert(std::is_same_v<decltype(R_WB.unframed()), const zrot&>);
static_assert(std::is_same_v<decltype(R_WC.matrix()), const mat3<double>&>);
static_assert(std::is_same_v<decltype(R_WB.matrix()), mat3<double>>);
// vectors: the frame moves, the coordinate type is the plain product's
static_assert(std::is_same_v<decltype(R_WB * rotkit::in<body>(vec3<double>{})), vec_in<world, vec3<double>>>);
static_assert(std::is_same_v<decltype(R_WB.col(0)), vec_in<world, vec3<double>>>);
static_assert(std::is_same_v<decltype(R_WB.row(0)), vec_in<body, vec3<double>>>);
// traits
static_assert(rotkit::is_framed_v<framed<world, body, zrot>> && !rotkit::is_framed_v<zrot>);
static_assert(rotkit::is_vec_in_v<vec_in<world, vec3<double>>> && !rotkit::is_vec_in_v<vec3<double>>);
static_assert(rotkit::detail::frames_match<world, world>::value && !rotkit::detail::frames_match<world, body>::value);
// a frame need not be complete
static_assert(
    std::is_same_v<decltype(rotkit::frames<declared_only, world>(rotation3<double>{}).inverse())::to_frame, world>);

// ---------------------------------------------------------------------------------------------
// Framed composition and application are the plain ones, bit for bit
// ---------------------------------------------------------------------------------------------
constexpr auto z30 = rotkit::rot_z(30_deg);
constexpr auto x45 = rotkit::rot_x(45_deg);
constexpr auto y20 = rotkit::rot_y(-20_deg);
constexpr auto F_WB = rotkit::frames<world, body>(z30);
constexpr auto F_BS = rotkit::frames<body, sensor>(x45);
constexpr auto F_SC = rotkit::frames<sensor, camera>(y20);
constexpr vec3<double> p{0.25, -1.5, 2};
static_assert((F_WB * F_BS * F_SC).unframed() == z30 * x45 * y20);
static_assert((F_WB * F_BS * F_SC).matrix() == (z30 * x45 * y20).matrix());
static_assert((F_WB * (F_BS * F_SC)).unframed() == z30 * (x45 * y20));
static_assert((F_WB * F_BS * F_SC * rotkit::in<camera>(p)).coords() == (z30 * x45 * y20) * p);
static_assert((F_WB * (F_BS * (F_SC * rotkit::in<camera>(p)))).coords() == z30 * (x45 * (y20 * p)));
static_assert(F_WB.inverse().unframed() == z30.inverse());
static_assert((F_WB * F_BS).inverse().unframed() == (z30 * x45).inverse());
// same-axis angles add, through frames
static_assert((rotkit::frames<world, body>(rotkit::rot_z(45_deg)) * rotkit::frames<body, sensor>(rotkit::rot_z(45_deg)))
                  .unframed()
                  .cos() == 0);
// 2D
constexpr auto P_WB = rotkit::frames<world, body>(rotkit::rotation2(90_deg));
constexpr auto P_BS = rotkit::frames<body, sensor>(rotkit::rotation2(90_deg));
static_assert(std::is_same_v<decltype(P_WB * P_BS), framed<world, sensor, rotkit::rotation2<double>>>);
static_assert((P_WB * P_BS).unframed() == rotkit::rotation2(180_deg));
static_assert(P_WB * rotkit::in<body>(vec2<double>{1, 0}) == rotkit::in<world>(vec2<double>{0, 1}));
// float stays float
constexpr auto Q_WB = rotkit::frames<world, body>(rotkit::rot_y(90_degf));
static_assert(std::is_same_v<decltype(Q_WB * rotkit::in<body>(vec3<float>{0, 0, 1})), vec_in<world, vec3<float>>>);
static_assert(Q_WB * rotkit::in<body>(vec3<float>{0, 0, 1}) == rotkit::in<world>(vec3<float>{1, 0, 0}));

// ---------------------------------------------------------------------------------------------
// Inverse chains come back to the identity; quarter turns exactly
// ---------------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(R_WC * R_WC.inverse()), framed<world, world, rotation3<double>>>);
static_assert(std::is_same_v<decltype(R_WC.inverse() * R_WC), framed<camera, camera, rotation3<double>>>);
static_assert((R_WC * R_WC.inverse()).unframed() == rotation3<double>{});
static_assert((R_WC.inverse() * R_WC).unframed() == rotation3<double>{});
static_assert((R_WC * R_SC.inverse() * R_BS.inverse() * R_WB.inverse()).unframed() == rotation3<double>{});
// the inverse of a chain is the reversed chain of inverses
static_assert(R_WC.inverse() == R_SC.inverse() * R_BS.inverse() * R_WB.inverse());
static_assert(R_WC.inverse() == R_WC.transpose());
static_assert(R_WC.inverse().matrix() == rotkit::transpose(R_WC.matrix()));
// there and back: camera -> world -> camera
constexpr auto c_C = rotkit::in<camera>(vec3<double>{3, -4, 12});
static_assert(R_WC.inverse() * (R_WC * c_C) == c_C);
// by hand: rot_y(90) takes (3, -4, 12)_C to (12, -4, -3)_S (z toward x), rot_x(90) to
// (12, 3, -4)_B (y toward z), rot_z(90) to (-3, 12, -4)_W (x toward y); exactly, each step:
static_assert(R_WC * c_C == rotkit::in<world>(vec3<double>{-3, 12, -4}));
static_assert(R_SC * c_C == rotkit::in<sensor>(vec3<double>{12, -4, -3}));
static_assert(R_BS * (R_SC * c_C) == rotkit::in<body>(vec3<double>{12, 3, -4}));
static_assert(R_WB * (R_BS * (R_SC * c_C)) == rotkit::in<world>(vec3<double>{-3, 12, -4}));
// identity: the default framed value, and a frame to itself
static_assert(framed<world, world, rotation3<double>>{} * rotkit::in<world>(p) == rotkit::in<world>(p));
static_assert((R_WB * framed<body, body, zrot>{}).unframed() == R_WB.unframed());

// ---------------------------------------------------------------------------------------------
// Rows and columns: the axes of one frame expressed in the other
// ---------------------------------------------------------------------------------------------
// column j of R_WB: body's axis j in world coordinates (= R_WB * e_j)
static_assert(R_WB.col(0) == rotkit::in<world>(vec3<double>{0, 1, 0}));
static_assert(R_WB.col(0) == R_WB * rotkit::in<body>(vec3<double>{1, 0, 0}));
// row i of R_WB: world's axis i in body coordinates (the derivation's rotated frame is world)
static_assert(R_WB.row(0) == rotkit::in<body>(vec3<double>{0, -1, 0}));
static_assert(R_WB.row(1) == R_WB.inverse() * rotkit::in<world>(vec3<double>{0, 1, 0}));
static_assert(R_WC.row(2) == R_WC.inverse().col(2));
// coordinates of v in A are the dot products with A's axes expressed in B ([D6])
static_assert((F_WB * rotkit::in<body>(p))[1] == rotkit::dot(F_WB.row(1), rotkit::in<body>(p)));

// ---------------------------------------------------------------------------------------------
// Vectors in frames: the arithmetic that keeps its meaning
// ---------------------------------------------------------------------------------------------
constexpr auto a_W = rotkit::in<world>(vec3<double>{1, 2, 3});
constexpr auto b_W = rotkit::in<world>(vec3<double>{-2, 0.5, 4});
static_assert((a_W + b_W).coords() == a_W.coords() + b_W.coords());
static_assert((a_W - b_W).coords() == a_W.coords() - b_W.coords());
static_assert((-a_W).coords() == -a_W.coords() && (+a_W) == a_W);
static_assert((a_W * 2.0).coords() == a_W.coords() * 2.0 && (2 * a_W) == a_W * 2.0);
static_assert(rotkit::dot(a_W, b_W) == rotkit::dot(a_W.coords(), b_W.coords()));
static_assert(rotkit::cross(a_W, b_W).coords() == rotkit::cross(a_W.coords(), b_W.coords()));
static_assert(std::is_same_v<decltype(rotkit::cross(a_W, b_W)), vec_in<world, vec3<double>>>);
static_assert(rotkit::norm(rotkit::in<world>(vec3<double>{3, 4, 12})) == 13);
static_assert(a_W[0] == 1 && a_W[2] == 3 && a_W.size() == 3 && a_W != b_W);
static_assert(dot(a_W, a_W) == 14);  // found by argument-dependent lookup too
// rotations preserve dot products and map cross products to cross products (quarter turns: exactly)
static_assert(rotkit::dot(R_WC * c_C, (R_WC * rotkit::in<camera>(p))) == rotkit::dot(c_C, rotkit::in<camera>(p)));
static_assert(R_WC * rotkit::cross(c_C, rotkit::in<camera>(p)) ==
              rotkit::cross(R_WC * c_C, (R_WC * rotkit::in<camera>(p))));
// compound assignment and element access in constant expressions
constexpr auto mutated = [] {
  auto v = rotkit::in<body>(vec3<double>{1, 2, 3});
  v[0] = 5;
  v += rotkit::in<body>(vec3<double>{1, 1, 1});
  v -= rotkit::in<body>(vec3<double>{0, 0, 4});
  v *= 2;
  return v;
}();
static_assert(mutated == rotkit::in<body>(vec3<double>{12, 6, 0}));
static_assert(vec_in<body, vec3<double>>{} == rotkit::in<body>(vec3<double>{0, 0, 0}));

// ---------------------------------------------------------------------------------------------
// Zero overhead: same size and alignment, trivially copyable, literal types
// ---------------------------------------------------------------------------------------------
template <class T, class Plain>
constexpr bool same_footprint = sizeof(T) == sizeof(Plain) && alignof(T) == alignof(Plain) &&
                                std::is_trivially_copyable_v<T> == std::is_trivially_copyable_v<Plain> &&
                                std::is_standard_layout_v<T> && std::is_nothrow_copy_constructible_v<T>;
static_assert(same_footprint<framed<world, body, rotation3<double>>, rotation3<double>>);
static_assert(same_footprint<framed<world, body, rotation3<float>>, rotation3<float>>);
static_assert(same_footprint<framed<world, body, zrot>, zrot>);
static_assert(same_footprint<framed<world, body, rotkit::rotation2<float>>, rotkit::rotation2<float>>);
static_assert(same_footprint<vec_in<world, vec3<double>>, vec3<double>>);
static_assert(same_footprint<vec_in<world, vec2<float>>, vec2<float>>);
static_assert(sizeof(framed<world, body, rotation3<double>>) == 9 * sizeof(double));
static_assert(sizeof(framed<world, body, zrot>) == 2 * sizeof(double));
static_assert(std::is_trivially_copyable_v<framed<world, body, rotation3<double>>>);
static_assert(std::is_trivially_copyable_v<framed<world, body, zrot>>);
static_assert(std::is_trivially_copyable_v<vec_in<world, vec3<double>>>);
static_assert(std::is_trivially_destructible_v<framed<world, body, rotation3<double>>>);
// everything is noexcept
static_assert(noexcept(R_WB * R_BS) && noexcept(R_WB.inverse()) && noexcept(R_WC * R_WC.inverse()) &&
              noexcept(R_WB.matrix()));
static_assert(noexcept(R_WB * std::declval<const vec_in<body, vec3<double>>&>()) && noexcept(a_W + b_W));
static_assert(noexcept(rotkit::frames<world, body>(z30)) && noexcept(rotkit::in<world>(p)));

// ---------------------------------------------------------------------------------------------
// Conversions: only within the same frame pair, and never to or from the plain types
// ---------------------------------------------------------------------------------------------
// an axis rotation converts to rotation3 (as the plain types do), the frames stay
static_assert(std::is_convertible_v<framed<world, body, zrot>, framed<world, body, rotation3<double>>>);
static_assert(!std::is_convertible_v<framed<world, body, rotation3<double>>, framed<world, body, zrot>>);
constexpr framed<world, body, rotation3<double>> R_WB3 = R_WB;
static_assert(R_WB3.matrix() == R_WB.matrix());
// different frame pairs: neither implicit nor explicit
static_assert(!std::is_convertible_v<framed<world, body, rotation3<double>>, framed<body, world, rotation3<double>>>);
static_assert(!std::is_constructible_v<framed<body, world, rotation3<double>>, framed<world, body, rotation3<double>>>);
static_assert(
    !std::is_constructible_v<framed<world, sensor, rotation3<double>>, framed<world, body, rotation3<double>>>);
static_assert(!std::is_constructible_v<framed<world, body, rotation3<double>>, framed<world, sensor, zrot>>);
static_assert(!std::is_constructible_v<vec_in<body, vec3<double>>, vec_in<world, vec3<double>>>);
// plain -> framed only explicitly; framed -> plain never (use unframed() / coords())
static_assert(std::is_constructible_v<framed<world, body, zrot>, zrot> &&
              !std::is_convertible_v<zrot, framed<world, body, zrot>>);
static_assert(!std::is_convertible_v<framed<world, body, zrot>, zrot> &&
              !std::is_constructible_v<zrot, framed<world, body, zrot>>);
static_assert(!std::is_convertible_v<framed<world, body, zrot>, rotation3<double>>);
static_assert(std::is_constructible_v<vec_in<world, vec3<double>>, vec3<double>> &&
              !std::is_convertible_v<vec3<double>, vec_in<world, vec3<double>>>);
static_assert(!std::is_convertible_v<vec_in<world, vec3<double>>, vec3<double>>);
static_assert(!std::is_constructible_v<vec3<double>, vec_in<world, vec3<double>>>);

// ---------------------------------------------------------------------------------------------
// Detection idiom: what has no meaning does not exist (SFINAE-friendly). The frame mismatches
// of meaningful operations (R_AB * R_CD, R_AB * v_C, v_A + v_B, dot/cross across frames) are
// not probed here: they are static_assert errors by design (static_tests/fail/frames_*.cpp).
// ---------------------------------------------------------------------------------------------
template <class L, class R, class = void>
struct has_mul : std::false_type {};
template <class L, class R>
struct has_mul<L, R, std::void_t<decltype(std::declval<L>() * std::declval<R>())>> : std::true_type {};
template <class L, class R, class = void>
struct has_add : std::false_type {};
template <class L, class R>
struct has_add<L, R, std::void_t<decltype(std::declval<L>() + std::declval<R>())>> : std::true_type {};
template <class L, class R, class = void>
struct has_sub : std::false_type {};
template <class L, class R>
struct has_sub<L, R, std::void_t<decltype(std::declval<L>() - std::declval<R>())>> : std::true_type {};
template <class L, class R, class = void>
struct has_eq : std::false_type {};
template <class L, class R>
struct has_eq<L, R, std::void_t<decltype(std::declval<L>() == std::declval<R>())>> : std::true_type {};
template <class L, class R, class = void>
struct has_dot : std::false_type {};
template <class L, class R>
struct has_dot<L, R, std::void_t<decltype(rotkit::dot(std::declval<L>(), std::declval<R>()))>> : std::true_type {};
template <class L, class R, class = void>
struct has_cross : std::false_type {};
template <class L, class R>
struct has_cross<L, R, std::void_t<decltype(rotkit::cross(std::declval<L>(), std::declval<R>()))>> : std::true_type {};

using R3_WB = framed<world, body, rotation3<double>>;
using R3_BS = framed<body, sensor, rotation3<double>>;
using V_W = vec_in<world, vec3<double>>;
using V_B = vec_in<body, vec3<double>>;
using V2_W = vec_in<world, vec2<double>>;
// the positives, for contrast
static_assert(has_mul<R3_WB, R3_BS>::value && has_mul<R3_WB, V_B>::value && has_mul<V_W, double>::value &&
              has_mul<double, V_W>::value && has_add<V_W, V_W>::value && has_sub<V_W, V_W>::value &&
              has_eq<V_W, V_W>::value && has_eq<R3_WB, R3_WB>::value && has_dot<V_W, V_W>::value &&
              has_cross<V_W, V_W>::value);
// a framed rotation applies to vectors in its source frame, not to plain coordinates ...
static_assert(!has_mul<R3_WB, vec3<double>>::value);
// ... and composes with framed rotations, not with plain ones, in either order
static_assert(!has_mul<R3_WB, rotation3<double>>::value && !has_mul<rotation3<double>, R3_BS>::value);
static_assert(!has_mul<R3_WB, zrot>::value && !has_mul<xrot, R3_BS>::value);
// a plain rotation does not take a framed vector
static_assert(!has_mul<rotation3<double>, V_B>::value && !has_mul<zrot, V_B>::value);
// no row-vector products, no vector * vector, no framed rotation sums
static_assert(!has_mul<V_W, R3_WB>::value && !has_mul<V_W, V_W>::value && !has_mul<V_W, vec3<double>>::value);
static_assert(!has_add<R3_WB, R3_WB>::value && !has_sub<R3_WB, R3_WB>::value);
// no mixing framed and plain vectors, no adding scalars
static_assert(!has_add<V_W, vec3<double>>::value && !has_add<vec3<double>, V_W>::value);
static_assert(!has_sub<V_W, vec3<double>>::value && !has_add<V_W, double>::value);
static_assert(!has_dot<V_W, vec3<double>>::value && !has_dot<vec3<double>, V_W>::value);
static_assert(!has_cross<V_W, vec3<double>>::value);
// cross products are 3D only
static_assert(!has_cross<V2_W, V2_W>::value && has_dot<V2_W, V2_W>::value);
// equality only within one frame (and one frame pair)
static_assert(!has_eq<V_W, V_B>::value && !has_eq<V_W, vec3<double>>::value);
static_assert(!has_eq<R3_WB, framed<body, world, rotation3<double>>>::value &&
              !has_eq<R3_WB, rotation3<double>>::value);
// a product that the plain types do not have does not exist framed either
static_assert(!has_mul<framed<world, body, rotkit::rotation2<double>>, R3_BS>::value);
static_assert(!has_mul<framed<world, body, rotation3<double>>, framed<body, sensor, rotation3<float>>>::value);
static_assert(!has_mul<framed<world, body, zrot>, vec_in<body, vec3<float>>>::value);

}  // namespace
