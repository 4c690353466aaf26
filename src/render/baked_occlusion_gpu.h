// The baked ambient occlusion of the current scene on the device: one storage buffer of per-vertex
// values (set 0, kBindingAmbientOcclusion) that pbr.vert reads at [instance base + vertex index].
// Re-baked only when ambientOcclusionBakeKey changes, so a frame sequence bakes once.
#pragma once

#include <cstdint>
#include <optional>

#include "core/render_stats.h"
#include "gpu/resources.h"
#include "occlusion/ambient_occlusion_bake.h"

namespace pbr {

class BakedOcclusionGpu {
  public:
    // Bakes (stage "ambient-occlusion") when render.ambientOcclusion is on and the key changed;
    // returns true when the buffer was replaced (descriptor sets pointing at it are stale).
    bool prepare(const gpu::Context& ctx, const LoadedScene& loaded, RenderStats& stats);
    // The bake the draws of `loaded` index into, or null when ambient occlusion is off.
    const BakedOcclusion* baked(const LoadedScene& loaded) const;
    // The storage buffer (at least one element, a storage binding may not be empty).
    vk::Buffer buffer(const gpu::Context& ctx);

  private:
    std::optional<BakedOcclusion> baked_;
    uint64_t key_ = 0;
    gpu::Buffer buffer_;
};

}  // namespace pbr
