// Compile-time suite: the API rules of docs/conventions.md ("API rules") on every rotation type.
// covers: REQ-API-21
#include <rotkit/rotkit.hpp>

#include <optional>
#include <type_traits>
#include <utility>

namespace {
using namespace rotkit::literals;
using rotkit::axis_angle;
using rotkit::axis_rotation;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation2;
using rotkit::rotation3;
using rotkit::vec3;
namespace axis = rotkit::axis;
using ypr = rotkit::yaw_pitch_roll<double, rotkit::degree>;
using zxz = rotkit::euler<axis::z, axis::x, axis::z, rotkit::extrinsic, float>;
struct world {};
struct body {};
using framed3 = rotkit::framed<world, body, rotation3<double>>;

// ---------------------------------------------------------------------------------------------
// Rule 3: every rotation type derives from rotation_base and has the same members
// ---------------------------------------------------------------------------------------------
template <class R, class = void>
struct has_members : std::false_type {};
template <class R>
struct has_members<
    R, std::void_t<decltype(std::declval<const R&>().matrix()), decltype(std::declval<const R&>().inverse()),
                   decltype(std::declval<const R&>().transpose()), decltype(std::declval<const R&>().row(0)),
                   decltype(std::declval<const R&>().col(0)),
                   decltype(std::declval<const R&>() == std::declval<const R&>()),
                   decltype(std::declval<const R&>() != std::declval<const R&>())>>
    : std::bool_constant<std::is_base_of_v<rotkit::rotation_base<R>, R> &&
                         std::is_same_v<decltype(std::declval<const R&>().transpose()),
                                        decltype(std::declval<const R&>().inverse())>> {};

template <class... R>
constexpr bool all_have_members(rotkit::type_list<R...>) {
  return (has_members<R>::value && ...);
}
static_assert(all_have_members(rotkit::rotation_types<double>{}) &&
              all_have_members(rotkit::rotation_types<float, rotkit::turn>{}));
static_assert(has_members<rotation2<double>>::value && has_members<rotation2<float>>::value);
// the seventh rotation type, rotation_vector, is one of rotation_types (checked above) and has them
static_assert(has_members<rotkit::rotation_vector<float>>::value &&
              has_members<rotkit::rotation_vector<double>>::value);
// framed is a wrapper, not a rotation type (it forwards to the rotation it holds)
static_assert(!std::is_base_of_v<rotkit::rotation_base<framed3>, framed3>);
// no size cost: the base is empty
static_assert(sizeof(rotation3<double>) == 9 * sizeof(double) && sizeof(quaternion<float>) == 4 * sizeof(float) &&
              sizeof(ypr) == 3 * sizeof(double) && sizeof(axis_angle<double>) == 4 * sizeof(double) &&
              sizeof(rotkit::rotation_vector<float>) == 3 * sizeof(float));

// row(i), col(i) are those of matrix(); transpose() is inverse(); != is !(==)
template <class R>
constexpr bool rows_cols_transpose(const R& r) {
  const auto m = r.matrix();
  bool ok = r.transpose() == r.inverse() && !(r != r) && r == r;
  for (std::size_t i = 0; i < m.rows(); ++i) ok = ok && r.row(i) == m.row(i) && r.col(i) == m.col(i);
  return ok;
}
constexpr auto R3 = rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg);
static_assert(rows_cols_transpose(R3) && rows_cols_transpose(rotkit::rot_y(30_deg)) &&
              rows_cols_transpose(rotation2<float>{10_degf}));
static_assert(rows_cols_transpose(rotkit::rotation_cast<quaternion<double>>(R3)));
static_assert(rows_cols_transpose(rotkit::rotation_cast<axis_angle<double, rotkit::degree>>(R3)));
static_assert(rows_cols_transpose(ypr{10_deg, 20_deg, 30_deg}) && rows_cols_transpose(zxz{1_radf, 2_radf, 3_radf}));
static_assert(rows_cols_transpose(rotkit::rotation_vector<double>{vec3<double>{0.5, -1, 2}}));
// the transpose of the matrix, exactly, where inverse() is exact in matrix form
static_assert(R3.transpose().matrix() == rotkit::transpose(R3.matrix()));
static_assert(rotkit::rot_x(30_deg).transpose().matrix() == rotkit::transpose(rotkit::rot_x(30_deg).matrix()));
static_assert(rotation2<double>{30_deg}.transpose().matrix() == rotkit::transpose(rotation2<double>{30_deg}.matrix()));
static_assert(quaternion<double>{0.5, 0.5, 0.5, 0.5}.transpose().matrix() ==
              rotkit::transpose(quaternion<double>{0.5, 0.5, 0.5, 0.5}.matrix()));
// == compares stored values; same_rotation compares rotations (one definition for every pair)
constexpr quaternion<double> q{0.5, 0.5, 0.5, 0.5};
static_assert(q != -q && rotkit::same_rotation(q, -q) && rotkit::same_rotation(q, -q, 0.0));
static_assert(rotkit::same_rotation(rotkit::rot_z(90_deg), rotkit::rotation_cast<ypr>(rotkit::rot_z(90_deg))));
static_assert(rotkit::same_rotation(axis_angle<double>{vec3<double>{0, 0, 1}, 1_rad},
                                    axis_angle<double>{vec3<double>{0, 0, -1}, -1_rad}));

// ---------------------------------------------------------------------------------------------
// Rule 1: each checked constructor has a try_make with the same arguments
// ---------------------------------------------------------------------------------------------
template <class R, class... A>
constexpr bool try_make_agrees(const A&... args) {
  const std::optional<R> t = R::try_make(args...);
  return t.has_value() && *t == R{args...};
}
static_assert(try_make_agrees<rotation2<double>>(30_deg) && try_make_agrees<axis_rotation<axis::y, float>>(0.25_turnf));
static_assert(try_make_agrees<rotation3<double>>(R3.matrix()) && try_make_agrees<rotation3<double>>(R3.matrix(), 1e-9));
static_assert(try_make_agrees<quaternion<double>>(0.5, 0.5, 0.5, 0.5));
static_assert(try_make_agrees<axis_angle<double, rotkit::degree>>(vec3<double>{0, 0, 2}, 90_deg));
static_assert(try_make_agrees<ypr>(10_deg, 20_deg, 30_deg));
static_assert(try_make_agrees<rotkit::rotation_vector<double>>(vec3<double>{0, 0, 0}) &&
              try_make_agrees<rotkit::rotation_vector<float>>(vec3<float>{1, 2, 3}));
constexpr double inf = std::numeric_limits<double>::infinity();
static_assert(!rotation2<double>::try_make(rotkit::radians<double>{inf}));
static_assert(!axis_rotation<axis::x, double>::try_make(rotkit::degrees<double>{-inf}));
static_assert(!rotation3<double>::try_make(mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}));
static_assert(!rotation3<double>::try_make(R3.matrix() * 1.001) &&
              rotation3<double>::try_make(R3.matrix() * 1.001, 0.01));
static_assert(!quaternion<double>::try_make(1, 1, 0, 0) && !ypr::try_make(rotkit::degrees<double>{inf}, 0_deg, 0_deg));
static_assert(!rotkit::rotation_vector<double>::try_make(vec3<double>{0, -inf, 0}));
// named factories from another kind of input: from_X with try_from_X
static_assert(rotation3<double>::try_from_rows({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}) ==
              std::optional<rotation3<double>>{rotation3<double>::from_rows({0, 1, 0}, {-1, 0, 0}, {0, 0, 1})});
static_assert(!rotation3<double>::try_from_rows({0, 1, 0}, {1, 0, 0}, {0, 0, 1}));  // left-handed
static_assert(quaternion<double>::try_from_unnormalized(2, 0, 0, 0) ==
              quaternion<double>::from_unnormalized(2, 0, 0, 0));
// the plane rotations are made the same way: the angle in the constructor
static_assert(std::is_constructible_v<rotkit::fixed_rotation2<rotkit::q15>, rotkit::turns<double>> &&
              !std::is_convertible_v<rotkit::turns<double>, rotkit::fixed_rotation2<rotkit::q15>>);
static_assert(std::is_constructible_v<rotation2<double>, rotkit::turns<double>> &&
              !std::is_convertible_v<rotkit::turns<double>, rotation2<double>>);
static_assert(rotkit::fixed_rotation2<rotkit::q15>{0.25_turn}.sin() == rotkit::q15::max());

// ---------------------------------------------------------------------------------------------
// Rule 4: one name, one meaning; every public trait is_X_v has its class template is_X
// ---------------------------------------------------------------------------------------------
static_assert((370_deg).wrapped() == 10_deg);  // angle: wrap
static_assert(rotkit::rot_z(90_deg).normalized() == rotkit::rot_z(90_deg) &&
              q.normalized() == q);  // rotations: renormalise
static_assert(rotkit::lut::try_sin_entry<rotkit::q15>(rotkit::lut::full_turn, 1024, 256)->raw() == 32767);
static_assert(!rotkit::lut::try_cos_entry<float>(rotkit::lut::full_turn, 0, 0));
template <template <class> class Trait, class Yes, class No>
constexpr bool trait_pair(bool v_yes, bool v_no) {
  return Trait<Yes>::value && !Trait<No>::value && v_yes && !v_no;
}
static_assert(trait_pair<rotkit::is_angle, rotkit::degrees<float>, double>(rotkit::is_angle_v<rotkit::degrees<float>>,
                                                                           rotkit::is_angle_v<double>));
static_assert(trait_pair<rotkit::is_axis, axis::y, int>(rotkit::is_axis_v<axis::y>, rotkit::is_axis_v<int>));
static_assert(trait_pair<rotkit::is_euler_order, rotkit::extrinsic, axis::x>(
    rotkit::is_euler_order_v<rotkit::extrinsic>, rotkit::is_euler_order_v<axis::x>));
static_assert(trait_pair<rotkit::is_euler, ypr, rotation3<double>>(rotkit::is_euler_v<ypr>,
                                                                   rotkit::is_euler_v<rotation3<double>>));
static_assert(trait_pair<rotkit::is_fixed, rotkit::q31, float>(rotkit::is_fixed_v<rotkit::q31>,
                                                               rotkit::is_fixed_v<float>));
static_assert(rotkit::is_rotation_type<quaternion<float>>::value && rotkit::is_rotation_type_v<zxz> &&
              !rotkit::is_rotation_type_v<rotation2<double>> && !rotkit::is_rotation_type_v<mat3<double>>);
static_assert(trait_pair<rotkit::is_framed, framed3, rotation3<double>>(rotkit::is_framed_v<framed3>,
                                                                        rotkit::is_framed_v<rotation3<double>>));
static_assert(trait_pair<rotkit::is_representation, quaternion<float>, rotation2<double>>(
    rotkit::is_representation_v<quaternion<float>>, rotkit::is_representation_v<rotation2<double>>));
static_assert(trait_pair<rotkit::is_cast_target, ypr, rotkit::axis_rotation<axis::x, double>>(
    rotkit::is_cast_target_v<ypr>, rotkit::is_cast_target_v<rotkit::axis_rotation<axis::x, double>>));
static_assert(rotkit::is_representation_v<rotkit::axis_rotation<axis::z, float>> &&
              !rotkit::is_representation_v<mat3<double>>);
}  // namespace
