// How far an image's coverage is from the reference's: over the pixels that either
// covers (so a mostly empty view does not dilute it), the mean and 99th percentile of
// |image - reference|, the largest, and the ink ratio (sum image / sum reference).
#pragma once
#include <cstddef>
#include <vector>

namespace tarmac {

struct CoverageError {
    size_t active = 0; // pixels either image covers
    double mean = 0, p99 = 0, max = 0;
    double inkImage = 0, inkReference = 0;
    double ink() const; // 1 when both are empty
};

CoverageError coverageError(const std::vector<double>& image, const std::vector<double>& reference);

} // namespace tarmac
