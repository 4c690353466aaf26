#include "gpu/resources.h"

#include <algorithm>
#include <cstring>

namespace pbr::gpu {

Buffer createHostBuffer(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage) {
    Buffer buf;
    buf.size = std::max<vk::DeviceSize>(size, 4);
    buf.buffer = ctx.device().createBuffer({.size = buf.size, .usage = usage});
    const auto req = buf.buffer.getMemoryRequirements();
    const uint32_t type = ctx.memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eHostVisible |
                                                                 vk::MemoryPropertyFlagBits::eHostCoherent);
    buf.memory = ctx.device().allocateMemory({.allocationSize = req.size, .memoryTypeIndex = type});
    buf.hostCached = bool(ctx.physicalDevice().getMemoryProperties().memoryTypes[type].propertyFlags &
                          vk::MemoryPropertyFlagBits::eHostCached);
    buf.buffer.bindMemory(*buf.memory, 0);
    buf.mapped = buf.memory.mapMemory(0, buf.size);
    return buf;
}

Buffer createHostBuffer(const Context& ctx, std::span<const std::byte> data, vk::BufferUsageFlags usage) {
    Buffer buf = createHostBuffer(ctx, data.size(), usage);
    if (!data.empty()) std::memcpy(buf.mapped, data.data(), data.size());
    return buf;
}

Image createImage(const Context& ctx, const ImageDesc& desc) {
    Image img;
    img.format = desc.format;
    img.extent = desc.extent;
    img.mipLevels = desc.mipLevels;
    img.layers = desc.cube ? 6 : std::max(desc.arrayLayers, 1u);
    img.samples = desc.samples;
    img.image = ctx.device().createImage(
        {.flags = desc.cube ? vk::ImageCreateFlagBits::eCubeCompatible : vk::ImageCreateFlags{},
         .imageType = vk::ImageType::e2D,
         .format = desc.format,
         .extent = {desc.extent.width, desc.extent.height, 1},
         .mipLevels = desc.mipLevels,
         .arrayLayers = img.layers,
         .samples = desc.samples,
         .tiling = vk::ImageTiling::eOptimal,
         .usage = desc.usage,
         .initialLayout = vk::ImageLayout::eUndefined});
    const auto req = img.image.getMemoryRequirements();
    img.memory = ctx.device().allocateMemory(
        {.allocationSize = req.size,
         .memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)});
    img.image.bindMemory(*img.memory, 0);
    img.view = ctx.device().createImageView(
        {.image = *img.image,
         .viewType = desc.cube              ? vk::ImageViewType::eCube
                     : desc.arrayLayers > 0 ? vk::ImageViewType::e2DArray
                                            : vk::ImageViewType::e2D,
         .format = desc.format,
         .subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, img.layers}});
    return img;
}

void transition(const vk::raii::CommandBuffer& cmd, const Image& image, vk::ImageLayout from,
                vk::ImageLayout to, vk::ImageAspectFlags aspect) {
    const vk::ImageMemoryBarrier2 barrier{
        .srcStageMask = vk::PipelineStageFlagBits2::eAllCommands,
        .srcAccessMask = vk::AccessFlagBits2::eMemoryWrite,
        .dstStageMask = vk::PipelineStageFlagBits2::eAllCommands,
        .dstAccessMask = vk::AccessFlagBits2::eMemoryRead | vk::AccessFlagBits2::eMemoryWrite,
        .oldLayout = from,
        .newLayout = to,
        .image = *image.image,
        .subresourceRange = {aspect, 0, image.mipLevels, 0, image.layers}};
    cmd.pipelineBarrier2({.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

void barrierTransferToHost(const vk::raii::CommandBuffer& cmd) {
    const vk::MemoryBarrier2 barrier{.srcStageMask = vk::PipelineStageFlagBits2::eAllTransfer,
                                     .srcAccessMask = vk::AccessFlagBits2::eTransferWrite,
                                     .dstStageMask = vk::PipelineStageFlagBits2::eHost,
                                     .dstAccessMask = vk::AccessFlagBits2::eHostRead};
    cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &barrier});
}

namespace {

vk::Extent2D mipExtent(vk::Extent2D e, uint32_t mip) {
    return {std::max(1u, e.width >> mip), std::max(1u, e.height >> mip)};
}

}  // namespace

void uploadLevels(Context& ctx, const Image& image, std::span<const std::span<const std::byte>> levels) {
    std::vector<vk::DeviceSize> offsets{0};
    for (const auto& level : levels) offsets.push_back(offsets.back() + level.size());
    Buffer staging = createHostBuffer(ctx, offsets.back(), vk::BufferUsageFlagBits::eTransferSrc);
    for (size_t mip = 0; mip < levels.size(); ++mip)
        std::memcpy(static_cast<std::byte*>(staging.mapped) + offsets[mip], levels[mip].data(), levels[mip].size());
    copyLevelsToImage(ctx, image, staging, offsets);
}

void copyLevelsToImage(Context& ctx, const Image& image, const Buffer& staging,
                       std::span<const vk::DeviceSize> levelOffsets) {
    std::vector<vk::BufferImageCopy> regions;
    for (uint32_t mip = 0; mip + 1 < levelOffsets.size(); ++mip) {
        const vk::Extent2D e = mipExtent(image.extent, mip);
        regions.push_back({.bufferOffset = levelOffsets[mip],
                           .imageSubresource = {vk::ImageAspectFlagBits::eColor, mip, 0, image.layers},
                           .imageExtent = {e.width, e.height, 1}});
    }
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        transition(cmd, image, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal);
        cmd.copyBufferToImage(*staging.buffer, *image.image, vk::ImageLayout::eTransferDstOptimal, regions);
        transition(cmd, image, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
}

}  // namespace pbr::gpu
