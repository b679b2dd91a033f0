// The error figures every accuracy test and `tarmac bench` report.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/coverage_error.h"

using namespace tarmac;

TEST(CoverageError, CountsOnlyPixelsEitherImageCovers) {
    std::vector<double> reference(1000, 0.0), image(1000, 0.0);
    for (int i = 0; i < 100; ++i) reference[size_t(i)] = 1.0;
    for (int i = 0; i < 100; ++i) image[size_t(i)] = 0.9; // 0.1 off everywhere it paints
    image[500] = 0.5;                                    // and one stray pixel
    CoverageError e = coverageError(image, reference);
    EXPECT_EQ(e.active, 101u);
    EXPECT_NEAR(e.mean, (100 * 0.1 + 0.5) / 101, 1e-12);
    EXPECT_NEAR(e.p99, 0.1, 1e-12); // the 99th percentile of 101 values is the 100th
    EXPECT_DOUBLE_EQ(e.max, 0.5);
    EXPECT_NEAR(e.ink(), 90.5 / 100, 1e-12);
}

TEST(CoverageError, EmptyImagesAgree) {
    std::vector<double> none(10, 0.0), some(10, 0.0);
    some[3] = 0.25;
    EXPECT_EQ(coverageError(none, none).active, 0u);
    EXPECT_EQ(coverageError(none, none).ink(), 1.0);
    EXPECT_TRUE(std::isinf(coverageError(some, none).ink()));
    EXPECT_EQ(coverageError(none, some).ink(), 0.0);
}
