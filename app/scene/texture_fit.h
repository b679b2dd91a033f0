// Textures larger than a device can hold are shrunk to fit rather than refused: a file
// made for one GPU still renders on another, a little blurrier.
#pragma once
#include "scene/scene.h"

namespace tarmac {

// The texture scaled down (sRGB-correct filtering, alpha respected) so that its larger
// side is `maxSide`, keeping its aspect (no side below 1 pixel); the sampler settings are
// kept. Returns it unchanged when it already fits.
Texture fitTexture(const Texture& t, int maxSide);

} // namespace tarmac
