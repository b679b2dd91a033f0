// What the subcommands share: the scene, grid and camera options.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "camera/camera_path.h"
#include "cli/args.h"
#include "host/hosting.h"
#include "marking/prepared_scene.h"

namespace tarmac {

bool wantsHelp(const std::vector<std::string>& args);

// The file's extension, lower case, with its dot ("" when it has none).
std::string extensionOf(const std::string& path);

// SCENE (at most one positional argument), or the built-in default airport. An apt.dat
// file (FILE.dat) needs --airport ICAO; its import summary goes to stderr, or into
// `details` (with the datum) when given. --terrain FILE.glb adds that file's triangles
// as the ground surface the markings drape onto.
Scene loadScene(const ParsedArgs& p, std::vector<std::string>* details = nullptr);
GridOptions gridOptions(const ParsedArgs& p);
// The same as the library's preparation options.
PrepareOptions prepareOptions(const ParsedArgs& p);
// --frustum L,R,B,T and --reverse-z; throws InputError for unusable angles or --fov beside --frustum.
Projection projectionOptions(const ParsedArgs& p);

// --eye, --target, --fov over `base`; throws InputError when unusable.
Camera cameraOptions(const ParsedArgs& p, Camera base);

// The scene's terrain heights (null without terrain), and the cameras the command places
// for the scene lifted onto them: `camera` (its default or --approach) and, for the
// built-in `approach` and `taxi` paths (by `pathName`), `path`'s keys. A path file, --eye
// and --target say where they are.
GroundHeight groundHeights(const Scene& scene);
void placeOverGround(const GroundHeight& ground, Camera& camera, CameraPath* path, const std::optional<std::string>& pathName);

} // namespace tarmac
