// Where a pixel's rays can meet a stroke, and how densely to sample it. The scene's
// ground box, seen through the camera, is a convex polygon on the screen; a pixel is
// sampled only over the part of its square that this polygon covers (its bounding
// rectangle), with counts per screen axis that follow the footprint's ground extent.
#pragma once
#include <vector>

#include "camera/camera.h"
#include "reference/reference.h"
#include "reference/stroke_box.h"
#include "reference/surface.h"

namespace tarmac {

struct ScreenRect {
    double x0, y0, x1, y1;
};

struct PixelFootprint {
    bool empty = true;  // no ray through this pixel meets the scene's box
    ScreenRect rect{};  // the part of the pixel square to sample
    GroundBox ground{}; // ground bounds of those rays' hits inside the scene's box
    int across = 0, along = 0; // samples along screen x and screen y
};

// Over a surface (terrain) every pixel is visited; a footprint's ground bounds are those
// of its corner rays between the lowest and highest heights of the surface under them
// (from the corners' hits, widened until the surface under the box stays within them),
// or the whole scene where a corner sees no ground.
class FootprintPlanner {
public:
    FootprintPlanner(const Camera& cam, int width, int height, const GroundBox& scene, const ReferenceOptions& opt,
                     const RaySurface* surface = nullptr);
    // The screen rectangle worth visiting (whole pixels), empty when x0 >= x1.
    ScreenRect screenBounds() const { return bounds_; }
    PixelFootprint pixel(int x, int y) const;

    // The ray through (px, py) and its ground hit; false when it does not meet z = 0 (or
    // the surface, or meets something standing on it first).
    bool ground(double px, double py, glm::dvec2& hit) const;

private:
    Camera cam_;
    CameraBasis basis_;
    int width_, height_;
    ReferenceOptions opt_;
    GroundBox scene_;
    const RaySurface* surface_ = nullptr;
    PixelFootprint onSurface(int x, int y) const;
    std::vector<glm::dvec2> polygon_; // the scene box on the screen, clipped to the screen
    ScreenRect bounds_{0, 0, 0, 0};
};

} // namespace tarmac
