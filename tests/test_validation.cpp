// The checks the render tests rely on are really on: the probe records faults the
// validation layer must report under the settings runProgram pins (as it does for every
// tarmac run), and the same commands done right, which it must not.
#include <gtest/gtest.h>

#include "test_support.h"

using namespace tarmac;

namespace {
size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}
} // namespace

TEST(Validation, SynchronizationHazardsAreReported) {
    test::RunResult missing = test::runProgram(TARMAC_VULKAN_PROBE, {"missing-barrier"});
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    EXPECT_NE(missing.err.find("validation layer: active"), std::string::npos) << missing.err;
    EXPECT_GT(count(missing.err, "validation error:"), 0u) << missing.err;
    EXPECT_GT(count(missing.err, "SYNC-HAZARD-READ-AFTER-WRITE"), 0u) << missing.err;
    test::RunResult right = test::runProgram(TARMAC_VULKAN_PROBE, {"with-barrier"});
    EXPECT_EQ(right.exitCode, 0) << right.err;
    test::expectValidated(right);
}

TEST(Validation, OneBarrierRecordsEveryTransition) {
    // Six images in one transition() call: one left out would still be UNDEFINED when it
    // is cleared as TRANSFER_DST, which the layer reports.
    test::RunResult r = test::runProgram(TARMAC_VULKAN_PROBE, {"six-transitions"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
}
