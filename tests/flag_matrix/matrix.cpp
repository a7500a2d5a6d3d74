// tests/flag_matrix/matrix.cpp — rotkit gives the bits of constant evaluation under any compiler
// flags. Every family of tests/flag_matrix/cases.hpp is evaluated
//   * in constant evaluation (one constexpr table per family, in this translation unit),
//   * at run time on inputs the optimiser cannot see (the case index passes through a volatile),
//   * at run time on inputs the optimiser can see (the first `visible_cases` cases of each family,
//     called with literal indices, so that it may inline and fold them as it likes),
// and the results are compared bit for bit. tools/flag_matrix.sh builds this file once per option
// set (compiler, -O level, -std, -ffp-contract, -march; the Cortex-M4F under QEMU) and runs it;
// the output ends with
//   flag-matrix: <N> results compared (<opaque> opaque, <visible> visible), <M> mismatches
// and the exit status is 0 only if M = 0. Built with -DROTKIT_FLAG_MATRIX_CONTROL it also
// evaluates an unfenced copy of two kernels (the negative control) and succeeds only if that copy
// does mismatch and nothing else does (run with FMA and contraction on).
// covers: REQ-FW-9
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

#include <unistd.h>  // write: POSIX on the host, newlib's semihosting on the Cortex-M4F

#include "cases.hpp"

namespace {

namespace fm = rotkit_flag_matrix;
using fm::family;

void put(const char* s) noexcept {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  (void)!write(1, s, n);
}
void put_u(std::size_t v) noexcept {
  char buf[24];
  std::size_t i = sizeof buf;
  buf[--i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  put(buf + i);
}
void put_hex(std::uint32_t v) noexcept {
  char buf[11] = "0x00000000";
  for (int k = 9; k >= 2; --k) {
    const std::uint32_t d = v & 0xFu;
    buf[k] = static_cast<char>(d < 10 ? '0' + d : 'a' + (d - 10));
    v >>= 4;
  }
  put(buf);
}

struct tally {
  std::size_t results = 0, opaque = 0, visible = 0, mismatches = 0, control_mismatches = 0, reported = 0;
  // FNV-1a (64-bit; Fowler, Noll, Vo: offset basis and prime) over the bytes of every run-time
  // word of the opaque cases outside the negative control, little-endian: equal across builds
  // and rotkit versions exactly when those results are.
  std::uint64_t fnv = 0xcbf29ce484222325u;
};

constexpr bool is_control(family f) noexcept {
#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
  return f == family::control_f || f == family::control_d;
#else
  static_cast<void>(f);
  return false;
#endif
}

template <family F>
void compare(tally& t, const fm::table<F>& expected, std::size_t i, const fm::words& got, bool visible) noexcept {
  using tab = fm::table<F>;
  bool bad = false;
  for (std::size_t k = 0; k < tab::words_per_case; ++k) {
    if (got.w[k] == expected.w[i * tab::words_per_case + k]) continue;
    bad = true;
    if (t.reported < 20 && !is_control(F)) {
      ++t.reported;
      put("MISMATCH ");
      put(fm::info(F).name);
      put(visible ? " visible case " : " case ");
      put_u(i);
      put(" word ");
      put_u(k);
      put(": run time ");
      put_hex(got.w[k]);
      put(", constant evaluation ");
      put_hex(expected.w[i * tab::words_per_case + k]);
      put("\n");
    }
  }
  if (!visible && !is_control(F)) {
    for (std::size_t k = 0; k < tab::words_per_case; ++k)
      for (unsigned b = 0; b < 32; b += 8) t.fnv = (t.fnv ^ ((got.w[k] >> b) & 0xFFu)) * 0x100000001b3u;
  }
  t.results += tab::results_per_case;
  (visible ? t.visible : t.opaque) += tab::results_per_case;
  if (bad) (is_control(F) ? t.control_mismatches : t.mismatches) += 1;
}

// The index goes through a volatile: the optimiser sees neither the inputs nor the results.
std::size_t hide(std::size_t i) noexcept {
  volatile std::size_t v = i;
  return v;
}

inline constexpr std::size_t visible_cases = 4;

template <family F, std::size_t... I>
void run_visible(tally& t, const fm::table<F>& expected, std::index_sequence<I...>) noexcept {
  // evaluate(F, I) with literal arguments in a run-time context: the optimiser may inline and fold.
  (compare<F>(t, expected, I, fm::evaluate(F, I), true), ...);
}

// ROTKIT_FLAG_MATRIX_FMA_ATTRIBUTE: the run-time evaluation is compiled for FMA by a target
// attribute (x86-64), in a translation unit compiled without it: rotkit's code inlined there is
// fenced only with ROTKIT_ALWAYS_FENCE (detail/fence.hpp).
#if defined(ROTKIT_FLAG_MATRIX_FMA_ATTRIBUTE)
#define ROTKIT_FLAG_MATRIX_TARGET __attribute__((target("fma"), flatten))
#else
#define ROTKIT_FLAG_MATRIX_TARGET
#endif

template <family F>
ROTKIT_FLAG_MATRIX_TARGET void run_family(tally& t) noexcept {
  static constexpr fm::table<F> expected = fm::compute<F>();
  for (std::size_t i = 0; i < fm::table<F>::cases; ++i) compare<F>(t, expected, i, fm::evaluate(F, hide(i)), false);
  run_visible<F>(t, expected, std::make_index_sequence<visible_cases>{});
}

// The quarter turns of constant evaluation are exact: every matrix entry is 0 or +-1.
template <family F>
constexpr bool all_exact_quarter_entries() noexcept {
  constexpr fm::table<F> t = fm::compute<F>();
  using T = std::conditional_t<F == family::quarter_f, float, double>;
  constexpr std::size_t per = sizeof(T) / 4;
  for (std::size_t k = 0; k < t.w.size(); k += per) {
    std::uint64_t b = t.w[k];
    if (per == 2) b |= std::uint64_t{t.w[k + 1]} << 32;
    const T v = rotkit::detail::from_bits<T>(static_cast<rotkit::detail::bits_t<T>>(b));
    if (!(v == T(0) || v == T(1) || v == T(-1))) return false;
  }
  return true;
}
static_assert(all_exact_quarter_entries<family::quarter_f>(),
              "float quarter turns must be exact in constant evaluation");
static_assert(all_exact_quarter_entries<family::quarter_d>(),
              "double quarter turns must be exact in constant evaluation");

template <std::size_t... F>
void run_all(tally& t, std::index_sequence<F...>) noexcept {
  (run_family<static_cast<family>(F)>(t), ...);
}

}  // namespace

extern "C" int rotkit_flag_matrix_main() {
  tally t;
  run_all(t, std::make_index_sequence<fm::family_count>{});
  put("flag-matrix: ");
  put_u(t.results);
  put(" results compared (");
  put_u(t.opaque);
  put(" opaque, ");
  put_u(t.visible);
  put(" visible), ");
  put_u(t.mismatches);
  put(t.mismatches == 1 ? " mismatch\n" : " mismatches\n");
  put("flag-matrix: FNV-1a of the opaque run-time results: ");
  put_hex(static_cast<std::uint32_t>(t.fnv >> 32));
  put_hex(static_cast<std::uint32_t>(t.fnv));  // high word, then low word
  put("\n");
#if defined(ROTKIT_FLAG_MATRIX_CONTROL)
  put("flag-matrix: negative control: ");
  put_u(t.control_mismatches);
  put(" mismatching cases of the unfenced copy (must be > 0)\n");
  return t.mismatches == 0 && t.control_mismatches > 0 ? 0 : 1;
#else
  return t.mismatches == 0 ? 0 : 1;
#endif
}

#if !defined(ROTKIT_FLAG_MATRIX_NO_MAIN)
int main() { return rotkit_flag_matrix_main(); }
#endif
