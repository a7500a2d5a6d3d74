// The checks of the random rows: what one sample of each group of rows measures. Each check is
// run by sample_body (random_rows.cpp), which draws its `arity` inputs for sample i of a stream
// (from the range's bounds for a full turn of `period()`, through `input`) and calls
// measure(x, rec); measure computes the exact values with MPFR and hands rotkit's and glibc's
// results to the recorder, row by row. Every check keeps its MPFR variables (per thread).
#ifndef ROTKIT_ACCURACY_CHECKS_HPP
#define ROTKIT_ACCURACY_CHECKS_HPP

#include <rotkit/trig.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <type_traits>
#include <vector>

#include "mpfr_oracle.hpp"
#include "stats.hpp"

namespace accuracy {

inline constexpr double k_two_pi = 6.283185307179586;  // the period of radians, for the range bounds only

// Records the results of one sample into its rows' accumulators; x and y are the inputs widened
// exactly to double (y = 0 for one-argument functions), shown for the worst input.
template <class T>
struct recorder {
  std::vector<acc>& a;
  double x, y;
  // rotkit's and glibc's result for `row`, against the same exact value.
  void both(std::size_t row, T rotkit_result, T glibc_result, const ref<T>& exact) {
    record(a[row].rk, rotkit_result, exact, x, y);
    record(a[row].gl, glibc_result, exact, x, y);
  }
  // A sincos member that differs (bitwise) from the lone sin or cos counts as a mismatch of `row`.
  void same(std::size_t row, T sincos_member, T lone) {
    if (!rotkit_test::same_bits(sincos_member, lone)) ++a[row].mismatches;
  }
};

// The defaults: one argument in radians, drawn as it is; nothing to do at the end of a thread.
template <class T, std::size_t Rows, std::size_t Arity = 1>
struct check_base {
  static constexpr std::size_t rows = Rows;
  static constexpr std::size_t arity = Arity;
  static double period() { return k_two_pi; }
  static T input(T x) { return x; }
  void finish() {}
};

// A histogram shared by the threads; each check fills its own and adds it here at the end.
struct shared_histogram {
  histogram h;
  std::mutex m;
};

// math::sin, math::cos, math::sincos (rows 0, 1, 2; sincos's members also compared with sin and
// cos bit for bit). The double rows also fill the histogram of math::sin errors, if one is given.
template <class T>
struct radian_trig_check : check_base<T, 3> {
  shared_histogram* shared;
  mp s, c;
  histogram h;
  explicit radian_trig_check(shared_histogram* hist) : shared(std::is_same_v<T, double> ? hist : nullptr) {}
  void measure(const T (&in)[1], recorder<T>& rec) {
    const T x = in[0];
    rotkit_test::exact_sin_cos(s, c, x);
    const T rs = rotkit::math::sin(x);
    const T rc = rotkit::math::cos(x);
    const rotkit::sincos_result<T> rsc = rotkit::math::sincos(x);
    const T gs = std::sin(x);
    const T gc = std::cos(x);
    T gss = 0, gsc = 0;
    if constexpr (std::is_same_v<T, float>) {
      ::sincosf(x, &gss, &gsc);
    } else {
      ::sincos(x, &gss, &gsc);
    }
    const ref<T> es(s), ec(c);
    rec.both(0, rs, gs, es);
    rec.both(1, rc, gc, ec);
    rec.both(2, rsc.sin, gss, es);
    rec.both(2, rsc.cos, gsc, ec);
    rec.same(2, rsc.sin, rs);
    rec.same(2, rsc.cos, rc);
    if (shared != nullptr) {
      ++h.rk[histogram::bin(es.ulp_error(rs))];
      ++h.gl[histogram::bin(es.ulp_error(gs))];
    }
  }
  void finish() {
    if (shared == nullptr) return;
    const std::lock_guard<std::mutex> lock(shared->m);
    for (std::size_t k = 0; k < hist_size; ++k) {
      shared->h.rk[k] += h.rk[k];
      shared->h.gl[k] += h.gl[k];
    }
  }
};

// rotkit::sin / cos / sincos of an angle in unit U (rows 0: sin, 1: cos; sincos's members are
// compared with sin and cos bit for bit, as mismatches of rows 0 and 1). The glibc column is
// std::sin(x * k), std::cos(x * k) with k = RN(2 pi / period).
template <class T, class U>
struct periodic_trig_check : check_base<T, 2> {
  T k;
  mp s, c;
  explicit periodic_trig_check(T kk) : k(kk) {}
  static double period() { return static_cast<double>(U::period); }
  void measure(const T (&in)[1], recorder<T>& rec) {
    const T x = in[0];
    rotkit_test::exact_sin_cos_periodic(s, c, x, U::period);
    const rotkit::angle<T, U> ang{x};
    const T rs = rotkit::sin(ang);
    const T rc = rotkit::cos(ang);
    const rotkit::sincos_result<T> rsc = rotkit::sincos(ang);
    const ref<T> es(s), ec(c);
    rec.both(0, rs, std::sin(x * k), es);
    rec.both(1, rc, std::cos(x * k), ec);
    rec.same(0, rsc.sin, rs);
    rec.same(1, rsc.cos, rc);
  }
};

template <class T>
struct atan_check : check_base<T, 1> {
  mp e;
  void measure(const T (&x)[1], recorder<T>& rec) {
    rotkit_test::exact_atan(e, x[0]);
    rec.both(0, rotkit::math::atan(x[0]), static_cast<T>(std::atan(x[0])), ref<T>(e));
  }
};

// atan2(y, x): in[0] is y, in[1] is x.
template <class T>
struct atan2_check : check_base<T, 1, 2> {
  mp e;
  void measure(const T (&in)[2], recorder<T>& rec) {
    const T y = in[0], x = in[1];
    rotkit_test::exact_atan2(e, y, x);
    rec.both(0, rotkit::math::atan2(y, x), static_cast<T>(std::atan2(y, x)), ref<T>(e));
  }
};

// sqrt of |x|.
template <class T>
struct sqrt_check : check_base<T, 1> {
  mp e;
  static T input(T x) { return std::fabs(x); }
  void measure(const T (&x)[1], recorder<T>& rec) {
    rotkit_test::exact_sqrt(e, x[0]);
    rec.both(0, rotkit::math::sqrt(x[0]), static_cast<T>(std::sqrt(x[0])), ref<T>(e));
  }
};

template <class T>
struct hypot_check : check_base<T, 1, 2> {
  mp e;
  void measure(const T (&in)[2], recorder<T>& rec) {
    const T x = in[0], y = in[1];
    rotkit_test::exact_hypot(e, x, y);
    rec.both(0, rotkit::math::hypot(x, y), static_cast<T>(std::hypot(x, y)), ref<T>(e));
  }
};

// math::tan (row 0).
template <class T>
struct tan_check : check_base<T, 1> {
  mp e;
  mp xm{64};
  void measure(const T (&x)[1], recorder<T>& rec) {
    rotkit_test::set_exact(xm.get(), x[0]);
    mpfr_tan(e, xm, MPFR_RNDN);
    rec.both(0, rotkit::math::tan(x[0]), static_cast<T>(std::tan(x[0])), ref<T>(e));
  }
};

// rotkit::tan of an angle in unit U (row 0). The reference is tan(2 pi x / period) from the exact
// periodic sin and cos (the reduction is exact, as for sin/cos); at an exact pole (cos = 0) the
// expected result is C23 tanpi's infinity, +Inf where sin = +1. The glibc column is std::tan(x * k).
template <class T, class U>
struct periodic_tan_check : check_base<T, 1> {
  T k;
  mp s, c, t;
  explicit periodic_tan_check(T kk) : k(kk) {}
  static double period() { return static_cast<double>(U::period); }
  void measure(const T (&in)[1], recorder<T>& rec) {
    const T x = in[0];
    rotkit_test::exact_sin_cos_periodic(s, c, x, U::period);
    const T rt = rotkit::tan(rotkit::angle<T, U>{x});
    const T gt = std::tan(x * k);
    if (mpfr_zero_p(c)) {
      const T want = mpfr_cmp_ui(s, 1) == 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
      constexpr double inf = std::numeric_limits<double>::infinity();
      rec.a[0].rk.add(rt == want ? 0.0 : inf, rt == want, rec.x, 0, static_cast<double>(rt), static_cast<double>(want));
      rec.a[0].gl.add(gt == want ? 0.0 : inf, gt == want, rec.x, 0, static_cast<double>(gt), static_cast<double>(want));
      return;
    }
    mpfr_div(t, s, c, MPFR_RNDN);
    rec.both(0, rt, gt, ref<T>(t));
  }
};

// math::asin and math::acos (rows 0, 1).
template <class T>
struct asin_acos_check : check_base<T, 2> {
  mp e;
  mp xm{64};
  void measure(const T (&x)[1], recorder<T>& rec) {
    rotkit_test::set_exact(xm.get(), x[0]);
    mpfr_asin(e, xm, MPFR_RNDN);
    rec.both(0, rotkit::math::asin(x[0]), static_cast<T>(std::asin(x[0])), ref<T>(e));
    mpfr_acos(e, xm, MPFR_RNDN);
    rec.both(1, rotkit::math::acos(x[0]), static_cast<T>(std::acos(x[0])), ref<T>(e));
  }
};

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_CHECKS_HPP
