// tests/fe_flags_test.cpp — floating-point exceptions of every operation family on ordinary
// rotations (random, by tiny angles, drifted matrices) and on poisoned input, checked with
// feclearexcept / fetestexcept around each operation. The special values of each public
// function are in special_values_test.cpp; this file covers the rotation operations themselves.
//
// The documented policy (docs/safety.md, section 4; docs/static-analysis.md, "Special values"):
//   * valid input: no FE_INVALID, FE_DIVBYZERO or FE_OVERFLOW; FE_UNDERFLOW only when a component
//     of the result is below 2^(P+8) m in magnitude (m the smallest normal: 2^-961 double,
//     2^-94 float), i.e. only for results that are themselves near the underflow range.
//     FE_INEXACT is always allowed.
//   * poisoned input (all-NaN rotations, rotations from a NaN angle): the result is poisoned, and
//     the operation may raise FE_INVALID (an ordered comparison or a conversion that meets a NaN),
//     but nothing else.
//
// How the flags observe real run-time arithmetic: every input goes through a volatile read after
// feclearexcept and every output component into a volatile write before fetestexcept, so nothing
// can be folded at compile time or moved across the two calls; GCC's default -ftrapping-math
// forbids speculative floating-point operations, and Clang builds the tests with
// -ffp-exception-behavior=maytrap (tests/CMakeLists.txt) for the same reason.
#include <rotkit/axis_angle.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/nearest_rotation.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_cast.hpp>
#include <rotkit/rotkit.hpp>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "catch.hpp"
#include "test_tools.hpp"

namespace {
using rotkit_test::opaque;

using namespace rotkit::literals;

template <class T>
void sink(T v) {
  volatile T x = v;
  static_cast<void>(x);
}

template <class T>
constexpr T small_limit() {
  return std::ldexp(T(1), std::numeric_limits<T>::min_exponent - 1 + std::numeric_limits<T>::digits + 8);
}

// Outputs as a flat list of components, written to volatiles.
template <class T>
struct outputs {
  std::vector<T> v;
  void add(T x) {
    sink(x);
    v.push_back(x);
  }
  template <std::size_t N>
  void add(const rotkit::vec<T, N>& x) {
    for (std::size_t i = 0; i < N; ++i) add(x[i]);
  }
  void add(const rotkit::mat3<T>& m) {
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) add(m(i, j));
  }
  void add(const rotkit::quaternion<T>& q) { add(q.wxyz()); }
  void add(const rotkit::rotation3<T>& r) { add(r.matrix()); }
  template <class A>
  void add(const rotkit::axis_rotation<A, T>& r) {
    add(r.cos());
    add(r.sin());
  }
  void add(const rotkit::rotation2<T>& r) {
    add(r.cos());
    add(r.sin());
  }
  template <class U>
  void add(const rotkit::axis_angle<T, U>& a) {
    add(a.axis());
    add(a.angle().value());
  }
  template <class A1, class A2, class A3, class O, class U>
  void add(const rotkit::euler<A1, A2, A3, O, T, U>& e) {
    add(e.first().value());
    add(e.second().value());
    add(e.third().value());
  }
  bool has_small() const {
    for (const T x : v)
      if (std::abs(x) < small_limit<T>() && x != T(0)) return true;
    return false;
  }
};

constexpr int all_but_inexact = FE_ALL_EXCEPT & ~FE_INEXACT;

std::string names(int f) {
  std::string s;
  if ((f & FE_INVALID) != 0) s += " invalid";
  if ((f & FE_DIVBYZERO) != 0) s += " divbyzero";
  if ((f & FE_OVERFLOW) != 0) s += " overflow";
  if ((f & FE_UNDERFLOW) != 0) s += " underflow";
  return s.empty() ? " none" : s;
}

// Per operation family: how many evaluations, and how many broke the policy (with the flags).
struct tally {
  long runs = 0;
  long bad = 0;
  int flags = 0;
};

// Same-axis axis_rotation and rotation2 products form s s' plainly (detail/plane_product.hpp): for
// two rotations by tiny angles it is a product of two input numbers below 2^(P+8) m, where the
// policy allows FE_UNDERFLOW (docs/safety.md, section 4). The other families meet the stricter
// rule checked here: no underflow unless a result component is that small.
const std::string same_axis_family = "product: same-axis, rotation2";

template <class T>
struct checker {
  std::map<std::string, tally> t;
  bool poisoned = false;
  bool tiny_angles = false;
  template <class F>
  void operator()(const std::string& family, F&& f) {
    outputs<T> o;
    std::feclearexcept(FE_ALL_EXCEPT);
    f(o);
    const int raised = std::fetestexcept(all_but_inexact);
    int allowed = 0;
    if (poisoned) allowed = FE_INVALID;
    else if (o.has_small() || (tiny_angles && family == same_axis_family)) allowed = FE_UNDERFLOW;
    tally& x = t[family];
    ++x.runs;
    if ((raised & ~allowed) != 0) {
      ++x.bad;
      x.flags |= raised & ~allowed;
    }
  }
  void report(const char* what) {
    long runs = 0;
    for (const auto& [family, x] : t) {
      INFO(what << ", " << family << ": " << x.bad << " of " << x.runs << " raised" << names(x.flags));
      CHECK(x.bad == 0);
      runs += x.runs;
    }
    INFO(what << ": " << runs << " checked evaluations in " << t.size() << " families");
    CHECK(runs > 0);
  }
};

using ypr = rotkit::yaw_pitch_roll<double>;

template <class T>
rotkit::quaternion<T> random_rotation(std::mt19937_64& g, T tiny_angle) {
  std::normal_distribution<double> n(0, 1);
  const rotkit::vec3<T> axis{static_cast<T>(n(g)), static_cast<T>(n(g)), static_cast<T>(n(g))};
  if (tiny_angle > T(0)) {
    // angle tiny_angle * (1 .. 2) about a random axis: the vector part is of that size
    std::uniform_real_distribution<double> u(1, 2);
    return rotkit::rotation_cast<rotkit::quaternion<T>>(
        rotkit::axis_angle<T>{axis, rotkit::radians<T>{tiny_angle * static_cast<T>(u(g))}});
  }
  return rotkit::quaternion<T>::from_unnormalized(static_cast<T>(n(g)), static_cast<T>(n(g)), static_cast<T>(n(g)),
                                                  static_cast<T>(n(g)));
}

// Every operation family on one pair of rotations (a, b), one vector p and one angle.
template <class T>
void families(checker<T>& ck, const rotkit::quaternion<T>& qa, const rotkit::quaternion<T>& qb,
              const rotkit::vec3<T>& pv, T ang, T t) {
  using Q = rotkit::quaternion<T>;
  using R3 = rotkit::rotation3<T>;
  using AA = rotkit::axis_angle<T>;
  using E = rotkit::yaw_pitch_roll<T>;
  const R3 ra = rotkit::rotation_cast<R3>(qa), rb = rotkit::rotation_cast<R3>(qb);
  const AA aa = rotkit::rotation_cast<AA>(qa);
  const E ea = rotkit::rotation_cast<E>(qa);
  const rotkit::radians<T> an{ang};
  ck("construct: rot_x, rot_z, rotation2", [&](outputs<T>& o) {
    o.add(rotkit::rot_x(rotkit::radians<T>{opaque(ang)}));
    o.add(rotkit::rot_z(rotkit::radians<T>{opaque(ang)}));
    o.add(rotkit::rotation2<T>(rotkit::radians<T>{opaque(ang)}));
  });
  ck("construct: quaternion (checked, try_make)", [&](outputs<T>& o) {
    o.add(Q{opaque(qa.w()), opaque(qa.x()), opaque(qa.y()), opaque(qa.z())});
    const auto m = Q::try_make(opaque(qa.w()), opaque(qa.x()), opaque(qa.y()), opaque(qa.z()));
    if (m) o.add(*m);
  });
  ck("construct: quaternion from_unnormalized", [&](outputs<T>& o) {
    o.add(Q::from_unnormalized(opaque(qa.w()), opaque(qa.x()), opaque(qa.y()), opaque(qa.z())));
  });
  ck("construct: axis_angle", [&](outputs<T>& o) {
    o.add(AA{rotkit::vec3<T>{opaque(pv[0]), opaque(pv[1]), opaque(pv[2])}, rotkit::radians<T>{opaque(ang)}});
  });
  ck("construct: euler", [&](outputs<T>& o) {
    o.add(E{rotkit::radians<T>{opaque(ang)}, rotkit::radians<T>{opaque(ea.second().value())},
            rotkit::radians<T>{opaque(ang)}});
  });
  ck("construct: rotation3(m), rotation3::try_make", [&](outputs<T>& o) {
    o.add(R3{opaque(ra.matrix())});
    const auto m = R3::try_make(opaque(ra.matrix()));
    if (m) o.add(*m);
  });
  ck("product: quaternion * quaternion", [&](outputs<T>& o) { o.add(opaque(qa) * opaque(qb)); });
  ck("product: rotation3 * rotation3",
     [&](outputs<T>& o) { o.add(R3{opaque(ra.matrix())} * R3{opaque(rb.matrix())}); });
  ck("product: other-axis", [&](outputs<T>& o) {
    o.add(rotkit::rot_x(rotkit::radians<T>{opaque(ang)}) * rotkit::rot_y(rotkit::radians<T>{opaque(ang)}));
  });
  ck(same_axis_family, [&](outputs<T>& o) {
    const auto x = rotkit::rot_x(rotkit::radians<T>{opaque(ang)});
    const auto y = rotkit::rot_y(rotkit::radians<T>{opaque(-ang)});
    const rotkit::rotation2<T> r2(rotkit::radians<T>{opaque(ang)});
    const rotkit::rotation2<T> q2(rotkit::radians<T>{opaque(T(0.5) * ang)});
    o.add(x * x);
    o.add(y * y);
    o.add(r2 * r2);
    o.add(r2 * q2);
    o.add(q2.inverse() * r2);
  });
  ck("product: mixed types", [&](outputs<T>& o) {
    o.add(opaque(qa) * R3{opaque(rb.matrix())});
    o.add(rotkit::rot_z(rotkit::radians<T>{opaque(ang)}) * opaque(qb));
  });
  ck("apply: quaternion * vec3",
     [&](outputs<T>& o) { o.add(opaque(qa) * rotkit::vec3<T>{opaque(pv[0]), pv[1], pv[2]}); });
  ck("apply: rotation3, axis_rotation, rotation2", [&](outputs<T>& o) {
    const rotkit::vec3<T> p{opaque(pv[0]), opaque(pv[1]), opaque(pv[2])};
    o.add(R3{opaque(ra.matrix())} * p);
    o.add(rotkit::rot_y(rotkit::radians<T>{opaque(ang)}) * p);
    o.add(rotkit::rotation2<T>(rotkit::radians<T>{opaque(ang)}) * rotkit::vec2<T>{p[0], p[1]});
  });
  ck("convert: quaternion -> rotation3, axis_angle, euler", [&](outputs<T>& o) {
    const Q q = opaque(qa);
    o.add(rotkit::rotation_cast<R3>(q));
    o.add(rotkit::rotation_cast<AA>(q));
    o.add(rotkit::rotation_cast<E>(q));
  });
  ck("convert: rotation3 -> quaternion, axis_angle, euler", [&](outputs<T>& o) {
    const R3 r = R3{opaque(ra.matrix())};
    o.add(rotkit::rotation_cast<Q>(r));
    o.add(rotkit::rotation_cast<AA>(r));
    o.add(rotkit::rotation_cast<E>(r));
  });
  ck("convert: axis_angle, euler -> the others", [&](outputs<T>& o) {
    const AA a{rotkit::vec3<T>{opaque(aa.axis()[0]), opaque(aa.axis()[1]), opaque(aa.axis()[2])},
               rotkit::radians<T>{opaque(aa.angle().value())}};
    const E e{rotkit::radians<T>{opaque(ea.first().value())}, rotkit::radians<T>{opaque(ea.second().value())},
              rotkit::radians<T>{opaque(ea.third().value())}};
    o.add(rotkit::rotation_cast<Q>(a));
    o.add(rotkit::rotation_cast<R3>(a));
    o.add(rotkit::rotation_cast<E>(a));
    o.add(rotkit::rotation_cast<Q>(e));
    o.add(rotkit::rotation_cast<R3>(e));
    o.add(rotkit::rotation_cast<AA>(e));
  });
  ck("matrix, inverse, canonical, normalized", [&](outputs<T>& o) {
    const Q q = opaque(qa);
    o.add(q.matrix());
    o.add(q.inverse());
    o.add(q.canonical());
    o.add(q.normalized());
    o.add(rotkit::rot_z(rotkit::radians<T>{opaque(ang)}).normalized());
    o.add(rotkit::rotation2<T>(rotkit::radians<T>{opaque(ang)}).normalized());
  });
  ck("nearest_rotation", [&](outputs<T>& o) {
    rotkit::mat3<T> m = opaque(ra.matrix());
    o.add(rotkit::nearest_rotation(m));
    for (std::size_t i = 0; i < 3; ++i) m(i, i) = m(i, i) * opaque(T(1.001));
    o.add(rotkit::nearest_rotation(m));
  });
  ck("slerp, nlerp", [&](outputs<T>& o) {
    o.add(rotkit::slerp(opaque(qa), opaque(qb), opaque(t)));
    o.add(rotkit::nlerp(opaque(qa), opaque(qb), opaque(t)));
    o.add(rotkit::slerp(opaque(qa), opaque(qb), opaque(T(3) - t)));
  });
  ck("angles: angle(), wrapped()", [&](outputs<T>& o) {
    o.add(rotkit::rotation2<T>(rotkit::radians<T>{opaque(ang)}).angle().value());
    o.add(rotkit::rot_x(rotkit::radians<T>{opaque(ang)}).angle().value());
    o.add(rotkit::radians<T>{opaque(ang) * T(7)}.wrapped().value());
  });
  static_cast<void>(an);
}

template <class T>
void check_valid(const char* what, T tiny_angle, std::uint64_t seed) {
  checker<T> ck;
  ck.tiny_angles = tiny_angle > T(0);
  std::mt19937_64 g(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const auto qa = random_rotation<T>(g, tiny_angle), qb = random_rotation<T>(g, tiny_angle);
    const rotkit::vec3<T> p{static_cast<T>(n(g)), static_cast<T>(n(g)), static_cast<T>(n(g))};
    const T ang = tiny_angle > T(0) ? tiny_angle * static_cast<T>(1 + u(g)) : static_cast<T>(4 * n(g));
    families<T>(ck, qa, qb, p, ang, static_cast<T>(u(g)));
  }
  ck.report(what);
}

template <class T>
void check_poisoned(const char* what) {
  checker<T> ck;
  ck.poisoned = true;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const auto bad = rotkit::detail::access::poisoned<rotkit::quaternion<T>>();
  const auto good = rotkit::quaternion<T>::from_unnormalized(T(0.3), T(0.2), T(-0.5), T(0.7));
  // a poisoned end, a NaN angle, a NaN vector: in every family
  families<T>(ck, bad, good, rotkit::vec3<T>{nan, nan, nan}, nan, nan);
  families<T>(ck, good, bad, rotkit::vec3<T>{nan, T(1), T(0)}, nan, T(0.5));
  families<T>(ck, bad, bad, rotkit::vec3<T>{T(1), T(0), T(0)}, nan, T(2));
  ck.report(what);
}

}  // namespace

TEST_CASE("fe flags: random rotations raise nothing but inexact (double)", "[fenv][REQ-BAD-11]") {
  check_valid<double>("double, random rotations", 0.0, 101);
}
TEST_CASE("fe flags: random rotations raise nothing but inexact (float)", "[fenv][REQ-BAD-11]") {
  check_valid<float>("float, random rotations", 0.0f, 102);
}
TEST_CASE("fe flags: rotations by tiny angles raise no spurious underflow (double, 1e-160 rad)", "[fenv][REQ-BAD-11]") {
  check_valid<double>("double, angles 1e-160 .. 2e-160 rad", 1e-160, 103);
}
TEST_CASE("fe flags: rotations by tiny angles raise no spurious underflow (float, 1e-20 rad)", "[fenv][REQ-BAD-11]") {
  check_valid<float>("float, angles 1e-20 .. 2e-20 rad", 1e-20f, 104);
}
TEST_CASE("fe flags: poisoned input raises at most invalid (double)", "[fenv][REQ-BAD-11]") {
  check_poisoned<double>("double, poisoned input");
}
TEST_CASE("fe flags: poisoned input raises at most invalid (float)", "[fenv][REQ-BAD-11]") {
  check_poisoned<float>("float, poisoned input");
}

// Found by fuzz/cast_oracle's flag oracle: each raised FE_UNDERFLOW on valid input whose results
// are not small (fixed: the tiny-remainder path of sincos in degrees, turns and gradians, and the
// axis-angle norm of a quaternion with a component below sqrt(min)).
namespace {
template <class F>
int flags_of(F&& f) {
  std::feclearexcept(FE_ALL_EXCEPT);
  f();
  return std::fetestexcept(all_but_inexact);
}
}  // namespace
TEST_CASE("fe flags: tiny angles in degrees, turns and gradians, and a quaternion to axis-angle",
          "[fenv][REQ-BAD-11]") {
  using namespace rotkit;
  for (int e = -960; e <= -20; e += 7) {
    const double x = opaque(std::ldexp(1.37, e));
    CHECK(flags_of([&] { sink(sin(degrees<double>{x}) + cos(degrees<double>{x})); }) == 0);
    CHECK(flags_of([&] {
            const auto r = sincos(turns<double>{-x});
            sink(r.sin + r.cos);
          }) == 0);
    CHECK(flags_of([&] {
            const auto r = sincos(gradians<double>{x});
            sink(r.sin + r.cos);
          }) == 0);
    CHECK(flags_of([&] { sink(tan(turns<double>{x})); }) == 0);
    const axis_angle<double, degree> aa{vec3<double>{0.6, 0.6, 0.6}, degrees<double>{x}};
    CHECK(flags_of([&] {
            const auto q = rotation_cast<quaternion<double>>(aa);
            sink(q.w() + q.x());
          }) == 0);
  }
  // axis-angle of a float quaternion with x = 2^-79 (x^2 = 2^-158 was formed in |v|)
  const auto q = quaternion<float>::from_unnormalized(opaque(0x1.b7cdfep-35f), opaque(0x1.b8fc5cp-79f),
                                                      opaque(0x1.add80ep-24f), opaque(1.0f));
  CHECK(flags_of([&] {
          const auto a = rotation_cast<axis_angle<float>>(q);
          sink(a.angle().value() + a.axis()[0]);
        }) == 0);
  CHECK(flags_of([&] {
          const auto a = rotation_cast<axis_angle<float, turn>>(q);
          sink(a.angle().value());
        }) == 0);
}
