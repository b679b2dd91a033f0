// Mip chains of one-byte images by a 2x2 box filter, on the CPU: exact means, where a
// linear blit would be whatever the driver's filter is.
#pragma once
#include <cstdint>
#include <vector>

namespace tarmac {

// Level 0 followed by `levels - 1` halvings (each side max(1, n >> l)), tightly packed.
std::vector<uint8_t> mipChain(const std::vector<uint8_t>& level0, uint32_t width, uint32_t height, uint32_t levels);

} // namespace tarmac
