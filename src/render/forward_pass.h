// Records one frame of the forward pass: clear, opaque and masked draws, the sky where they left
// the background, transmissive draws, blended draws (in the order given: the caller sorts them
// back to front), MSAA resolve, copy to the readback buffer. With a transmission backdrop the
// pass is split after the sky: what is drawn so far is copied into the backdrop (with its mips),
// and the transmissive and blended draws continue on the same colour and depth.
#pragma once

#include <span>

#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/pipelines.h"
#include "render/transmission_backdrop.h"
#include "scene/scene.h"

namespace pbr {

// Where the frame's debug view (FrameUniforms.modes.y) lives in its uniform buffer. With a
// backdrop, the caller writes the final view there: what transmissive surfaces show through them
// is the opaque scene as it looks, whatever term is being viewed. For another view the pass then
// writes `view` and draws the opaque scene again in it before the transmissive draws.
struct DebugViewSlot {
    vk::Buffer buffer;
    vk::DeviceSize offset = 0;
    int32_t view = 0;
};

// `draws` in the order opaque (not transmissive), transmissive (not blended), blended. `backdrop`
// is required when a draw is transmissive; it must be of the targets' extent.
void recordForwardPass(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const Pipelines& pipes,
                       vk::DescriptorSet frameSet, std::span<const Draw> draws, const RenderSettings& settings,
                       const TransmissionBackdrop* backdrop, const DebugViewSlot& viewSlot, vk::Buffer readback);

}  // namespace pbr
