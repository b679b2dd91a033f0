// The viewer's flight model, free of any window or GPU so it is unit-tested alone: a
// free-flying camera moved by the keys held, turned by mouse drags, with speed steps and
// clamps, three preset views, and playback of the approach path. The window turns its
// input events into these calls and draws flightCamera().
#pragma once
#include <optional>

#include "camera/camera.h"
#include "camera/camera_path.h"

namespace tarmac {

struct Scene;

constexpr double kFlightSpeed = 20;                          // m/s at start and after a reset
constexpr double kMinFlightSpeed = 0.5, kMaxFlightSpeed = 5000;
constexpr double kFastFactor = 5;                            // with Shift held
constexpr double kDegreesPerPixel = 0.15;                    // mouse drag

// The keys held during a frame.
struct FlightKeys {
    bool forward = false, back = false, left = false, right = false, up = false, down = false, fast = false;
};

enum class FlightCommand { TouchdownView, ApproachView, TopView, Reset, TogglePlayback, Faster, Slower };

struct Flight {
    glm::dvec3 eye{0, 0, 10};
    double yawDeg = 0, pitchDeg = 0, fovDeg = 45; // heading from +X towards +Y; pitch up
    double speed = kFlightSpeed;
    bool playing = false;  // the approach path is playing
    double playTime = 0;   // seconds into it
    Camera presets[3];     // touchdown (also the fallback), approach, top
    CameraPath approach;
    GroundHeight ground;   // over terrain: the eye stays kEyeHeightFloor above it
};

// The scene's presets and approach path, over `ground` when it is terrain (liftCamera);
// starts at `start` (taken as given), else at the touchdown view.
Flight createFlight(const Scene& scene, const std::optional<Camera>& start = std::nullopt,
                    const GroundHeight& ground = {});

Camera flightCamera(const Flight& f);
void setFlightCamera(Flight& f, const Camera& c);

void applyFlightCommand(Flight& f, FlightCommand command);
// A drag of (dx, dy) pixels turns the view and takes over from playback.
void dragLook(Flight& f, double dx, double dy);
// Scroll clicks change the speed by 1.25 each.
void scrollSpeed(Flight& f, double clicks);
// dt seconds on: along the path while playing, else by the keys held (any move stops
// playback). Then the camera is kept sane: never below kEyeHeightFloor over the ground,
// never NaN, never looking quite vertically, speed within its bounds.
void advanceFlight(Flight& f, const FlightKeys& keys, double dt);

// Scripted runs: frame `frame` of `frames` evenly along `path` (first to last key), or
// `fixed` when there is no path; over terrain (`ground`) the path's keys say where the eye
// is, as evaluatePath's caller over terrain decides.
Camera scriptedCamera(const std::optional<CameraPath>& path, const Camera& fixed, int frame, int frames,
                      const GroundHeight& ground = {});

} // namespace tarmac
