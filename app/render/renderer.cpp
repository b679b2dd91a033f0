#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <iterator>
#include <utility>

#include "gpu/pipelines.h"
#include "gpu/vk_check.h"
#include "render/screen_tiles.h"

namespace tarmac {

namespace {

// Into `l`, which holds what was made if a call throws.
void makePassLayouts(const Device& dev, MarkingShader shader, VkDescriptorSetLayout extraLayout, PassLayouts& l) {
    const uint32_t bindingIds[] = {gpu::kBindingFrame,    gpu::kBindingSegments, gpu::kBindingMarkings,
                                   gpu::kBindingCellTable, gpu::kBindingCellLists, gpu::kBindingLevels,
                                   gpu::kBindingStats,     gpu::kBindingTileLists, gpu::kBindingFillPieces,
                                   gpu::kBindingFillRegions};
    constexpr uint32_t kSetBindings = std::size(bindingIds);
    VkDescriptorSetLayoutBinding bindings[kSetBindings]{};
    for (uint32_t i = 0; i < kSetBindings; ++i) {
        bindings[i].binding = bindingIds[i];
        bool frame = bindingIds[i] == gpu::kBindingFrame;
        bindings[i].descriptorType = frame ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[i].descriptorCount = 1;
        // The tiles' vertex shader reads the frame and the tile lists.
        bool vertex = frame || bindingIds[i] == gpu::kBindingTileLists;
        bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT | (vertex ? VK_SHADER_STAGE_VERTEX_BIT : 0);
    }
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = kSetBindings;
    li.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, dev.allocator, &l.setLayout));
    VkDescriptorSetLayoutBinding texture{gpu::kBindingMaterialTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    li.bindingCount = 1;
    li.pBindings = &texture;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, dev.allocator, &l.materialLayout));
    // Tarmac's own pass has no extra set: its set 2 is the draped pass's host depth.
    VkDescriptorSetLayout extra = extraLayout;
    if (!extra && shader == MarkingShader::Tarmac) {
        VkDescriptorSetLayoutBinding depth{gpu::kBindingSurfaceDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                           VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
        li.pBindings = &depth;
        VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, dev.allocator, &l.surfaceLayout));
        extra = l.surfaceLayout;
        VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        si.magFilter = si.minFilter = VK_FILTER_NEAREST;
        si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        VK_CHECK(vkCreateSampler(dev.device, &si, dev.allocator, &l.surfaceSampler));
    }
    VkDescriptorSetLayout layouts[3] = {l.setLayout, l.materialLayout, extra};
    VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GroundPush)};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = extra ? 3 : 2;
    pli.pSetLayouts = layouts;
    pli.pushConstantRangeCount = 1;
    pli.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &pli, dev.allocator, &l.pipelineLayout));
}

} // namespace

PassLayouts createPassLayouts(const Device& dev, MarkingShader shader, VkDescriptorSetLayout extraLayout) {
    PassLayouts l;
    try {
        makePassLayouts(dev, shader, extraLayout, l);
    } catch (...) {
        destroyPassLayouts(dev, l);
        throw;
    }
    return l;
}

void destroyPassLayouts(const Device& dev, PassLayouts& l) {
    vkDestroyPipelineLayout(dev.device, l.pipelineLayout, dev.allocator);
    vkDestroySampler(dev.device, l.surfaceSampler, dev.allocator);
    vkDestroyDescriptorSetLayout(dev.device, l.surfaceLayout, dev.allocator);
    vkDestroyDescriptorSetLayout(dev.device, l.materialLayout, dev.allocator);
    vkDestroyDescriptorSetLayout(dev.device, l.setLayout, dev.allocator);
    l = {};
}

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r, const RendererOptions& options) {
    const VkBufferUsageFlags ssbo = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Each buffer is bound whole: refuse, before anything is made, a scene this device
    // cannot bind (the limit is 128 MiB on some devices, 2^27 bytes the least Vulkan allows).
    // The filled regions' table, lists and levels follow the markings' in the same buffers.
    const FillGrid& fills = scene.fills;
    std::vector<glm::uvec2> table = scene.grid.table;
    table.insert(table.end(), fills.table.begin(), fills.table.end());
    std::vector<uint32_t> lists = scene.grid.lists;
    lists.insert(lists.end(), fills.lists.begin(), fills.lists.end());
    std::vector<gpu::GridLevel> levels = scene.gpuLevels;
    levels.insert(levels.end(), fills.gpuLevels.begin(), fills.gpuLevels.end());
    // Each buffer is bound whole: refuse, before anything is made, a scene this device
    // cannot bind (the limit is 128 MiB on some devices, 2^27 bytes the least Vulkan allows).
    const std::pair<const char*, size_t> bound[] = {
        {"segments", scene.gpuSegments.size() * sizeof(gpu::Segment)},
        {"markings", scene.gpuMarkings.size() * sizeof(gpu::Marking)},
        {"cell table", table.size() * sizeof(glm::uvec2)},
        {"cell lists", lists.size() * sizeof(uint32_t)},
        {"grid levels", levels.size() * sizeof(gpu::GridLevel)},
        {"fill pieces", fills.gpuPieces.size() * sizeof(gpu::FillPiece)},
        {"fill regions", fills.gpuRegions.size() * sizeof(gpu::FillRegion)}};
    for (const auto& [what, bytes] : bound)
        if (bytes > dev.properties.limits.maxStorageBufferRange)
            throw InputError(scene.scene.source + ": its " + what + " take " + std::to_string(bytes) +
                             " bytes, over this device's maxStorageBufferRange of " +
                             std::to_string(dev.properties.limits.maxStorageBufferRange) + " bytes");
    r.segments = createDeviceBuffer(dev, scene.gpuSegments.data(), scene.gpuSegments.size() * sizeof(gpu::Segment), ssbo);
    r.markings = createDeviceBuffer(dev, scene.gpuMarkings.data(), scene.gpuMarkings.size() * sizeof(gpu::Marking), ssbo);
    r.cellTable = createDeviceBuffer(dev, table.data(), table.size() * sizeof(glm::uvec2), ssbo);
    r.cellLists = createDeviceBuffer(dev, lists.data(), lists.size() * sizeof(uint32_t), ssbo);
    r.levels = createDeviceBuffer(dev, levels.data(), levels.size() * sizeof(gpu::GridLevel), ssbo);
    r.fillPieces = createDeviceBuffer(dev, fills.gpuPieces.data(), fills.gpuPieces.size() * sizeof(gpu::FillPiece), ssbo);
    r.fillRegions = createDeviceBuffer(dev, fills.gpuRegions.data(), fills.gpuRegions.size() * sizeof(gpu::FillRegion), ssbo);
    r.shader = options.shader;
    const uint32_t slots = options.framesInFlight;
    // Each view's uniforms sit at a dynamic offset in the slot's buffer: several views
    // (display channels) per frame, one descriptor set.
    const VkDeviceSize align = std::max<VkDeviceSize>(dev.properties.limits.minUniformBufferOffsetAlignment, 16);
    r.uniformStride = (sizeof(gpu::FrameUniforms) + align - 1) / align * align;

    r.layouts = options.layouts ? *options.layouts : createPassLayouts(dev, options.shader, options.extraLayout);
    r.ownsLayouts = !options.layouts;
    r.extraSet = options.extraSet;
    createGround(dev, scene, r.layouts.materialLayout, r.ground);
    r.flatDraws = scene.flatDraws;
    r.raisedDraws = scene.raisedDraws;
    r.terrainDraws = scene.terrainDraws;
    r.clipBelowGround = r.terrainDraws.empty(); // over terrain, its depth hides what is under it
    r.discardBelowGround = r.clipBelowGround && !dev.clipDistance;

    const uint32_t surfaceSets = r.layouts.surfaceLayout ? slots * kMaxViewsPerFrame : 0;
    VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, slots},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 9 * slots},
                                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, surfaceSets}};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = slots + surfaceSets;
    dpi.poolSizeCount = surfaceSets ? 3 : 2;
    dpi.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev.device, &dpi, dev.allocator, &r.descriptorPool));
    r.slots.resize(slots);
    for (FrameSlot& slot : r.slots) {
        slot.uniforms = createHostBuffer(dev, r.uniformStride * kMaxViewsPerFrame, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        slot.stats = createHostBuffer(dev, sizeof(gpu::PassStats), ssbo | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        slot.tiles = createHostBuffer(dev, kTileListWords * sizeof(uint32_t), ssbo);
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = r.descriptorPool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &r.layouts.setLayout;
        VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, &slot.set));
        if (r.layouts.surfaceLayout) {
            VkDescriptorSetLayout same[kMaxViewsPerFrame];
            std::fill(std::begin(same), std::end(same), r.layouts.surfaceLayout);
            ai.descriptorSetCount = kMaxViewsPerFrame;
            ai.pSetLayouts = same;
            VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, slot.surfaceSets));
        }
        const std::pair<uint32_t, const Buffer*> buffers[] = {
            {gpu::kBindingFrame, &slot.uniforms}, {gpu::kBindingSegments, &r.segments},
            {gpu::kBindingMarkings, &r.markings}, {gpu::kBindingCellTable, &r.cellTable},
            {gpu::kBindingCellLists, &r.cellLists}, {gpu::kBindingLevels, &r.levels},
            {gpu::kBindingStats, &slot.stats}, {gpu::kBindingTileLists, &slot.tiles},
            {gpu::kBindingFillPieces, &r.fillPieces}, {gpu::kBindingFillRegions, &r.fillRegions}};
        constexpr uint32_t n = std::size(buffers);
        VkDescriptorBufferInfo infos[n];
        VkWriteDescriptorSet writes[n];
        for (uint32_t i = 0; i < n; ++i) {
            bool frame = buffers[i].first == gpu::kBindingFrame;
            infos[i] = {buffers[i].second->buffer, 0, frame ? VkDeviceSize(sizeof(gpu::FrameUniforms)) : VK_WHOLE_SIZE};
            writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[i].dstSet = slot.set;
            writes[i].dstBinding = buffers[i].first;
            writes[i].descriptorCount = 1;
            writes[i].descriptorType = frame ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[i].pBufferInfo = &infos[i];
        }
        vkUpdateDescriptorSets(dev.device, n, writes, 0, nullptr);
    }

    r.localOrigin = scene.localOrigin;
    gpu::FrameUniforms& u = r.sceneUniforms;
    const Scene& s = scene.scene;
    u.skyColor = glm::vec4(s.skyColor, 1);
    u.groundColor = glm::vec4(s.groundColor, 1);
    u.sceneLo = glm::vec2(scene.strokeLo - scene.localOrigin);
    u.sceneHi = glm::vec2(scene.strokeHi - scene.localOrigin);
    u.levelCount = uint32_t(scene.gpuLevels.size());
    u.coarsestList = scene.grid.coarsestList;
    u.sceneList = scene.grid.sceneList;
    u.segmentCount = uint32_t(scene.gpuSegments.size());
    u.longestCellList = scene.longestCellList;
    u.firstFillLevel = uint32_t(scene.gpuLevels.size());
    u.fillLevelCount = uint32_t(fills.gpuLevels.size());
    u.longestFillList = fills.longestList;
    r.scene = &scene;
}

void destroyRenderer(const Device& dev, Renderer& r) {
    for (FrameSlot& slot : r.slots) {
        destroyBuffer(dev, slot.tiles);
        destroyBuffer(dev, slot.stats);
        destroyBuffer(dev, slot.uniforms);
    }
    vkDestroyDescriptorPool(dev.device, r.descriptorPool, dev.allocator);
    destroyGround(dev, r.ground);
    if (r.ownsLayouts) destroyPassLayouts(dev, r.layouts);
    destroyBuffer(dev, r.fillRegions);
    destroyBuffer(dev, r.fillPieces);
    destroyBuffer(dev, r.levels);
    destroyBuffer(dev, r.cellLists);
    destroyBuffer(dev, r.cellTable);
    destroyBuffer(dev, r.markings);
    destroyBuffer(dev, r.segments);
}

size_t sceneBufferBytes(const Renderer& r) {
    size_t bytes = 0;
    for (const Buffer* b : {&r.segments, &r.markings, &r.cellTable, &r.cellLists, &r.levels, &r.fillPieces, &r.fillRegions}) bytes += b->size;
    return bytes;
}

PassPipelines createPassPipelines(const Device& dev, const Renderer& r, const TargetFormat& target) {
    PassPipelines p;
    p.target = target;
    try {
        p.flat = createGroundPipeline(dev, r.layouts.pipelineLayout, GroundKind::Flat, target);
        p.raised = createGroundPipeline(dev, r.layouts.pipelineLayout, GroundKind::Raised, target, r.clipBelowGround);
        if (!r.terrainDraws.empty()) p.terrain = createGroundPipeline(dev, r.layouts.pipelineLayout, GroundKind::Terrain, target);
        if (target.drape && r.layouts.surfaceLayout)
            p.markingDraped = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::Draped);
        p.marking = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::Reached);
        if (r.shader == MarkingShader::Tarmac) {
            p.markingUnreached = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::Unreached);
            p.markingSky = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::Sky);
            p.markingFilled = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::Filled);
            p.markingFillsWhole = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::ReachedFillsWhole);
            if (pointTiles(dev, target.samples)) {
                p.markingPoints = createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::ReachedPoints);
                p.markingFillsWholePoints =
                    createMarkingPipeline(dev, r.layouts.pipelineLayout, target, r.shader, TileClass::ReachedFillsWholePoints);
            }
        }
    } catch (...) {
        destroyPassPipelines(dev, p);
        throw;
    }
    return p;
}

void destroyPassPipelines(const Device& dev, PassPipelines& p) {
    for (VkPipeline* q : {&p.markingFillsWholePoints, &p.markingFillsWhole, &p.markingFilled, &p.markingSky, &p.markingPoints,
                          &p.markingUnreached, &p.marking, &p.markingDraped, &p.terrain, &p.raised, &p.flat}) {
        vkDestroyPipeline(dev.device, *q, dev.allocator);
        *q = VK_NULL_HANDLE;
    }
}

void beginSlot(Renderer& r, uint32_t slot) {
    FrameSlot& s = r.slots.at(slot);
    s.views = 0;
    s.tileWords = 0;
    s.tilesInViews = s.tilesReached = s.tilesFilled = s.tilesFillsWhole = 0;
    s.tileListMs = 0;
    std::memset(s.stats.mapped, 0, sizeof(gpu::PassStats)); // the slot is idle: host order suffices
}

uint32_t writeView(Renderer& r, uint32_t slot, const gpu::FrameUniforms& uniforms) {
    FrameSlot& s = r.slots.at(slot);
    if (s.views >= kMaxViewsPerFrame)
        throw InputError("more than " + std::to_string(kMaxViewsPerFrame) +
                         " recordGround and recordMarkings calls in one frame slot");
    uint32_t offset = uint32_t(r.uniformStride * s.views++);
    gpu::FrameUniforms u = uniforms;
    const bool listed = u.tilesListed != 0 && r.shader == MarkingShader::Tarmac && u.variant == gpu::kVariantGrid;
    u.tilesListed = 0;
    s.viewTiles[s.views - 1] = {};
    if (listed) {
        auto start = std::chrono::steady_clock::now();
        const TileCounts counts = listTiles(*r.scene, u, s.tileScratch);
        s.tileListMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const size_t words = s.tileScratch.size();
        if (words <= kTileListWords - s.tileWords) {
            std::memcpy(static_cast<uint32_t*>(s.tiles.mapped) + s.tileWords, s.tileScratch.data(), words * sizeof(uint32_t));
            s.viewTiles[s.views - 1] = counts;
            u.reachedTiles = counts.reached;
            u.tileListOffset = s.tileWords;
            u.tilesListed = u.collectStats == 0 ? 1u : 0u;
            s.tileWords += uint32_t(words);
            s.tilesInViews += viewTiles(u);
            s.tilesReached += u.reachedTiles;
            s.tilesFilled += counts.filledTiles;
            s.tilesFillsWhole += counts.reached - counts.reachedAny;
        }
    }
    std::memcpy(static_cast<char*>(s.uniforms.mapped) + offset, &u, sizeof u);
    s.viewUniforms[s.views - 1] = u;
    return offset;
}

namespace {

void bindView(VkCommandBuffer cmd, const Renderer& r, uint32_t slot, uint32_t viewOffset, const VkRect2D& viewport,
              bool reversedDepth, bool marking) {
    VkViewport vp{float(viewport.offset.x), float(viewport.offset.y), float(viewport.extent.width),
                  float(viewport.extent.height), 0, 1};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &viewport);
    // The marking pass's depth is its ground hit, pulled towards the eye: it passes where
    // the host drew nothing nearer. Raised ground geometry hides what lies behind it.
    VkCompareOp op = marking ? (reversedDepth ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL)
                             : (reversedDepth ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS);
    vkCmdSetDepthCompareOp(cmd, op);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layouts.pipelineLayout, 0, 1, &r.slots[slot].set, 1,
                            &viewOffset);
}

void drawGround(VkCommandBuffer cmd, const Renderer& r, const std::vector<GroundDraw>& draws, bool raised) {
    for (const GroundDraw& d : draws) {
        size_t m = materialSlot(r.ground, d.material);
        gpu::GroundPush push = r.ground.materialPush[m];
        push.raised = raised ? 1u : 0u;
        push.clipBelowGround = raised && r.discardBelowGround ? 1u : 0u;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layouts.pipelineLayout, 1, 1, &r.ground.materialSets[m], 0,
                                nullptr);
        vkCmdPushConstants(cmd, r.layouts.pipelineLayout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, 0, 0);
    }
}

} // namespace

void recordGroundPass(VkCommandBuffer cmd, const Renderer& r, const PassPipelines& p, uint32_t slot, uint32_t viewOffset,
                      const VkRect2D& viewport, bool reversedDepth, GroundDraws parts) {
    const bool surface = parts != GroundDraws::Raised, raised = parts != GroundDraws::Surface;
    if ((!surface || (r.flatDraws.empty() && r.terrainDraws.empty())) && (!raised || r.raisedDraws.empty())) return;
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &r.ground.vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, r.ground.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    if (surface && !r.flatDraws.empty()) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.flat);
        bindView(cmd, r, slot, viewOffset, viewport, reversedDepth, false);
        drawGround(cmd, r, r.flatDraws, false);
    }
    if (raised && !r.raisedDraws.empty()) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.raised);
        bindView(cmd, r, slot, viewOffset, viewport, reversedDepth, false);
        drawGround(cmd, r, r.raisedDraws, true);
    }
    if (surface && !r.terrainDraws.empty()) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.terrain);
        bindView(cmd, r, slot, viewOffset, viewport, reversedDepth, false);
        drawGround(cmd, r, r.terrainDraws, true);
    }
}

void recordMarkingPass(VkCommandBuffer cmd, const Device& dev, Renderer& r, const PassPipelines& p, uint32_t slot,
                       uint32_t viewOffset, const VkRect2D& viewport, bool reversedDepth, const SurfaceImage& surface) {
    if (surface.depth) {
        // The slot's set for this view: the slot's last frame is done with it (beginSlot).
        VkDescriptorSet set = r.slots.at(slot).surfaceSets[viewOffset / r.uniformStride];
        writeImageDescriptor(dev, set, gpu::kBindingSurfaceDepth, r.layouts.surfaceSampler, surface.depth, surface.layout);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.markingDraped);
        bindView(cmd, r, slot, viewOffset, viewport, reversedDepth, true);
        // Multisampled, where the target's stencil marks the ground, it alone says where
        // ground shows: a pixel's samples lie at other depths than its centre (a tenth of
        // the distance apart on a grazing slope), and tested against the centre's depth its
        // nearer samples would lose their markings. Single-sampled the depth test stays
        // (the terrain figures are the same either way, measured).
        if (p.target.groundStencil != 0 && p.target.samples != VK_SAMPLE_COUNT_1_BIT)
            vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_ALWAYS);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layouts.pipelineLayout, 2, 1, &set, 0, nullptr);
        return vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.marking);
    bindView(cmd, r, slot, viewOffset, viewport, reversedDepth, true);
    if (r.extraSet)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layouts.pipelineLayout, 2, 1, &r.extraSet, 0, nullptr);
    if (!p.markingUnreached) return vkCmdDraw(cmd, 3, 1, 0, 0);
    // The view's tiles: those a marking may reach through the whole pass, the rest (listed
    // after them) through its variant without lookups. Unlisted (statistics, brute force,
    // --every-tile), the whole pass runs as one full-screen triangle (tiles.vert).
    const FrameSlot& s = r.slots.at(slot);
    const size_t view = viewOffset / r.uniformStride;
    const gpu::FrameUniforms& u = s.viewUniforms[view];
    if (!u.tilesListed) return vkCmdDraw(cmd, 3, 1, 0, 0);
    const TileCounts& counts = s.viewTiles[view];
    const uint32_t reached = u.reachedTiles;
    // The rectangles of unreached tiles the variant draws: the ground's, then those the
    // horizon crosses. Blended over, what they would add is nothing on the ground
    // (transparent black: ONE, ONE_MINUS_SRC_ALPHA leaves the colour as it is), and the
    // sky only where the view paints it. The sky's own rectangles, after them, paint
    // the sky where the view does and nothing otherwise (the variant would discard).
    uint32_t first = 0, end = counts.groundRects + counts.horizonRects;
    if (p.target.output == PassOutput::BlendOver && !u.showSkippedTiles) {
        first = counts.groundRects;
        if (!u.paintSky) end = first;
    }
    // Whole reached tiles as points where the device can: two triangles would shade the
    // blocks along their shared diagonal twice (a quarter more, on lavapipe).
    // The reached tiles where the filled regions are whole everywhere follow the others,
    // drawn the same way by the pass compiled without the slices' fill areas.
    auto drawReached = [&](uint32_t begin, uint32_t whole, uint32_t stop, VkPipeline asPoints, VkPipeline asTriangles) {
        const uint32_t points = asPoints ? whole : 0;
        if (points > 0) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, asPoints);
            vkCmdDraw(cmd, points, 1, begin, 0);
        }
        if (stop > begin + points) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, asTriangles);
            vkCmdDraw(cmd, 6 * (stop - begin - points), 1, 6 * (begin + points), 0);
        }
    };
    drawReached(0, counts.reachedWhole, counts.reachedAny, p.markingPoints, p.marking);
    drawReached(counts.reachedAny, counts.fillsWholeWhole, reached, p.markingFillsWholePoints, p.markingFillsWhole);
    if (first < end) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.markingUnreached);
        vkCmdDraw(cmd, 6 * (end - first), 1, 6 * first, 0);
    }
    if (u.paintSky && counts.skyRects > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.markingSky);
        vkCmdDraw(cmd, 6 * counts.skyRects, 1, 6 * (counts.groundRects + counts.horizonRects), 0);
    }
    // The tiles the regions fill whole, in every output: they paint.
    if (counts.filledRects > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.markingFilled);
        vkCmdDraw(cmd, 6 * counts.filledRects, 1, 6 * (counts.groundRects + counts.horizonRects + counts.skyRects), 0);
    }
}

gpu::PassStats passStats(const Renderer& r, uint32_t slot) {
    gpu::PassStats s;
    std::memcpy(&s, r.slots[slot].stats.mapped, sizeof s);
    return s;
}

} // namespace tarmac
