// Descriptor layouts and graphics pipelines of the forward pass, built once per sample count and
// reused for every frame (pipeline creation JIT-compiles shaders on lavapipe, which is slow).
#pragma once

#include <map>
#include <tuple>

#include <glm/glm.hpp>

#include "assets/model.h"
#include "gpu/context.h"
#include "shared/gpu_types.h"

namespace pbr {

// Binding numbers: shaders/shared/gpu_types.h defines them for the shaders and for us.
struct Bindings {
    static constexpr uint32_t kFrameUniforms = shader::kBindingFrameUniforms;  // set 0
    static constexpr uint32_t kEnvironment = shader::kBindingEnvironment;
    static constexpr uint32_t kPrefiltered = shader::kBindingPrefiltered;
    static constexpr uint32_t kBrdfLut = shader::kBindingBrdfLut;
    static constexpr uint32_t kLights = shader::kBindingLights;
    static constexpr uint32_t kShadowMap = shader::kBindingShadowMap;
    static constexpr uint32_t kShadowViews = shader::kBindingShadowViews;
    static constexpr uint32_t kBackdrop = shader::kBindingBackdrop;
    static constexpr uint32_t kAmbientOcclusion = shader::kBindingAmbientOcclusion;
    static constexpr uint32_t kMaterialUniforms = shader::kBindingMaterialUniforms;  // set 1
    static constexpr uint32_t kMaterialTextures = shader::kBindingMaterialTextures;
    static constexpr uint32_t kTextureSlots = shader::kTextureSlotCount;
};

// Per-instance vertex data (binding 1, input rate instance) of pbr.vert and pbr_deformed.vert at
// locations 6–13; the shadow pass's vertex shaders read `model` only.
struct DrawConstants {
    glm::mat4 model;
    glm::mat4 normalMatrix;  // inverse-transpose 3x3; [3][3] = sign of det(model); [3][0] = 1:
                             // facing per vertex (Draw::facingPerVertex); [3][1] = 1 + first baked
                             // ambient-occlusion value of this instance (0: none)
};
static_assert(sizeof(DrawConstants) == 128, "eight vec4 instance attributes, tightly packed");

// Vertex binding 1 (one DrawConstants per instance) and its attributes: the model matrix at
// locations 6–9, the normal matrix at 10–13 when `withNormalMatrix`.
vk::VertexInputBindingDescription instanceBinding();
std::vector<vk::VertexInputAttributeDescription> instanceAttributes(bool withNormalMatrix);

constexpr vk::Format kColorFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;

struct Pipelines {
    Pipelines(const gpu::Context& ctx, vk::SampleCountFlagBits samples);

    vk::SampleCountFlagBits samples;
    vk::raii::DescriptorSetLayout frameLayout = nullptr;
    vk::raii::DescriptorSetLayout materialLayout = nullptr;
    vk::raii::PipelineLayout layout = nullptr;
    vk::raii::Pipeline opaque = nullptr;  // OPAQUE and MASK materials; cull mode/front face dynamic
    vk::raii::Pipeline sky = nullptr;     // full-screen environment background
    vk::raii::DescriptorSetLayout deformLayout = nullptr;  // set 2: pose, influences, morph deltas

    // The forward pipeline of a draw: opaque or blend (BLEND materials: premultiplied over, no
    // depth write), pbr.vert or pbr_deformed.vert (skinned and morphed draws), its topology, and
    // the material features (shader::kMaterialFeature* bits) pbr.frag is specialised for. Every
    // combination but `opaque` is built on first use: pipeline creation JIT-compiles on lavapipe
    // (about 30 ms each here), and what a scene does not draw would cost every scene its time and memory.
    vk::Pipeline forward(Topology topology, bool deformed, bool blend, int materialFeatures = 0) const;

  private:
    const vk::raii::Device* device_ = nullptr;
    mutable std::map<std::tuple<Topology, bool, bool, int>, vk::raii::Pipeline> variants_;
};

}  // namespace pbr
