#include "gpu/pipeline.h"

namespace pbr::gpu {

vk::raii::ShaderModule createShaderModule(const vk::raii::Device& device, std::span<const uint32_t> spirv) {
    return device.createShaderModule({.codeSize = spirv.size_bytes(), .pCode = spirv.data()});
}

vk::raii::Pipeline createGraphicsPipeline(const vk::raii::Device& device, const GraphicsPipelineDesc& desc) {
    const vk::raii::ShaderModule vert = createShaderModule(device, desc.vertexSpirv);
    const bool hasFragment = !desc.fragmentSpirv.empty();
    const vk::raii::ShaderModule frag = hasFragment ? createShaderModule(device, desc.fragmentSpirv) : nullptr;
    const vk::SpecializationInfo specialization{
        .mapEntryCount = uint32_t(desc.specializationEntries.size()),
        .pMapEntries = desc.specializationEntries.data(),
        .dataSize = desc.specializationData.size(),
        .pData = desc.specializationData.data()};
    const std::array stages = {
        vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eVertex, .module = *vert, .pName = "main"},
        vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eFragment,
                                          .module = hasFragment ? *frag : vk::ShaderModule{},
                                          .pName = "main",
                                          .pSpecializationInfo = desc.specializationEntries.empty() ? nullptr : &specialization}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput{
        .vertexBindingDescriptionCount = uint32_t(desc.bindings.size()),
        .pVertexBindingDescriptions = desc.bindings.data(),
        .vertexAttributeDescriptionCount = uint32_t(desc.attributes.size()),
        .pVertexAttributeDescriptions = desc.attributes.data()};
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly{.topology = desc.topology};
    const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
    const vk::PipelineRasterizationStateCreateInfo raster{.polygonMode = vk::PolygonMode::eFill,
                                                          .cullMode = desc.cullMode,
                                                          .frontFace = desc.frontFace,
                                                          .depthBiasEnable = desc.depthBiasConstant != 0.0f ||
                                                                             desc.depthBiasSlope != 0.0f,
                                                          .depthBiasConstantFactor = desc.depthBiasConstant,
                                                          .depthBiasSlopeFactor = desc.depthBiasSlope,
                                                          .lineWidth = 1.0f};
    const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples = desc.samples,
                                                             .alphaToCoverageEnable = desc.alphaToCoverage};
    const vk::PipelineDepthStencilStateCreateInfo depth{.depthTestEnable = desc.depthTest,
                                                        .depthWriteEnable = desc.depthWrite,
                                                        .depthCompareOp = desc.depthCompare};
    const auto all = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                     vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
    const vk::PipelineColorBlendAttachmentState attachment{
        .blendEnable = desc.blend,
        .srcColorBlendFactor = vk::BlendFactor::eOne,
        .dstColorBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
        .colorBlendOp = vk::BlendOp::eAdd,
        .srcAlphaBlendFactor = vk::BlendFactor::eOne,
        .dstAlphaBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
        .alphaBlendOp = vk::BlendOp::eAdd,
        .colorWriteMask = all};
    const bool hasColor = desc.colorFormat != vk::Format::eUndefined;
    const vk::PipelineColorBlendStateCreateInfo blend{.attachmentCount = hasColor ? 1u : 0u, .pAttachments = &attachment};
    std::vector<vk::DynamicState> dynamicStates = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    if (desc.dynamicCullAndFrontFace) {
        dynamicStates.push_back(vk::DynamicState::eCullMode);
        dynamicStates.push_back(vk::DynamicState::eFrontFace);
    }
    const vk::PipelineDynamicStateCreateInfo dynamic{.dynamicStateCount = uint32_t(dynamicStates.size()),
                                                     .pDynamicStates = dynamicStates.data()};
    const vk::PipelineRenderingCreateInfo rendering{.colorAttachmentCount = hasColor ? 1u : 0u,
                                                    .pColorAttachmentFormats = &desc.colorFormat,
                                                    .depthAttachmentFormat = desc.depthFormat};
    return device.createGraphicsPipeline(nullptr, vk::GraphicsPipelineCreateInfo{
                                                      .pNext = &rendering,
                                                      .stageCount = hasFragment ? 2u : 1u,
                                                      .pStages = stages.data(),
                                                      .pVertexInputState = &vertexInput,
                                                      .pInputAssemblyState = &inputAssembly,
                                                      .pViewportState = &viewport,
                                                      .pRasterizationState = &raster,
                                                      .pMultisampleState = &multisample,
                                                      .pDepthStencilState = &depth,
                                                      .pColorBlendState = &blend,
                                                      .pDynamicState = &dynamic,
                                                      .layout = desc.layout});
}

vk::raii::Pipeline createComputePipeline(const vk::raii::Device& device, std::span<const uint32_t> spirv,
                                         vk::PipelineLayout layout) {
    const vk::raii::ShaderModule module = createShaderModule(device, spirv);
    return device.createComputePipeline(
        nullptr, {.stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *module, .pName = "main"},
                  .layout = layout});
}

}  // namespace pbr::gpu
