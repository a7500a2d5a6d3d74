// Compile-time suite: rotation_vector<T>, exp and log (include/rotkit/rotation_vector.hpp). Exact
// cases only: exp(0), the quarter and half turns about every principal axis in both senses, the
// branch rule at pi, the inverse, the checked constructor and try_make, rotation_cast to and from
// the other representations; bounded cases with the bound derived next to them.
// covers: REQ-RV-1 REQ-RV-2 REQ-RV-3 REQ-RV-4
#include <rotkit/rotkit.hpp>

#include <limits>
#include <optional>
#include <type_traits>

namespace {
using namespace rotkit::literals;
using rotkit::exp;
using rotkit::log;
using rotkit::mat3;
using rotkit::quaternion;
using rotkit::rotation3;
using rotkit::rotation_cast;
using rotkit::rotation_vector;
using rotkit::vec3;

template <class T>
constexpr T rn_pi = rotkit::detail::constants<T>::pi.hi;  // RN(pi)
template <class T>
constexpr T rn_pi_2 = rotkit::detail::constants<T>::pi_2.hi;  // RN(pi/2) = RN(pi)/2

// ---- REQ-RV-1: the type -------------------------------------------------------------------------
static_assert(rotation_vector<double>{}.vector() == vec3<double>{0, 0, 0});  // the identity
static_assert(rotation_vector<double>{}.matrix() == rotkit::identity<double, 3>());
static_assert(rotation_vector<float>{vec3<float>{1, -2, 3}}.vector() == vec3<float>{1, -2, 3});  // stored unchanged
static_assert(rotation_vector<double>{vec3<double>{1, -2, 3}}.inverse().vector() == vec3<double>{-1, 2, -3});
static_assert(rotation_vector<double>::try_make(vec3<double>{0, 1e300, 0}) ==
              std::optional<rotation_vector<double>>{rotation_vector<double>{vec3<double>{0, 1e300, 0}}});
static_assert(!rotation_vector<double>::try_make(vec3<double>{0, std::numeric_limits<double>::infinity(), 0}));
static_assert(!rotation_vector<float>::try_make(vec3<float>{0, 0, std::numeric_limits<float>::quiet_NaN()}));
static_assert(!std::is_convertible_v<vec3<double>, rotation_vector<double>>);  // explicit
static_assert(rotkit::is_rotation_type_v<rotation_vector<float>> && rotkit::is_cast_target_v<rotation_vector<double>>);
static_assert(sizeof(rotation_vector<double>) == 3 * sizeof(double));

// ---- REQ-RV-2: exp ------------------------------------------------------------------------------
template <class T>
constexpr bool exp_exact_cases() {
  const quaternion<T> one{};
  bool ok = exp(rotation_vector<T>{}) == one && exp<rotation3<T>>(rotation_vector<T>{}) == rotation3<T>{};
  // a tiny vector: the series gives cos h = 1 and k = 1/2 exactly, so q = (1, v/2) exactly
  const T t = T(0x1p-40);
  ok = ok && exp(rotation_vector<T>{vec3<T>{t, -t, T(2) * t}}) == quaternion<T>{T(1), t / 2, -t / 2, t};
  // the half turn RN(pi) e_z: (cos(RN(pi)/2), 0, 0, sin(RN(pi)/2)); the zero components stay exactly 0
  const quaternion<T> h = exp(rotation_vector<T>{vec3<T>{0, 0, rn_pi<T>}});
  ok = ok && h.x() == T(0) && h.y() == T(0) && h.z() == T(1);
  // beyond pi: w < 0 (exp is not canonical); the same rotation as the canonical cast
  const quaternion<T> b = exp(rotation_vector<T>{vec3<T>{T(4), 0, 0}});
  ok = ok && b.w() < T(0) && rotation_cast<quaternion<T>>(rotation_vector<T>{vec3<T>{T(4), 0, 0}}) == b.canonical();
  return ok;
}
static_assert(exp_exact_cases<double>() && exp_exact_cases<float>());

// exp of the exact quarter-turn vector (0, 0, RN(pi/2)) against rot_z(90_deg)'s exact matrix:
// the vector itself is off by |pi/2 - RN(pi/2)| < u (rad), cos/sin of the half angle are within
// 1 ulp, and matrix() adds 3 roundings per entry of magnitude <= 1: within 2 eps per entry.
template <class T>
constexpr bool exp_quarter_turns() {
  const T e2 = T(2) * std::numeric_limits<T>::epsilon();
  bool ok = true;
  for (int s = -1; s <= 1; s += 2) {
    const T a = T(s) * rn_pi_2<T>;
    ok = ok && rotkit::same_rotation(exp<rotation3<T>>(rotation_vector<T>{vec3<T>{a, 0, 0}}),
                                     rotkit::rot_x(rotkit::degrees<T>{T(90 * s)}), e2);
    ok = ok && rotkit::same_rotation(exp<rotation3<T>>(rotation_vector<T>{vec3<T>{0, a, 0}}),
                                     rotkit::rot_y(rotkit::degrees<T>{T(90 * s)}), e2);
    ok = ok && rotkit::same_rotation(exp<rotation3<T>>(rotation_vector<T>{vec3<T>{0, 0, a}}),
                                     rotkit::rot_z(rotkit::degrees<T>{T(90 * s)}), e2);
  }
  return ok;
}
static_assert(exp_quarter_turns<double>() && exp_quarter_turns<float>());
// ... and the bound is not loose: the entry (0, 0) is cos(RN(pi/2)) rounded through the
// quaternion, not 0
static_assert(exp<rotation3<double>>(rotation_vector<double>{vec3<double>{0, 0, rn_pi_2<double>}}).matrix()(0, 0) !=
              0.0);

// ---- REQ-RV-3: log, exact quarter and half turns, the branch at pi ------------------------------
template <class T>
constexpr vec3<T> log_of(const mat3<T>& m) {
  return log(rotation3<T>{m}).vector();
}
template <class T>
constexpr bool log_exact_cases() {
  bool ok = log(quaternion<T>{}).vector() == vec3<T>{0, 0, 0} && log(rotation3<T>{}).vector() == vec3<T>{0, 0, 0};
  for (int s = -1; s <= 1; s += 2) {
    const rotkit::degrees<T> q{T(90 * s)};
    const T a = T(s) * rn_pi_2<T>;
    ok = ok && log_of(rotkit::rot_x(q).matrix()) == vec3<T>{a, 0, 0};
    ok = ok && log_of(rotkit::rot_y(q).matrix()) == vec3<T>{0, a, 0};
    ok = ok && log_of(rotkit::rot_z(q).matrix()) == vec3<T>{0, 0, a};
    // half turns: +RN(pi) along the axis whichever way the turn was made (the rule at pi)
    const rotkit::degrees<T> h{T(180 * s)};
    ok = ok && log_of(rotkit::rot_x(h).matrix()) == vec3<T>{rn_pi<T>, 0, 0};
    ok = ok && log_of(rotkit::rot_y(h).matrix()) == vec3<T>{0, rn_pi<T>, 0};
    ok = ok && log_of(rotkit::rot_z(h).matrix()) == vec3<T>{0, 0, rn_pi<T>};
  }
  // q and -q give the same vector; at w = 0 the first non-zero component is positive
  const T r = T(0.6), c = T(0.8);
  ok = ok && log(quaternion<T>{0, 0, -r, c}) == log(quaternion<T>{0, 0, r, -c});
  ok = ok && log(quaternion<T>{0, 0, -r, c}).vector()[1] > T(0) && log(quaternion<T>{0, 0, -r, c}).vector()[2] < T(0);
  ok = ok && log(quaternion<T>{0, 0, 0, -1}).vector() == vec3<T>{0, 0, rn_pi<T>};
  ok = ok &&
       log(quaternion<T>{T(-0.5), T(0.5), T(0.5), T(0.5)}) == log(quaternion<T>{T(0.5), T(-0.5), T(-0.5), T(-0.5)});
  return ok;
}
static_assert(log_exact_cases<double>() && log_exact_cases<float>());

// The 120-degree rotation about (1, 1, 1): the quaternion (1/2, 1/2, 1/2, 1/2) is exact, its log
// (2 pi / 3)(1, 1, 1)/sqrt 3 has three equal components (one formula for each).
static_assert(log(quaternion<double>{0.5, 0.5, 0.5, 0.5}).vector()[0] ==
                  log(quaternion<double>{0.5, 0.5, 0.5, 0.5}).vector()[2] &&
              log(quaternion<double>{0.5, 0.5, 0.5, 0.5}).vector()[0] > 1.2091995 &&
              log(quaternion<double>{0.5, 0.5, 0.5, 0.5}).vector()[0] < 1.2091996);

// ---- REQ-RV-4: the hub -----------------------------------------------------------------------------
// to and from the other representations; exact where the route is exact
static_assert(rotation_cast<rotation_vector<double>>(rotkit::rot_y(-90_deg)).vector() ==
              vec3<double>{0, -rn_pi_2<double>, 0});
static_assert(rotation_cast<rotation_vector<float>>(rotkit::rot_z(180_deg)).vector() ==
              vec3<float>{0, 0, rn_pi<float>});  // double source, float target
static_assert(rotation_cast<rotation_vector<double>>(quaternion<double>{0.5, 0.5, 0.5, 0.5}) ==
              log(quaternion<double>{0.5, 0.5, 0.5, 0.5}));
static_assert(rotation_cast<quaternion<double>>(rotation_vector<double>{}) == quaternion<double>{});
static_assert(rotation_cast<rotation3<double>>(rotation_vector<double>{}) == rotation3<double>{});
static_assert(rotkit::try_rotation_cast<rotation_vector<double>>(rotkit::rot_x(30_deg)).has_value());
// same type: unchanged, even beyond pi; another value type: reduced onto the branch first, so a
// huge finite vector does not overflow in float
static_assert(rotation_cast<rotation_vector<double>>(rotation_vector<double>{vec3<double>{7, 0, 0}}).vector()[0] ==
              7.0);
static_assert(rotation_cast<rotation_vector<float>>(rotation_vector<double>{vec3<double>{0.5, 0, 0}}).vector() ==
              vec3<float>{0.5f, 0, 0});
static_assert(rotation_cast<rotation_vector<double>>(rotation_vector<float>{vec3<float>{0.1f, 0, 0}}).vector()[0] ==
              static_cast<double>(0.1f));  // widening is exact
static_assert(rotation_cast<rotation_vector<float>>(rotation_vector<double>{vec3<double>{1e300, 0, 0}}).vector()[0] <=
              rn_pi<float>);
// mixed and same-type products are the rotation3 of the matrix product
static_assert(std::is_same_v<decltype(rotation_vector<double>{} * rotation_vector<double>{}), rotation3<double>>);
static_assert(std::is_same_v<decltype(rotation_vector<double>{} * quaternion<double>{}), rotation3<double>>);
static_assert((rotation_vector<double>{} * rotkit::rot_z(90_deg)) == rotation3<double>{rotkit::rot_z(90_deg).matrix()});
static_assert(rotation_vector<double>{} * vec3<double>{1, 2, 3} == vec3<double>{1, 2, 3});
}  // namespace
