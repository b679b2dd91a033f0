// The scene as loaded: markings as polylines in world metres (Z up, ground z = 0).
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tarmac/errors.h"

namespace tarmac {

// InputError (tarmac/errors.h): bad input from the user, exit code 2 with its one line.

enum class Cap { Round, Butt };

constexpr int kMaxParallelLines = 8;
// Coordinates beyond this (metres from the origin) are refused: float on the GPU would
// lose them, and no airport is that large.
constexpr double kMaxCoordinate = 1e7;

struct Marking {
    std::string name;                // for messages: "mesh 'x' primitive 0"
    std::vector<glm::dvec2> points;  // world xy, metres
    std::vector<glm::dvec2> normals; // from the file, one per point, or empty
    bool closed = false;
    bool smooth = true;
    double width = 0.15;
    Cap cap = Cap::Round;
    glm::vec4 color{1, 1, 1, 1}; // linear RGB + opacity
    double dashOn = 0, dashOff = 0; // metres along the running chord length; 0 = solid
    int lines = 1;                  // parallel copies offset along the normal
    double spacing = 0;             // between the copies' centre lines, metres
    // The colour of the rim this marking lies on, wholly inside it (a black-bordered
    // line's core on its border, drawn as a marking before it); alpha 0: none.
    glm::vec4 rim{0, 0, 0, 0};
};

// How a filled region's rings decide what is inside (SVG's fill-rule): even-odd counts
// crossings (apt.dat's outer ring and holes, whatever their directions), non-zero sums
// them with direction (a ring drawn twice, or nested rings of one direction, stay filled).
enum class FillRule { EvenOdd, NonZero };

// One closed boundary of a region, smoothed like a marking's polyline (METHOD.md's normal
// rules; normals from the file win) unless `smooth` is false (a polygon).
struct Ring {
    std::vector<glm::dvec2> points;  // world xy, metres; the last joins the first
    std::vector<glm::dvec2> normals; // one per point, or empty
    bool smooth = true;
    // The source's own unit tangents (apt.dat's Beziers), one per point, along the ring:
    // the curve leaves point i along leaving[i] and arrives at it along arriving[i], which
    // differ at a corner. When given they win over normals and smooth.
    std::vector<glm::dvec2> leaving, arriving;
};

// A filled area on the ground (pavement, a shoulder, grass): painted per pixel by the
// marking pass with analytic coverage, under every marking, regions in file order.
struct Region {
    std::string name; // for messages
    std::vector<Ring> rings;
    glm::vec4 color{0.3f, 0.3f, 0.3f, 1}; // linear RGB + opacity
    FillRule rule = FillRule::EvenOdd;
};

// glTF sampler codes (the OpenGL enums glTF reuses).
namespace gl {
constexpr int kNearest = 9728, kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497, kClampToEdge = 33071, kMirroredRepeat = 33648;
} // namespace gl

// A decoded texture and how the file asks for it to be sampled.
struct Texture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba; // 8-bit sRGB, row 0 at the top
    int magFilter = gl::kLinear, minFilter = gl::kLinearMipmapLinear;
    int wrapS = gl::kRepeat, wrapT = gl::kRepeat;
};

struct GroundMaterial {
    glm::vec4 color{1, 1, 1, 1}; // linear base colour factor
    int texture = -1;            // index into Scene::textures, or -1
};

// Ground geometry: triangles in world metres (Z up). Triangles lying on z = 0 are
// pavement and grass (markings paint over them); raised ones (a building) hide markings.
struct GroundMesh {
    std::string name;
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec2> uvs;  // empty, or one per position
    std::vector<uint32_t> indices; // triangle list
    int material = -1;           // index into Scene::materials, or -1 for white
    // The ground surface itself (glTF extras "terrain": true): drawn as ground, and the
    // markings and regions drape onto it vertically. Without terrain the ground is z = 0.
    bool terrain = false;
};

// Where the scene says its runways and taxi routes are (glTF scene extras), for camera
// paths and info.
struct Runway {
    std::string name;       // "09/27"
    glm::dvec2 threshold1;  // landing threshold of the first designator
    glm::dvec2 threshold2;
    double width = 45;
};

struct Scene {
    std::string source; // file name, or "<built-in>"
    std::vector<Marking> markings;
    std::vector<Region> regions; // painted under the markings, in this order
    std::vector<GroundMesh> ground;
    std::vector<GroundMaterial> materials;
    std::vector<Texture> textures;
    std::vector<Runway> runways;
    std::vector<glm::dvec2> taxiRoute; // from a runway exit to a stand
    glm::vec3 skyColor{0.36f, 0.55f, 0.85f};    // linear
    glm::vec3 groundColor{0.05f, 0.05f, 0.055f}; // linear, outside any polygon
    bool hasExtent = false;
    glm::dvec2 extentMin{0}, extentMax{0};       // the scene's ground area, if given
};

const char* capName(Cap cap);

// Whether any ground mesh is terrain: the markings then drape onto the drawn surface.
bool hasTerrain(const Scene& scene);

// The markings' and ground's extent in the plane (or the scene's own, when it gives one).
void sceneBounds(const Scene& scene, glm::dvec2& lo, glm::dvec2& hi);

// Throws InputError (prefixed with the scene's source) when the geometry cannot be drawn:
// fewer than two points, non-finite numbers, coordinates out of range. Style rules (width,
// dashes, parallel copies) are checked where styles are read: scene/gltf_extras.
void validateScene(const Scene& scene);

} // namespace tarmac
