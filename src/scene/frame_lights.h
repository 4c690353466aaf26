// The lights of a frame in the shaders' layout: enabled scene lights, then (when render.gltfLights)
// every KHR_lights_punctual light of every model, placed by its model's transform. No device.
// GpuLight::cone.w is 0 for a light that casts a shadow and -1 for one that does not
// (planShadowViews replaces it with the light's first shadow layer).
#pragma once

#include <vector>

#include "scene/loaded_scene.h"
#include "shared/gpu_types.h"

namespace pbr {

// Throws InputError when there are more than shader::kMaxLights.
std::vector<shader::GpuLight> frameLights(const LoadedScene& scene);

}  // namespace pbr
