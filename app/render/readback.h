// Frames read back to the host: the copy of a target's output into a host buffer, its
// pixels, and the presenter that hands every finished frame over (headless rendering;
// the window's screenshots use the same copy).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "render/frame_loop.h"

namespace tarmac {

struct HeadlessFrame {
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> samples; // RGBA8 (sRGB), one 16-bit coverage or 16-bit RGBA per pixel
    uint32_t channels = 0;
    uint32_t bitDepth = 8;
};

// What the readback of an output format holds; throws std::logic_error for a format the
// frame loop does not render into.
struct ReadbackLayout {
    uint32_t channels, bytesPerChannel;
};
ReadbackLayout readbackLayout(VkFormat outputFormat);

// Copies the target's output (TRANSFER_SRC_OPTIMAL, as recordFrame leaves it) into
// `readback`, made visible to the host.
void recordReadback(VkCommandBuffer cmd, const FrameTarget& target, const Buffer& readback);
HeadlessFrame readbackFrame(const Buffer& readback, const Image& output);

// Reads every frame back and passes it, with its GPU pass times, to `onFrame` in the
// order the frames were rendered.
class ReadbackPresenter : public Presenter {
public:
    using FrameHandler = std::function<void(uint64_t frame, HeadlessFrame&& pixels, const PassTimes& times)>;
    explicit ReadbackPresenter(FrameHandler onFrame) : onFrame_(std::move(onFrame)) {}
    void record(VkCommandBuffer cmd, uint32_t slot, const FrameLoopSlot& s) override;
    void finished(uint32_t slot, const FrameLoopSlot& s, const PassTimes& times) override;

private:
    FrameHandler onFrame_;
};

} // namespace tarmac
