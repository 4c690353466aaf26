// Device side of skins and morph targets (shaders/shared/deform.glsl): per primitive, its
// influences and morph deltas, uploaded once with the model; per scene, one host-visible pose
// buffer that refreshScene rewrites every frame (joint matrices and weights only, so a frame
// sequence of a skinned model never re-uploads vertices), and a descriptor set per deformed
// primitive, bound at set 2 with the draw's slice of the pose buffer as dynamic offset.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "gpu/resources.h"
#include "render/pipelines.h"
#include "scene/loaded_scene.h"

namespace pbr {

struct DeformBuffers {
    gpu::Buffer influences;  // Influences per vertex (absent: not skinned)
    gpu::Buffer deltas;      // 3 vec4 per target and vertex (absent: no targets)
};

// The buffers of a deformable primitive (both absent for a rigid one).
DeformBuffers uploadDeformBuffers(gpu::Context& ctx, const Primitive& prim);

// What a deformed draw binds.
struct DeformBinding {
    vk::DescriptorSet set;
    uint32_t poseOffset = 0;
    uint64_t poseHash = 0;  // of the slice's bytes: the shadow cache redraws when a pose changes
};

class GpuDeform {
  public:
    // Key of a deformed primitive: (scene model, mesh, primitive).
    using Key = std::tuple<size_t, size_t, size_t>;

    // Sizes the pose buffer for the scene's deformed instances and makes one set per deformed
    // primitive. `buffers(model, mesh, primitive)` gives the primitive's DeformBuffers.
    template <class BuffersOf>
    void prepare(gpu::Context& ctx, const Pipelines& pipelines, const LoadedScene& scene,
                 BuffersOf&& buffers);

    // Writes the pose slice of `inst` drawing `prim` (at the next free offset) and returns what
    // the draw binds. Call begin() first each frame.
    void begin() { next_ = 0; }
    DeformBinding write(const Key& key, const MeshInstance& inst, const Primitive& prim);

    // Whether `inst` draws `prim` through the deformed pipelines.
    static bool deforms(const MeshInstance& inst, const Primitive& prim) {
        return inst.deformed() && prim.deformable();
    }

  private:
    void allocate(gpu::Context& ctx, const Pipelines& pipelines, vk::DeviceSize poseBytes,
                  vk::DeviceSize maxSlice,
                  const std::vector<std::pair<Key, const DeformBuffers*>>& primitives);

    vk::DeviceSize align_ = 16;
    vk::DeviceSize next_ = 0;
    gpu::Buffer pose_;
    gpu::Buffer placeholder_;  // bound where a primitive has no influences or no deltas
    vk::raii::DescriptorPool pool_ = nullptr;
    std::vector<vk::raii::DescriptorSet> sets_;
    std::map<Key, size_t> setIndex_;
};

// Bytes of the pose slice of `inst` drawing a primitive (header, weights, joint matrices).
vk::DeviceSize poseSliceBytes(const MeshInstance& inst);

template <class BuffersOf>
void GpuDeform::prepare(gpu::Context& ctx, const Pipelines& pipelines, const LoadedScene& scene,
                        BuffersOf&& buffers) {
    align_ = std::max<vk::DeviceSize>(
        16, ctx.physicalDevice().getProperties().limits.minStorageBufferOffsetAlignment);
    vk::DeviceSize total = 0, maxSlice = 16;
    std::vector<std::pair<Key, const DeformBuffers*>> primitives;
    std::map<Key, bool> seen;
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        if (!scene.models[mi].visible) continue;
        const Model& model = scene.models[mi].model;
        for (const MeshInstance& inst : model.instances) {
            const Mesh& mesh = model.meshes[size_t(inst.mesh)];
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                if (!deforms(inst, mesh.primitives[p]) || mesh.primitives[p].indices.empty())
                    continue;
                const vk::DeviceSize slice = poseSliceBytes(inst);
                total += (slice + align_ - 1) / align_ * align_;
                maxSlice = std::max(maxSlice, slice);
                const Key key{mi, size_t(inst.mesh), p};
                if (seen.emplace(key, true).second)
                    primitives.emplace_back(key, &buffers(mi, size_t(inst.mesh), p));
            }
        }
    }
    if (primitives.empty()) return;
    allocate(ctx, pipelines, total + maxSlice, maxSlice, primitives);
}

}  // namespace pbr
