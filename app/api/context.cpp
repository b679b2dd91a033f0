// The public API's context: the host's device wrapped, scenes swapped without stalling
// the host's frames, and the passes recorded into the host's command buffers.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <tuple>

#include "api/bridge.h"
#include "gpu/memory_pool.h"
#include "gpu/vk_check.h"
#include "gpu/vk_dispatch.h"
#include "render/method.h"
#include "render/view.h"

namespace tarmac {

namespace {

// One scene's GPU objects, and the uploads that fill them.
struct SceneGpu {
    std::shared_ptr<const ReadyScene::Impl> ready; // the method renderer reads it
    MethodRenderer method;
    // Per target, by TargetId: the context's shared pipelines, or for the bitmap (whose
    // layout is its own) those in ownPipelines.
    std::vector<const PassPipelines*> pipelines;
    std::deque<PassPipelines> ownPipelines;
    DeferredUploads uploads;
    bool uploaded = false;
    uint64_t uploadFrame = UINT64_MAX; // the frame that ran the uploads
    SceneInfo info;
    glm::vec3 sky{0}, ground{0};
};

void destroyUploads(const Device& dev, SceneGpu& s) {
    for (Buffer* b : s.uploads.staging) {
        destroyBuffer(dev, *b);
        delete b;
    }
    s.uploads.staging.clear();
    if (s.uploads.pool) vkDestroyCommandPool(dev.device, s.uploads.pool, dev.allocator); // frees its buffer
    s.uploads = {};
}

void destroySceneGpu(const Device& dev, SceneGpu& s) {
    for (PassPipelines& p : s.ownPipelines) destroyPassPipelines(dev, p);
    destroyMethodRenderer(dev, s.method);
    destroyUploads(dev, s);
}

Method internalMethod(MarkingMethod m) {
    switch (m) {
    case MarkingMethod::Tarmac: return Method::Tarmac;
    case MarkingMethod::Seed: return Method::Seed;
    case MarkingMethod::Brute: return Method::Brute;
    case MarkingMethod::Bitmap: return Method::Bitmap;
    case MarkingMethod::Empty: return Method::Empty;
    }
    throw InputError("unknown marking method");
}

PassOutput internalOutput(OutputMode m) {
    switch (m) {
    case OutputMode::BlendOver: return PassOutput::BlendOver;
    case OutputMode::Premultiplied: return PassOutput::Premultiplied;
    case OutputMode::Coverage: return PassOutput::Coverage;
    }
    throw InputError("unknown output mode");
}

glm::dmat4 fromMatrix(const Matrix& m) {
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = m[size_t(4 * c + r)];
    return out;
}

// A device of the same handles for a worker thread, whose uploads it defers.
std::unique_ptr<Device> workerDevice(const Device& dev, DeferredUploads* uploads) {
    auto w = std::make_unique<Device>();
    w->instance = dev.instance;
    w->physical = dev.physical;
    w->device = dev.device;
    w->queue = VK_NULL_HANDLE; // a worker never submits
    w->queueFamily = dev.queueFamily;
    w->commandPool = VK_NULL_HANDLE;
    w->properties = dev.properties;
    w->driver = dev.driver;
    w->memory = dev.memory;
    w->anisotropy = dev.anisotropy;
    w->largePoints = dev.largePoints;
    w->clipDistance = dev.clipDistance;
    w->allocator = dev.allocator;
    w->pipelineCache = dev.pipelineCache;
    w->memoryPool = dev.memoryPool;
    w->deferred = uploads;
    return w;
}

} // namespace

struct Context::Impl {
    Device dev; // the host's handles; the command pool is tarmac's own
    uint32_t framesInFlight = 2;
    std::vector<TargetFormat> targets;
    std::unique_ptr<SceneGpu> current;
    std::future<std::unique_ptr<SceneGpu>> pending;
    struct Retired {
        uint64_t lastFrame; // the last frame that may have used it
        std::unique_ptr<SceneGpu> scene;
    };
    std::vector<Retired> retired;

    // Layouts and pipelines every scene of a shader shares (all but the bitmap's), made
    // at the first scene that needs them and kept to the end: a host that switches
    // airports compiles no pipeline after the first (on lavapipe ten pipelines took
    // 0.9 s a scene). Scenes are made on worker threads too, hence the lock.
    // (Over terrain raised geometry is not cut at z = 0: clipBelowGround follows terrain.)
    struct PipelineKey {
        MarkingShader shader;
        size_t target;
        bool terrain;
        bool operator<(const PipelineKey& o) const {
            return std::tie(shader, target, terrain) < std::tie(o.shader, o.target, o.terrain);
        }
    };
    std::mutex sharedLock;
    std::map<MarkingShader, PassLayouts> sharedLayouts;
    std::map<PipelineKey, PassPipelines> sharedPipelines;

    const PassLayouts* layoutsFor(Method method) {
        if (method == Method::Bitmap) return nullptr;
        std::lock_guard<std::mutex> hold(sharedLock);
        MarkingShader shader = markingShader(method);
        auto it = sharedLayouts.find(shader);
        if (it == sharedLayouts.end()) it = sharedLayouts.emplace(shader, createPassLayouts(dev, shader)).first;
        return &it->second;
    }

    // The scene's pipelines for every target of `formats` it has none for yet.
    void addPipelines(SceneGpu& s, const std::vector<TargetFormat>& formats) {
        const Renderer& r = s.method.renderer;
        for (size_t target = s.pipelines.size(); target < formats.size(); ++target) {
            if (r.ownsLayouts) {
                s.ownPipelines.push_back(createPassPipelines(dev, r, formats[target]));
                s.pipelines.push_back(&s.ownPipelines.back());
                continue;
            }
            std::lock_guard<std::mutex> hold(sharedLock);
            PipelineKey key{r.shader, target, !r.terrainDraws.empty()};
            auto it = sharedPipelines.find(key);
            if (it == sharedPipelines.end())
                it = sharedPipelines.emplace(key, createPassPipelines(dev, r, formats[target])).first;
            s.pipelines.push_back(&it->second);
        }
    }
    uint64_t frames = 0; // frames begun
    int slot = -1;       // the slot of the frame being recorded, -1 between frames
    bool statsThisFrame = false;

    // GPU objects for a prepared scene, on whichever thread calls it. Uploads are
    // recorded for the host's next frame; the bitmap, which bakes on the GPU, submits and
    // waits on a device of its own thread instead.
    std::unique_ptr<SceneGpu> makeScene(std::shared_ptr<const ReadyScene::Impl> ready, const SceneOptions& options,
                                        std::vector<TargetFormat> forTargets) {
        auto s = std::make_unique<SceneGpu>();
        s->ready = std::move(ready);
        const PreparedScene& scene = s->ready->prepared;
        if (options.method == MarkingMethod::Brute && scene.segments.size() > kMaxBruteForceSegments)
            throw InputError("brute force evaluates every segment at every pixel: " + std::to_string(scene.segments.size()) +
                             " segments are more than its " + std::to_string(kMaxBruteForceSegments) + " (use tarmac)");
        MethodOptions mo;
        mo.texelSize = options.bitmapTexel;
        Method method = internalMethod(options.method);
        mo.layouts = layoutsFor(method);
        try {
            if (method == Method::Bitmap) {
                createMethodRenderer(dev, scene, method, mo, s->method, framesInFlight);
                s->uploaded = true;
            } else {
                VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
                pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
                pci.queueFamilyIndex = dev.queueFamily;
                VK_CHECK(vkCreateCommandPool(dev.device, &pci, dev.allocator, &s->uploads.pool));
                VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
                ai.commandPool = s->uploads.pool;
                ai.level = VK_COMMAND_BUFFER_LEVEL_SECONDARY;
                ai.commandBufferCount = 1;
                VK_CHECK(vkAllocateCommandBuffers(dev.device, &ai, &s->uploads.commands));
                VkCommandBufferInheritanceInfo inherit{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
                VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
                bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
                bi.pInheritanceInfo = &inherit;
                VK_CHECK(vkBeginCommandBuffer(s->uploads.commands, &bi));
                auto worker = workerDevice(dev, &s->uploads);
                createMethodRenderer(*worker, scene, method, mo, s->method, framesInFlight);
                VK_CHECK(vkEndCommandBuffer(s->uploads.commands));
            }
            addPipelines(*s, forTargets);
        } catch (...) {
            destroySceneGpu(dev, *s);
            throw;
        }
        s->info.segments = scene.segments.size();
        s->info.gpuBytes = s->method.gpuBytes;
        s->info.preprocessMs = s->method.preprocessMs;
        s->info.setting = s->method.setting;
        s->info.groundTriangles = scene.groundTriangles;
        s->info.raisedGeometry = !scene.raisedDraws.empty();
        s->info.terrain = !scene.terrainDraws.empty();
        s->sky = scene.scene.skyColor;
        s->ground = scene.scene.groundColor;
        return s;
    }

    void retire(std::unique_ptr<SceneGpu> s) {
        if (!s) return;
        // The frame being recorded (if any), else the last one ended, may have used it.
        uint64_t last = slot >= 0 ? frames : (frames == 0 ? 0 : frames - 1);
        retired.push_back({last, std::move(s)});
    }

    // Scenes whose last frame is done: beginFrame of frame `frames` (0-based) promises
    // that frame frames - framesInFlight has finished.
    void collect() {
        if (current && current->uploads.pool && current->uploadFrame != UINT64_MAX &&
            current->uploadFrame + framesInFlight <= frames)
            destroyUploads(dev, *current); // the frame that copied from them is done
        for (size_t i = 0; i < retired.size();) {
            if (retired[i].lastFrame + framesInFlight <= frames) {
                destroySceneGpu(dev, *retired[i].scene);
                retired.erase(retired.begin() + long(i));
            } else {
                ++i;
            }
        }
    }

    void adopt(std::unique_ptr<SceneGpu> s) {
        // Targets added while a worker built it.
        addPipelines(*s, targets);
        retire(std::move(current));
        current = std::move(s);
    }

    // The scene a draw in a frame records, or none (no scene yet, or one set in this
    // frame, drawn from the next); refuses a draw outside a frame or to an unknown target.
    SceneGpu* drawable(uint32_t target, const char* call) const {
        if (slot < 0) throw InputError(std::string(call) + ": outside beginFrame/endFrame");
        if (target >= targets.size()) throw InputError(std::string(call) + ": unknown target " + std::to_string(target));
        return current && current->uploaded ? current.get() : nullptr;
    }

    ViewMatrices matrices(const ViewDesc& v) const {
        ViewMatrices m;
        m.view = fromMatrix(v.view);
        m.projection = fromMatrix(v.projection);
        m.viewport = v.viewport;
        return m;
    }
};

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<Context> Context::create(const HostDevice& host) {
    if (!host.instance || !host.physicalDevice || !host.device || !host.queue)
        throw InputError("tarmac::HostDevice: instance, physicalDevice, device and queue are all needed");
    if (host.framesInFlight < 1 || host.framesInFlight > kMaxFramesInFlight)
        throw InputError("tarmac::HostDevice: framesInFlight must be 1 to " + std::to_string(kMaxFramesInFlight));
    if (host.apiVersion < VK_API_VERSION_1_3)
        throw UnsupportedError("tarmac needs a Vulkan 1.3 instance (HostDevice.apiVersion is older)");
    // From here on every Vulkan call on the host's instance and device goes through the
    // functions its getInstanceProcAddr gives (gpu/vk_dispatch.h).
    vkd::registerInstance(host.instance, host.getInstanceProcAddr);
    vkd::registerDevice(host.instance, host.device);
    auto impl = std::make_unique<Impl>();
    Device& dev = impl->dev;
    dev.driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &dev.driver};
    vkGetPhysicalDeviceProperties2(host.physicalDevice, &p2);
    dev.properties = p2.properties;
    if (dev.properties.apiVersion < VK_API_VERSION_1_3)
        throw UnsupportedError(std::string("tarmac needs a Vulkan 1.3 device; ") + dev.properties.deviceName + " is older");
    if (!host.enabledFeatures)
        throw InputError("tarmac::HostDevice: enabledFeatures must be the VkPhysicalDeviceFeatures2 the device was made with");
    bool dynamicRendering = false, sync2 = false;
    for (auto* p = static_cast<const VkBaseInStructure*>(host.enabledFeatures->pNext); p; p = p->pNext) {
        if (p->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES) {
            auto* f = reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(p);
            dynamicRendering |= f->dynamicRendering == VK_TRUE;
            sync2 |= f->synchronization2 == VK_TRUE;
        } else if (p->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES) {
            dynamicRendering |= reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(p)->dynamicRendering == VK_TRUE;
        } else if (p->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES) {
            sync2 |= reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(p)->synchronization2 == VK_TRUE;
        }
    }
    std::string missing;
    if (!dynamicRendering) missing += " dynamicRendering";
    if (!sync2) missing += " synchronization2";
    // The marking pass has a storage buffer it writes (statistics, when asked for).
    if (!host.enabledFeatures->features.fragmentStoresAndAtomics) missing += " fragmentStoresAndAtomics";
    if (!missing.empty()) throw UnsupportedError("tarmac needs these device features enabled:" + missing);
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &n, families.data());
    if (host.queueFamily >= n || !(families[host.queueFamily].queueFlags & VK_QUEUE_GRAPHICS_BIT))
        throw InputError("tarmac::HostDevice: queueFamily is not a graphics queue family of the device");

    dev.instance = host.instance;
    dev.physical = host.physicalDevice;
    dev.device = host.device;
    dev.queue = host.queue;
    dev.queueFamily = host.queueFamily;
    dev.allocator = host.allocator;
    dev.pipelineCache = host.pipelineCache;
    dev.anisotropy = host.enabledFeatures->features.samplerAnisotropy == VK_TRUE;
    dev.largePoints = host.enabledFeatures->features.largePoints == VK_TRUE;
    dev.clipDistance = host.enabledFeatures->features.shaderClipDistance == VK_TRUE;
    vkGetPhysicalDeviceMemoryProperties(dev.physical, &dev.memory);
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = dev.queueFamily;
    VK_CHECK(vkCreateCommandPool(dev.device, &pci, dev.allocator, &dev.commandPool));
    dev.memoryPool = std::make_shared<MemoryPool>(dev); // tarmac's objects in blocks of its own
    impl->framesInFlight = host.framesInFlight;
    return std::unique_ptr<Context>(new Context(std::move(impl)));
}

Context::~Context() {
    Impl& m = *impl_;
    if (m.pending.valid()) {
        try {
            if (auto s = m.pending.get()) destroySceneGpu(m.dev, *s);
        } catch (...) { // the worker's error has no one left to hear it
        }
    }
    vkDeviceWaitIdle(m.dev.device); // teardown: the host's frames that used tarmac must end
    m.retire(std::move(m.current));
    for (auto& r : m.retired) destroySceneGpu(m.dev, *r.scene);
    for (auto& [key, p] : m.sharedPipelines) destroyPassPipelines(m.dev, p);
    for (auto& [shader, l] : m.sharedLayouts) destroyPassLayouts(m.dev, l);
    vkDestroyCommandPool(m.dev.device, m.dev.commandPool, m.dev.allocator);
    m.dev.memoryPool.reset(); // its blocks: after every object in them
}

TargetId Context::addTarget(const TargetDesc& t) {
    Impl& m = *impl_;
    const VkPhysicalDeviceLimits& lim = m.dev.properties.limits;
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(m.dev.physical, t.colorFormat, &fp);
    VkFormatFeatureFlags want = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
    if (t.output == OutputMode::BlendOver) want |= VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
    if (t.colorFormat == VK_FORMAT_UNDEFINED || (fp.optimalTilingFeatures & want) != want)
        throw InputError("tarmac target: colour format " + std::to_string(t.colorFormat) + " cannot be " +
                         (t.output == OutputMode::BlendOver ? "blended into" : "rendered to") + " on this device");
    VkSampleCountFlags counts = lim.framebufferColorSampleCounts;
    if (t.depthFormat != VK_FORMAT_UNDEFINED) {
        vkGetPhysicalDeviceFormatProperties(m.dev.physical, t.depthFormat, &fp);
        if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
            throw InputError("tarmac target: depth format " + std::to_string(t.depthFormat) + " is not a depth attachment format");
        counts &= lim.framebufferDepthSampleCounts;
    }
    bool oneToEight = t.samples == VK_SAMPLE_COUNT_1_BIT || t.samples == VK_SAMPLE_COUNT_2_BIT ||
                      t.samples == VK_SAMPLE_COUNT_4_BIT || t.samples == VK_SAMPLE_COUNT_8_BIT;
    if (!oneToEight || !(counts & t.samples))
        throw InputError("tarmac target: " + std::to_string(t.samples) + " samples are not supported (1, 2, 4 or 8 where the device has them)");
    if (t.groundStencilBits != 0 && (!hasStencil(t.depthFormat) || t.groundStencilBits > 0xFF))
        throw InputError("tarmac target: groundStencilBits needs a depth format with 8 stencil bits, and bits within them");
    TargetFormat f{t.colorFormat, t.depthFormat, t.samples, internalOutput(t.output), t.groundStencilBits, t.drape};
    m.targets.push_back(f);
    try {
        if (m.current) m.addPipelines(*m.current, m.targets);
    } catch (...) {
        m.targets.pop_back();
        throw;
    }
    return TargetId(m.targets.size() - 1);
}

void Context::setScene(const ReadyScene& scene, const SceneOptions& options) {
    Impl& m = *impl_;
    if (!scene.impl) throw InputError("setScene: an empty ReadyScene");
    m.adopt(m.makeScene(scene.impl, options, m.targets));
}

void Context::setSceneAsync(SceneData scene, PrepareOptions prepare, SceneOptions options) {
    Impl& m = *impl_;
    if (options.method == MarkingMethod::Bitmap)
        throw InputError("setSceneAsync: the bitmap method bakes on the GPU with submissions of its own; use setScene");
    if (m.pending.valid()) { // a newer scene replaces the one still being made (waits for it)
        if (auto s = m.pending.get()) m.retire(std::move(s));
    }
    m.pending = std::async(std::launch::async, [&m, scene = std::move(scene), prepare, options, targets = m.targets] {
        ReadyScene ready = prepareScene(scene, prepare);
        return m.makeScene(ready.impl, options, targets);
    });
}

bool Context::scenePending() const { return impl_->pending.valid(); }
bool Context::hasScene() const { return impl_->current != nullptr; }
SceneInfo Context::sceneInfo() const { return impl_->current ? impl_->current->info : SceneInfo{}; }
std::array<float, 3> Context::skyColor() const {
    glm::vec3 c = impl_->current ? impl_->current->sky : glm::vec3(0);
    return {c.x, c.y, c.z};
}
std::array<float, 3> Context::groundColor() const {
    glm::vec3 c = impl_->current ? impl_->current->ground : glm::vec3(0);
    return {c.x, c.y, c.z};
}

void Context::beginFrame(VkCommandBuffer cmd, uint32_t slot) {
    Impl& m = *impl_;
    if (slot >= m.framesInFlight) throw InputError("beginFrame: slot " + std::to_string(slot) + " is not below framesInFlight");
    if (m.slot >= 0) throw InputError("beginFrame: the frame before was not ended (endFrame)");
    m.collect();
    if (m.pending.valid() && m.pending.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        auto s = m.pending.get(); // rethrows the worker's error
        m.adopt(std::move(s));
    }
    m.slot = int(slot);
    m.statsThisFrame = false;
    if (!m.current) return;
    SceneGpu& s = *m.current;
    if (!s.uploaded) {
        // The scene's copies and their barriers, recorded off the frame; its staging
        // buffers go when this frame is done.
        vkCmdExecuteCommands(cmd, 1, &s.uploads.commands);
        s.uploaded = true;
        s.uploadFrame = m.frames;
    }
    beginSlot(s.method.renderer, slot);
}

namespace {

template <typename Record>
void recordView(Context::Impl& m, SceneGpu& s, TargetId target, const ViewDesc& v, bool marking, Record record) {
    const TargetFormat& t = m.targets[target];
    uint32_t kind = t.output == PassOutput::Coverage ? gpu::kOutputCoverage : gpu::kOutputColor;
    ViewSetup setup = viewSetup(s.method.renderer, m.matrices(v), kind, s.method.variant, v.paintSky);
    setup.uniforms.collectStats = v.collectStats ? 1u : 0u;
    // The ground pass draws no tiles; a draped view's tile proofs would need the surface.
    setup.uniforms.tilesListed = marking && v.skipEmptyTiles && !v.groundDepth ? 1u : 0u;
    setup.uniforms.showSkippedTiles = v.showSkippedTiles ? 1u : 0u;
    setup.uniforms.surfaceSample = glm::vec2(v.groundDepthPosition[0], v.groundDepthPosition[1]);
    // One sample of a multisampled ground, whose stencil keeps the markings off the samples
    // that see no ground (the draped pass then takes a neighbour's ground where sample 0
    // sees none, and weighs only the slices that meet the ground).
    setup.uniforms.surfaceOneSample = t.samples != VK_SAMPLE_COUNT_1_BIT && t.groundStencil != 0 ? 1u : 0u;
    m.statsThisFrame |= v.collectStats;
    Renderer& renderer = s.method.renderer; // its slot's uniforms are the frame's
    uint32_t offset = writeView(renderer, uint32_t(m.slot), setup.uniforms);
    record(renderer, *s.pipelines[target], offset, setup.reversedDepth);
}

} // namespace

void Context::recordGround(VkCommandBuffer cmd, TargetId target, const ViewDesc& view, GroundParts parts) {
    Impl& m = *impl_;
    SceneGpu* s = m.drawable(target, "recordGround");
    if (!s) return;
    const GroundDraws draws = parts == GroundParts::Surface  ? GroundDraws::Surface
                              : parts == GroundParts::Raised ? GroundDraws::Raised
                                                             : GroundDraws::All;
    recordView(m, *s, target, view, false, [&](Renderer& r, const PassPipelines& p, uint32_t offset, bool reversed) {
        recordGroundPass(cmd, r, p, uint32_t(m.slot), offset, view.viewport, reversed, draws);
    });
}

void Context::recordMarkings(VkCommandBuffer cmd, TargetId target, const ViewDesc& view) {
    Impl& m = *impl_;
    SceneGpu* s = m.drawable(target, "recordMarkings");
    if (!s) return;
    if (view.groundDepth) {
        for (float f : view.groundDepthPosition)
            if (!(f >= 0.0f && f <= 1.0f)) throw InputError("recordMarkings: groundDepthPosition must lie in the pixel (0 to 1)");
        if (!m.targets[target].drape)
            throw InputError("recordMarkings: the view drapes on groundDepth, but its target was not added with drape");
        if (!s->method.renderer.layouts.surfaceLayout)
            throw InputError("recordMarkings: only tarmac's method and brute force drape on a host's ground");
    }
    recordView(m, *s, target, view, true, [&](Renderer& r, const PassPipelines& p, uint32_t offset, bool reversed) {
        recordMarkingPass(cmd, m.dev, r, p, uint32_t(m.slot), offset, view.viewport, reversed,
                          {view.groundDepth, view.groundDepthLayout});
    });
}

void Context::endFrame(VkCommandBuffer cmd) {
    Impl& m = *impl_;
    if (m.slot < 0) throw InputError("endFrame: no frame was begun");
    if (m.statsThisFrame) {
        VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        b.srcStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
        b.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        b.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        di.memoryBarrierCount = 1;
        di.pMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &di);
    }
    m.slot = -1;
    ++m.frames;
}

PassStats Context::passStats(uint32_t slot) const {
    const Impl& m = *impl_;
    PassStats out;
    if (!m.current || slot >= m.framesInFlight) return out;
    gpu::PassStats s = tarmac::passStats(m.current->method.renderer, slot);
    out.evaluated = gpu::passStatTotal(s.evaluatedLo, s.evaluatedHi);
    out.pixels = gpu::passStatTotal(s.pixelsLo, s.pixelsHi);
    out.slices = gpu::passStatTotal(s.slicesLo, s.slicesHi);
    out.listed = gpu::passStatTotal(s.listedLo, s.listedHi);
    out.maxEvaluatedPerPixel = s.maxPerPixel;
    out.maxListedPerPixel = s.maxListedPerPixel;
    const FrameSlot& f = m.current->method.renderer.slots.at(slot);
    out.tiles = f.tilesInViews;
    out.tilesReached = f.tilesReached;
    out.tilesFilled = f.tilesFilled;
    out.tilesFillsWhole = f.tilesFillsWhole;
    out.tileListMs = f.tileListMs;
    return out;
}

std::string Context::deviceName() const { return deviceIdentity(impl_->dev); }

} // namespace tarmac
