// The one frame loop of tarmac's own hosts (the command line, the window, the bitmap's
// bake). It owns kFramesInFlight frame slots (command buffer, fence, offscreen target,
// readback buffer, timestamps). A frame waits for its slot, hands the slot's previous
// frame to the presenter, and records: the caller's begin (outside any rendering), a
// ground rendering (cleared colour and depth) with the caller's ground draws, a marking
// rendering (loaded, resolved when multisampled) with the caller's marking draws (after
// its raised geometry where the loop drapes multisampled: splitsGround), then
// the presenter's commands; so while one frame is on the GPU the CPU records the next,
// or writes the last one's PNG. The caller's draws go through tarmac's API, like any
// host's.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

#include "gpu/resources.h"

namespace tarmac {

constexpr uint32_t kFramesInFlight = 2;
constexpr uint32_t kTimestampsPerSlot = 3; // start, ground rendering done, marking rendering done

// The images one frame renders through: colour (multisampled, or the output itself) and
// depth, resolved into the output (colour or coverage).
struct FrameTarget {
    VkExtent2D extent{};
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    Image msaa, depth, output;
    // Draped and multisampled: the ground rendering's depth resolved (sample 0) before any
    // raised geometry is drawn, so it holds the ground alone.
    Image groundDepth;
    // Draped: the depth aspect the marking rendering reads (depth's, or groundDepth's).
    VkImageView depthSampled = VK_NULL_HANDLE;
};

struct FrameLoopSettings {
    VkExtent2D extent{};
    VkFormat outputFormat = VK_FORMAT_UNDEFINED; // an 8-bit sRGB colour or a 16-bit coverage format
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool reversedDepth = false;     // clear depth to 0 (reversed Z) or 1
    glm::vec4 clearColor{0, 0, 0, 1}; // linear
    // The markings drape on the ground the ground rendering drew: the marking rendering
    // reads its depth through depthSampled. Single-sampled, that is the depth attachment
    // itself, read-only both ways. Multisampled, the ground rendering draws the ground's
    // surface alone and resolves its depth (sample 0) into groundDepth; raised geometry is
    // drawn at the start of the marking rendering (FramePhase::Raised), so its samples
    // hide the markings at its edges, where a single sample could not.
    bool drape = false;
};

// The ground rendering draws the surface alone and the marking rendering the raised
// geometry (FramePhase::Raised) first.
inline bool splitsGround(const FrameLoopSettings& s) { return s.drape && s.samples != VK_SAMPLE_COUNT_1_BIT; }

struct FrameLoopSlot {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkFence finished = VK_NULL_HANDLE; // signalled once the slot's last submission is done
    FrameTarget target;
    Buffer readback;       // host copy of the output, when a presenter records one
    bool inFlight = false; // submitted and not yet handed back to the presenter
    uint64_t frame = 0;    // number of the frame last submitted from this slot
};

// Where the loop splitsGround, the raised geometry is drawn in the marking rendering and
// counts in markingMs.
struct PassTimes {
    double groundMs, markingMs;
};

struct SubmitSemaphores {
    VkSemaphore wait = VK_NULL_HANDLE; // waited on at waitStage before the frame's commands
    VkPipelineStageFlags2 waitStage = VK_PIPELINE_STAGE_2_NONE;
    VkSemaphore signal = VK_NULL_HANDLE; // signalled at signalStage when they are done
    VkPipelineStageFlags2 signalStage = VK_PIPELINE_STAGE_2_NONE;
};

// Where frames go. The loop calls, per frame: acquire, record, semaphores, submitted;
// and finished once the GPU is done with it (oldest frame first).
class Presenter {
public:
    virtual ~Presenter() = default;
    // Before recording into `slot`; false skips the frame (the window's swapchain was out
    // of date). The slot's previous frame has been handed back by then.
    virtual bool acquire(uint32_t /*slot*/) { return true; }
    // Commands after the frame (which leaves the output in TRANSFER_SRC_OPTIMAL).
    virtual void record(VkCommandBuffer cmd, uint32_t slot, const FrameLoopSlot& s) = 0;
    virtual SubmitSemaphores semaphores(uint32_t /*slot*/) { return {}; }
    // Right after the submit (the window presents here).
    virtual void submitted(uint32_t /*slot*/) {}
    // The GPU finished the slot's frame: its readback buffer, if recorded, holds it.
    virtual void finished(uint32_t slot, const FrameLoopSlot& s, const PassTimes& times) = 0;
};

// What the caller records into a frame, at each of its points: before the renderings,
// inside the ground one, inside the marking one (raised geometry first, where the loop
// splitsGround), after them.
enum class FramePhase { Begin, Ground, Raised, Markings, End };
using FrameRecorder = std::function<void(VkCommandBuffer cmd, uint32_t slot, FramePhase phase)>;

struct FrameLoop {
    const Device* dev = nullptr;
    FrameLoopSettings settings;
    FrameLoopSlot slots[kFramesInFlight];
    VkQueryPool timestamps = VK_NULL_HANDLE;
    uint32_t next = 0;      // the slot the next frame uses: the oldest one
    uint64_t submitted = 0; // frames submitted so far
    // A submit failed: what it submitted, if anything, is unknown (device loss leaves it
    // undefined), so destruction waits for the device instead of the slots' fences.
    bool faulted = false;
};

void createFrameLoop(const Device& dev, const FrameLoopSettings& settings, FrameLoop& loop);
// Waits for the frames in flight (bounded by the loop's own fences), then destroys.
void destroyFrameLoop(const Device& dev, FrameLoop& loop);

// One frame; false when the presenter skipped it.
bool renderFrame(FrameLoop& loop, Presenter& presenter, const FrameRecorder& record);
// Waits for every frame in flight and hands each to the presenter, oldest first.
void finishFrames(FrameLoop& loop, Presenter& presenter);
// New targets of `extent`, after finishing the frames in flight.
void resizeFrameLoop(FrameLoop& loop, Presenter& presenter, VkExtent2D extent);

inline VkExtent2D frameExtent(const FrameLoop& loop) { return loop.settings.extent; }
// The slot of the frame submitted last.
inline uint32_t lastSlot(const FrameLoop& loop) { return (loop.next + kFramesInFlight - 1) % kFramesInFlight; }

// 4 samples where the device has them for colour and depth, else 1 (multisampling is for
// the silhouettes of raised geometry).
VkSampleCountFlagBits multisampleCount(const Device& dev);

} // namespace tarmac
