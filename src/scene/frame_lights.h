// The lights of a frame in the shaders' layout: enabled scene lights, then (when render.gltfLights)
// every KHR_lights_punctual light of every model, placed by its model's transform. No device.
#pragma once

#include <vector>

#include "scene/loaded_scene.h"
#include "shared/gpu_types.h"

namespace pbr {

// Throws InputError when there are more than shader::kMaxLights.
std::vector<shader::GpuLight> frameLights(const LoadedScene& scene);

}  // namespace pbr
