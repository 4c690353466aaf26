// Buffers and images with their memory. One allocation per resource: scenes hold few, large
// resources, and lavapipe's memory is host memory anyway.
#pragma once

#include <cstddef>
#include <span>

#include "gpu/context.h"

namespace pbr::gpu {

struct Buffer {
    vk::raii::Buffer buffer = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::DeviceSize size = 0;
    void* mapped = nullptr;  // host-visible buffers stay mapped for their lifetime
    bool hostCached = false;  // reads of `mapped` are fast (not write-combined memory)
};

// A host-visible, coherent buffer (staging, uniforms, vertices: on CPU drivers it is all one).
Buffer createHostBuffer(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage);
Buffer createHostBuffer(const Context& ctx, std::span<const std::byte> data, vk::BufferUsageFlags usage);

struct Image {
    vk::raii::Image image = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::raii::ImageView view = nullptr;
    vk::Format format = vk::Format::eUndefined;
    vk::Extent2D extent;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
};

struct ImageDesc {
    vk::Format format = vk::Format::eR8G8B8A8Unorm;
    vk::Extent2D extent;
    uint32_t mipLevels = 1;
    bool cube = false;  // 6 layers, cube-compatible, samplerCube view
    uint32_t arrayLayers = 0;  // > 0: that many layers behind a 2D-array view (not with cube)
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    vk::ImageUsageFlags usage;
    vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor;
};

Image createImage(const Context& ctx, const ImageDesc& desc);

// Records a layout transition of all mips/layers with synchronization2 (coarse stages: offline
// rendering does few transitions, so simplicity wins over minimal barriers).
void transition(const vk::raii::CommandBuffer& cmd, const Image& image, vk::ImageLayout from,
                vk::ImageLayout to, vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor);

// Makes transfer writes (copies into host-visible buffers) visible to host reads after the fence:
// record it after every copy whose result the CPU reads.
void barrierTransferToHost(const vk::raii::CommandBuffer& cmd);

// Uploads every mip level given (levels[m] holds all layers of mip m); SHADER_READ_ONLY_OPTIMAL.
void uploadLevels(Context& ctx, const Image& image, std::span<const std::span<const std::byte>> levels);

// Copies mip m from staging bytes [levelOffsets[m], levelOffsets[m + 1]) (all layers); the image
// ends SHADER_READ_ONLY_OPTIMAL. For callers that build the levels in a reused staging buffer.
void copyLevelsToImage(Context& ctx, const Image& image, const Buffer& staging,
                       std::span<const vk::DeviceSize> levelOffsets);

}  // namespace pbr::gpu
