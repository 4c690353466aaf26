#include "render/shadow_pass.h"

#include <cstring>

#include "core/error.h"

#include "gpu/pipeline.h"
#include "shadow.vert.spv.h"
#include "shadow_deformed.vert.spv.h"
#include "shadow_mask.frag.spv.h"

namespace pbr {
static_assert(sizeof(shader::ShadowView) == 80, "std430 layout of ShadowView");

namespace {

// Blended and transmissive surfaces let light through (no coloured or caustic shadows are
// modelled); points and lines cast none.
bool castsShadow(const Draw& d) { return !d.blend && !d.transmissive() && d.topology == Topology::Triangles; }

// The bytes that decide a shadow image's content; empty when it must be redrawn regardless.
std::vector<std::byte> contentKey(std::span<const Draw> draws, std::span<const shader::ShadowView> views) {
    std::vector<std::byte> key;
    const auto append = [&key](const auto& value) {
        const auto* bytes = reinterpret_cast<const std::byte*>(&value);
        key.insert(key.end(), bytes, bytes + sizeof value);
    };
    for (const shader::ShadowView& view : views) append(view);
    for (const Draw& d : draws) {
        if (!castsShadow(d)) continue;
        if (d.masked) return {};
        append(static_cast<VkBuffer>(d.vertices));
        append(static_cast<VkBuffer>(d.indices));
        append(d.indexCount);
        append(d.instanceCount);
        for (const DrawConstants& instance : d.instanceConstants) append(instance.model);
        if (d.deformed) append(d.deform.poseHash);  // the joint matrices and weights of the slice
    }
    append(views.size());  // non-empty even without views: the placeholder is a content too
    return key;
}

// Slope-scaled bias in the depth pass, on top of the receiver's normal offset (shadows.glsl):
// the offset handles surfaces facing the light, the slope term the steep ones.
constexpr float kDepthBiasSlope = 1.5f;
constexpr float kDepthBiasConstant = 1.0f;

gpu::GraphicsPipelineDesc depthOnly(vk::PipelineLayout layout) {
    gpu::GraphicsPipelineDesc desc;
    desc.vertexSpirv = shadow_vert_spv;
    desc.layout = layout;
    desc.bindings = {{0, sizeof(Vertex), vk::VertexInputRate::eVertex}, instanceBinding()};
    desc.attributes = {{0, 0, vk::Format::eR32G32B32Sfloat, uint32_t(offsetof(Vertex, position))},
                       {3, 0, vk::Format::eR32G32Sfloat, uint32_t(offsetof(Vertex, uv0))},
                       {4, 0, vk::Format::eR32G32Sfloat, uint32_t(offsetof(Vertex, uv1))},
                       {5, 0, vk::Format::eR32G32B32A32Sfloat, uint32_t(offsetof(Vertex, color))}};
    for (const auto& a : instanceAttributes(false)) desc.attributes.push_back(a);
    desc.colorFormat = vk::Format::eUndefined;
    desc.depthFormat = kShadowFormat;
    // Both faces cast: open and single-sided meshes still block light, and the bias, not the
    // culling, keeps surfaces from shadowing themselves.
    desc.cullMode = vk::CullModeFlagBits::eNone;
    desc.depthBiasConstant = kDepthBiasConstant;
    desc.depthBiasSlope = kDepthBiasSlope;
    return desc;
}

}  // namespace

ShadowPipelines::ShadowPipelines(const gpu::Context& ctx, const Pipelines& forward)
    : ctx_(ctx), layout_(*forward.layout) {
    opaque_ = gpu::createGraphicsPipeline(ctx.device(), depthOnly(layout_));
}

vk::Pipeline ShadowPipelines::deformed(bool masked) {
    vk::raii::Pipeline& pipeline = masked ? maskedDeformed_ : opaqueDeformed_;
    if (!*pipeline) {
        gpu::GraphicsPipelineDesc desc = depthOnly(layout_);
        desc.vertexSpirv = shadow_deformed_vert_spv;
        if (masked) desc.fragmentSpirv = shadow_mask_frag_spv;
        pipeline = gpu::createGraphicsPipeline(ctx_.device(), desc);
    }
    return *pipeline;
}

vk::Pipeline ShadowPipelines::masked() {
    if (!*masked_) {
        gpu::GraphicsPipelineDesc desc = depthOnly(layout_);
        desc.fragmentSpirv = shadow_mask_frag_spv;
        masked_ = gpu::createGraphicsPipeline(ctx_.device(), desc);
    }
    return *masked_;
}

ShadowMaps::ShadowMaps(const gpu::Context& ctx) {
    sampler_ = ctx.device().createSampler({.magFilter = vk::Filter::eLinear,
                                           .minFilter = vk::Filter::eLinear,
                                           .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                           .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                           .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                           .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                           .compareEnable = true,
                                           .compareOp = vk::CompareOp::eLessOrEqual,
                                           .maxLod = 0.0f,
                                           .borderColor = vk::BorderColor::eFloatOpaqueWhite});
    views_ = gpu::createHostBuffer(ctx, sizeof(shader::ShadowView) * shader::kMaxShadowLayers,
                                   vk::BufferUsageFlagBits::eStorageBuffer);
}

void ShadowMaps::useImage(const gpu::Context& ctx, int size, int layers) {
    if (size == size_ && layers == layers_) return;
    drawn_.clear();
    layerViews_.clear();
    image_ = gpu::createImage(ctx, {.format = kShadowFormat,
                                    .extent = {uint32_t(size), uint32_t(size)},
                                    .arrayLayers = uint32_t(layers),
                                    .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment |
                                             vk::ImageUsageFlagBits::eSampled,
                                    .aspect = vk::ImageAspectFlagBits::eDepth});
    for (int layer = 0; layer < layers; ++layer)
        layerViews_.push_back(ctx.device().createImageView(
            {.image = *image_.image,
             .viewType = vk::ImageViewType::e2D,
             .format = kShadowFormat,
             .subresourceRange = {vk::ImageAspectFlagBits::eDepth, 0, 1, uint32_t(layer), 1}}));
    size_ = size;
    layers_ = layers;
}

void ShadowMaps::render(gpu::Context& ctx, ShadowPipelines* pipes, vk::PipelineLayout layout,
                        std::span<const Draw> draws, std::span<const shader::ShadowView> views, int mapSize) {
    PBR_CHECK(views.size() <= size_t(shader::kMaxShadowLayers), "too many shadow layers");
    std::vector<std::byte> key = contentKey(draws, views);
    if (!key.empty() && key == drawn_ && size_ == (views.empty() ? 1 : mapSize)) return;
    PBR_CHECK(views.empty() || pipes, "shadow layers without depth pipelines");
    const int size = views.empty() ? 1 : mapSize;
    useImage(ctx, size, std::max<int>(int(views.size()), 1));
    if (!views.empty()) std::memcpy(views_.mapped, views.data(), views.size_bytes());
    const vk::Extent2D extent{uint32_t(size), uint32_t(size)};
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        gpu::transition(cmd, image_, vk::ImageLayout::eUndefined, vk::ImageLayout::eDepthAttachmentOptimal,
                        vk::ImageAspectFlagBits::eDepth);
        for (int layer = 0; layer < layers_; ++layer) {
            const vk::RenderingAttachmentInfo depth{.imageView = *layerViews_[size_t(layer)],
                                                    .imageLayout = vk::ImageLayout::eDepthAttachmentOptimal,
                                                    .loadOp = vk::AttachmentLoadOp::eClear,
                                                    .storeOp = vk::AttachmentStoreOp::eStore,
                                                    .clearValue = vk::ClearValue{.depthStencil = {1.0f, 0}}};
            cmd.beginRendering({.renderArea = {{0, 0}, extent}, .layerCount = 1, .pDepthAttachment = &depth});
            if (size_t(layer) < views.size() && views[size_t(layer)].params.w == 0.0f) {
                cmd.setViewport(0, vk::Viewport{0.0f, 0.0f, float(size), float(size), 0.0f, 1.0f});
                cmd.setScissor(0, vk::Rect2D{{0, 0}, extent});
                vk::Pipeline bound{};
                for (const Draw& d : draws) {
                    if (!castsShadow(d)) continue;
                    const vk::Pipeline wanted = d.deformed ? pipes->deformed(d.masked)
                                                : d.masked   ? pipes->masked()
                                                             : pipes->opaque();
                    if (wanted != bound) cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, bound = wanted);
                    if (d.deformed)
                        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, layout, 2, {d.deform.set},
                                               {d.deform.poseOffset});
                    if (d.masked) cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, layout, 1, {d.material}, {});
                    cmd.pushConstants<glm::mat4>(layout, vk::ShaderStageFlagBits::eVertex, 0,
                                                 views[size_t(layer)].viewProj);
                    cmd.bindVertexBuffers(0, {d.vertices, d.instances}, {vk::DeviceSize(0), vk::DeviceSize(0)});
                    cmd.bindIndexBuffer(d.indices, 0, vk::IndexType::eUint32);
                    cmd.drawIndexed(d.indexCount, d.instanceCount, 0, 0, d.firstInstance);
                }
            }
            cmd.endRendering();
        }
        gpu::transition(cmd, image_, vk::ImageLayout::eDepthAttachmentOptimal,
                        vk::ImageLayout::eShaderReadOnlyOptimal, vk::ImageAspectFlagBits::eDepth);
    });
    drawn_ = std::move(key);
}

}  // namespace pbr
