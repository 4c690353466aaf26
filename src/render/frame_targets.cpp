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

}  // namespace pbr
