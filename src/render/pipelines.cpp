#include "render/pipelines.h"

#include "assets/model.h"
#include "gpu/pipeline.h"
#include "pbr.frag.spv.h"
#include "pbr.vert.spv.h"
#include "pbr_deformed.vert.spv.h"
#include "sky.frag.spv.h"
#include "sky.vert.spv.h"

namespace pbr {
namespace {

using Stage = vk::ShaderStageFlagBits;

vk::raii::DescriptorSetLayout frameSetLayout(const vk::raii::Device& device) {
    const std::array bindings = {
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kFrameUniforms,
                                       .descriptorType = vk::DescriptorType::eUniformBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eVertex | Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kEnvironment,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kPrefiltered,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kBrdfLut,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kLights,
                                       .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kShadowMap,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kShadowViews,
                                       .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kBackdrop,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kAmbientOcclusion,
                                       .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eVertex}};
    return device.createDescriptorSetLayout({.bindingCount = uint32_t(bindings.size()), .pBindings = bindings.data()});
}

vk::raii::DescriptorSetLayout materialSetLayout(const vk::raii::Device& device) {
    const std::array bindings = {
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kMaterialUniforms,
                                       .descriptorType = vk::DescriptorType::eUniformBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = Stage::eFragment},
        vk::DescriptorSetLayoutBinding{.binding = Bindings::kMaterialTextures,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = Bindings::kTextureSlots,
                                       .stageFlags = Stage::eFragment}};
    return device.createDescriptorSetLayout({.bindingCount = uint32_t(bindings.size()), .pBindings = bindings.data()});
}

vk::raii::DescriptorSetLayout deformSetLayout(const vk::raii::Device& device) {
    auto storage = [](uint32_t binding, vk::DescriptorType type) {
        return vk::DescriptorSetLayoutBinding{
            .binding = binding, .descriptorType = type, .descriptorCount = 1, .stageFlags = Stage::eVertex};
    };
    const std::array bindings = {storage(0, vk::DescriptorType::eStorageBufferDynamic),
                                 storage(1, vk::DescriptorType::eStorageBuffer),
                                 storage(2, vk::DescriptorType::eStorageBuffer)};
    return device.createDescriptorSetLayout({.bindingCount = uint32_t(bindings.size()), .pBindings = bindings.data()});
}

}  // namespace

vk::VertexInputBindingDescription instanceBinding() {
    return {1, sizeof(DrawConstants), vk::VertexInputRate::eInstance};
}

std::vector<vk::VertexInputAttributeDescription> instanceAttributes(bool withNormalMatrix) {
    std::vector<vk::VertexInputAttributeDescription> attributes;
    for (uint32_t column = 0; column < (withNormalMatrix ? 8u : 4u); ++column)
        attributes.push_back({6 + column, 1, vk::Format::eR32G32B32A32Sfloat, uint32_t(column * sizeof(glm::vec4))});
    return attributes;
}

namespace {

std::vector<vk::VertexInputAttributeDescription> vertexAttributes() {
    return {{0, 0, vk::Format::eR32G32B32Sfloat, uint32_t(offsetof(Vertex, position))},
            {1, 0, vk::Format::eR32G32B32Sfloat, uint32_t(offsetof(Vertex, normal))},
            {2, 0, vk::Format::eR32G32B32A32Sfloat, uint32_t(offsetof(Vertex, tangent))},
            {3, 0, vk::Format::eR32G32Sfloat, uint32_t(offsetof(Vertex, uv0))},
            {4, 0, vk::Format::eR32G32Sfloat, uint32_t(offsetof(Vertex, uv1))},
            {5, 0, vk::Format::eR32G32B32A32Sfloat, uint32_t(offsetof(Vertex, color))}};
}

gpu::GraphicsPipelineDesc forwardDesc(vk::PipelineLayout layout, vk::SampleCountFlagBits samples, bool blend,
                                      std::span<const uint32_t> vertexSpirv) {
    gpu::GraphicsPipelineDesc desc;
    desc.vertexSpirv = vertexSpirv;
    desc.fragmentSpirv = pbr_frag_spv;
    desc.layout = layout;
    desc.bindings = {{0, sizeof(Vertex), vk::VertexInputRate::eVertex}, instanceBinding()};
    desc.attributes = vertexAttributes();
    for (const auto& a : instanceAttributes(true)) desc.attributes.push_back(a);
    desc.colorFormat = kColorFormat;
    desc.depthFormat = kDepthFormat;
    desc.samples = samples;
    desc.dynamicCullAndFrontFace = true;
    desc.blend = blend;  // BLEND: premultiplied over, no depth write
    desc.depthWrite = !blend;
    return desc;
}

}  // namespace

vk::Pipeline Pipelines::forward(Topology topology, bool deformedDraw, bool blendPipeline, int materialFeatures) const {
    if (topology == Topology::Triangles && !deformedDraw && !blendPipeline && materialFeatures == 0) return *opaque;
    const auto key = std::tuple{topology, deformedDraw, blendPipeline, materialFeatures};
    if (auto it = variants_.find(key); it != variants_.end()) return *it->second;
    gpu::GraphicsPipelineDesc desc = forwardDesc(*layout, samples, blendPipeline,
                                                 deformedDraw ? std::span<const uint32_t>(pbr_deformed_vert_spv)
                                                              : std::span<const uint32_t>(pbr_vert_spv));
    // 1 px points (the vertex shaders write gl_PointSize 1) and 1 px lines need neither
    // largePoints nor wideLines. Culling does not apply to them.
    if (topology != Topology::Triangles)
        desc.topology = topology == Topology::Points ? vk::PrimitiveTopology::ePointList : vk::PrimitiveTopology::eLineList;
    const int32_t features = materialFeatures;  // pbr.frag's kMaterialFeatures
    desc.specializationEntries = {{0, 0, sizeof features}};
    desc.specializationData = std::as_bytes(std::span(&features, 1));
    return *variants_.emplace(key, gpu::createGraphicsPipeline(*device_, desc)).first->second;
}

Pipelines::Pipelines(const gpu::Context& ctx, vk::SampleCountFlagBits sampleCount) : samples(sampleCount) {
    const vk::raii::Device& device = ctx.device();
    frameLayout = frameSetLayout(device);
    materialLayout = materialSetLayout(device);
    deformLayout = deformSetLayout(device);
    device_ = &device;
    const std::array setLayouts = {*frameLayout, *materialLayout, *deformLayout};
    // The shadow pass's light view-projection (shadow.vert); the forward pass takes its matrices
    // per instance (instanceBinding).
    const vk::PushConstantRange push{.stageFlags = Stage::eVertex, .offset = 0, .size = sizeof(glm::mat4)};
    layout = device.createPipelineLayout({.setLayoutCount = uint32_t(setLayouts.size()),
                                          .pSetLayouts = setLayouts.data(),
                                          .pushConstantRangeCount = 1,
                                          .pPushConstantRanges = &push});

    opaque = gpu::createGraphicsPipeline(device, forwardDesc(*layout, samples, false, pbr_vert_spv));

    gpu::GraphicsPipelineDesc skyDesc;
    skyDesc.vertexSpirv = sky_vert_spv;
    skyDesc.fragmentSpirv = sky_frag_spv;
    skyDesc.layout = *layout;
    skyDesc.colorFormat = kColorFormat;
    skyDesc.depthFormat = kDepthFormat;
    skyDesc.samples = samples;
    skyDesc.cullMode = vk::CullModeFlagBits::eNone;
    skyDesc.depthTest = true;  // drawn after opaque geometry at depth 1: only where nothing was drawn
    skyDesc.depthCompare = vk::CompareOp::eLessOrEqual;
    skyDesc.depthWrite = false;
    sky = gpu::createGraphicsPipeline(device, skyDesc);
}

}  // namespace pbr
