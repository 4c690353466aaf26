// The shadow maps of a frame on the device: one depth-array image with a layer per shadow view
// (src/scene/shadow_views.h), its projections in a storage buffer, and the depth-only pipelines
// that fill it. Recorded once per frame before the forward pass (supersampled tiles and extra
// views reuse it); the image is kept while the size and layer count stay the same.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "gpu/resources.h"
#include "render/gpu_scene.h"
#include "render/pipelines.h"
#include "shared/gpu_types.h"

namespace pbr {

constexpr vk::Format kShadowFormat = vk::Format::eD32Sfloat;

// Depth-only pipelines, built on the forward pass's layout so the masked one reads the material
// set. The push constant is the layer's light view-projection; each instance's model matrix comes
// from the draw's instance buffer (vertex binding 1). The
// masked one is built on first use: pipeline creation JIT-compiles on lavapipe (~20 ms), and
// most scenes have no alpha-masked material.
class ShadowPipelines {
public:
    ShadowPipelines(const gpu::Context& ctx, const Pipelines& forward);
    vk::Pipeline opaque() const { return *opaque_; }  // no fragment stage
    vk::Pipeline masked();                             // alpha-mask discard (shadow_mask.frag)
    vk::Pipeline deformed(bool masked);                // shadow_deformed.vert (skins, morphs); on first use

private:
    const gpu::Context& ctx_;
    vk::PipelineLayout layout_;
    vk::raii::Pipeline opaque_ = nullptr;
    vk::raii::Pipeline masked_ = nullptr;
    vk::raii::Pipeline opaqueDeformed_ = nullptr, maskedDeformed_ = nullptr;
};

class ShadowMaps {
public:
    explicit ShadowMaps(const gpu::Context& ctx);

    // Fills the layers of `views` from `draws` (blended draws cast no shadow) and leaves the
    // image ready for sampling. With no views it binds a one-texel placeholder nothing reads.
    // Nothing is redrawn when the views and the casters are those of the last call (a camera
    // turntable moves neither); masked casters are always redrawn, as their material uniforms
    // (the alpha cutoff) may have changed in place.
    void render(gpu::Context& ctx, ShadowPipelines* pipes, vk::PipelineLayout layout, std::span<const Draw> draws,
                std::span<const shader::ShadowView> views, int mapSize);

    vk::ImageView view() const { return *image_.view; }
    vk::Sampler sampler() const { return *sampler_; }
    vk::Buffer viewBuffer() const { return *views_.buffer; }

private:
    void useImage(const gpu::Context& ctx, int size, int layers);

    gpu::Image image_;
    std::vector<vk::raii::ImageView> layerViews_;  // one 2D view per layer, for rendering
    vk::raii::Sampler sampler_ = nullptr;          // bilinear depth comparison (2×2 PCF per tap)
    gpu::Buffer views_;                             // kMaxShadowLayers ShadowView
    int size_ = 0, layers_ = 0;
    std::vector<std::byte> drawn_;  // what the image holds: views and casters (empty: unknown)
};

}  // namespace pbr
