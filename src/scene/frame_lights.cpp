#include "scene/frame_lights.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pbr {
namespace {

int gpuKind(LightType type) {
    return type == LightType::Directional ? shader::kLightDirectional
           : type == LightType::Spot      ? shader::kLightSpot
                                          : shader::kLightPoint;
}

// Scene lights: the thesis's attenuation (r0 / r)² and a smoothstep cone.
shader::GpuLight toGpu(const LightDesc& light) {
    shader::GpuLight g{};
    g.positionType = glm::vec4(light.position, float(gpuKind(light.type)));
    g.directionRange = glm::vec4(light.direction, 0.0f);
    g.colorR0 = glm::vec4(light.color * light.intensity, light.r0);
    g.cone = {std::cos(glm::radians(light.innerConeDeg)), std::cos(glm::radians(light.outerConeDeg)),
              float(shader::kFalloffThesis), light.castsShadow ? 0.0f : -1.0f};
    return g;
}

// KHR_lights_punctual lights: the physical 1/r² falloff with the extension's range window.
shader::GpuLight toGpu(const PunctualLight& light, const glm::mat4& transform) {
    shader::GpuLight g{};
    g.positionType = glm::vec4(glm::vec3(transform * glm::vec4(light.position, 1.0f)), float(gpuKind(light.type)));
    g.directionRange = glm::vec4(glm::normalize(glm::mat3(transform) * light.direction), light.range);
    g.colorR0 = glm::vec4(light.color * light.intensity, 1.0f);
    g.cone = {std::cos(light.innerConeAngle), std::cos(light.outerConeAngle), float(shader::kFalloffKhr), 0.0f};
    return g;
}

}  // namespace

std::vector<shader::GpuLight> frameLights(const LoadedScene& loaded) {
    std::vector<shader::GpuLight> lights;
    for (const LightDesc& light : loaded.scene.lights)
        if (light.enabled) lights.push_back(toGpu(light));
    if (loaded.scene.render.useGltfLights)
        for (const PlacedModel& placed : loaded.models)
            for (const PunctualLight& light : placed.model.lights) lights.push_back(toGpu(light, placed.transform));
    if (lights.size() > size_t(shader::kMaxLights))
        throw InputError(loaded.scene.sourceFile.empty() ? "scene" : loaded.scene.sourceFile.string(),
                         std::to_string(lights.size()) + " lights (scene lights plus glTF lights) exceed the limit of " +
                             std::to_string(shader::kMaxLights) + " per frame");
    return lights;
}

}  // namespace pbr
