#include "render/gpu_deform.h"

#include <cstring>

#include "core/error.h"

namespace pbr {
namespace {

// shaders/shared/deform.glsl's Influences.
struct GpuInfluences {
    glm::uvec4 joints0{0}, joints1{0};
    glm::vec4 weights0{0.0f}, weights1{0.0f};
};
static_assert(sizeof(GpuInfluences) == 64, "std430 layout of Influences");

uint64_t fnv1a(const std::byte* data, size_t size) {
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < size; ++i) h = (h ^ uint64_t(data[i])) * 1099511628211ull;
    return h;
}

}  // namespace

DeformBuffers uploadDeformBuffers(gpu::Context& ctx, const Primitive& prim) {
    DeformBuffers out;
    const size_t count = prim.vertices.size();
    if (prim.skin.sets > 0) {
        std::vector<GpuInfluences> inf(count);
        for (size_t v = 0; v < count; ++v) {
            const size_t k = v * size_t(prim.skin.sets);
            inf[v].joints0 = prim.skin.joints[k];
            inf[v].weights0 = prim.skin.weights[k];
            if (prim.skin.sets > 1) {
                inf[v].joints1 = prim.skin.joints[k + 1];
                inf[v].weights1 = prim.skin.weights[k + 1];
            }
        }
        out.influences =
            gpu::createHostBuffer(ctx, std::as_bytes(std::span(inf)), vk::BufferUsageFlagBits::eStorageBuffer);
    }
    if (!prim.targets.empty()) {
        std::vector<glm::vec4> deltas(prim.targets.size() * count * 3, glm::vec4(0.0f));
        for (size_t t = 0; t < prim.targets.size(); ++t) {
            const MorphTarget& target = prim.targets[t];
            for (size_t v = 0; v < count; ++v) {
                glm::vec4* d = &deltas[(t * count + v) * 3];
                if (!target.position.empty()) d[0] = glm::vec4(target.position[v], 0.0f);
                if (!target.normal.empty()) d[1] = glm::vec4(target.normal[v], 0.0f);
                if (!target.tangent.empty()) d[2] = glm::vec4(target.tangent[v], 0.0f);
            }
        }
        out.deltas =
            gpu::createHostBuffer(ctx, std::as_bytes(std::span(deltas)), vk::BufferUsageFlagBits::eStorageBuffer);
    }
    return out;
}

vk::DeviceSize poseSliceBytes(const MeshInstance& inst) {
    return 16 + 16 * ((inst.weights.size() + 3) / 4) + 64 * inst.joints.size();
}

void GpuDeform::allocate(gpu::Context& ctx, const Pipelines& pipelines, vk::DeviceSize poseBytes,
                         vk::DeviceSize maxSlice,
                         const std::vector<std::pair<Key, const DeformBuffers*>>& primitives) {
    pose_ = gpu::createHostBuffer(ctx, poseBytes, vk::BufferUsageFlagBits::eStorageBuffer);
    placeholder_ = gpu::createHostBuffer(ctx, 64, vk::BufferUsageFlagBits::eStorageBuffer);
    std::memset(placeholder_.mapped, 0, 64);
    const uint32_t count = uint32_t(primitives.size());
    const std::array sizes = {
        vk::DescriptorPoolSize{vk::DescriptorType::eStorageBufferDynamic, count},
        vk::DescriptorPoolSize{vk::DescriptorType::eStorageBuffer, 2 * count}};
    pool_ = ctx.device().createDescriptorPool(
        {.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
         .maxSets = count,
         .poolSizeCount = uint32_t(sizes.size()),
         .pPoolSizes = sizes.data()});
    const std::vector<vk::DescriptorSetLayout> layouts(count, *pipelines.deformLayout);
    sets_ = ctx.device().allocateDescriptorSets(
        {.descriptorPool = *pool_, .descriptorSetCount = count, .pSetLayouts = layouts.data()});
    for (size_t i = 0; i < primitives.size(); ++i) {
        const auto& [key, buffers] = primitives[i];
        setIndex_[key] = i;
        auto info = [&](const gpu::Buffer& b) {
            const gpu::Buffer& use = *b.buffer ? b : placeholder_;
            return vk::DescriptorBufferInfo{
                .buffer = *use.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
        };
        const vk::DescriptorBufferInfo poseInfo{
            .buffer = *pose_.buffer, .offset = 0, .range = maxSlice};
        const vk::DescriptorBufferInfo infInfo = info(buffers->influences),
                                       deltaInfo = info(buffers->deltas);
        const std::array writes = {
            vk::WriteDescriptorSet{.dstSet = *sets_[i],
                                   .dstBinding = 0,
                                   .descriptorCount = 1,
                                   .descriptorType = vk::DescriptorType::eStorageBufferDynamic,
                                   .pBufferInfo = &poseInfo},
            vk::WriteDescriptorSet{.dstSet = *sets_[i],
                                   .dstBinding = 1,
                                   .descriptorCount = 1,
                                   .descriptorType = vk::DescriptorType::eStorageBuffer,
                                   .pBufferInfo = &infInfo},
            vk::WriteDescriptorSet{.dstSet = *sets_[i],
                                   .dstBinding = 2,
                                   .descriptorCount = 1,
                                   .descriptorType = vk::DescriptorType::eStorageBuffer,
                                   .pBufferInfo = &deltaInfo}};
        ctx.device().updateDescriptorSets(writes, {});
    }
}

DeformBinding GpuDeform::write(const Key& key, const MeshInstance& inst, const Primitive& prim) {
    const vk::DeviceSize bytes = poseSliceBytes(inst);
    PBR_CHECK(setIndex_.contains(key) && next_ + bytes <= pose_.size,
              "GpuDeform: a pose outside the prepared scene");
    PBR_CHECK(inst.weights.empty() || inst.weights.size() == prim.targets.size(),
              "GpuDeform: weights != targets");
    std::vector<glm::vec4> slice(bytes / 16, glm::vec4(0.0f));
    const uint32_t info[4] = {uint32_t(prim.skin.sets > 0 ? inst.joints.size() : 0),
                              uint32_t(inst.weights.size()), uint32_t(prim.vertices.size()),
                              uint32_t(prim.skin.sets)};
    std::memcpy(&slice[0], info, sizeof info);
    float* weights = &slice[1].x;
    for (size_t t = 0; t < inst.weights.size() && t < prim.targets.size(); ++t)
        weights[t] = inst.weights[t];
    const size_t jointBase = 1 + (inst.weights.size() + 3) / 4;
    std::memcpy(&slice[jointBase], inst.joints.data(), inst.joints.size() * sizeof(glm::mat4));
    std::memcpy(static_cast<std::byte*>(pose_.mapped) + next_, slice.data(), bytes);
    const auto* raw = reinterpret_cast<const std::byte*>(slice.data());
    const DeformBinding binding{*sets_[setIndex_.at(key)], uint32_t(next_), fnv1a(raw, bytes)};
    next_ += (bytes + align_ - 1) / align_ * align_;
    return binding;
}

}  // namespace pbr
