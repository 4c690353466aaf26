// The backdrop of transmissive surfaces (KHR_materials_transmission): a mip-mapped copy of the
// opaque scene as the camera sees it, which pbr.frag samples where a refracted ray leaves the
// surface, at a mip as blurred as the refracted lobe (docs/shading.md, "Transmission and volume").
#pragma once

#include "gpu/resources.h"

namespace pbr {

class TransmissionBackdrop {
public:
    // RGBA16F (radiance needs no more; filtered and blitted by every Vulkan device), the full mip
    // chain of `extent`, left SHADER_READ_ONLY_OPTIMAL so a frame set may point at it at once.
    TransmissionBackdrop(gpu::Context& ctx, vk::Extent2D extent);

    vk::Extent2D extent() const { return image_.extent; }
    uint32_t mipLevels() const { return image_.mipLevels; }
    vk::ImageView view() const { return *image_.view; }
    vk::Sampler sampler() const { return *sampler_; }

    // Records: `source` (the resolved opaque scene, `extent` in size, TRANSFER_SRC_OPTIMAL) into
    // mip 0, each further mip a linear 2:1 blit of the one above; ends SHADER_READ_ONLY_OPTIMAL.
    void record(const vk::raii::CommandBuffer& cmd, vk::Image source) const;

private:
    gpu::Image image_;
    vk::raii::Sampler sampler_ = nullptr;
};

}  // namespace pbr
