// tools/accuracy/main.cpp — ULP error of rotkit's math functions against MPFR, next to glibc.
//
// Build and run (from the repository root; run.sh does exactly this and passes its arguments on):
//   mkdir -p build/accuracy
//   g++ -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion
//       -Wshadow -Wdouble-promotion -Wold-style-cast -Werror -Iinclude -Itests -pthread
//       tools/accuracy/*.cpp -o build/accuracy/accuracy -lmpfr -lgmp              (one line)
//   build/accuracy/accuracy [--samples N] [--threads N] [--seed S] [--histogram FILE]
//                  [--only GROUPS] [--exhaustive-float[=FUNCS]] [--exhaustive-strict]
//                  [--exhaustive-slice K] [--exhaustive-chunks A:B]
//   or simply: tools/accuracy/run.sh [same options]
//
// Files: main.cpp (this), options.cpp/hpp (the command line), random_rows.cpp/hpp (the random rows:
// sampling, ranges and the one templated sample_body), checks.hpp (what a sample of each group
// measures), exhaustive.cpp/hpp (the exhaustive float mode), report.cpp/hpp (the tables and the
// histogram CSV), stats.hpp (error statistics and rows).
//
// Options:
//   --samples N          random samples per row (default 1000000; 0 skips the random rows)
//   --threads N          worker threads (default 2). Results do not depend on timing; the mean
//                        ULP's last digits may depend on N (sums are split per thread).
//   --seed S             base seed of the counter-based generator (default 20240601)
//   --histogram FILE     CSV of the double math::sin errors (all its rows), bins of 0.01 ULP,
//                        rotkit and glibc counts side by side
//   --only GROUPS        only these random-row groups, comma-separated, from: trig (sin/cos/
//                        sincos), degrees, turns, gradians, atan, atan2, sqrt, hypot, tan (radians),
//                        tan-units (degrees/turns/gradians), asin-acos; or "inverse" for the last
//                        three (default: all)
//   --exhaustive-float   add rows for math::sin and math::cos over all 2^32 float bit patterns
//   --exhaustive-float=FUNCS
//                        the same for the functions FUNCS, comma-separated, from sin cos tan asin
//                        acos atan sqrt, or all (e.g. --exhaustive-float=tan,asin,acos,atan)
//   --exhaustive-strict  with --exhaustive-float[=FUNCS]: MPFR for every input (hours, see below);
//                        alone it means --exhaustive-float --exhaustive-strict
//   --exhaustive-slice K with --exhaustive-float: only K of the 256 chunks of 2^24 inputs,
//                        evenly spaced (to time the full run: it takes about 256/K times longer)
//   --exhaustive-chunks A:B with --exhaustive-float: only chunks A to B - 1 (0 <= A < B <= 256;
//                        chunk k holds the bit patterns k * 2^24 to (k + 1) * 2^24 - 1, e.g. 63
//                        is [0.5, 2)), to compare a region with --exhaustive-strict cheaply
// Exit status: 0; 1 for a usage error; 2 if a spot check of the exhaustive mode's double reference
// fails (nothing printed); 3 if the exhaustive mode found a rotkit result outside a function's
// domain that is not NaN, a zero of the wrong sign, or math::sqrt differing from
// detail::sqrt_integer (the tables are printed first).
//
// Method. Every reference value is MPFR's, computed with tests/mpfr_oracle.hpp at 200 bits;
// error = |computed - exact| / ulp(exact), ulp being that of the target type in the exact
// value's binade (subnormal spacing below the normal range). Each exact value is summarised once
// in MPFR as RN(exact) and (exact - RN(exact)) / ulp (rotkit_test::reference), and each error is
// finished in double arithmetic, exactly for results within a factor 2 of the exact value.
// "% CR" counts results equal to RN(exact) (the MPFR value rounded once to the target type).
// Each random row takes its N samples half uniform in the range and half log-uniform in
// magnitude (from 2^-40, double, or 2^-20, float, up to the bound), random sign; "all finite"
// rows draw random bit patterns and keep the finite ones; "tiny" rows are log-uniform over the
// subnormals and just above them (|x| from 2^-1074 to 2^-1000, float 2^-149 to 2^-120).
// math::sin/cos/sincos and math::tan also get a row "x ≈ kπ/2": within 3 ULPs of k·π/2, k
// log-uniform up to 2^30 (float 2^14), where the remainder of the argument reduction is small
// (for tan: next to its zeros and poles). math::tan also gets "π/2 − d": d log-uniform from
// 2^-40 (float 2^-20) to 1/2, towards the first pole. asin and acos take their own ranges:
// [-1, 1] uniform; |x| <= 1/2 log-uniform from 2^-40 (float 2^-20) ("near 0"); 1 - |x| = k·2^-p
// with k log-uniform in [1, 2^(p-1)] ("near ±1", down to the last ULP below 1); "tiny". Two-argument
// functions draw both arguments that way, independently. The glibc columns evaluate std::sin,
// std::cos, ::sincos, std::atan, std::atan2, std::sqrt, std::hypot (float overloads: sinf, ...)
// on the same samples (and std::tan, std::asin, std::acos); for degrees/turns/gradians glibc has no
// such function, so the column shows what plain code does without rotkit: std::sin(x * k) (and
// std::tan(x * k)), k = RN(2 pi / period) in the same type. Exact poles of tan in those units
// (x = quarter turn + n half turns, exact value infinite) count as correct, error 0, when the
// result is the infinity of C23 tanpi's sign (mpfr_tanu's); any other result there counts as an
// error of +Inf. std::tan(x * k) is never infinite, so glibc's column shows inf for such rows.
//
// Exhaustive float mode. 2^32 inputs through MPFR would take about 4 core-hours per function, so
// by default the reference is glibc's double-precision function of the float input (sincos() for
// sin and cos, tan(), asin(), acos(), atan(), sqrt(): error below 1 double ULP = 2^-29 float
// ULP) and MPFR at 200 bits recomputes every input where that could change a decision: an
// estimated error within 1e-6 ULP of 0.5 (correct rounding), a reference within 8 double ULPs of
// a power of two (the binade of the ULP; for sin and cos not at +-1, which |sin|, |cos| never
// reach), the exact cases (x = +-0, a zero reference as acos(1) = +0, atan(+-Inf), sqrt(+Inf):
// MPFR also checks the sign of zero results), and the maximum:
//   * sin, cos: every input whose estimate is within 1e-6 ULP of the running maximum (when above
//     1/4), so their max ULP (when >= 1/4) is MPFR's, and so is the worst input;
//   * tan, asin, acos, atan, sqrt: the input of largest estimate in each chunk of 2^24 (acos near
//     0 and atan near +-Inf have hundreds of millions of errors within 2^-30 ULP of each other,
//     which the rule above would send to MPFR one by one). The max ULP is MPFR's error at that
//     input, and no input's error exceeds it by more than 2^-27 ULP (twice the estimates' error).
// % CR is MPFR's; the mean is within 1e-8 ULP of MPFR's. Inputs outside a function's domain
// (sin/cos/tan of +-Inf, asin/acos of |x| > 1, sqrt of x < 0, NaN for all) are not measured; they
// must give NaN (counted on stderr). sqrt is also compared, bit for bit, with detail::sqrt_integer,
// the algorithm constant evaluation uses. One input in 4096 (of the measured finite ones) is also
// checked against MPFR to confirm the double reference's error bound (reported on stderr; a
// violation stops the program with exit status 2). --exhaustive-strict sends every input to MPFR
// instead.
#include <chrono>
#include <cstddef>
#include <cstdio>

#include "exhaustive.hpp"
#include "options.hpp"
#include "random_rows.hpp"
#include "report.hpp"
#include "stats.hpp"

int main(int argc, char** argv) {
  using namespace accuracy;
  const options o = parse(argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  report rep;
  random_totals totals;
  if (o.samples > 0) {
    run_random_rows<float>(o, t0, rep, totals);
    run_random_rows<double>(o, t0, rep, totals);
  }
  if (o.samples > 0) {
    std::fprintf(stderr, "CPU seconds per group:");
    for (int g = 0; g < group_count; ++g)
      if (o.groups[static_cast<std::size_t>(g)]) std::fprintf(stderr, " %s %.1f;", group_names[g], totals.group_cpu[g]);
    std::fprintf(stderr, "\n");
  }
  const bool special_ok = !o.exhaustive || run_exhaustive(o, t0, rep);
  print_tables(rep);
  if (!o.histogram_file.empty()) write_histogram(o.histogram_file, totals.hist.h);
  std::fprintf(stderr, "total %.1f s\n", elapsed_s(t0));
  return special_ok ? 0 : 3;
}
