// Shader modules from embedded SPIR-V and a small builder for dynamic-rendering graphics
// pipelines (no render passes: Vulkan 1.3 core).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gpu/vulkan.h"

namespace pbr::gpu {

vk::raii::ShaderModule createShaderModule(const vk::raii::Device& device, std::span<const uint32_t> spirv);

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertexSpirv;
    std::span<const uint32_t> fragmentSpirv;  // empty: no fragment stage (depth only)
    vk::PipelineLayout layout;
    std::vector<vk::VertexInputBindingDescription> bindings;
    std::vector<vk::VertexInputAttributeDescription> attributes;
    vk::Format colorFormat = vk::Format::eR32G32B32A32Sfloat;  // eUndefined: no colour attachment
    vk::Format depthFormat = vk::Format::eD32Sfloat;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    vk::PrimitiveTopology topology = vk::PrimitiveTopology::eTriangleList;  // lines: 1 px wide
    vk::CullModeFlags cullMode = vk::CullModeFlagBits::eBack;
    vk::FrontFace frontFace = vk::FrontFace::eCounterClockwise;
    bool depthTest = true;
    bool depthWrite = true;
    vk::CompareOp depthCompare = vk::CompareOp::eLess;
    bool blend = false;  // premultiplied-alpha "over"
    float depthBiasConstant = 0.0f, depthBiasSlope = 0.0f;  // both 0: no depth bias
    bool alphaToCoverage = false;
    bool dynamicCullAndFrontFace = false;  // set per draw (double-sided, mirrored instances)
    std::vector<vk::SpecializationMapEntry> specializationEntries;  // fragment stage
    std::span<const std::byte> specializationData;
};

vk::raii::Pipeline createGraphicsPipeline(const vk::raii::Device& device, const GraphicsPipelineDesc& desc);

vk::raii::Pipeline createComputePipeline(const vk::raii::Device& device, std::span<const uint32_t> spirv,
                                         vk::PipelineLayout layout);

}  // namespace pbr::gpu
