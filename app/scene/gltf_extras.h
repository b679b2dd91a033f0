// tarmac's glTF extras, both directions in one place: the writer builds them with the
// *Extras functions, the loader reads them back with the apply* ones, so the schema and
// its rules live here only.
//
// Marking style (primitive, else mesh, else node extras): "width" (m), "cap" ("round" |
// "butt"), "smooth" (bool), "dash" [on, off] (m), "lines" (1..kMaxParallelLines), "spacing" (m).
// Scene extras: "sky" / "ground" linear [r, g, b], "extent" [xmin, ymin, xmax, ymax],
// "runways" [{name, ends [x1, y1, x2, y2], width}], "taxiRoute" [x, y, x, y, ...], all in
// world metres (Z up).
#pragma once
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "scene/scene.h"

namespace tarmac {

tinygltf::Value markingExtras(const Marking& m);
tinygltf::Value sceneExtras(const Scene& s);

// Sets the style fields of `m` from the first of `chain` (most specific first) that has
// each key; refuses (InputError "where: ...") a style that cannot be drawn.
void applyMarkingExtras(Marking& m, const std::vector<const tinygltf::Value*>& chain, const std::string& where);
// `path` names the file in messages.
void applySceneExtras(const tinygltf::Value& extras, Scene& scene, const std::string& path);

} // namespace tarmac
