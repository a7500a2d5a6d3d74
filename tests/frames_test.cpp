// Run-time checks of frame-typed rotations (rotkit/frames.hpp) with inputs the compiler cannot
// fold: every framed result is the plain result, bit for bit (the same operations in the same
// order on the same values), and the frame algebra holds numerically (chains and inverses).
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <type_traits>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::max_abs_diff;
using rotkit_test::opaque;
using rotkit_test::same_bits;
using namespace rotkit::literals;
using rotkit::framed;
using rotkit::rotation3;
using rotkit::vec3;
using rotkit::vec_in;

struct world {};
struct body {};
struct sensor {};
struct camera {};

constexpr int samples = 5000;

}  // namespace

TEST_CASE("frames: framed composition and application are the plain ones, bit for bit",
          "[frames][REQ-FRM-1][REQ-DET-3]") {
  std::mt19937_64 gen(7070);
  std::uniform_real_distribution<double> angle(-400.0, 400.0);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  for (int i = 0; i < samples; ++i) {
    const rotkit::degrees<double> a{angle(gen)}, b{angle(gen)}, c{angle(gen)}, d{angle(gen)};
    const rotation3<double> A = rotkit::rot_z(a) * rotkit::rot_y(b);
    const rotation3<double> B = rotkit::rot_x(c) * rotkit::rot_z(d);
    const auto C = rotkit::rot_y(c);
    const vec3<double> p{coord(gen), coord(gen), coord(gen)};

    const auto R_WB = rotkit::frames<world, body>(A);
    const auto R_BS = rotkit::frames<body, sensor>(B);
    const auto R_SC = rotkit::frames<sensor, camera>(C);
    const auto p_C = rotkit::in<camera>(p);

    // composition: a chain of four frames
    const auto R_WC = R_WB * R_BS * R_SC;
    static_assert(std::is_same_v<decltype(R_WC), const framed<world, camera, rotation3<double>>>);
    REQUIRE(same_bits(R_WC.matrix(), (A * B * C).matrix()));
    REQUIRE(same_bits((R_WB * (R_BS * R_SC)).matrix(), (A * (B * C)).matrix()));
    // application, composed or step by step
    REQUIRE(same_bits((R_WC * p_C).coords(), (A * B * C) * p));
    REQUIRE(same_bits((R_WB * (R_BS * (R_SC * p_C))).coords(), A * (B * (C * p))));
    // inverse and transpose
    REQUIRE(same_bits(R_WC.inverse().matrix(), (A * B * C).inverse().matrix()));
    REQUIRE(same_bits(R_WC.transpose().matrix(), rotkit::transpose((A * B * C).matrix())));
    REQUIRE(same_bits((R_WC.inverse() * rotkit::in<world>(p)).coords(), (A * B * C).inverse() * p));
    // rows and columns are the plain ones, in the right frames
    for (std::size_t k = 0; k < 3; ++k) {
      REQUIRE(same_bits(R_WC.row(k).coords(), (A * B * C).row(k)));
      REQUIRE(same_bits(R_WC.col(k).coords(), (A * B * C).col(k)));
    }
  }
}

TEST_CASE("frames: axis rotations, 2D and float through frames, bit for bit", "[frames][REQ-FRM-1]") {
  std::mt19937 gen(99);
  std::uniform_real_distribution<float> anglef(-7.0f, 7.0f);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  for (int i = 0; i < samples; ++i) {
    // same-axis composition stays an axis rotation, framed or not
    const rotkit::radians<float> a{anglef(gen)}, b{anglef(gen)};
    const auto zz = rotkit::frames<world, body>(rotkit::rot_z(a)) * rotkit::frames<body, sensor>(rotkit::rot_z(b));
    static_assert(
        std::is_same_v<decltype(zz), const framed<world, sensor, rotkit::axis_rotation<rotkit::axis::z, float>>>);
    const auto plain_zz = rotkit::rot_z(a) * rotkit::rot_z(b);
    REQUIRE(zz.unframed() == plain_zz);
    const rotkit::vec3<float> q{anglef(gen), anglef(gen), anglef(gen)};
    REQUIRE(same_bits((zz * rotkit::in<sensor>(q)).coords(), plain_zz * q));
    // 2D
    const rotkit::radians<double> t{angle(gen)}, u{angle(gen)};
    const auto P =
        rotkit::frames<world, body>(rotkit::rotation2(t)) * rotkit::frames<body, sensor>(rotkit::rotation2(u));
    REQUIRE(same_bits(P.matrix(), (rotkit::rotation2(t) * rotkit::rotation2(u)).matrix()));
    const rotkit::vec2<double> r{angle(gen), angle(gen)};
    REQUIRE(same_bits((P * rotkit::in<sensor>(r)).coords(), (rotkit::rotation2(t) * rotkit::rotation2(u)) * r));
    // the converting constructor (axis rotation -> rotation3, same frames) keeps the matrix
    const framed<world, sensor, rotkit::rotation3<float>> general = zz;
    REQUIRE(same_bits(general.matrix(), plain_zz.matrix()));
  }
}

TEST_CASE("frames: vector arithmetic in one frame is the plain arithmetic, bit for bit", "[frames][REQ-FRM-1]") {
  std::mt19937_64 gen(31337);
  std::uniform_real_distribution<double> coord(-1e3, 1e3);
  for (int i = 0; i < samples; ++i) {
    const vec3<double> x{coord(gen), coord(gen), coord(gen)};
    const vec3<double> y{coord(gen), coord(gen), coord(gen)};
    const double s = coord(gen);
    const auto x_W = rotkit::in<world>(x), y_W = rotkit::in<world>(y);
    REQUIRE(same_bits((x_W + y_W).coords(), x + y));
    REQUIRE(same_bits((x_W - y_W).coords(), x - y));
    REQUIRE(same_bits((-x_W).coords(), -x));
    REQUIRE(same_bits((x_W * s).coords(), x * s));
    REQUIRE(same_bits((s * x_W).coords(), s * x));
    REQUIRE(same_bits(rotkit::dot(x_W, y_W), rotkit::dot(x, y)));
    REQUIRE(same_bits(rotkit::cross(x_W, y_W).coords(), rotkit::cross(x, y)));
    REQUIRE(same_bits(rotkit::norm(x_W), rotkit::norm(x)));
    auto z_W = x_W;
    z_W += y_W;
    z_W *= s;
    z_W -= x_W;
    vec3<double> z = x;
    z += y;
    z *= s;
    z -= x;
    REQUIRE(same_bits(z_W.coords(), z));
    z_W[1] = opaque(0.5);
    REQUIRE(z_W[1] == 0.5);
  }
}

TEST_CASE("frames: chains and their inverses come back to the identity", "[frames][REQ-FRM-5]") {
  std::mt19937_64 gen(424242);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  // Entries of a product of up to 6 rotations from < 1 ULP sin/cos, each 3x3 product adding at
  // most 3 roundings per entry (see docs/conventions.md): well within 64 epsilon.
  const double tol = rotkit::default_tolerance<double>;
  double worst = 0, worst_there_and_back = 0;
  for (int i = 0; i < samples; ++i) {
    const rotkit::radians<double> a{angle(gen)}, b{angle(gen)}, c{angle(gen)};
    const auto R_WB = rotkit::frames<world, body>(rotkit::rot_x(a) * rotkit::rot_y(b));
    const auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_z(c) * rotkit::rot_x(b));
    const auto R_WS = R_WB * R_BS;
    const auto I_W = R_WS * R_WS.inverse();                   // framed<world, world, ...>
    const auto I_S = R_BS.inverse() * R_WB.inverse() * R_WS;  // framed<sensor, sensor, ...>
    static_assert(std::is_same_v<decltype(I_W)::from_frame, world> && std::is_same_v<decltype(I_W)::to_frame, world>);
    static_assert(std::is_same_v<decltype(I_S)::from_frame, sensor> && std::is_same_v<decltype(I_S)::to_frame, sensor>);
    worst = std::max(worst, max_abs_diff(I_W.matrix(), rotkit::identity<double, 3>()));
    worst = std::max(worst, max_abs_diff(I_S.matrix(), rotkit::identity<double, 3>()));
    REQUIRE(rotkit::is_rotation(R_WS.matrix()));
    // sensor -> world -> sensor
    const auto p_S = rotkit::in<sensor>(vec3<double>{coord(gen), coord(gen), coord(gen)});
    const auto back = R_WS.inverse() * (R_WS * p_S);
    worst_there_and_back = std::max(worst_there_and_back, rotkit::norm(back - p_S) / rotkit::norm(p_S));
  }
  INFO("worst |R R^-1 - I| = " << worst << ", worst relative there-and-back error = " << worst_there_and_back);
  CHECK(worst <= tol);
  CHECK(worst_there_and_back <= tol);
}

TEST_CASE("frames: quarter turns stay exact through frames at run time", "[frames][REQ-FRM-5]") {
  const rotkit::degrees<double> q{opaque(90.0)};
  const auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(q));
  const auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(q));
  const auto R_SC = rotkit::frames<sensor, camera>(rotkit::rot_y(q));
  const auto c_C = rotkit::in<camera>(vec3<double>{opaque(3.0), -4, 12});
  CHECK(R_WB * R_BS * R_SC * c_C == rotkit::in<world>(vec3<double>{-3, 12, -4}));
  CHECK((R_WB * R_BS * R_SC * (R_WB * R_BS * R_SC).inverse()).unframed() == rotation3<double>{});
  CHECK(R_WB.col(0) == rotkit::in<world>(vec3<double>{0, 1, 0}));
  CHECK(R_WB.row(0) == rotkit::in<body>(vec3<double>{0, -1, 0}));
}
