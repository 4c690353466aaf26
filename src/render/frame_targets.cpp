#include "render/frame_targets.h"

#include "render/pipelines.h"

namespace pbr {

FrameTargets::FrameTargets(const gpu::Context& ctx, vk::Extent2D size, vk::SampleCountFlagBits sampleCount)
    : extent(size), samples(sampleCount) {
    using Usage = vk::ImageUsageFlagBits;
    const bool msaa = samples != vk::SampleCountFlagBits::e1;
    color = gpu::createImage(ctx, {.format = kColorFormat,
                                   .extent = extent,
                                   .samples = samples,
                                   .usage = Usage::eColorAttachment | (msaa ? Usage{} : Usage::eTransferSrc)});
    depth = gpu::createImage(ctx, {.format = kDepthFormat,
                                   .extent = extent,
                                   .samples = samples,
                                   .usage = Usage::eDepthStencilAttachment,
                                   .aspect = vk::ImageAspectFlagBits::eDepth});
    if (msaa)
        resolved = gpu::createImage(ctx, {.format = kColorFormat,
                                          .extent = extent,
                                          .usage = Usage::eColorAttachment | Usage::eTransferSrc});
}

FrameMemory frameMemory(vk::Extent2D extent, int samples, int readbackSlots) {
    constexpr uint64_t kColorTexel = 16, kDepthTexel = 4;  // kColorFormat, kDepthFormat
    const uint64_t pixels = uint64_t(extent.width) * extent.height;
    FrameMemory m;
    m.largestAllocation = pixels * kColorTexel * uint64_t(samples);
    m.total = m.largestAllocation + pixels * kDepthTexel * uint64_t(samples) +
              (samples > 1 ? pixels * kColorTexel : 0) + pixels * kColorTexel * uint64_t(readbackSlots);
    return m;
}

}  // namespace pbr
