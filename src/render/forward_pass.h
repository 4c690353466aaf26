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

// `draws` in the order opaque (not transmissive), transmissive (not blended), blended. `backdrop`
// is required when a draw is transmissive; it must be of the targets' extent.
void recordForwardPass(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const Pipelines& pipes,
                       vk::DescriptorSet frameSet, std::span<const Draw> draws, const RenderSettings& settings,
                       const TransmissionBackdrop* backdrop, vk::Buffer readback);

}  // namespace pbr
