// The suballocator's bookkeeping (gpu/memory_pool.h): aligned first fit, merging on
// release, and a block that comes back whole; the pool itself runs under the validation
// layer in every render test (overlapping or misaligned bindings are validation errors).
#include <gtest/gtest.h>

#include <random>

#include "gpu/memory_pool.h"

using namespace tarmac;

TEST(RangeAllocator, AlignedFirstFitAndMergeOnRelease) {
    RangeAllocator r(1024);
    auto a = r.allocate(100, 1), b = r.allocate(100, 256), c = r.allocate(10, 64);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(*a, 0u);
    EXPECT_EQ(*b, 256u); // aligned up past a
    EXPECT_EQ(*c, 128u); // first fit: the gap between a and b
    EXPECT_FALSE(r.allocate(1024, 1)); // no room for the whole block
    r.release(*b, 100);
    r.release(*a, 100);
    EXPECT_FALSE(r.empty());
    r.release(*c, 10);
    EXPECT_TRUE(r.empty()); // every gap merged back into one range
    EXPECT_EQ(*r.allocate(1024, 1), 0u);
}

TEST(RangeAllocator, RandomAllocationsNeverOverlapAndAllComeBack) {
    std::mt19937 rng(3);
    RangeAllocator r(1 << 20);
    std::vector<std::pair<VkDeviceSize, VkDeviceSize>> live;
    for (int step = 0; step < 20000; ++step) {
        if (live.empty() || rng() % 3 != 0) {
            VkDeviceSize size = 1 + rng() % 5000, align = VkDeviceSize(1) << (rng() % 9);
            if (auto at = r.allocate(size, align)) {
                EXPECT_EQ(*at % align, 0u);
                EXPECT_LE(*at + size, VkDeviceSize(1) << 20);
                for (auto [o, s] : live) ASSERT_TRUE(*at + size <= o || o + s <= *at) << "overlap at step " << step;
                live.push_back({*at, size});
            }
        } else {
            size_t k = rng() % live.size();
            r.release(live[k].first, live[k].second);
            live.erase(live.begin() + long(k));
        }
    }
    for (auto [o, s] : live) r.release(o, s);
    EXPECT_TRUE(r.empty());
}
