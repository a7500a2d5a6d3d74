// Compile-time proof of every equation of the derivation ("Deriving 2D and 3D Rotations",
// K. E. Hoff III, 2000; docs/derivation.md maps each equation [Dn] to the block below).
// Compile-only: every check is a namespace-scope static_assert, so if this file compiles, the
// compiler has proven the statements for the angles used.
// covers: REQ-DET-5
#include <rotkit/rotkit.hpp>

#include "test_tools.h"

namespace {
using rotkit_test::near;
using namespace rotkit::literals;
using rotkit::mat2;
using rotkit::mat3;
using rotkit::vec2;
using rotkit::vec3;

// The tolerance of every near() below: 4 epsilon, absolute.
constexpr double tol = 4 * std::numeric_limits<double>::epsilon();

// Angles that are not quarter turns, in several units: the equations hold for each.
constexpr rotkit::degrees<double> t1 = 30_deg;
constexpr rotkit::radians<double> t2 = 1.25_rad;
constexpr rotkit::turns<double> t3 = -0.3_turn;
constexpr double c1 = rotkit::cos(t1), s1 = rotkit::sin(t1);
constexpr double c2 = rotkit::cos(t2), s2 = rotkit::sin(t2);
constexpr double c3 = rotkit::cos(t3), s3 = rotkit::sin(t3);

// ---------------------------------------------------------------------------------------------
// [D1] 2D: p' = [cos t  -sin t; sin t  cos t] p, positive = counter-clockwise
// covers: REQ-DER-1
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::rotation2(t1).matrix() == mat2<double>{c1, -s1, s1, c1});
static_assert(rotkit::rotation2(t2).matrix() == mat2<double>{c2, -s2, s2, c2});
static_assert(rotkit::rotation2(t3).matrix() == mat2<double>{c3, -s3, s3, c3});
// counter-clockwise: a quarter turn takes x to y and y to -x, exactly
static_assert(rotkit::rotation2(90_deg) * vec2<double>{1, 0} == vec2<double>{0, 1});
static_assert(rotkit::rotation2(90_deg) * vec2<double>{0, 1} == vec2<double>{-1, 0});
static_assert(rotkit::rotation2(90_deg).matrix() == mat2<double>{0, -1, 1, 0});
static_assert(rotkit::rotation2(0.25_turn).matrix() == mat2<double>{0, -1, 1, 0});
static_assert(rotkit::rotation2(100_grad).matrix() == mat2<double>{0, -1, 1, 0});
// a small positive angle moves (1, 0) to positive y
static_assert((rotkit::rotation2(1_deg) * vec2<double>{1, 0})[1] > 0);

// ---------------------------------------------------------------------------------------------
// [D2] p' = (p . x', p . y') with x' = (cos t, -sin t), y' = (sin t, cos t): the rows
// covers: REQ-DER-2
// ---------------------------------------------------------------------------------------------
constexpr vec2<double> p2{3, -2};
static_assert(rotkit::rotation2(t1).row(0) == vec2<double>{c1, -s1});
static_assert(rotkit::rotation2(t1).row(1) == vec2<double>{s1, c1});
static_assert(rotkit::rotation2(t1) * p2 == vec2<double>{rotkit::dot(p2, rotkit::rotation2(t1).row(0)),
                                                         rotkit::dot(p2, rotkit::rotation2(t1).row(1))});
static_assert(rotkit::rotation2(t2) * p2 == vec2<double>{rotkit::dot(p2, rotkit::rotation2(t2).row(0)),
                                                         rotkit::dot(p2, rotkit::rotation2(t2).row(1))});
// rotating p by t = expressing p in the frame rotated by -t
static_assert(near(rotkit::rotation2(t1) * p2,
                   vec2<double>{rotkit::dot(p2, rotkit::rotation2(-t1) * vec2<double>{1, 0}),
                                rotkit::dot(p2, rotkit::rotation2(-t1) * vec2<double>{0, 1})},
                   tol));

// ---------------------------------------------------------------------------------------------
// [D3] Z axis: [cos -sin 0; sin cos 0; 0 0 1]; right-hand rule: x toward y
// covers: REQ-DER-3
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::rot_z(t1).matrix() == mat3<double>{c1, -s1, 0, s1, c1, 0, 0, 0, 1});
static_assert(rotkit::rot_z(t2).matrix() == mat3<double>{c2, -s2, 0, s2, c2, 0, 0, 0, 1});
static_assert(rotkit::rot_z(90_deg).matrix() == mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
static_assert(rotkit::rot_z(90_deg) * vec3<double>{1, 0, 0} == vec3<double>{0, 1, 0});
static_assert(rotkit::rot_z(90_deg) * vec3<double>{0, 1, 0} == vec3<double>{-1, 0, 0});
// z' = (0, 0, 1): the z coordinate is unaffected
static_assert(rotkit::rot_z(t2).row(2) == vec3<double>{0, 0, 1});
static_assert((rotkit::rot_z(t2) * vec3<double>{1, 2, 3})[2] == 3);

// ---------------------------------------------------------------------------------------------
// [D4] X axis: [1 0 0; 0 cos -sin; 0 sin cos]; right-hand rule: y toward z
// covers: REQ-DER-4
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::rot_x(t1).matrix() == mat3<double>{1, 0, 0, 0, c1, -s1, 0, s1, c1});
static_assert(rotkit::rot_x(t3).matrix() == mat3<double>{1, 0, 0, 0, c3, -s3, 0, s3, c3});
static_assert(rotkit::rot_x(90_deg).matrix() == mat3<double>{1, 0, 0, 0, 0, -1, 0, 1, 0});
static_assert(rotkit::rot_x(90_deg) * vec3<double>{0, 1, 0} == vec3<double>{0, 0, 1});
static_assert(rotkit::rot_x(90_deg) * vec3<double>{0, 0, 1} == vec3<double>{0, -1, 0});
static_assert(rotkit::rot_x(t2).row(0) == vec3<double>{1, 0, 0});  // x' = (1, 0, 0)
static_assert((rotkit::rot_x(t2) * vec3<double>{1, 2, 3})[0] == 1);

// ---------------------------------------------------------------------------------------------
// [D5] Y axis: [cos 0 sin; 0 1 0; -sin 0 cos]; right-hand rule: z toward x (the "swapped" one)
// covers: REQ-DER-5
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::rot_y(t1).matrix() == mat3<double>{c1, 0, s1, 0, 1, 0, -s1, 0, c1});
static_assert(rotkit::rot_y(t2).matrix() == mat3<double>{c2, 0, s2, 0, 1, 0, -s2, 0, c2});
static_assert(rotkit::rot_y(90_deg).matrix() == mat3<double>{0, 0, 1, 0, 1, 0, -1, 0, 0});
static_assert(rotkit::rot_y(90_deg) * vec3<double>{0, 0, 1} == vec3<double>{1, 0, 0});
static_assert(rotkit::rot_y(90_deg) * vec3<double>{1, 0, 0} == vec3<double>{0, 0, -1});
static_assert(rotkit::rot_y(t2).row(1) == vec3<double>{0, 1, 0});  // y' = (0, 1, 0)
static_assert((rotkit::rot_y(t2) * vec3<double>{1, 2, 3})[1] == 2);
// the right-hand rule as a cross product: rotating "first" a quarter turn gives "second"
static_assert(rotkit::cross(vec3<double>{1, 0, 0}, vec3<double>{0, 1, 0}) == vec3<double>{0, 0, 1});
static_assert(rotkit::cross(vec3<double>{0, 1, 0}, vec3<double>{0, 0, 1}) == vec3<double>{1, 0, 0});
static_assert(rotkit::cross(vec3<double>{0, 0, 1}, vec3<double>{1, 0, 0}) == vec3<double>{0, 1, 0});

// ---------------------------------------------------------------------------------------------
// [D6] p' = (p . x', p . y', p . z'): applying a rotation = dotting with its rows
// covers: REQ-DER-6
// ---------------------------------------------------------------------------------------------
constexpr vec3<double> p3{0.5, -2, 3};
constexpr auto G = rotkit::rot_z(t1) * rotkit::rot_x(t2) * rotkit::rot_y(t3);  // general rotation3
static_assert(std::is_same_v<std::remove_const_t<decltype(G)>, rotkit::rotation3<double>>);
static_assert(G * p3 == vec3<double>{rotkit::dot(p3, G.row(0)), rotkit::dot(p3, G.row(1)), rotkit::dot(p3, G.row(2))});
static_assert(rotkit::rot_y(t1) * p3 == vec3<double>{rotkit::dot(p3, rotkit::rot_y(t1).row(0)),
                                                     rotkit::dot(p3, rotkit::rot_y(t1).row(1)),
                                                     rotkit::dot(p3, rotkit::rot_y(t1).row(2))});
// the axis rotation's 4-multiplication apply equals the full matrix product
static_assert(rotkit::rot_x(t2) * p3 == rotkit::rot_x(t2).matrix() * p3);
static_assert(rotkit::rot_y(t2) * p3 == rotkit::rot_y(t2).matrix() * p3);
static_assert(rotkit::rot_z(t2) * p3 == rotkit::rot_z(t2).matrix() * p3);

// ---------------------------------------------------------------------------------------------
// [D7] Rows are the axes of the rotated frame; the matrix is orthonormal (unit, orthogonal rows)
// covers: REQ-DER-7
// ---------------------------------------------------------------------------------------------
static_assert(rotkit::is_orthonormal(G.matrix()) && rotkit::is_rotation(G.matrix()));
static_assert(near(rotkit::dot(G.row(0), G.row(0)), 1, tol) && near(rotkit::dot(G.row(1), G.row(1)), 1, tol) &&
              near(rotkit::dot(G.row(2), G.row(2)), 1, tol));
static_assert(near(rotkit::dot(G.row(0), G.row(1)), 0, tol) && near(rotkit::dot(G.row(1), G.row(2)), 0, tol) &&
              near(rotkit::dot(G.row(0), G.row(2)), 0, tol));
// the rows form a right-handed frame: x' x y' = z'
static_assert(near(rotkit::cross(G.row(0), G.row(1)), G.row(2), tol));
// building a rotation from a rotated frame's axes gives that frame back as rows
static_assert(rotkit::rotation3<double>::from_rows(G.row(0), G.row(1), G.row(2)) == G);
static_assert(rotkit::rotation3<double>::from_rows({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}).matrix() ==
              rotkit::rot_z(-90_deg).matrix());
// the rows are the original axes carried by the inverse rotation: row i = R^T e_i
static_assert(G.row(0) == G.inverse() * vec3<double>{1, 0, 0} ||
              near(G.row(0), G.inverse() * vec3<double>{1, 0, 0}, tol));
static_assert(near(G.row(2), G.inverse() * vec3<double>{0, 0, 1}, tol));
// and the columns are the images of the axes: col i = R e_i
static_assert(near(G.col(1), (G * vec3<double>{0, 1, 0}), tol));
static_assert(rotkit::is_rotation(rotkit::rotation2(t2).matrix()));
static_assert(rotkit::is_rotation(rotkit::rot_y(t3).matrix()));

// ---------------------------------------------------------------------------------------------
// [D8] The inverse rotation is the transpose
// covers: REQ-DER-8
// ---------------------------------------------------------------------------------------------
static_assert(G.inverse().matrix() == rotkit::transpose(G.matrix()));
static_assert(G.transpose() == G.inverse());
static_assert(near((G * G.inverse()).matrix(), rotkit::identity<double, 3>(), tol));
static_assert(near((G.inverse() * G).matrix(), rotkit::identity<double, 3>(), tol));
static_assert(rotkit::rot_x(t1).inverse().matrix() == rotkit::transpose(rotkit::rot_x(t1).matrix()));
static_assert(rotkit::rot_y(t1).inverse().matrix() == rotkit::transpose(rotkit::rot_y(t1).matrix()));
static_assert(rotkit::rot_z(t1).inverse().matrix() == rotkit::transpose(rotkit::rot_z(t1).matrix()));
static_assert(rotkit::rotation2(t1).inverse().matrix() == rotkit::transpose(rotkit::rotation2(t1).matrix()));
// inverse = rotation by the opposite angle (exactly, since sin is odd and cos even)
static_assert(rotkit::rot_y(t2).inverse() == rotkit::rot_y(-t2));
static_assert(rotkit::rotation2(t3).inverse() == rotkit::rotation2(-t3));
// quarter turns: exact, R R^T = I with no rounding at all
static_assert(rotkit::rot_z(90_deg).matrix() * rotkit::transpose(rotkit::rot_z(90_deg).matrix()) ==
              rotkit::identity<double, 3>());
static_assert((rotkit::rot_x(90_deg) * rotkit::rot_y(90_deg) * rotkit::rot_z(90_deg)).inverse() *
                  (rotkit::rot_x(90_deg) * rotkit::rot_y(90_deg) * rotkit::rot_z(90_deg)) ==
              rotkit::rotation3<double>{});

}  // namespace
