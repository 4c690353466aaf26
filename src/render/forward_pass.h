// Records one frame of the forward pass: clear, opaque and masked draws, the sky where they left
// the background, blended draws (in the order given: the caller sorts them back to front), MSAA
// resolve, copy to the readback buffer.
#pragma once

#include <span>

#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/pipelines.h"
#include "scene/scene.h"

namespace pbr {

void recordForwardPass(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const Pipelines& pipes,
                       vk::DescriptorSet frameSet, std::span<const Draw> draws, const RenderSettings& settings,
                       vk::Buffer readback);

}  // namespace pbr
