// The scene used when no file is given: the default airport, as generated into
// assets/default_airport.gltf and embedded in the binary at build time.
#pragma once
#include "scene/scene.h"

namespace tarmac {
Scene builtinScene();
}
