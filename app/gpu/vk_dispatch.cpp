#include "gpu/vk_dispatch.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace tarmac::vkd {

namespace {

// The loader's dispatch pointer: the first word of every dispatchable object, the same
// for an instance and its physical devices, and for a device, its queues and its command
// buffers.
const void* keyOf(const void* handle) {
    if (!handle) throw std::logic_error("tarmac: a Vulkan call on a null dispatchable handle");
    return *static_cast<const void* const*>(handle);
}

// Entries are never removed (a Vulkan call on another thread may be reading one): a key
// that a new instance or device reuses is registered again over the old one.
struct Entry {
    std::atomic<const void*> key{nullptr};
    std::atomic<const Table*> table{nullptr};
};
constexpr size_t kEntries = 1024;
Entry entries[kEntries];
std::mutex writing;
std::vector<std::unique_ptr<Table>> owned; // every table ever registered, alive to the end

const Table* find(const void* key) {
    for (const Entry& e : entries) {
        const void* k = e.key.load(std::memory_order_acquire);
        if (k == key) return e.table.load(std::memory_order_acquire);
        if (!k) break; // entries fill in order
    }
    return nullptr;
}

void put(const void* key, std::unique_ptr<Table> table) {
    std::lock_guard lock(writing);
    const Table* t = table.get();
    owned.push_back(std::move(table));
    for (Entry& e : entries) {
        const void* k = e.key.load(std::memory_order_relaxed);
        if (k == key) {
            e.table.store(t, std::memory_order_release);
            return;
        }
        if (!k) { // the table before the key: a reader that sees the key sees its table
            e.table.store(t, std::memory_order_release);
            e.key.store(key, std::memory_order_release);
            return;
        }
    }
    throw std::runtime_error("tarmac: more than 1024 Vulkan instances and devices in one process");
}

} // namespace

const Globals& globals() {
    static const Globals g = [] {
        Globals out;
#define TARMAC_VK_LOAD(name) out.name = reinterpret_cast<PFN_##name>(::vkGetInstanceProcAddr(VK_NULL_HANDLE, #name));
        TARMAC_VK_GLOBAL_FUNCTIONS(TARMAC_VK_LOAD)
#undef TARMAC_VK_LOAD
        return out;
    }();
    return g;
}

const Table& of(const void* handle) {
    if (const Table* t = find(keyOf(handle))) return *t;
    throw std::logic_error("tarmac: a Vulkan call on a handle of an instance or device tarmac was not given");
}

void registerInstance(VkInstance instance, PFN_vkGetInstanceProcAddr getInstanceProcAddr) {
    PFN_vkGetInstanceProcAddr gipa = getInstanceProcAddr ? getInstanceProcAddr : &::vkGetInstanceProcAddr;
    auto t = std::make_unique<Table>();
#define TARMAC_VK_LOAD(name) t->name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
    TARMAC_VK_INSTANCE_FUNCTIONS(TARMAC_VK_LOAD)
#undef TARMAC_VK_LOAD
    if (!t->vkGetDeviceProcAddr || !t->vkEnumeratePhysicalDevices)
        throw std::runtime_error("the instance's vkGetInstanceProcAddr returned no vkGetDeviceProcAddr");
    put(keyOf(instance), std::move(t));
}

void registerDevice(VkInstance instance, VkDevice device) {
    const Table* inst = find(keyOf(instance));
    if (!inst) throw std::logic_error("tarmac: a device registered before its instance");
    auto t = std::make_unique<Table>(*inst);
    PFN_vkGetDeviceProcAddr gdpa = inst->vkGetDeviceProcAddr;
#define TARMAC_VK_LOAD(name) t->name = reinterpret_cast<PFN_##name>(gdpa(device, #name));
    TARMAC_VK_DEVICE_FUNCTIONS(TARMAC_VK_LOAD)
#undef TARMAC_VK_LOAD
    if (!t->vkCmdDraw) throw std::runtime_error("the device's vkGetDeviceProcAddr returned no vkCmdDraw");
    put(keyOf(device), std::move(t));
}

} // namespace tarmac::vkd
