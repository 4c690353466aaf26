#include "render/forward_pass.h"

#include <algorithm>

namespace pbr {
namespace {

vk::ClearColorValue clearColor(const RenderSettings& r) {
    if (r.background == BackgroundKind::Color)
        return vk::ClearColorValue(std::array{r.backgroundColor.r, r.backgroundColor.g, r.backgroundColor.b,
                                              r.backgroundColor.a});
    return vk::ClearColorValue(std::array{0.0f, 0.0f, 0.0f, 0.0f});
}

// One dynamic-rendering pass over the targets: cleared or continuing what an earlier pass stored.
struct ScenePass {
    const vk::raii::CommandBuffer& cmd;
    const FrameTargets& t;
    const Pipelines& pipes;
    vk::DescriptorSet frameSet;
    vk::Pipeline bound{};

    void begin(const RenderSettings& r, bool clear, bool storeForLater) {
        const bool msaa = t.samples != vk::SampleCountFlagBits::e1;
        const vk::AttachmentLoadOp load = clear ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad;
        const vk::RenderingAttachmentInfo colorAttachment{
            .imageView = *t.color.view,
            .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
            .resolveMode = msaa ? vk::ResolveModeFlagBits::eAverage : vk::ResolveModeFlagBits::eNone,
            .resolveImageView = msaa ? *t.resolved.view : vk::ImageView{},
            .resolveImageLayout = vk::ImageLayout::eColorAttachmentOptimal,
            .loadOp = load,
            .storeOp = msaa && !storeForLater ? vk::AttachmentStoreOp::eDontCare : vk::AttachmentStoreOp::eStore,
            .clearValue = vk::ClearValue{.color = clearColor(r)}};
        const vk::RenderingAttachmentInfo depthAttachment{
            .imageView = *t.depth.view,
            .imageLayout = vk::ImageLayout::eDepthAttachmentOptimal,
            .loadOp = load,
            .storeOp = storeForLater ? vk::AttachmentStoreOp::eStore : vk::AttachmentStoreOp::eDontCare,
            .clearValue = vk::ClearValue{.depthStencil = {1.0f, 0}}};
        cmd.beginRendering({.renderArea = {{0, 0}, t.extent},
                            .layerCount = 1,
                            .colorAttachmentCount = 1,
                            .pColorAttachments = &colorAttachment,
                            .pDepthAttachment = &depthAttachment});
        setViewport(0.0f);
        cmd.setScissor(0, vk::Rect2D{{0, 0}, t.extent});
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipes.layout, 0, {frameSet}, {});
        bound = vk::Pipeline{};
    }

    void setViewport(float minDepth) {
        cmd.setViewport(0, vk::Viewport{0.0f, 0.0f, float(t.extent.width), float(t.extent.height), minDepth, 1.0f});
    }

    void draw(std::span<const Draw> list) {
        for (const Draw& d : list) {
            const vk::Pipeline wanted = pipes.forward(d.topology, d.deformed, d.blend, d.materialFeatures);
            if (wanted != bound) cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, bound = wanted);
            if (d.deformed)
                cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipes.layout, 2, {d.deform.set},
                                       {d.deform.poseOffset});
            cmd.setCullMode(d.doubleSided || d.facingPerVertex ? vk::CullModeFlagBits::eNone
                                                               : vk::CullModeFlagBits::eBack);
            cmd.setFrontFace(d.mirrored ? vk::FrontFace::eClockwise : vk::FrontFace::eCounterClockwise);
            cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipes.layout, 1, {d.material}, {});
            cmd.bindVertexBuffers(0, {d.vertices, d.instances}, {vk::DeviceSize(0), vk::DeviceSize(0)});
            cmd.bindIndexBuffer(d.indices, 0, vk::IndexType::eUint32);
            cmd.drawIndexed(d.indexCount, d.instanceCount, 0, 0, d.firstInstance);
        }
    }

    // The sky only where the draws so far left the cleared depth (its viewport puts it at depth 1
    // and it tests LESS_OR_EQUAL without writing), so covered pixels never run the sky shader;
    // samples it does reach get the same colour as when it was drawn first.
    void sky() {
        setViewport(1.0f);
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, bound = *pipes.sky);
        cmd.draw(3, 1, 0, 0);
        setViewport(0.0f);
    }
};

// Switches the frame's debug view between two passes of one command buffer.
void writeDebugView(const vk::raii::CommandBuffer& cmd, const DebugViewSlot& slot) {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const auto barrier = [&](Stage src, Access srcAccess, Stage dst, Access dstAccess) {
        const vk::MemoryBarrier2 b{.srcStageMask = src, .srcAccessMask = srcAccess, .dstStageMask = dst, .dstAccessMask = dstAccess};
        cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &b});
    };
    barrier(Stage::eAllGraphics, Access::eUniformRead, Stage::eAllTransfer, Access::eTransferWrite);
    cmd.updateBuffer<int32_t>(slot.buffer, slot.offset, slot.view);
    barrier(Stage::eAllTransfer, Access::eTransferWrite, Stage::eAllGraphics, Access::eUniformRead);
}

}  // namespace

void recordForwardPass(const vk::raii::CommandBuffer& cmd, const FrameTargets& t, const Pipelines& pipes,
                       vk::DescriptorSet frameSet, std::span<const Draw> draws, const RenderSettings& r,
                       const TransmissionBackdrop* backdrop, const DebugViewSlot& viewSlot, vk::Buffer readback) {
    const bool msaa = t.samples != vk::SampleCountFlagBits::e1;
    gpu::transition(cmd, t.color, vk::ImageLayout::eUndefined, vk::ImageLayout::eColorAttachmentOptimal);
    gpu::transition(cmd, t.depth, vk::ImageLayout::eUndefined, vk::ImageLayout::eDepthAttachmentOptimal,
                    vk::ImageAspectFlagBits::eDepth);
    if (msaa)
        gpu::transition(cmd, t.resolved, vk::ImageLayout::eUndefined, vk::ImageLayout::eColorAttachmentOptimal);
    const auto firstTransmissive = std::find_if(draws.begin(), draws.end(), [](const Draw& d) { return d.transmissive() || d.blend; });
    const bool split = backdrop && std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.transmissive(); });
    const gpu::Image& result = t.result();
    ScenePass pass{cmd, t, pipes, frameSet};
    pass.begin(r, true, split);
    pass.draw(std::span(draws.begin(), firstTransmissive));
    if (r.background == BackgroundKind::Environment) pass.sky();
    if (split) {
        // The opaque scene so far becomes the backdrop; drawing then goes on over it.
        cmd.endRendering();
        gpu::transition(cmd, result, vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eTransferSrcOptimal);
        backdrop->record(cmd, *result.image);
        gpu::transition(cmd, result, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eColorAttachmentOptimal);
        if (msaa) gpu::transition(cmd, t.color, vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eColorAttachmentOptimal);
        gpu::transition(cmd, t.depth, vk::ImageLayout::eDepthAttachmentOptimal, vk::ImageLayout::eDepthAttachmentOptimal,
                        vk::ImageAspectFlagBits::eDepth);
        if (viewSlot.view == shader::kViewFinal) {
            pass.begin(r, false, false);
        } else {  // the opaque scene was drawn in the final view for the backdrop: again in this one
            writeDebugView(cmd, viewSlot);
            pass.begin(r, true, false);
            pass.draw(std::span(draws.begin(), firstTransmissive));
            if (r.background == BackgroundKind::Environment) pass.sky();
        }
    }
    pass.draw(std::span(firstTransmissive, draws.end()));
    cmd.endRendering();
    gpu::transition(cmd, result, vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eTransferSrcOptimal);
    cmd.copyImageToBuffer(*result.image, vk::ImageLayout::eTransferSrcOptimal, readback,
                          vk::BufferImageCopy{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                              .imageExtent = {t.extent.width, t.extent.height, 1}});
    gpu::barrierTransferToHost(cmd);
}

}  // namespace pbr
