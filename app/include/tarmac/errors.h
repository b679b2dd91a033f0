// The errors tarmac throws besides std::runtime_error (a Vulkan call that failed).
#pragma once
#include <stdexcept>

#include "tarmac/export.h"

namespace tarmac {

// Bad input from the host or user (a file, a matrix, a format): one line naming it and
// what is wrong. tarmac's command line exits 2 on it.
struct TARMAC_API InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The device lacks what tarmac needs; the message names it.
struct TARMAC_API UnsupportedError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace tarmac
