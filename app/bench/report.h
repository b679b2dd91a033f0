// What `tarmac bench` hands over: a table on the terminal, CSV files, and plots drawn by
// gnuplot from those files (frame time against error; the scaling curves).
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "bench/run.h"

namespace tarmac {

void printTable(FILE* out, const BenchResults& r);
// The targets of issue 9 and 10 in sentences, from the figures measured.
void printTargets(FILE* out, const BenchResults& r);

// bench.csv and scaling.csv in `dir`; returns their paths.
std::vector<std::string> writeCsv(const std::string& dir, const BenchResults& r);

// speed_error.png, scaling_segments.png and scaling_size.png in `dir`, from the CSV files,
// by running gnuplot; returns the plots written, or throws with gnuplot's complaint.
std::vector<std::string> writePlots(const std::string& dir, const BenchResults& r);

} // namespace tarmac
