// Limits on what one scene file may hold (stated in the README): a hostile file is
// refused against these before anything is allocated for it.
#pragma once
#include <cstddef>

namespace tarmac {

constexpr size_t kMaxFileBytes = 256u << 20;
// Positions, normals, texture coordinates and indices, of every primitive, in all.
constexpr size_t kMaxScenePoints = 4u << 20;

} // namespace tarmac
