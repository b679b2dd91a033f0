// A view as a host gives it: its view matrix (world to eye) and any perspective
// projection (off-axis, reversed or standard depth, finite or infinite far plane), and
// the rectangle of the attachments it covers. From them, in double precision and relative
// to the eye (so world coordinates of 1e6 m stay exact), the marking pass's pixel rays
// and the ground pass's clip transform.
#pragma once
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "camera/camera.h"
#include "layout.h"
#include "render/renderer.h"

namespace tarmac {

struct ViewMatrices {
    glm::dmat4 view{1.0};       // world metres (Z up) to eye space (right-handed, looking down -Z)
    glm::dmat4 projection{1.0}; // eye space to Vulkan clip space (y down, depth 0..1)
    VkRect2D viewport{};        // where the view lands in the attachments
};

struct ViewSetup {
    gpu::FrameUniforms uniforms;
    bool reversedDepth = false; // depth falls with distance (reversed Z)
};

// Throws InputError when the projection is not a perspective one with its eye at the
// origin (orthographic, degenerate, non-finite) or the viewport is empty.
ViewSetup viewSetup(const Renderer& r, const ViewMatrices& v, uint32_t outputKind, uint32_t variant, bool paintSky);

// The eye's view matrix looking from `eye` at `target` with +Z up (as cameraBasis).
glm::dmat4 lookAtView(const Camera& cam);
// A perspective projection from the tangents of its edges' angles from the view axis
// (left and bottom negative), near plane `near`, infinite far plane; reversed or
// standard depth.
glm::dmat4 frustumProjection(double tanLeft, double tanRight, double tanBottom, double tanTop, double near,
                             bool reversedDepth);
// The camera's symmetric view over the whole extent (its vertical field of view).
ViewMatrices cameraView(const Camera& cam, VkExtent2D extent, bool reversedDepth);

constexpr double kNearPlane = 0.05; // metres: the eye may come this close to geometry

} // namespace tarmac
