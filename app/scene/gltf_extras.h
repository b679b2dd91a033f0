// tarmac's glTF extras, both directions in one place: the writer builds them with the
// *Extras functions, the loader reads them back with the apply* ones, so the schema and
// its rules live here only.
//
// Marking style (primitive, else mesh, else node extras): "width" (m), "cap" ("round" |
// "butt"), "smooth" (bool), "dash" [on, off] (m), "lines" (1..kMaxParallelLines), "spacing" (m).
// Filled regions: "fill" true on a LINE_LOOP primitive (or its mesh or node) makes the loop
// a ring of a filled region instead of a line; a mesh instance's fill loops are one region
// (the outer ring and its holes), in the material's colour, "smooth" as for lines, and
// "fillRule" "evenodd" (the default) or "nonzero"; the primitive's "tangents" [lx, ly, ax,
// ay, ...] (world xy, 4 per point) give each point's leaving and arriving tangent (a corner
// where they differ), as apt.dat's Beziers do.
// Ground: "terrain" true on a triangle primitive (or its mesh or node) makes it the ground
// surface the markings and regions drape onto (without terrain the ground is z = 0).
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
tinygltf::Value fillExtras(const Region& r, const Ring& ring);

// Sets the style fields of `m` from the first of `chain` (most specific first) that has
// each key; refuses (InputError "where: ...") a style that cannot be drawn.
void applyMarkingExtras(Marking& m, const std::vector<const tinygltf::Value*>& chain, const std::string& where);
// Whether the chain asks for a fill ("fill": true); sets the region's rule from "fillRule".
// A fill primitive's "tangents", 4 per point, or none.
std::vector<double> fillTangents(const tinygltf::Value& primitiveExtras, size_t points, const std::string& where);
// Whether the chain marks triangles as terrain ("terrain": true).
bool terrainExtra(const std::vector<const tinygltf::Value*>& chain, const std::string& where);
bool applyFillExtras(Region& r, const std::vector<const tinygltf::Value*>& chain, const std::string& where);
// `path` names the file in messages.
void applySceneExtras(const tinygltf::Value& extras, Scene& scene, const std::string& path);

} // namespace tarmac
