#include "render/transmission_backdrop.h"

#include <algorithm>
#include <bit>

namespace pbr {
namespace {

constexpr vk::Format kBackdropFormat = vk::Format::eR16G16B16A16Sfloat;

vk::Offset3D mipCorner(vk::Extent2D e, uint32_t mip) {
    return {int32_t(std::max(1u, e.width >> mip)), int32_t(std::max(1u, e.height >> mip)), 1};
}

// A barrier on one mip level: what the previous transfer wrote becomes readable (or writable).
void mipBarrier(const vk::raii::CommandBuffer& cmd, vk::Image image, uint32_t mip, vk::ImageLayout from,
                vk::ImageLayout to, vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess) {
    const vk::ImageMemoryBarrier2 barrier{.srcStageMask = vk::PipelineStageFlagBits2::eAllTransfer,
                                          .srcAccessMask = vk::AccessFlagBits2::eTransferWrite,
                                          .dstStageMask = dstStage,
                                          .dstAccessMask = dstAccess,
                                          .oldLayout = from,
                                          .newLayout = to,
                                          .image = image,
                                          .subresourceRange = {vk::ImageAspectFlagBits::eColor, mip, 1, 0, 1}};
    cmd.pipelineBarrier2({.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

}  // namespace

TransmissionBackdrop::TransmissionBackdrop(gpu::Context& ctx, vk::Extent2D extent) {
    using Usage = vk::ImageUsageFlagBits;
    const uint32_t levels = uint32_t(std::bit_width(std::max(extent.width, extent.height)));
    image_ = gpu::createImage(ctx, {.format = kBackdropFormat,
                                    .extent = extent,
                                    .mipLevels = levels,
                                    .usage = Usage::eSampled | Usage::eTransferSrc | Usage::eTransferDst});
    sampler_ = ctx.device().createSampler({.magFilter = vk::Filter::eLinear,
                                           .minFilter = vk::Filter::eLinear,
                                           .mipmapMode = vk::SamplerMipmapMode::eLinear,
                                           .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                           .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                           .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                           .maxLod = float(levels)});
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        gpu::transition(cmd, image_, vk::ImageLayout::eUndefined, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
}

void TransmissionBackdrop::record(const vk::raii::CommandBuffer& cmd, vk::Image source) const {
    using Layout = vk::ImageLayout;
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::Image image = *image_.image;
    const vk::Extent2D e = image_.extent;
    // Last frame's contents are not needed: every level is rewritten.
    gpu::transition(cmd, image_, Layout::eUndefined, Layout::eTransferDstOptimal);
    const auto blit = [&](vk::Image from, Layout fromLayout, uint32_t fromMip, uint32_t toMip) {
        const vk::ImageBlit region{.srcSubresource = {vk::ImageAspectFlagBits::eColor, fromMip, 0, 1},
                                   .srcOffsets = std::array{vk::Offset3D{0, 0, 0}, mipCorner(e, fromMip)},
                                   .dstSubresource = {vk::ImageAspectFlagBits::eColor, toMip, 0, 1},
                                   .dstOffsets = std::array{vk::Offset3D{0, 0, 0}, mipCorner(e, toMip)}};
        cmd.blitImage(from, fromLayout, image, Layout::eTransferDstOptimal, region, vk::Filter::eLinear);
    };
    blit(source, Layout::eTransferSrcOptimal, 0, 0);  // RGBA32F → RGBA16F, same size
    for (uint32_t mip = 1; mip < image_.mipLevels; ++mip) {
        mipBarrier(cmd, image, mip - 1, Layout::eTransferDstOptimal, Layout::eTransferSrcOptimal, Stage::eAllTransfer,
                   Access::eTransferRead);
        blit(image, Layout::eTransferSrcOptimal, mip - 1, mip);
    }
    // Every level but the last is TRANSFER_SRC now, the last TRANSFER_DST.
    for (uint32_t mip = 0; mip < image_.mipLevels; ++mip)
        mipBarrier(cmd, image, mip, mip + 1 < image_.mipLevels ? Layout::eTransferSrcOptimal : Layout::eTransferDstOptimal,
                   Layout::eShaderReadOnlyOptimal, Stage::eFragmentShader, Access::eShaderSampledRead);
}

}  // namespace pbr
