#include "render/baked_occlusion_gpu.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace pbr {

bool BakedOcclusionGpu::prepare(const gpu::Context& ctx, const LoadedScene& loaded,
                                RenderStats& stats) {
    const RenderSettings& r = loaded.scene.render;
    if (!r.ambientOcclusion) return false;
    const uint64_t key = ambientOcclusionBakeKey(loaded);
    if (baked_ && key == key_) return false;
    StageTimer timer(stats, "ambient-occlusion");
    baked_ = bakeAmbientOcclusion(loaded, r.ambientOcclusionSamples, r.ambientOcclusionDistance);
    key_ = key;
    const size_t count = std::max<size_t>(baked_->values.size(), 1);
    buffer_ =
        gpu::createHostBuffer(ctx, count * sizeof(float), vk::BufferUsageFlagBits::eStorageBuffer);
    if (!baked_->values.empty())
        std::memcpy(buffer_.mapped, baked_->values.data(), baked_->values.size() * sizeof(float));
    return true;
}

const BakedOcclusion* BakedOcclusionGpu::baked(const LoadedScene& loaded) const {
    return loaded.scene.render.ambientOcclusion && baked_ ? &*baked_ : nullptr;
}

vk::Buffer BakedOcclusionGpu::buffer(const gpu::Context& ctx) {
    if (!*buffer_.buffer) {
        buffer_ =
            gpu::createHostBuffer(ctx, sizeof(float), vk::BufferUsageFlagBits::eStorageBuffer);
        const float one = 1.0f;
        std::memcpy(buffer_.mapped, &one, sizeof one);
    }
    return *buffer_.buffer;
}

}  // namespace pbr
