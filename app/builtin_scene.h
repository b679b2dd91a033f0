// The small scene used when no file is given: a runway end with threshold bars and
// centreline stripes, and a curved yellow taxiway lead-off, around the origin.
#pragma once
#include "scene.h"

namespace tarmac {
Scene builtinScene();
}
