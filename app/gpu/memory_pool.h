// Device memory suballocated from large blocks, so that a scene's buffers and images and a
// frame loop's targets cost a few vkAllocateMemory calls, not one each (a host renderer
// lives within maxMemoryAllocationCount, as few as 4096, with its own allocations too).
// Buffers and optimal-tiling images take separate blocks, so bufferImageGranularity never
// applies between neighbours. Thread-safe: a scene prepared off the frame allocates on
// its worker thread.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

namespace tarmac {

struct Device;

// First-fit ranges within one block: offsets aligned as asked, freed ranges merged with
// their free neighbours. Pure bookkeeping, tested on its own.
class RangeAllocator {
public:
    explicit RangeAllocator(VkDeviceSize size) : size_(size) { free_[0] = size; }
    std::optional<VkDeviceSize> allocate(VkDeviceSize size, VkDeviceSize alignment);
    void release(VkDeviceSize offset, VkDeviceSize size);
    bool empty() const { return free_.size() == 1 && free_.begin()->second == size_; }
    VkDeviceSize size() const { return size_; }

private:
    VkDeviceSize size_;
    std::map<VkDeviceSize, VkDeviceSize> free_; // offset -> size
};

// Where an object's memory lies: its block's memory at an offset, mapped when host-visible.
struct MemorySlice {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0, size = 0;
    void* mapped = nullptr;
    uint32_t block = UINT32_MAX;
};

class MemoryPool {
public:
    // Blocks of this size; a request over a quarter of it gets a block of its own.
    static constexpr VkDeviceSize kBlockSize = VkDeviceSize(16) << 20;

    // Holds copies of what it needs, not the Device: a Device is a plain struct that is
    // copied into worker devices and may move.
    explicit MemoryPool(const Device& dev);
    ~MemoryPool(); // frees every block: after every object in them is destroyed
    MemoryPool(const MemoryPool&) = delete;
    MemoryPool& operator=(const MemoryPool&) = delete;

    MemorySlice allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags props, bool forImage);
    void release(const MemorySlice& slice);
    size_t blockCount() const;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t type = 0;
        bool forImage = false, dedicated = false, hostVisible = false;
        void* mapped = nullptr;
        RangeAllocator ranges{0};
    };
    VkDevice device_;
    const VkAllocationCallbacks* allocator_;
    VkPhysicalDeviceMemoryProperties memory_;
    mutable std::mutex mutex_;
    std::vector<Block> blocks_; // a freed block keeps its index, with null memory
};

} // namespace tarmac
