// firmware/suite.cpp — the Cortex-M4F bit-for-bit suite, run under QEMU (mps2-an386).
//
// For every case of firmware/cases.hpp it compares, word for word:
//   run time   the target's own run-time evaluation (VFP code; every input word read through a
//              volatile, so nothing is folded by the cross compiler), and
//   cross      the cross compiler's constant evaluation (constexpr arrays in the image's flash),
// with the HOST compiler's constant evaluation (expected.hpp, written by gen_expected). Tables
// are compared as constants and as generated at run time on the target (the turn_range read
// through a volatile). The float functions of float_path.cpp (the object the float-only check
// inspects) are compared too. A summary goes to the semihosting console; the exit status is 0
// only if every word matched.
//
// rotkit_fw_inject_mismatch (defined in inject_off.cpp / inject_on.cpp, another translation unit,
// so it is not folded) flips one bit of one run-time result: the negative control image must
// then report exactly one mismatch and exit with status 1 (test fw.qemu.negative_control).
// The Cortex-M4F has VFMA.F32, so the target's run time takes the fused exact products of the
// float kernels (detail::fma_exact_product) while both constant evaluations take the unfused ones.
// covers: REQ-DET-6, REQ-DET-8, REQ-FW-7
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <unistd.h>  // write (semihosting, librdimon)

#include "cases.hpp"
#include "expected.hpp"

extern "C" {
extern const bool rotkit_fw_inject_mismatch;
float rotkit_fw_sin_f(float x);
float rotkit_fw_cos_f(float x);
void rotkit_fw_sincos_f(float x, float* s, float* c);
int rotkit_fw_main();
}

namespace {

using rotkit_fw::family;
using rotkit_fw::table;

// ---- console output without printf (no heap, no float formatting) ----
void put(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  (void)write(1, s, n);
}
void put_u(std::size_t v) {
  char buf[24];
  std::size_t i = sizeof buf;
  buf[--i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  put(buf + i);
}
void put_hex(std::uint32_t v) {
  char buf[11] = "0x00000000";
  for (int k = 0; k < 8; ++k) buf[9 - k] = "0123456789abcdef"[(v >> (4 * k)) & 0xFu];
  put(buf);
}

struct tally {
  std::size_t compared = 0;
  std::size_t mismatched = 0;
  std::size_t reported = 0;
  void check(std::uint32_t got, std::uint32_t want, const char* what, const char* name, std::size_t index) {
    ++compared;
    if (got == want) return;
    ++mismatched;
    if (reported++ < 8) {
      put("  MISMATCH ");
      put(what);
      put(" ");
      put(name);
      put(" word ");
      put_u(index);
      put(": ");
      put_hex(got);
      put(" != host ");
      put_hex(want);
      put("\n");
    }
  }
};

tally run_time_total;
tally cross_total;

void report(const char* name, std::size_t words, const tally& run, const tally& cross) {
  put(run.mismatched == 0 && cross.mismatched == 0 ? "ok   " : "FAIL ");
  put(name);
  put(": ");
  put_u(words);
  put(" words; run time == host ");
  put_u(run.compared - run.mismatched);
  put("/");
  put_u(run.compared);
  put(", cross compile time == host ");
  put_u(cross.compared - cross.mismatched);
  put("/");
  put_u(cross.compared);
  put("\n");
}

void add(tally& total, const tally& t) {
  total.compared += t.compared;
  total.mismatched += t.mismatched;
}

// The cross compiler's constant evaluation, in flash.
template <family F>
inline constexpr auto cross_family = rotkit_fw::compute<F>();
template <table T>
inline constexpr auto cross_table = rotkit_fw::table_constant<T>();
// Room for a table generated at run time: in .bss (zero-initialised, no constructor), not on
// the stack. A function-local static would need a guard (and libstdc++'s __cxa_guard_*).
template <table T>
std::remove_const_t<decltype(cross_table<T>)> run_time_table{};

template <family F>
void check_family() {
  constexpr rotkit_fw::family_info fi = rotkit_fw::info(F);
  constexpr std::size_t index = static_cast<std::size_t>(F);
  static_assert(rotkit_fw::expected::family_sizes[index] == fi.cases * fi.words,
                "expected.hpp does not match cases.hpp: rebuild rotkit_fw_expected");
  const std::uint32_t* host = rotkit_fw::expected::families[index];
  tally run;
  tally cross;
  for (std::size_t i = 0; i < fi.cases; ++i) {
    rotkit_fw::input in = rotkit_fw::make_input(F, i);
    for (std::uint64_t& w : in.u) {
      volatile std::uint64_t opaque = w;
      w = opaque;
    }
    volatile std::size_t opaque_i = i;
    rotkit_fw::words w = rotkit_fw::evaluate(F, in, opaque_i);
    if (index == 0 && i == 3 && rotkit_fw_inject_mismatch) w.w[0] ^= 1u;
    for (std::size_t k = 0; k < fi.words; ++k) {
      const std::size_t at = i * fi.words + k;
      run.check(w.w[k], host[at], "run time", fi.name, at);
      cross.check(cross_family<F>[at], host[at], "cross compile time", fi.name, at);
    }
  }
  report(fi.name, fi.cases * fi.words, run, cross);
  add(run_time_total, run);
  add(cross_total, cross);
}

template <table T>
void check_table() {
  constexpr std::size_t index = static_cast<std::size_t>(T);
  static_assert(rotkit_fw::expected::table_sizes[index] == cross_table<T>.size(),
                "expected.hpp does not match cases.hpp: rebuild rotkit_fw_expected");
  const std::uint32_t* host = rotkit_fw::expected::tables[index];
  // Generated at run time on the target: the range is opaque, so this is the generator's code
  // running on the Cortex-M4F (soft double inside: lut's generators work in double).
  volatile std::int64_t den = 1;
  const rotkit::lut::turn_range full{0, 1, den};
  const rotkit::lut::turn_range quarter{0, 1, 4 * den};
  auto& run_time = run_time_table<T>;
  run_time = rotkit_fw::table_words(rotkit_fw::generate<T>(full, quarter));
  tally run;
  tally cross;
  for (std::size_t k = 0; k < run_time.size(); ++k) {
    run.check(run_time[k], host[k], "run time", rotkit_fw::table_name(T), k);
    cross.check(cross_table<T>[k], host[k], "cross compile time", rotkit_fw::table_name(T), k);
  }
  report(rotkit_fw::table_name(T), run_time.size(), run, cross);
  add(run_time_total, run);
  add(cross_total, cross);
}

// float_path.cpp's functions (the object the float-only check inspects) on the trig_rad_f inputs.
void check_float_path() {
  constexpr family F = family::trig_rad_f;
  constexpr rotkit_fw::family_info fi = rotkit_fw::info(F);
  const std::uint32_t* host = rotkit_fw::expected::families[0];
  tally run;
  for (std::size_t i = 0; i < fi.cases; ++i) {
    volatile std::uint64_t opaque = rotkit_fw::make_input(F, i).u[0];
    rotkit_fw::input in = rotkit_fw::make_input(F, i);
    in.u[0] = opaque;
    const float x = rotkit_fw::radian_input<float>(in, i);
    float s = 0.0f;
    float c = 0.0f;
    rotkit_fw_sincos_f(x, &s, &c);
    run.check(rotkit::detail::to_bits(rotkit_fw_sin_f(x)), host[i * fi.words + 0], "float_path", "rotkit_fw_sin_f", i);
    run.check(rotkit::detail::to_bits(rotkit_fw_cos_f(x)), host[i * fi.words + 1], "float_path", "rotkit_fw_cos_f", i);
    run.check(rotkit::detail::to_bits(s), host[i * fi.words + 2], "float_path", "rotkit_fw_sincos_f", i);
    run.check(rotkit::detail::to_bits(c), host[i * fi.words + 3], "float_path", "rotkit_fw_sincos_f", i);
  }
  report("float_path.cpp (sin, cos, sincos)", fi.cases * fi.words, run, tally{});
  add(run_time_total, run);
}

template <std::size_t... I>
void check_families(std::index_sequence<I...>) {
  (check_family<static_cast<family>(I)>(), ...);
}
template <std::size_t... I>
void check_tables(std::index_sequence<I...>) {
  (check_table<static_cast<table>(I)>(), ...);
}

}  // namespace

int rotkit_fw_main() {
  put("rotkit Cortex-M4F suite: target results vs the host compiler's constant evaluation\n");
  check_families(std::make_index_sequence<rotkit_fw::family_count>{});
  check_tables(std::make_index_sequence<rotkit_fw::table_count>{});
  check_float_path();
  const std::size_t bad = run_time_total.mismatched + cross_total.mismatched;
  put("summary: run time ");
  put_u(run_time_total.compared - run_time_total.mismatched);
  put("/");
  put_u(run_time_total.compared);
  put(" words equal, cross compile time ");
  put_u(cross_total.compared - cross_total.mismatched);
  put("/");
  put_u(cross_total.compared);
  put(" words equal: ");
  put_u(bad);
  put(bad == 1 ? " mismatch\n" : " mismatches\n");
  return bad == 0 ? 0 : 1;
}
