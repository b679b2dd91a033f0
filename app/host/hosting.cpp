#include "host/hosting.h"

#include <cmath>

namespace tarmac {

const char* methodName(MarkingMethod m) {
    switch (m) {
    case MarkingMethod::Seed: return "seed";
    case MarkingMethod::Tarmac: return "tarmac";
    case MarkingMethod::Brute: return "brute";
    case MarkingMethod::Bitmap: return "bitmap";
    case MarkingMethod::Empty: return "empty";
    }
    return "?";
}

std::optional<MarkingMethod> parseMarkingMethod(const std::string& name) {
    for (MarkingMethod m : kAllMarkingMethods)
        if (name == methodName(m)) return m;
    return std::nullopt;
}

std::unique_ptr<Context> createHostedContext(const Device& dev) {
    // What gpu/device.cpp's createDevice enabled, as a host states it.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    features.features.fragmentStoresAndAtomics = VK_TRUE;
    features.features.samplerAnisotropy = dev.anisotropy ? VK_TRUE : VK_FALSE;
    features.features.robustBufferAccess = dev.robustBufferAccess ? VK_TRUE : VK_FALSE;
    features.features.largePoints = dev.largePoints ? VK_TRUE : VK_FALSE;
    features.features.shaderClipDistance = dev.clipDistance ? VK_TRUE : VK_FALSE;
    HostDevice host;
    host.instance = dev.instance;
    host.physicalDevice = dev.physical;
    host.device = dev.device;
    host.queueFamily = dev.queueFamily;
    host.queue = dev.queue;
    host.apiVersion = VK_API_VERSION_1_3;
    host.enabledFeatures = &features;
    host.framesInFlight = kFramesInFlight;
    return Context::create(host);
}

ViewDesc cameraViewDesc(const Camera& cam, VkExtent2D extent, const Projection& p, bool paintSky) {
    ViewDesc v;
    v.view = lookAt({cam.eye.x, cam.eye.y, cam.eye.z}, {cam.target.x, cam.target.y, cam.target.z});
    double aspect = double(extent.width) / extent.height;
    v.projection = p.offAxis ? frustum(p.left, p.right, p.bottom, p.top, 0.05, p.reversedDepth)
                             : perspective(cam.fovDeg, aspect, 0.05, p.reversedDepth);
    v.viewport = {{0, 0}, extent};
    v.paintSky = paintSky;
    return v;
}

FrameLoopSettings hostedLoopSettings(const Device& dev, const Context& ctx, VkExtent2D extent, HostedOutput output,
                                     bool reversedDepth) {
    FrameLoopSettings s;
    s.extent = extent;
    s.outputFormat = output == HostedOutput::Coverage        ? VK_FORMAT_R16_UNORM
                     : output == HostedOutput::Premultiplied ? VK_FORMAT_R16G16B16A16_UNORM
                                                             : VK_FORMAT_R8G8B8A8_SRGB;
    s.depthFormat = VK_FORMAT_D32_SFLOAT;
    // Multisampling is for the silhouettes of raised geometry (buildings), which hide
    // markings and stand out against the sky. Flat polygons lie under the markings; drawn
    // single-sampled the ground pass costs a quarter of what it did with 4 samples.
    s.samples = ctx.sceneInfo().raisedGeometry ? multisampleCount(dev) : VK_SAMPLE_COUNT_1_BIT;
    s.reversedDepth = reversedDepth;
    // Draped, the marking pass reads the ground's depth per pixel, and the ground's stencil
    // bit. With raised geometry the frame is multisampled, as above: the ground's surface
    // is drawn first and its depth resolved at sample 0 (at its standard position), and
    // the raised geometry's samples (and the stencil bit they clear) then hide the markings
    // sample by sample at its edges.
    s.drape = ctx.sceneInfo().terrain;
    if (s.drape) {
        // Float depth (reversed Z) keeps the ground point precise far away; Vulkan promises
        // D32S8 or D24S8 as a depth attachment, not both, and not as a sampled image.
        s.depthFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;
        VkFormatProperties fp;
        vkGetPhysicalDeviceFormatProperties(dev.physical, s.depthFormat, &fp);
        const VkFormatFeatureFlags want = VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
        if ((fp.optimalTilingFeatures & want) != want)
            throw UnsupportedError("this device cannot render and sample D32_SFLOAT_S8_UINT depth, which draping on terrain needs");
        VkImageFormatProperties ifp{};
        const bool multisampled =
            s.samples != VK_SAMPLE_COUNT_1_BIT && dev.properties.limits.standardSampleLocations &&
            vkGetPhysicalDeviceImageFormatProperties(dev.physical, s.depthFormat, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL,
                                                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, &ifp) == VK_SUCCESS &&
            (ifp.sampleCounts & s.samples);
        if (!multisampled) s.samples = VK_SAMPLE_COUNT_1_BIT;
    }
    std::array<float, 3> g = s.drape ? ctx.skyColor() : ctx.groundColor();
    s.clearColor = output == HostedOutput::Coverage        ? glm::vec4(0, 0, 0, 1)
                   : output == HostedOutput::Premultiplied ? glm::vec4(0)
                                                           : glm::vec4(g[0], g[1], g[2], 1);
    return s;
}

TargetDesc hostedTarget(const FrameLoopSettings& s, HostedOutput output) {
    OutputMode mode = output == HostedOutput::Coverage        ? OutputMode::Coverage
                      : output == HostedOutput::Premultiplied ? OutputMode::Premultiplied
                                                              : OutputMode::BlendOver;
    TargetDesc t{s.outputFormat, s.depthFormat, s.samples, mode};
    t.drape = s.drape;
    t.groundStencilBits = s.drape ? 1u : 0u;
    return t;
}

FrameRecorder recordViews(Context& ctx, TargetId target, const FrameLoop& loop, std::vector<ViewDesc> views) {
    return [&ctx, &loop, target, views = std::move(views)](VkCommandBuffer cmd, uint32_t slot, FramePhase phase) mutable {
        const bool split = splitsGround(loop.settings);
        for (ViewDesc& v : views) {
            v.groundDepth = loop.slots[slot].target.depthSampled;
            v.groundDepthPosition = sampleZeroPosition(split ? loop.settings.samples : VK_SAMPLE_COUNT_1_BIT);
        }
        switch (phase) {
        case FramePhase::Begin: ctx.beginFrame(cmd, slot); break;
        case FramePhase::Ground:
            for (const ViewDesc& v : views) ctx.recordGround(cmd, target, v, split ? GroundParts::Surface : GroundParts::All);
            break;
        case FramePhase::Raised:
            for (const ViewDesc& v : views) ctx.recordGround(cmd, target, v, GroundParts::Raised);
            break;
        case FramePhase::Markings:
            for (const ViewDesc& v : views) ctx.recordMarkings(cmd, target, v);
            break;
        case FramePhase::End: ctx.endFrame(cmd); break;
        }
    };
}

} // namespace tarmac
