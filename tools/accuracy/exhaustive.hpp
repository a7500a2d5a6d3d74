// The exhaustive float mode of the accuracy tool: every float bit pattern (or the chunks of 2^24
// of them that --exhaustive-slice / --exhaustive-chunks select) through the functions of
// options::exh_sel, against glibc's double functions and MPFR where they could decide a result.
#ifndef ROTKIT_ACCURACY_EXHAUSTIVE_HPP
#define ROTKIT_ACCURACY_EXHAUSTIVE_HPP

#include <chrono>

#include "options.hpp"
#include "stats.hpp"

namespace accuracy {

// Appends the rows (and notes) of the exhaustive mode to out. Exits with status 2 if a spot check
// of the double reference fails. Returns false if some rotkit result outside the measured domain
// was not NaN, some zero result had the wrong sign, or math::sqrt differed from
// detail::sqrt_integer (the rows are appended all the same).
bool run_exhaustive(const options& o, std::chrono::steady_clock::time_point t0, report& out);

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_EXHAUSTIVE_HPP
