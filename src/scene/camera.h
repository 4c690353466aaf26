// The frame's camera from a loaded scene: look-at, glTF camera or automatic framing. No device.
#pragma once

#include <glm/glm.hpp>
#include <optional>

#include "scene/loaded_scene.h"

namespace pbr {

// Camera matrices for a frame (Vulkan clip space: y down, depth 0..1).
struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 position{0.0f};
    float nearPlane = 0.1f, farPlane = 100.0f;
};

// The camera for `scene` at `aspect` (width / height): explicit look-at, a glTF camera, or the
// automatic framing described in docs/scene-format.md.
CameraMatrices computeCamera(const LoadedScene& scene, float aspect);

// The same camera as an explicit look-at description (position, target, up, fov; near/far as
// the scene gives them, or the glTF camera's): what --dump-scene writes, so a framing can be
// copied and one thing changed. nullopt for an orthographic glTF camera, which look-at cannot
// express. Throws what computeCamera throws.
std::optional<CameraDesc> resolvedLookAt(const LoadedScene& scene, float aspect);

}  // namespace pbr
