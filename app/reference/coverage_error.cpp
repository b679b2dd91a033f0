#include "reference/coverage_error.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

double CoverageError::ink() const {
    return inkReference > 0 ? inkImage / inkReference : (inkImage > 0 ? INFINITY : 1.0);
}

CoverageError coverageError(const std::vector<double>& image, const std::vector<double>& reference) {
    CoverageError e;
    std::vector<double> errors;
    size_t n = std::min(image.size(), reference.size());
    for (size_t i = 0; i < n; ++i) {
        e.inkImage += image[i];
        e.inkReference += reference[i];
        if (image[i] > 0 || reference[i] > 0) errors.push_back(std::abs(image[i] - reference[i]));
    }
    e.active = errors.size();
    if (errors.empty()) return e;
    std::sort(errors.begin(), errors.end());
    for (double x : errors) e.mean += x;
    e.mean /= double(errors.size());
    e.p99 = errors[std::min(errors.size() - 1, size_t(0.99 * double(errors.size())))];
    e.max = errors.back();
    return e;
}

} // namespace tarmac
