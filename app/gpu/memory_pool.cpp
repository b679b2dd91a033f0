#include "gpu/memory_pool.h"

#include <stdexcept>

#include "gpu/device.h"
#include "gpu/vk_check.h"

namespace tarmac {

std::optional<VkDeviceSize> RangeAllocator::allocate(VkDeviceSize size, VkDeviceSize alignment) {
    if (size == 0) size = 1;
    if (alignment == 0) alignment = 1;
    for (auto it = free_.begin(); it != free_.end(); ++it) {
        VkDeviceSize start = it->first, length = it->second;
        VkDeviceSize at = (start + alignment - 1) / alignment * alignment;
        if (at < start || at - start > length || length - (at - start) < size) continue;
        free_.erase(it);
        if (at > start) free_[start] = at - start;               // the gap the alignment leaves
        if (at + size < start + length) free_[at + size] = start + length - at - size; // the rest
        return at;
    }
    return std::nullopt;
}

void RangeAllocator::release(VkDeviceSize offset, VkDeviceSize size) {
    if (size == 0) size = 1;
    auto next = free_.lower_bound(offset);
    if (next != free_.end() && next->first == offset + size) { // merge with the range after
        size += next->second;
        next = free_.erase(next);
    }
    if (next != free_.begin()) { // and with the range before
        auto prev = std::prev(next);
        if (prev->first + prev->second == offset) {
            prev->second += size;
            return;
        }
    }
    free_[offset] = size;
}

namespace {

uint32_t memoryTypeOf(const VkPhysicalDeviceMemoryProperties& memory, uint32_t bits, VkMemoryPropertyFlags want) {
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
    throw std::runtime_error("no suitable Vulkan memory type");
}

} // namespace

MemoryPool::MemoryPool(const Device& dev) : device_(dev.device), allocator_(dev.allocator), memory_(dev.memory) {}

MemoryPool::~MemoryPool() {
    for (Block& b : blocks_)
        if (b.memory) vkFreeMemory(device_, b.memory, allocator_); // unmapped with it
}

MemorySlice MemoryPool::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags props, bool forImage) {
    const uint32_t type = memoryTypeOf(memory_, req.memoryTypeBits, props);
    const bool hostVisible = (props & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
    std::lock_guard<std::mutex> lock(mutex_);
    const bool dedicated = req.size > kBlockSize / 4;
    if (!dedicated)
        for (uint32_t i = 0; i < blocks_.size(); ++i) {
            Block& b = blocks_[i];
            // A host-visible request needs a mapped block; on unified memory (lavapipe) the
            // device-local blocks have the same type but are not mapped.
            if (!b.memory || b.dedicated || b.type != type || b.forImage != forImage || b.hostVisible != hostVisible)
                continue;
            if (auto at = b.ranges.allocate(req.size, req.alignment))
                return {b.memory, *at, req.size, b.mapped ? static_cast<char*>(b.mapped) + *at : nullptr, i};
        }
    Block b;
    b.type = type, b.forImage = forImage, b.dedicated = dedicated, b.hostVisible = hostVisible;
    b.ranges = RangeAllocator(dedicated ? req.size : kBlockSize);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = b.ranges.size();
    ai.memoryTypeIndex = type;
    VK_CHECK(vkAllocateMemory(device_, &ai, allocator_, &b.memory));
    if (hostVisible) {
        VkResult r = vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
        if (r != VK_SUCCESS) {
            vkFreeMemory(device_, b.memory, allocator_);
            VK_CHECK(r);
        }
    }
    std::optional<VkDeviceSize> at = b.ranges.allocate(req.size, req.alignment); // at 0: always fits
    uint32_t index = uint32_t(blocks_.size());
    for (uint32_t i = 0; i < blocks_.size(); ++i)
        if (!blocks_[i].memory) index = i;
    if (index == blocks_.size()) blocks_.push_back(b);
    else blocks_[index] = b;
    return {b.memory, *at, req.size, b.mapped ? static_cast<char*>(b.mapped) + *at : nullptr, index};
}

void MemoryPool::release(const MemorySlice& slice) {
    if (!slice.memory) return;
    std::lock_guard<std::mutex> lock(mutex_);
    Block& b = blocks_.at(slice.block);
    b.ranges.release(slice.offset, slice.size);
    if (b.ranges.empty()) { // an empty block goes back: memory follows what is alive
        vkFreeMemory(device_, b.memory, allocator_);
        b = Block{};
    }
}

size_t MemoryPool::blockCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    size_t n = 0;
    for (const Block& b : blocks_) n += b.memory != VK_NULL_HANDLE;
    return n;
}

} // namespace tarmac
