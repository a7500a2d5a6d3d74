// The accuracy tool's output: the tables of every row (sorted by function, type and range), the
// worst inputs, the sincos bit-identity count and the notes, to standard output; and the CSV of
// the double math::sin histogram.
#ifndef ROTKIT_ACCURACY_REPORT_HPP
#define ROTKIT_ACCURACY_REPORT_HPP

#include <string>

#include "stats.hpp"

namespace accuracy {

// Sorts rep.rows and prints the tables.
void print_tables(report& rep);

// Writes the histogram as CSV (bins of 0.01 ULP, rotkit and glibc counts); exits with status 1 if
// the file cannot be written.
void write_histogram(const std::string& file, const histogram& h);

}  // namespace accuracy

#endif  // ROTKIT_ACCURACY_REPORT_HPP
