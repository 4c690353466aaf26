// The frame's camera from a loaded scene: look-at, glTF camera or automatic framing. No device.
#pragma once

#include <glm/glm.hpp>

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

}  // namespace pbr
