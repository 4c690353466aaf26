#include "render/ibl_precompute.h"

#include <algorithm>
#include <cstring>

#include "brdf_lut.comp.spv.h"
#include "core/error.h"
#include "core/mip_levels.h"
#include "gpu/pipeline.h"
#include "prefilter.comp.spv.h"
#include "shared/ggx_sampling.h"
#include "shared/gpu_types.h"

namespace pbr {
namespace {

struct PushParams {
    float roughness;
    uint32_t sampleCount;
    float sourceFaceSize;
    float sourceMipCount;
    uint32_t targetSize;
};

constexpr uint32_t kGroupSize = 8;

uint32_t groups(uint32_t n) { return (n + kGroupSize - 1) / kGroupSize; }

void imageBarrier(const vk::raii::CommandBuffer& cmd, const gpu::Image& image, vk::ImageLayout from,
                  vk::ImageLayout to) {
    gpu::transition(cmd, image, from, to);
}

}  // namespace

int prefilterSizeFor(int faceSize) { return std::min(faceSize, kPrefilterMaxSize); }

int prefilterSamplesForLevel(int base, int level) {
    long long n = base;
    for (int m = 1; m < level && n < kPrefilterMaxSamples; ++m) n *= 4;
    return int(std::min<long long>(std::max(n, 1LL), std::max(base, kPrefilterMaxSamples)));
}

int prefilterLevelsFor(int faceSize) {
    return std::min(kPrefilterLevels, fullMipCount(prefilterSizeFor(faceSize)));
}

IblPrecompute::IblPrecompute(const gpu::Context& ctx) {
    const vk::raii::Device& device = ctx.device();
    const std::array bindings = {
        vk::DescriptorSetLayoutBinding{.binding = shader::kBindingPrefilterSource, .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute},
        vk::DescriptorSetLayoutBinding{.binding = shader::kBindingPrefilterTarget, .descriptorType = vk::DescriptorType::eStorageImage,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute}};
    setLayout_ = device.createDescriptorSetLayout({.bindingCount = uint32_t(bindings.size()), .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = vk::ShaderStageFlagBits::eCompute, .size = sizeof(PushParams)};
    layout_ = device.createPipelineLayout(
        {.setLayoutCount = 1, .pSetLayouts = &*setLayout_, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
    // The table pass gets its own layout: every binding of a bound set must be valid (lavapipe
    // reads them all), and it has no source cube.
    lutSetLayout_ = device.createDescriptorSetLayout({.bindingCount = 1, .pBindings = &bindings[1]});
    lutLayout_ = device.createPipelineLayout(
        {.setLayoutCount = 1, .pSetLayouts = &*lutSetLayout_, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
    prefilterPipeline_ = gpu::createComputePipeline(device, prefilter_comp_spv, *layout_);
    lutPipeline_ = gpu::createComputePipeline(device, brdf_lut_comp_spv, *lutLayout_);
    const std::array sizes = {vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, 16},
                              vk::DescriptorPoolSize{vk::DescriptorType::eStorageImage, 16}};
    pool_ = device.createDescriptorPool({.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                         .maxSets = 16,
                                         .poolSizeCount = uint32_t(sizes.size()),
                                         .pPoolSizes = sizes.data()});
}

gpu::Image IblPrecompute::prefilter(gpu::Context& ctx, const gpu::Image& radiance, vk::Sampler sampler,
                                    int samples) {
    const uint32_t size = uint32_t(prefilterSizeFor(int(radiance.extent.width)));
    gpu::Image out = gpu::createImage(ctx, {.format = vk::Format::eR32G32B32A32Sfloat,
                                            .extent = {size, size},
                                            .mipLevels = uint32_t(prefilterLevelsFor(int(radiance.extent.width))),
                                            .cube = true,
                                            .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eStorage |
                                                     vk::ImageUsageFlagBits::eTransferSrc |
                                                     vk::ImageUsageFlagBits::eTransferDst});
    // Level 0 is copied when the sizes match; a larger source is sampled at the matching mip.
    const bool copyMirrorLevel = radiance.extent.width == size;
    // One 2D-array view per mip (storage images address a single level).
    std::vector<vk::raii::ImageView> mipViews;
    for (uint32_t m = 0; m < out.mipLevels; ++m)
        mipViews.push_back(ctx.device().createImageView({.image = *out.image,
                                                         .viewType = vk::ImageViewType::e2DArray,
                                                         .format = out.format,
                                                         .subresourceRange = {vk::ImageAspectFlagBits::eColor, m, 1, 0, 6}}));
    pool_.reset();
    std::vector<vk::DescriptorSetLayout> layouts(out.mipLevels, *setLayout_);
    vk::raii::DescriptorSets sets(ctx.device(), {.descriptorPool = *pool_,
                                                 .descriptorSetCount = out.mipLevels,
                                                 .pSetLayouts = layouts.data()});
    const vk::DescriptorImageInfo sourceInfo{.sampler = sampler, .imageView = *radiance.view,
                                             .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    for (uint32_t m = 0; m < out.mipLevels; ++m) {
        const vk::DescriptorImageInfo targetInfo{.imageView = *mipViews[m], .imageLayout = vk::ImageLayout::eGeneral};
        ctx.device().updateDescriptorSets(
            {vk::WriteDescriptorSet{.dstSet = *sets[m], .dstBinding = shader::kBindingPrefilterSource, .descriptorCount = 1,
                                    .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &sourceInfo},
             vk::WriteDescriptorSet{.dstSet = *sets[m], .dstBinding = shader::kBindingPrefilterTarget, .descriptorCount = 1,
                                    .descriptorType = vk::DescriptorType::eStorageImage, .pImageInfo = &targetInfo}},
            {});
    }
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        if (copyMirrorLevel) {
            imageBarrier(cmd, out, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal);
            imageBarrier(cmd, radiance, vk::ImageLayout::eShaderReadOnlyOptimal, vk::ImageLayout::eTransferSrcOptimal);
            const vk::ImageSubresourceLayers level0{vk::ImageAspectFlagBits::eColor, 0, 0, 6};
            cmd.copyImage(*radiance.image, vk::ImageLayout::eTransferSrcOptimal, *out.image,
                          vk::ImageLayout::eTransferDstOptimal,
                          vk::ImageCopy{.srcSubresource = level0, .dstSubresource = level0, .extent = {size, size, 1}});
            imageBarrier(cmd, radiance, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
            imageBarrier(cmd, out, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eGeneral);
        } else {
            imageBarrier(cmd, out, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral);
        }
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *prefilterPipeline_);
        for (uint32_t m = copyMirrorLevel ? 1 : 0; m < out.mipLevels; ++m) {
            const uint32_t mipSize = std::max(1u, size >> m);
            const PushParams params{.roughness = shader::prefilterLevelRoughness(float(m), float(out.mipLevels)),
                                    .sampleCount = uint32_t(prefilterSamplesForLevel(samples, int(m))),
                                    .sourceFaceSize = float(radiance.extent.width),
                                    .sourceMipCount = float(radiance.mipLevels),
                                    .targetSize = mipSize};
            cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, {*sets[m]}, {});
            cmd.pushConstants<PushParams>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, params);
            cmd.dispatch(groups(mipSize), groups(mipSize), 6);
        }
        imageBarrier(cmd, out, vk::ImageLayout::eGeneral, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
    return out;
}

gpu::Image IblPrecompute::brdfLut(gpu::Context& ctx) {
    gpu::Image lut = gpu::createImage(ctx, {.format = vk::Format::eR32G32B32A32Sfloat,
                                            .extent = {kBrdfLutSize, kBrdfLutSize},
                                            .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eStorage |
                                                     vk::ImageUsageFlagBits::eTransferSrc});
    const vk::raii::ImageView arrayView = ctx.device().createImageView(
        {.image = *lut.image, .viewType = vk::ImageViewType::e2DArray, .format = lut.format,
         .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}});
    pool_.reset();
    vk::raii::DescriptorSets sets(ctx.device(), {.descriptorPool = *pool_, .descriptorSetCount = 1, .pSetLayouts = &*lutSetLayout_});
    const vk::DescriptorImageInfo targetInfo{.imageView = *arrayView, .imageLayout = vk::ImageLayout::eGeneral};
    ctx.device().updateDescriptorSets({vk::WriteDescriptorSet{.dstSet = *sets[0], .dstBinding = shader::kBindingPrefilterTarget, .descriptorCount = 1,
                                                              .descriptorType = vk::DescriptorType::eStorageImage,
                                                              .pImageInfo = &targetInfo}},
                                      {});
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        imageBarrier(cmd, lut, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral);
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *lutPipeline_);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *lutLayout_, 0, {*sets[0]}, {});
        const PushParams params{.sampleCount = kBrdfLutSamples, .targetSize = kBrdfLutSize};
        cmd.pushConstants<PushParams>(*lutLayout_, vk::ShaderStageFlagBits::eCompute, 0, params);
        cmd.dispatch(groups(kBrdfLutSize), groups(kBrdfLutSize), 1);
        imageBarrier(cmd, lut, vk::ImageLayout::eGeneral, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
    return lut;
}

Cubemap readbackCube(gpu::Context& ctx, const gpu::Image& cube) {
    Cubemap out;
    out.size = int(cube.extent.width);
    out.mipCount = int(cube.mipLevels);
    std::vector<vk::BufferImageCopy> regions;
    vk::DeviceSize total = 0;
    for (uint32_t m = 0; m < cube.mipLevels; ++m) {
        const uint32_t s = std::max(1u, cube.extent.width >> m);
        regions.push_back({.bufferOffset = total,
                           .imageSubresource = {vk::ImageAspectFlagBits::eColor, m, 0, 6},
                           .imageExtent = {s, s, 1}});
        total += vk::DeviceSize(s) * s * 6 * 4 * sizeof(float);
    }
    gpu::Buffer buffer = gpu::createHostBuffer(ctx, total, vk::BufferUsageFlagBits::eTransferDst);
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        gpu::transition(cmd, cube, vk::ImageLayout::eShaderReadOnlyOptimal, vk::ImageLayout::eTransferSrcOptimal);
        cmd.copyImageToBuffer(*cube.image, vk::ImageLayout::eTransferSrcOptimal, *buffer.buffer, regions);
        gpu::barrierTransferToHost(cmd);
        gpu::transition(cmd, cube, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
    for (uint32_t m = 0; m < cube.mipLevels; ++m) {
        const uint32_t s = std::max(1u, cube.extent.width >> m);
        std::vector<float> level(size_t(s) * s * 6 * 4);
        std::memcpy(level.data(), static_cast<const std::byte*>(buffer.mapped) + regions[m].bufferOffset,
                    level.size() * sizeof(float));
        out.levels.push_back(std::move(level));
    }
    return out;
}

std::vector<float> readbackBrdfTable(gpu::Context& ctx, const gpu::Image& table) {
    const uint32_t size = table.extent.width;
    std::vector<float> texels(size_t(size) * size * 4);
    gpu::Buffer buffer = gpu::createHostBuffer(ctx, texels.size() * sizeof(float), vk::BufferUsageFlagBits::eTransferDst);
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        gpu::transition(cmd, table, vk::ImageLayout::eShaderReadOnlyOptimal, vk::ImageLayout::eTransferSrcOptimal);
        cmd.copyImageToBuffer(*table.image, vk::ImageLayout::eTransferSrcOptimal, *buffer.buffer,
                              vk::BufferImageCopy{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                                  .imageExtent = {size, size, 1}});
        gpu::barrierTransferToHost(cmd);
        gpu::transition(cmd, table, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
    std::memcpy(texels.data(), buffer.mapped, texels.size() * sizeof(float));
    return texels;
}

gpu::Image uploadBrdfTable(gpu::Context& ctx, int size, std::span<const float> texels) {
    PBR_CHECK(texels.size() == size_t(size) * size * 4, "BRDF table texel count");
    gpu::Image image = gpu::createImage(ctx, {.format = vk::Format::eR32G32B32A32Sfloat,
                                              .extent = {uint32_t(size), uint32_t(size)},
                                              .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst});
    const std::array levels = {std::as_bytes(texels)};
    gpu::uploadLevels(ctx, image, levels);
    return image;
}

gpu::Image uploadCube(gpu::Context& ctx, const Cubemap& cube) {
    const uint32_t size = uint32_t(cube.size);
    gpu::Image image = gpu::createImage(ctx, {.format = vk::Format::eR32G32B32A32Sfloat,
                                              .extent = {size, size},
                                              .mipLevels = uint32_t(cube.mipCount),
                                              .cube = true,
                                              .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst |
                                                       vk::ImageUsageFlagBits::eTransferSrc});
    std::vector<std::span<const std::byte>> levels;
    for (const auto& level : cube.levels) levels.push_back(std::as_bytes(std::span(level)));
    gpu::uploadLevels(ctx, image, levels);
    return image;
}

}  // namespace pbr
