// Cleanup that runs on every path out of a scope, returns and exceptions alike: a failed
// Vulkan call or an unwritable output must still leave the device with no live objects.
#pragma once
#include <utility>

#include "gpu/device.h"

namespace tarmac {

// Runs `f` when the scope ends: for objects that live within one function.
template <typename F> class ScopeExit {
public:
    explicit ScopeExit(F f) : f_(std::move(f)) {}
    ~ScopeExit() { f_(); }
    ScopeExit(const ScopeExit&) = delete;
    ScopeExit& operator=(const ScopeExit&) = delete;

private:
    F f_;
};

// Owns a T that a create function fills in and `Destroy(dev, T&)` releases. The destroy
// functions accept partly created values (null handles are skipped by Vulkan), so a
// create that throws half way is undone as well. Nothing waits for the whole device: a
// frame loop's destroy waits for its own frames' fences, and what those frames use is
// declared before the loop, so it is destroyed after it (reverse order), once idle.
template <typename T, void (*Destroy)(const Device&, T&)> class Owned {
public:
    explicit Owned(const Device& dev) : dev_(dev) {}
    ~Owned() { Destroy(dev_, value_); }
    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;
    T& operator*() { return value_; }
    T* operator->() { return &value_; }
    const T& operator*() const { return value_; }
    const T* operator->() const { return &value_; }

private:
    const Device& dev_;
    T value_{};
};

} // namespace tarmac
