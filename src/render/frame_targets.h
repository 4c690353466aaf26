// The offscreen attachments of one frame size: MSAA colour + depth and the single-sample resolve
// target. Reused while the size stays the same. (Readback buffers live apart, per batch slot, so
// rebuilding targets never frees a buffer an encoder is still reading.)
#pragma once

#include "gpu/resources.h"

namespace pbr {

struct FrameTargets {
    FrameTargets(const gpu::Context& ctx, vk::Extent2D extent, vk::SampleCountFlagBits samples);

    vk::Extent2D extent;
    vk::SampleCountFlagBits samples;
    gpu::Image color;    // samples > 1: multisampled, resolved into `resolved`
    gpu::Image depth;
    gpu::Image resolved; // single-sample result (the colour target itself when samples == 1)

    const gpu::Image& result() const { return samples == vk::SampleCountFlagBits::e1 ? color : resolved; }
};

// Device memory the targets of `extent` at `samples` and `readbackSlots` readback buffers take:
// checked against the device before anything is allocated, so an absurd size is a clear error.
struct FrameMemory {
    uint64_t largestAllocation = 0;  // the multisampled colour target
    uint64_t total = 0;
};
FrameMemory frameMemory(vk::Extent2D extent, int samples, int readbackSlots);

}  // namespace pbr
