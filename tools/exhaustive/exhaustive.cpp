// tools/exhaustive/exhaustive.cpp — checks float sin, cos and sincos bit for bit against the
// correctly rounded value (round to nearest-even) over all 2^32 inputs, or a range or stride of
// them, and reports the floating-point exceptions each call raised.
//
//   exhaustive [--impl LIST] [--from HEX] [--to HEX] [--stride S] [--threads N] [--examples K]
//              [--no-flags] [--hard-scan]
//
//   --impl     a comma-separated list, checked in one pass (one reference per input), of
//              current: rotkit::math::sin/cos/sincos<float> (the public functions);
//              host, soft: the correctly rounded kernel's double-hardware path and its float-only
//              path (rotkit/detail/sinf_cr.hpp, namespace rotkit::detail, both compiled into
//              this program);
//              glibc: sinf, cosf, sincosf (a control). Default current.
//   --hard-scan  instead of the check: over the range, counts the inputs where the correctly
//              rounded kernel's rounding tests fail (the double path's and the float-only path's
//              fast step's, which then take the accurate integer step, and the accurate step's,
//              which then looks the input up in sinf_cr_hard), and prints each accurate-step
//              failure with the kernel's guess and MPFR's value (the entries of sinf_cr_hard)
//   --from, --to  the first and last bit pattern (inclusive, hexadecimal; default 0 .. ffffffff)
//   --stride S every S-th pattern from --from (default 1)
//
// Reference. For every finite input the double y = glibc sin((double)x) (cos, sincos) is
// computed; glibc's double sin and cos are below 1 double ULP from the exact value. RN_float(y)
// equals RN_float(exact) unless a float rounding boundary (a midpoint between two floats) lies
// between y and the exact value, so where y is within `guard` = 16 double ULP of a midpoint (the
// low 29 bits of its significand within 16 of 2^28), or y is outside the normal float range, the
// value comes from MPFR instead: mpfr_sin/mpfr_cos at 160 bits, rounded once to float with
// emin/emax set for binary32 and mpfr_subnormalize. Exception: |x| < 2^-60, where RN(sin x) = x
// and RN(cos x) = 1 without a reference (|sin x - x| < |x|^3/6 < 2^-120 |x| is below half the
// spacing of the floats next to x, subnormal spacing included; 1 - cos x < 2^-121). NaN and +-Inf
// inputs must give a quiet NaN. A spot check of the filter runs first (MPFR for 2^16 inputs
// spread over all binades; exit status 2 if the filtered reference disagrees with MPFR).
//
// Exceptions (on by default): the flags cleared before and read after each call (MXCSR directly on
// x86-64, <cfenv> elsewhere), the call made through a function pointer the compiler cannot see
// into. Reported: FE_UNDERFLOW with a normal result
// (|result| >= 2^-126, "spurious underflow"), FE_UNDERFLOW at all, FE_OVERFLOW, FE_DIVBYZERO,
// FE_INVALID on a non-signalling input, and inputs whose inexact result did not raise
// FE_INEXACT (every finite nonzero input: sin x and cos x are irrational there; sin(+-0) and
// cos(+-0) are exact).
//
// Output: per function, the inputs checked, the misrounded ones (with the first --examples of
// them: input, result, expected), the maximum error in float ULP (against the double
// reference: |result - y| / ulp(y), which is within 2^-28 of the exact error), the MPFR calls, and
// the exception counts. Exit status 0 if no result was misrounded, 3 otherwise, 1 on a usage
// error, 2 if the spot check failed.
#include <rotkit/math/sincos.hpp>
#if __has_include(<rotkit/detail/sinf_cr.hpp>)
#include <rotkit/detail/sinf_cr.hpp>
#define ROTKIT_EXHAUSTIVE_HAVE_CR 1
#endif

#include <mpfr.h>

#include <atomic>
#include <cfenv>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

float from_u(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
std::uint32_t to_u(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
std::uint64_t to_u64(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

struct pair {
  float s, c;
};

// The implementations, each called through a pointer (noinline) so that the exception flags
// read before and after the call belong to it.
using fn1 = float (*)(float);
using fn2 = pair (*)(float);

__attribute__((noinline)) float cur_sin(float x) { return rotkit::math::sin(x); }
__attribute__((noinline)) float cur_cos(float x) { return rotkit::math::cos(x); }
__attribute__((noinline)) pair cur_sincos(float x) {
  const auto r = rotkit::math::sincos(x);
  return {r.sin, r.cos};
}
#if defined(ROTKIT_EXHAUSTIVE_HAVE_CR)
__attribute__((noinline)) float host_sin(float x) { return rotkit::detail::sinf_cr<0, false>(x); }
__attribute__((noinline)) float host_cos(float x) { return rotkit::detail::sinf_cr<1, false>(x); }
__attribute__((noinline)) pair host_sincos(float x) {
  const auto r = rotkit::detail::sincosf_cr<false>(x);
  return {r.sin, r.cos};
}
__attribute__((noinline)) float soft_sin(float x) { return rotkit::detail::sinf_cr<0, true>(x); }
__attribute__((noinline)) float soft_cos(float x) { return rotkit::detail::sinf_cr<1, true>(x); }
__attribute__((noinline)) pair soft_sincos(float x) {
  const auto r = rotkit::detail::sincosf_cr<true>(x);
  return {r.sin, r.cos};
}
#endif
__attribute__((noinline)) float glibc_sin(float x) { return ::sinf(x); }
__attribute__((noinline)) float glibc_cos(float x) { return ::cosf(x); }
__attribute__((noinline)) pair glibc_sincos(float x) {
  float s, c;
  ::sincosf(x, &s, &c);
  return {s, c};
}

struct impl {
  const char* name;
  fn1 sin;
  fn1 cos;
  fn2 sincos;
};
const impl impls[] = {{"current", cur_sin, cur_cos, cur_sincos},
#if defined(ROTKIT_EXHAUSTIVE_HAVE_CR)
                      {"host", host_sin, host_cos, host_sincos},
                      {"soft", soft_sin, soft_cos, soft_sincos},
#endif
                      {"glibc", glibc_sin, glibc_cos, glibc_sincos}};

// Correctly rounded float from MPFR (Cos = false: sin, true: cos).
float mpfr_ref(float x, bool cos) {
  mpfr_t a, r;
  mpfr_init2(a, 160);
  mpfr_init2(r, 24);
  mpfr_set_flt(a, x, MPFR_RNDN);
  if (cos) mpfr_cos(a, a, MPFR_RNDN);
  else mpfr_sin(a, a, MPFR_RNDN);
  // Round once to 24 bits in the binary32 exponent range (subnormals: mpfr_subnormalize).
  const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  mpfr_set_emin(-148);
  mpfr_set_emax(128);
  int t = mpfr_set(r, a, MPFR_RNDN);
  t = mpfr_check_range(r, t, MPFR_RNDN);
  mpfr_subnormalize(r, t, MPFR_RNDN);
  const float v = mpfr_get_flt(r, MPFR_RNDN);  // exact: r has 24 bits and float's range
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
  mpfr_clear(a);
  mpfr_clear(r);
  return v;
}

constexpr std::uint64_t guard = 16;  // double ULP around a float midpoint sent to MPFR

// RN_float(exact f(x)), f = sin or cos, for finite x; y = glibc's double f((double)x).
// Counts the MPFR calls.
float reference(float x, double y, bool cos, std::uint64_t& mpfr_calls) {
  if ((to_u(x) & 0x7fffffffu) < 0x21800000u) return cos ? 1.0f : x;  // |x| < 2^-60, see the header
  const std::uint64_t b = to_u64(y) & 0x7fffffffffffffffu;
  const std::uint64_t low = b & 0x1fffffffu;  // bits below float's rounding position
  const std::uint64_t dist = low > 0x10000000u ? low - 0x10000000u : 0x10000000u - low;
  // Normal float range for the result: 2^-126 <= |y| < 2^128 (|sin|, |cos| <= 1 anyway).
  const bool normal = b >= 0x3810000000000000u;
  if (normal && dist > guard) return static_cast<float>(y);
  ++mpfr_calls;
  return mpfr_ref(x, cos);
}

double ulp_of(double y) {  // float ULP in y's binade (y finite, nonzero), subnormal spacing at least
  // |y| in [2^(e-1), 2^e) with e - 1 = the unbiased exponent of y (y normal in double).
  const int e = static_cast<int>((to_u64(y) >> 52) & 0x7ffu) - 1023 + 1;
  const int k = e - 24 < -149 ? -149 : e - 24;
  const std::uint64_t b = static_cast<std::uint64_t>(k + 1023) << 52;
  double r;
  std::memcpy(&r, &b, 8);
  return r;
}

struct stats {
  std::uint64_t checked = 0, misrounded = 0, mpfr_calls = 0;
  double max_ulp = 0;
  std::uint32_t max_ulp_at = 0;
  std::uint64_t uf_spurious = 0, uf = 0, of = 0, dz = 0, inv = 0, no_inexact = 0;
  std::uint32_t first_uf_spurious = 0, first_no_inexact = 0;
  bool has_uf_spurious = false, has_no_inexact = false;
  std::vector<std::uint32_t> examples;  // inputs
};

void merge(stats& a, const stats& b, std::size_t keep) {
  a.checked += b.checked;
  a.misrounded += b.misrounded;
  a.mpfr_calls += b.mpfr_calls;
  if (b.max_ulp > a.max_ulp) a.max_ulp = b.max_ulp, a.max_ulp_at = b.max_ulp_at;
  a.uf_spurious += b.uf_spurious;
  a.uf += b.uf;
  a.of += b.of;
  a.dz += b.dz;
  a.inv += b.inv;
  a.no_inexact += b.no_inexact;
  if (b.has_uf_spurious && (!a.has_uf_spurious || b.first_uf_spurious < a.first_uf_spurious))
    a.first_uf_spurious = b.first_uf_spurious, a.has_uf_spurious = true;
  if (b.has_no_inexact && (!a.has_no_inexact || b.first_no_inexact < a.first_no_inexact))
    a.first_no_inexact = b.first_no_inexact, a.has_no_inexact = true;
  for (std::uint32_t u : b.examples)
    if (a.examples.size() < keep) a.examples.push_back(u);
}

constexpr int kMaxImpl = 4;
struct options {
  const impl* ims[kMaxImpl] = {&impls[0]};
  int nim = 1;
  std::uint64_t from = 0, to = 0xffffffffu, stride = 1;
  unsigned threads = 2;
  std::size_t examples = 10;
  bool flags = true;
  bool hard_scan = false;
};

constexpr int kSin = 0, kCos = 1, kScS = 2, kScC = 3, kFuncs = 4;
const char* const func_names[kFuncs] = {"sin", "cos", "sincos.sin", "sincos.cos"};

// The exception flags, read and cleared directly in MXCSR on x86 (glibc's fetestexcept and
// feclearexcept also go through the x87 environment, about 50 times slower); <cfenv> elsewhere.
// Every operation of the functions under test is SSE on x86-64, so MXCSR holds all their flags.
#if defined(__x86_64__)
constexpr int kInvalid = 1, kDivByZero = 4, kOverflow = 8, kUnderflow = 16, kInexact = 32;
inline void flags_clear() {
  unsigned m = 0;
  __asm__ volatile("stmxcsr %0" : "=m"(m));
  m &= ~0x3fu;
  __asm__ volatile("ldmxcsr %0" : : "m"(m));
}
inline int flags_get() {
  unsigned m = 0;
  __asm__ volatile("stmxcsr %0" : "=m"(m));
  return static_cast<int>(m & 0x3fu);
}
#else
constexpr int kInvalid = FE_INVALID, kDivByZero = FE_DIVBYZERO, kOverflow = FE_OVERFLOW, kUnderflow = FE_UNDERFLOW,
              kInexact = FE_INEXACT;
inline void flags_clear() { std::feclearexcept(FE_ALL_EXCEPT); }
inline int flags_get() { return std::fetestexcept(FE_ALL_EXCEPT); }
#endif

// One result: compares, and accounts its flags.
void account(stats& st, std::uint32_t u, float got, float want, double y, int fl, bool flags, std::size_t keep) {
  ++st.checked;
  const float x = from_u(u);
  const bool x_nan = std::isnan(x), finite = std::isfinite(x);
  bool ok;
  if (!finite) {
    ok = std::isnan(got) && (to_u(got) & 0x00400000u) != 0;
  } else {
    ok = to_u(got) == to_u(want);
    if (std::isfinite(got)) {
      const double e = std::fabs(static_cast<double>(got) - y) / ulp_of(y);
      if (e > st.max_ulp) st.max_ulp = e, st.max_ulp_at = u;
    } else {
      st.max_ulp = INFINITY, st.max_ulp_at = u;
    }
  }
  if (!ok) {
    ++st.misrounded;
    if (st.examples.size() < keep) st.examples.push_back(u);
  }
  if (!flags) return;
  const bool snan = x_nan && (u & 0x00400000u) == 0;
  if ((fl & kUnderflow) != 0) {
    ++st.uf;
    if (std::isfinite(got) && std::fabs(got) >= 0x1p-126f) {
      ++st.uf_spurious;
      if (!st.has_uf_spurious) st.first_uf_spurious = u, st.has_uf_spurious = true;
    }
  }
  if ((fl & kOverflow) != 0) ++st.of;
  if ((fl & kDivByZero) != 0) ++st.dz;
  if ((fl & kInvalid) != 0 && !snan && !std::isinf(x)) ++st.inv;
  if (finite && (u & 0x7fffffffu) != 0 && (fl & kInexact) == 0) {
    ++st.no_inexact;
    if (!st.has_no_inexact) st.first_no_inexact = u, st.has_no_inexact = true;
  }
}

void work(const options& o, std::uint64_t lo, std::uint64_t hi, stats (&sts)[kMaxImpl][kFuncs]) {
  for (std::uint64_t k = lo; k < hi; ++k) {
    const std::uint32_t u = static_cast<std::uint32_t>(o.from + k * o.stride);
    const float x = from_u(u);
    double ys = 0, yc = 0;
    float ws = 0, wc = 0;
    if (std::isfinite(x)) {
      ::sincos(static_cast<double>(x), &ys, &yc);
      ws = reference(x, ys, false, sts[0][kSin].mpfr_calls);
      wc = reference(x, yc, true, sts[0][kCos].mpfr_calls);
    }
    for (int m = 0; m < o.nim; ++m) {
      const impl& im = *o.ims[m];
      stats(&st)[kFuncs] = sts[m];
      int fl = 0;
      if (o.flags) flags_clear();
      const float s = im.sin(x);
      if (o.flags) fl = flags_get(), flags_clear();
      account(st[kSin], u, s, ws, ys, fl, o.flags, o.examples);
      const float c = im.cos(x);
      if (o.flags) fl = flags_get(), flags_clear();
      account(st[kCos], u, c, wc, yc, fl, o.flags, o.examples);
      const pair sc = im.sincos(x);
      if (o.flags) fl = flags_get();
      // sincos's flags are those of both halves; account them once, on the sine.
      account(st[kScS], u, sc.s, ws, ys, fl, o.flags, o.examples);
      account(st[kScC], u, sc.c, wc, yc, 0, false, o.examples);
    }
  }
}

#if defined(ROTKIT_EXHAUSTIVE_HAVE_CR)
// --hard-scan: the rounding tests of the correctly rounded kernel.
int hard_scan(const options& o) {
  const std::uint64_t n = (o.to - o.from) / o.stride + 1;
  std::atomic<std::uint64_t> next{0}, dbl_hard[2] = {0, 0}, flt_hard[2] = {0, 0};
  std::mutex mu;
  std::vector<std::uint32_t> soft_hard[2];
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < o.threads; ++t)
    pool.emplace_back([&] {
      std::uint64_t dh[2] = {0, 0}, fh[2] = {0, 0};
      std::vector<std::uint32_t> sh[2];
      for (;;) {
        const std::uint64_t lo = next.fetch_add(65536);
        if (lo >= n) break;
        const std::uint64_t hi = lo + 65536 < n ? lo + 65536 : n;
        for (std::uint64_t k = lo; k < hi; ++k) {
          const std::uint32_t u = static_cast<std::uint32_t>(o.from + k * o.stride), ax = u & 0x7fffffffu;
          if (ax < 0x39800000u || ax >= 0x7f800000u) continue;
          const float x = from_u(u);
          const rotkit::detail::sinf_cr_frac f = rotkit::detail::sinf_cr_reduce(ax);
          bool h0 = false, h1 = false;
          rotkit::detail::sinf_cr_kernel<0>(f, h0);
          rotkit::detail::sinf_cr_kernel<1>(f, h1);
          if (h0) sh[0].push_back(u);
          if (h1) sh[1].push_back(u);
          const rotkit::detail::sinf_cr_dred red = ax < 0x44800000u ? rotkit::detail::sinf_cr_dreduce_small(x)
                                                                    : rotkit::detail::sinf_cr_dreduce_large(x, ax);
          const double z = red.f * red.f;
          if (rotkit::detail::sinf_cr_dhard(rotkit::detail::sinf_cr_dpoly<0>(red.f, z, red.n))) ++dh[0];
          if (rotkit::detail::sinf_cr_dhard(rotkit::detail::sinf_cr_dpoly<1>(red.f, z, red.n))) ++dh[1];
          const rotkit::detail::sinf_cr_fred fred = rotkit::detail::sinf_cr_freduce(ax);
          std::uint32_t bits = 0;
          if (!rotkit::detail::sinf_cr_fkernel<0>(fred, bits)) ++fh[0];
          if (!rotkit::detail::sinf_cr_fkernel<1>(fred, bits)) ++fh[1];
        }
      }
      std::lock_guard<std::mutex> g(mu);
      for (int out = 0; out < 2; ++out) {
        dbl_hard[out] += dh[out];
        flt_hard[out] += fh[out];
        soft_hard[out].insert(soft_hard[out].end(), sh[out].begin(), sh[out].end());
      }
    });
  for (auto& th : pool) th.join();
  for (int out = 0; out < 2; ++out) {
    std::printf("%s: double path's test fails on %" PRIu64 " inputs; float-only path's fast step's on %" PRIu64
                ", its accurate step's on %zu\n",
                out == 0 ? "sin" : "cos", dbl_hard[out].load(), flt_hard[out].load(), soft_hard[out].size());
    for (std::uint32_t u : soft_hard[out]) {
      bool h = false;
      const std::uint32_t guess =
          out == 0 ? rotkit::detail::sinf_cr_kernel<0>(rotkit::detail::sinf_cr_reduce(u & 0x7fffffffu), h)
                   : rotkit::detail::sinf_cr_kernel<1>(rotkit::detail::sinf_cr_reduce(u & 0x7fffffffu), h);
      const float want = mpfr_ref(from_u(u & 0x7fffffffu), out == 1);
      std::printf("  x = %a (0x%08x): kernel 0x%08x, correctly rounded %a (0x%08x)%s\n", static_cast<double>(from_u(u)),
                  u, guess, static_cast<double>(want), to_u(want), guess == to_u(want) ? "" : "  <- differs");
    }
  }
  return 0;
}
#endif

int spot_check() {
  // 2^16 inputs spread over all binades: the filtered reference against MPFR directly.
  std::uint64_t calls = 0;
  int bad = 0;
  for (std::uint32_t k = 0; k < 65536; ++k) {
    const std::uint32_t u = k * 65537u + 12345u;
    const float x = from_u(u);
    if (!std::isfinite(x)) continue;
    double ys, yc;
    ::sincos(static_cast<double>(x), &ys, &yc);
    if (to_u(reference(x, ys, false, calls)) != to_u(mpfr_ref(x, false)) ||
        to_u(reference(x, yc, true, calls)) != to_u(mpfr_ref(x, true)))
      ++bad, std::fprintf(stderr, "spot check: reference differs from MPFR at %a\n", static_cast<double>(x));
  }
  return bad;
}

bool parse_u64(const char* s, std::uint64_t& v, int base) {
  char* end = nullptr;
  v = std::strtoull(s, &end, base);
  return end != s && *end == 0;
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    bool ok = true;
    if (a == "--impl" && v) {
      // A comma-separated list: every implementation is checked in the same pass.
      o.nim = 0;
      std::string list = v;
      for (std::size_t p0 = 0; ok && p0 <= list.size();) {
        const std::size_t p1 = list.find(',', p0) == std::string::npos ? list.size() : list.find(',', p0);
        const std::string name = list.substr(p0, p1 - p0);
        const impl* found = nullptr;
        for (const impl& m : impls)
          if (name == m.name) found = &m;
        ok = found != nullptr && o.nim < kMaxImpl;
        if (ok) o.ims[o.nim++] = found;
        p0 = p1 + 1;
      }
      ++i;
    } else if (a == "--from" && v) {
      ok = parse_u64(v, o.from, 16), ++i;
    } else if (a == "--to" && v) {
      ok = parse_u64(v, o.to, 16), ++i;
    } else if (a == "--stride" && v) {
      ok = parse_u64(v, o.stride, 0) && o.stride > 0, ++i;
    } else if (a == "--threads" && v) {
      std::uint64_t t = 0;
      ok = parse_u64(v, t, 0) && t > 0 && t <= 64, o.threads = static_cast<unsigned>(t), ++i;
    } else if (a == "--examples" && v) {
      std::uint64_t t = 0;
      ok = parse_u64(v, t, 0), o.examples = t, ++i;
    } else if (a == "--hard-scan") {
      o.hard_scan = true;
    } else if (a == "--no-flags") {
      o.flags = false;
    } else {
      ok = false;
    }
    if (!ok || o.from > o.to || o.to > 0xffffffffu) {
      std::fprintf(stderr,
                   "usage: exhaustive [--impl current,host,soft,glibc (any of them, comma-separated)] [--from HEX] "
                   "[--to HEX] [--stride S] [--threads N] [--examples K] [--no-flags] [--hard-scan]\n");
      return 1;
    }
  }
#if defined(ROTKIT_EXHAUSTIVE_HAVE_CR)
  if (o.hard_scan) return hard_scan(o);
#endif
  if (spot_check() != 0) return 2;
  const std::uint64_t n = (o.to - o.from) / o.stride + 1;
  std::printf("inputs 0x%08" PRIx64 " .. 0x%08" PRIx64 " stride %" PRIu64 " (%" PRIu64 " inputs), %u threads\n", o.from,
              o.to, o.stride, n, o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  // Work is handed out in blocks of 2^16 inputs.
  constexpr std::uint64_t block = 65536;
  std::atomic<std::uint64_t> next{0};
  std::mutex mu;
  static stats totals[kMaxImpl][kFuncs];
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < o.threads; ++t)
    pool.emplace_back([&] {
      static thread_local stats st[kMaxImpl][kFuncs];
      for (;;) {
        const std::uint64_t lo = next.fetch_add(block);
        if (lo >= n) break;
        work(o, lo, lo + block < n ? lo + block : n, st);
      }
      std::lock_guard<std::mutex> g(mu);
      for (int m = 0; m < o.nim; ++m)
        for (int f = 0; f < kFuncs; ++f) merge(totals[m][f], st[m][f], o.examples);
    });
  for (auto& th : pool) th.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::uint64_t bad = 0;
  for (int m = 0; m < o.nim; ++m)
    for (int f = 0; f < kFuncs; ++f) {
      const impl* const im = o.ims[m];
      if (f == 0) std::printf("impl %s (MPFR calls are counted with the first implementation)\n", im->name);
      const stats& s = totals[m][f];
      bad += s.misrounded;
      std::printf("%-11s checked %" PRIu64 ", misrounded %" PRIu64 ", max %.4f ULP (at %a), MPFR calls %" PRIu64 "\n",
                  func_names[f], s.checked, s.misrounded, s.max_ulp, static_cast<double>(from_u(s.max_ulp_at)),
                  s.mpfr_calls);
      if (o.flags) {
        std::printf("%-11s flags: underflow %" PRIu64 " (with a normal result %" PRIu64 "), overflow %" PRIu64
                    ", divbyzero %" PRIu64 ", invalid (non-sNaN input) %" PRIu64 ", inexact missing %" PRIu64 "\n",
                    func_names[f], s.uf, s.uf_spurious, s.of, s.dz, s.inv, s.no_inexact);
        if (s.has_uf_spurious)
          std::printf("  first spurious underflow at x = %a\n", static_cast<double>(from_u(s.first_uf_spurious)));
        if (s.has_no_inexact)
          std::printf("  first missing inexact at x = %a\n", static_cast<double>(from_u(s.first_no_inexact)));
      }
      for (std::uint32_t u : s.examples) {
        const float x = from_u(u);
        const float got = (f == kSin)   ? im->sin(x)
                          : (f == kCos) ? im->cos(x)
                          : (f == kScS) ? im->sincos(x).s
                                        : im->sincos(x).c;
        const float want = std::isfinite(x) ? mpfr_ref(x, f == kCos || f == kScC) : NAN;
        std::printf("  %s(%a) = %a, correctly rounded %a\n", func_names[f], static_cast<double>(x),
                    static_cast<double>(got), static_cast<double>(want));
      }
    }
  std::printf("time %.1f s\n", secs);
  return bad == 0 ? 0 : 3;
}
