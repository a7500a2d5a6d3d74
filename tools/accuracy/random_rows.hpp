// The random rows of the accuracy tool: N samples per row (half uniform in the range, half
// log-uniform in magnitude, or the special ranges), each measured by a check of checks.hpp, for
// every group that options::groups selects.
#ifndef ROTKIT_ACCURACY_RANDOM_ROWS_HPP
#define ROTKIT_ACCURACY_RANDOM_ROWS_HPP

#include <chrono>

#include "checks.hpp"
#include "options.hpp"
#include "stats.hpp"

namespace accuracy {

// What the random rows add up besides their table rows.
struct random_totals {
  shared_histogram hist;               // double math::sin errors (with --histogram)
  double group_cpu[group_count] = {};  // CPU seconds (all threads) per group
};

// The random rows of T (float or double) for every selected group, appended to out.
template <class T>
void run_random_rows(const options& o, std::chrono::steady_clock::time_point t0, report& out, random_totals& totals);

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_RANDOM_ROWS_HPP
